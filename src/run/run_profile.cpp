#include "polyform/run/run_profile.hpp"

#include <cstdio>
#include <vector>

namespace polyform {
namespace {

struct Part {
  const char* key;
  const char* what;
  double seconds;
};

std::vector<Part> parts(const RunProfile& p) {
  std::vector<Part> out = {{"setup", "setup: plant, law, output files", p.setup},
                           {"law", "formation law", p.step.law},
                           {"plant", "robots: control and physics", p.step.plant},
                           {"reference", "ideal agents tracked (virtual feed)", p.step.reference},
                           {"step_rest", "commands, centre point, events, sensing", p.step.rest},
                           {"sampling", "output samples' figures", p.sampling},
                           {"recording", "CSV, contacts, events written", p.recording},
                           {"visuals", "frames, video, figures", p.visuals},
                           {"output", "metrics.json, view page", p.output}};
  double sum = 0.0;
  for (const Part& part : out) sum += part.seconds;
  out.push_back({"other", "the rest (progress, the loop itself)", p.wall - sum});
  return out;
}

struct Phase {
  const char* key;
  const char* what;
  const char* where;
  double StepPhases::*field;
};

// In the order of a step; `where` says which threads run it (docs/physics.md, Speed at scale).
constexpr Phase kPhases[] = {
    {"predict", "gravity, damping, motion, boxes", "all threads", &StepPhases::predict},
    {"boxes", "boxes into the broadphase tree", "one thread", &StepPhases::boxes},
    {"pairs", "new pairs and narrow phase", "one thread; ground contacts on all", &StepPhases::pairs},
    {"islands", "simulation islands", "one thread, beside the ground contacts", &StepPhases::islands},
    {"solve_serial", "solve: sorts, island build, batching", "mostly one thread", &StepPhases::solve_serial},
    {"solve_groups", "solve: solver groups", "all threads", &StepPhases::solve_groups},
    {"integrate", "integration", "all threads", &StepPhases::integrate},
};

double share(double seconds, double wall) { return wall > 0.0 ? seconds / wall : 0.0; }

}  // namespace

nlohmann::json to_json(const RunProfile& p) {
  nlohmann::json j;
  j["wall_time_s"] = p.wall;
  j["control_steps"] = p.step.steps;
  j["threads"] = p.threads;
  nlohmann::json& out = j["parts"];
  for (const Part& part : parts(p)) out[part.key] = {{"s", part.seconds}, {"share", share(part.seconds, p.wall)}};
  if (!p.physics) {
    j["physics"] = nullptr;
    return j;
  }
  const StepPhases& ph = *p.physics;
  const double per_step = ph.steps > 0 ? 1e3 / static_cast<double>(ph.steps) : 0.0;
  nlohmann::json& phys = j["physics"];
  phys["steps"] = ph.steps;
  for (const Phase& phase : kPhases) {
    phys["ms_per_step"][phase.key] = ph.*phase.field * per_step;
    phys["threads"][phase.key] = phase.where;
  }
  phys["ms_per_step"]["step"] = ph.step * per_step;
  return j;
}

std::string format_profile(const RunProfile& p) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "where the time went (wall %.2f s, %ld control steps):\n", p.wall, p.step.steps);
  out += line;
  for (const Part& part : parts(p)) {
    std::snprintf(line, sizeof line, "  %-42s %9.3f s %6.1f %%\n", part.what, part.seconds,
                  100.0 * share(part.seconds, p.wall));
    out += line;
  }
  if (!p.physics || p.physics->steps == 0) return out;
  const StepPhases& ph = *p.physics;
  const double per_step = 1e3 / static_cast<double>(ph.steps);
  std::snprintf(line, sizeof line, "physics: %ld steps on %d thread%s, %.3f ms each:\n", ph.steps, p.threads,
                p.threads == 1 ? "" : "s", ph.step * per_step);
  out += line;
  for (const Phase& phase : kPhases) {
    std::snprintf(line, sizeof line, "  %-42s %9.3f ms  %s\n", phase.what, ph.*phase.field * per_step, phase.where);
    out += line;
  }
  return out;
}

}  // namespace polyform
