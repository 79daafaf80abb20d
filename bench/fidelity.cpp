// How faithful a physics setting is: every manoeuvre run at the setting and at a converged
// reference (the default physics model at 1/16 of the default step and 16x its solver iterations,
// --reference=K for another factor),
// and the difference measured in physical terms: the largest distance between the robot's
// positions in the two runs over the stated part of the manoeuvre (mm), the largest hinge error (mm) and the
// delay of the first contacts (ms), and the same position and hinge measures for a failed robot
// braked from rest and left standing. The convergence of the reference itself is shown by the
// same measures for the reference at half its step and twice its iterations.
// Manoeuvres are "chosen" (the ones the settings were chosen on) or "held back" (reported, never
// used to choose). Prints a markdown table; docs/physics.md ("Fidelity") holds its output.
// Run: build/bench/fidelity [--settings=defaults,full_model,...] [--reference=16] [--jobs=2]
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <future>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "polyform/models/bullet_plant.hpp"
#include "polyform/models/robot_model.hpp"
#include "support/manoeuvres.hpp"

namespace polyform {
namespace {

constexpr double kDt = 1.0 / 60.0;  // s, the control step of every config

// The bounds, in physical terms, and why.
// Position: the 10 mm to which the tests hold a robot's stop at a point, the tightest tolerance
// any result of polyform is judged by (spacing, clearance and tracking are judged in metres).
constexpr double kPositionBoundMm = 10.0;
// Hinge: 1 mm of wheel axle drift out of its bearing, under 0.3 % of the wheel radius.
constexpr double kHingeBoundMm = 1.0;
// Contact onset: one control step, the resolution at which runs report contacts and metrics.
constexpr double kOnsetBoundMs = 1000.0 * kDt;

using testing::Reference;
using testing::ReferenceFn;

struct Manoeuvre {
  std::string name;  ///< with its path, for the table
  bool held_back = false;
  ReferenceFn ref;
  Pose2 start;
  double duration = 0.0;  ///< s
  double settle = 0.0;    ///< s: the measures are taken from then on, past the start from rest
};

Pose2 pose(double x, double y, double theta) {
  Pose2 p;
  p.position = {x, y};
  p.theta = theta;
  return p;
}

Manoeuvre circle(double R, double v, bool held_back) {
  std::ostringstream name;
  name << "circle R " << R << " m at " << v << " m/s, from rest on it, 20-40 s";
  return {name.str(), held_back, testing::circle_path(R, v), pose(R, 0.0, std::numbers::pi / 2), 40.0, 20.0};
}

Manoeuvre figure_eight(double A, double w, bool held_back) {
  std::ostringstream name;
  name << "figure-eight " << 2 * A << " x " << A << " m, peak " << std::round(A * w * std::numbers::sqrt2 * 10) / 10.0
       << " m/s, 15-50 s";
  // Facing along the path at the crossing (its velocity is (A w, A w) at t = 0).
  return {name.str(), held_back, testing::figure_eight_path(A, w), pose(0.0, 0.0, std::numbers::pi / 4), 50.0, 15.0};
}

// A smooth (quintic) move of `length` m toward `angle_deg` from the heading, from rest to rest
// in T s, then held at rest for `hold` s (the controller's stop zone).
Manoeuvre rest_to_rest(double length, double angle_deg, double T, bool held_back, double hold = 8.0) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d dir(std::cos(a), std::sin(a));
  std::ostringstream name;
  name << "rest to rest " << length << " m, goal " << angle_deg << " deg from the heading, in " << T << " s, ";
  if (hold > 8.0) name << "then held at rest, ";
  name << "0-" << T + hold << " s";
  return {name.str(),          held_back, testing::rest_to_rest_path({0.0, 0.0}, dir, length, T),
          pose(0.0, 0.0, 0.0), T + hold,  0.0};
}

// Constant acceleration along the heading from rest.
Manoeuvre accelerate(double a, double T, bool held_back) {
  std::ostringstream name;
  name << "straight, " << a << " m/s^2 from rest, 0-" << T << " s";
  auto ref = [a](double t) { return Reference{{0.5 * a * t * t, 0.0}, {a * t, 0.0}, {a, 0.0}}; };
  return {name.str(), held_back, ref, pose(0.0, 0.0, 0.0), T, 0.0};
}

// A sinusoidal slalom at constant forward speed.
Manoeuvre slalom(double v, double amplitude, double wavelength, bool held_back) {
  const double k = 2 * std::numbers::pi / wavelength;
  std::ostringstream name;
  name << "slalom at " << v << " m/s, +-" << amplitude << " m every " << wavelength << " m, 15-40 s";
  auto ref = [=](double t) {
    const double x = v * t;
    return Reference{{x, amplitude * std::sin(k * x)},
                     {v, amplitude * k * v * std::cos(k * x)},
                     {0.0, -amplitude * k * k * v * v * std::sin(k * x)}};
  };
  return {name.str(), held_back, ref, pose(0.0, 0.0, std::atan(amplitude * k)), 40.0, 15.0};
}

std::vector<Manoeuvre> manoeuvres() {
  return {
      // Chosen: the accuracy figures the settings were chosen on.
      accelerate(2.0, 3.0, false),
      circle(30.0, 8.0, false),
      figure_eight(30.0, 0.2, false),
      rest_to_rest(40.0, 0.0, 10.0, false),
      rest_to_rest(40.0, 90.0, 10.0, false),
      // Held back.
      circle(10.0, 2.0, true),
      circle(20.0, 5.0, true),
      circle(50.0, 10.0, true),
      circle(80.0, 12.0, true),
      figure_eight(15.0, 0.3, true),
      rest_to_rest(30.0, 180.0, 12.0, true),
      rest_to_rest(60.0, -45.0, 12.0, true),
      slalom(5.0, 2.0, 40.0, true),
      // A robot held where it stopped, as at a formed polygon.
      rest_to_rest(40.0, 30.0, 10.0, true, 120.0),
  };
}

struct Trace {
  std::vector<Eigen::Vector2d> q;  ///< per control step
  std::vector<double> error;       ///< m, distance to the reference, per control step
  double hinge_max = 0.0;          ///< m
  bool finite = true;
};

RobotModel robot() { return load_robot_model(robot_model_path("diff_drive")); }

// The virtual feed: the robot tracks the reference, as every run's robots track their agents.
Trace run(const Manoeuvre& m, const WorldSpec& physics) {
  Experiment e;
  e.physics = physics;
  BulletPlant plant(e, robot());
  plant.add_robot(0, m.start);
  std::vector<RobotState> states;
  std::vector<Command> commands(1);
  Trace out;
  const int steps = static_cast<int>(std::lround(m.duration / kDt));
  out.q.reserve(steps + 1);
  for (int k = 0; k < steps; ++k) {
    plant.sense(states);
    const Reference r = m.ref(k * kDt);
    out.q.push_back(states[0].q);
    out.error.push_back((states[0].q - r.q).norm());
    if (!states[0].q.allFinite()) {
      out.finite = false;
      return out;
    }
    commands[0].has_reference = true;
    commands[0].u = r.a;
    commands[0].q_d = r.q;
    commands[0].p_d = r.p;
    plant.advance(commands, kDt);
    out.hinge_max = std::max(out.hinge_max, plant.diff_drive(0).joint_error());
  }
  plant.sense(states);
  out.q.push_back(states[0].q);
  out.error.push_back((states[0].q - m.ref(steps * kDt).q).norm());
  return out;
}

// A failed robot: braked from rest at t = 0 and left standing (it falls asleep once at rest).
constexpr double kStandingSeconds = 60.0;

Trace run_standing(const WorldSpec& physics) {
  Experiment e;
  e.physics = physics;
  BulletPlant plant(e, robot());
  plant.add_robot(0, pose(0.0, 0.0, 0.3));
  plant.fail_robot(0);
  std::vector<RobotState> states;
  const std::vector<Command> commands(1);  // a failed robot takes none
  Trace out;
  const int steps = static_cast<int>(std::lround(kStandingSeconds / kDt));
  for (int k = 0;; ++k) {
    plant.sense(states);
    out.q.push_back(states[0].q);
    if (!states[0].q.allFinite()) {
      out.finite = false;
      return out;
    }
    if (k == steps) return out;
    plant.advance(commands, kDt);
    out.hinge_max = std::max(out.hinge_max, plant.diff_drive(0).joint_error());
  }
}

std::size_t first_step(const Manoeuvre& m) { return static_cast<std::size_t>(std::lround(m.settle / kDt)); }

// The contact scene of BulletPlant.RecordsRobotAndObstacleContacts (two robots head-on, one into
// an obstacle, tests/support/manoeuvres.hpp) for 5 s: the first onset of each kind, s (-1 if none).
struct Onsets {
  double robot = -1.0;
  double obstacle = -1.0;
};

Onsets run_contacts(const WorldSpec& physics) {
  BulletPlant plant(testing::contact_scene(physics), robot());
  testing::run_contact_scene(plant, 5.0, kDt);
  std::vector<Contact> contacts;
  plant.drain_contacts(contacts);
  Onsets out;
  for (const Contact& c : contacts) {
    double& first = c.with == Contact::With::Robot ? out.robot : out.obstacle;
    if (first < 0.0) first = c.time;
  }
  return out;
}

struct Setting {
  std::string name;
  std::string meaning;
  WorldSpec physics;
};

WorldSpec converged(int refinement) {
  WorldSpec w = WorldSpec::full_model();  // every option at its most detailed, finer and longer
  w.rate_hz *= refinement;
  w.solver_iterations *= refinement;
  return w;
}

// The defaults, and each setting one change away from them that would be faster (a longer
// step, fewer iterations) or more detailed; the full model at three rates.
std::vector<Setting> known_settings() {
  const WorldSpec d;
  WorldSpec d60 = d;
  d60.rate_hz = 60.0;
  WorldSpec d8 = d;
  d8.solver_iterations = 8;
  WorldSpec d16 = d;
  d16.solver_iterations = 16;
  WorldSpec d_step = d;
  d_step.velocity_sensing = WorldSpec::VelocitySensing::Step;
  const WorldSpec full = WorldSpec::full_model();
  WorldSpec full120 = full;
  full120.rate_hz = 120.0;
  WorldSpec full480 = full;
  full480.rate_hz = 480.0;
  return {
      {"defaults", "the defaults (120 Hz, 10 iterations, the caster a support, one ground point per wheel, ...)", d},
      {"defaults_60hz", "the defaults at 60 Hz, one physics step per control step", d60},
      {"defaults_8it", "the defaults with 8 solver iterations", d8},
      {"defaults_16it", "the defaults with 16 solver iterations", d16},
      {"defaults_step_sensing", "the defaults with the velocity read as Bullet stores it", d_step},
      {"full_model", "WorldSpec::full_model() (240 Hz, 10 iterations, every option at its most detailed)", full},
      {"full_model_120hz", "the full model at 120 Hz", full120},
      {"full_model_480hz", "the full model at 480 Hz", full480},
  };
}

struct Result {
  std::vector<double> deviation_mm;  ///< per manoeuvre, against the reference
  std::vector<double> hinge_mm;      ///< per manoeuvre
  Onsets onsets;
};

// The largest distance between the robot's positions in two runs, from step `from` on.
double max_deviation_mm(const Trace& a, const Trace& b, std::size_t from) {
  if (!a.finite || !b.finite || a.q.size() != b.q.size()) return INFINITY;
  double d = 0.0;
  for (std::size_t k = from; k < a.q.size(); ++k) d = std::max(d, (a.q[k] - b.q[k]).norm());
  return 1000.0 * d;
}

// The RMS distance to the reference path from step `from` on (the tracking figures of the tests).
double rms_error_mm(const Trace& a, std::size_t from) {
  if (!a.finite) return INFINITY;
  double sum2 = 0.0;
  for (std::size_t k = from; k < a.error.size(); ++k) sum2 += a.error[k] * a.error[k];
  return 1000.0 * std::sqrt(sum2 / static_cast<double>(a.error.size() - from));
}

double onset_delay_ms(double t, double ref) { return t < 0.0 || ref < 0.0 ? INFINITY : 1000.0 * (t - ref); }

std::string cell(double value, double bound) {
  char buf[64];
  if (!std::isfinite(value)) return "failed";
  std::snprintf(buf, sizeof buf, std::abs(value) <= bound ? "%.2f" : "**%.2f**", value);
  return buf;
}

int usage(const char* why) {
  std::fprintf(stderr,
               "fidelity: %s\nusage: fidelity [--settings=NAME,NAME,...] [--reference=K] [--jobs=N]\n"
               "settings: defaults, defaults_60hz, defaults_8it, defaults_16it, defaults_step_sensing, full_model, "
               "full_model_120hz, full_model_480hz (default: all)\n"
               "--reference=K: the reference is the full model at K times its rate and iterations (16),\n"
               "its convergence shown at 2K\n",
               why);
  return 2;
}

int main_impl(int argc, char** argv) {
  std::vector<Setting> settings = known_settings();
  int jobs = 2;
  int refinement = 16;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--jobs=", 0) == 0) {
      jobs = std::atoi(arg.c_str() + 7);
      if (jobs < 1) return usage("--jobs needs a whole number >= 1");
    } else if (arg.rfind("--reference=", 0) == 0) {
      refinement = std::atoi(arg.c_str() + 12);
      if (refinement < 2) return usage("--reference needs a whole number >= 2");
    } else if (arg.rfind("--settings=", 0) == 0) {
      std::vector<Setting> picked;
      std::stringstream names(arg.substr(11));
      for (std::string name; std::getline(names, name, ',');) {
        const auto it =
            std::find_if(settings.begin(), settings.end(), [&](const Setting& s) { return s.name == name; });
        if (it == settings.end()) return usage(("no setting named " + name).c_str());
        picked.push_back(*it);
      }
      settings = picked;
    } else {
      return usage(("unknown argument " + arg).c_str());
    }
  }
  const std::vector<Manoeuvre> ms = manoeuvres();
  // Column 0 is the reference, column 1 the reference refined once more (its convergence).
  std::vector<Setting> columns = {{"reference", "", converged(refinement)}, {"refined", "", converged(2 * refinement)}};
  columns.insert(columns.end(), settings.begin(), settings.end());

  // Every (column, manoeuvre) run is independent: `jobs` at a time.
  std::vector<std::vector<Trace>> traces(columns.size(), std::vector<Trace>(ms.size()));
  std::vector<Onsets> onsets(columns.size());
  std::vector<Trace> standing(columns.size());
  std::vector<std::function<void()>> work;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (std::size_t k = 0; k < ms.size(); ++k)
      work.emplace_back([&, c, k] { traces[c][k] = run(ms[k], columns[c].physics); });
    work.emplace_back([&, c] { onsets[c] = run_contacts(columns[c].physics); });
    work.emplace_back([&, c] { standing[c] = run_standing(columns[c].physics); });
  }
  // The references first: they take longest.
  std::size_t next = 0;
  std::vector<std::future<void>> running;
  while (next < work.size() || !running.empty()) {
    while (next < work.size() && static_cast<int>(running.size()) < jobs)
      running.push_back(std::async(std::launch::async, work[next++]));
    running.front().get();
    running.erase(running.begin());
  }

  std::printf("Bounds: position %.0f mm over the stated part of each path, hinge %.0f mm, contact onset %.1f ms.\n",
              kPositionBoundMm, kHingeBoundMm, kOnsetBoundMs);
  std::printf("Reference: %.0f Hz, %d iterations; refined: %.0f Hz, %d iterations.\n\n", columns[0].physics.rate_hz,
              columns[0].physics.solver_iterations, columns[1].physics.rate_hz, columns[1].physics.solver_iterations);
  std::printf("| measure (against the reference) | bound |");
  for (std::size_t c = 1; c < columns.size(); ++c) std::printf(" %s |", columns[c].name.c_str());
  std::printf("\n|---|---|");
  for (std::size_t c = 1; c < columns.size(); ++c) std::printf("---|");
  std::printf("\n");
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const std::size_t from = first_step(ms[k]);
    std::printf("| %s%s: largest position difference (mm) | %.0f |", ms[k].held_back ? "(held back) " : "",
                ms[k].name.c_str(), kPositionBoundMm);
    for (std::size_t c = 1; c < columns.size(); ++c) {
      std::printf(" %s |", cell(max_deviation_mm(traces[c][k], traces[0][k], from), kPositionBoundMm).c_str());
    }
    std::printf("\n| &nbsp; tracking error RMS (mm; reference %.2f) | - |", rms_error_mm(traces[0][k], from));
    for (std::size_t c = 1; c < columns.size(); ++c) std::printf(" %.2f |", rms_error_mm(traces[c][k], from));
    std::printf("\n");
  }
  std::printf(
      "| a failed robot braked from rest and left standing, 0-%.0f s: largest position difference (mm) | %.0f |",
      kStandingSeconds, kPositionBoundMm);
  for (std::size_t c = 1; c < columns.size(); ++c)
    std::printf(" %s |", cell(max_deviation_mm(standing[c], standing[0], 0), kPositionBoundMm).c_str());
  std::printf("\n| &nbsp; its largest hinge error (mm; reference %.3f) | %.0f |", 1000.0 * standing[0].hinge_max,
              kHingeBoundMm);
  for (std::size_t c = 1; c < columns.size(); ++c)
    std::printf(" %s |", cell(1000.0 * standing[c].hinge_max, kHingeBoundMm).c_str());
  std::printf("\n");
  std::printf("| largest hinge error over the manoeuvres (mm; reference %.3f) | %.0f |",
              1000.0 * std::max_element(traces[0].begin(), traces[0].end(),
                                        [](const Trace& a, const Trace& b) { return a.hinge_max < b.hinge_max; })
                           ->hinge_max,
              kHingeBoundMm);
  for (std::size_t c = 1; c < columns.size(); ++c) {
    double h = 0.0;
    for (const Trace& t : traces[c]) h = std::max(h, t.hinge_max);
    std::printf(" %s |", cell(1000.0 * h, kHingeBoundMm).c_str());
  }
  std::printf("\n");
  const char* kinds[] = {"robot-robot", "robot-obstacle"};
  for (int kind = 0; kind < 2; ++kind) {
    const double ref = kind == 0 ? onsets[0].robot : onsets[0].obstacle;
    std::printf("| first %s contact, delay (ms; reference at %.3f s) | %.1f |", kinds[kind], ref, kOnsetBoundMs);
    for (std::size_t c = 1; c < columns.size(); ++c) {
      const double t = kind == 0 ? onsets[c].robot : onsets[c].obstacle;
      std::printf(" %s |", cell(onset_delay_ms(t, ref), kOnsetBoundMs).c_str());
    }
    std::printf("\n");
  }
  std::printf("\nSettings:\n");
  for (const Setting& s : settings) std::printf("- %s: %s\n", s.name.c_str(), s.meaning.c_str());
  return 0;
}

}  // namespace
}  // namespace polyform

int main(int argc, char** argv) { return polyform::main_impl(argc, argv); }
