#include "polyform/sim/run.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>

#include "polyform/experiment/config_error.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/models/bullet_plant.hpp"
#include "polyform/models/point_mass_plant.hpp"
#include "polyform/physics/robot_model.hpp"
#include "polyform/render/video_encoder.hpp"
#include "polyform/sim/recorder.hpp"
#include "polyform/sim/simulation.hpp"
#include "polyform/sim/visual_output.hpp"

namespace polyform {
namespace fs = std::filesystem;

namespace {

// A folder we may replace: absent, empty, or one of our own outputs.
bool replaceable(const fs::path& dir) {
  if (!fs::exists(dir)) return true;
  if (!fs::is_directory(dir)) return false;
  if (fs::is_empty(dir)) return true;
  return fs::exists(dir / "config.resolved.json") || fs::exists(dir / "metrics.json");
}

void write_json(const fs::path& path, const nlohmann::json& j) {
  std::ofstream out(path, std::ios::binary);
  out << j.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::unique_ptr<Plant> make_plant(const Experiment& experiment) {
  switch (experiment.sim.model) {
    case ModelKind::PointMass: return std::make_unique<PointMassPlant>();
    case ModelKind::Bullet: {
      const RobotModel model = load_robot_model(robot_model_path(experiment.robots.model));
      check_footprint(experiment, footprint_radius(model));
      return std::make_unique<BulletPlant>(experiment, model);
    }
  }
  throw ConfigError("/sim/model", "unknown model");
}

void preflight(const Experiment& experiment, const fs::path& out_dir) {
  if (!replaceable(out_dir)) {
    throw ConfigError("", "output folder " + out_dir.string() +
                              " exists and is not a polyform output folder (no config.resolved.json); "
                              "choose another with --out");
  }
  const RenderSpec& r = experiment.render;
  if (r.enabled && r.video) {
    try {
      render::check_ffmpeg();
    } catch (const std::exception& e) {
      throw ConfigError("/render/video", std::string(e.what()) + "; or run with --no-render");
    }
  }
}

nlohmann::json run_experiment(const Experiment& experiment, const RunOptions& options) {
  preflight(experiment, options.out_dir);
  auto plant = make_plant(experiment);

  const fs::path staging = options.out_dir.string() + ".partial";
  fs::remove_all(staging);
  fs::create_directories(staging);
  write_json(staging / "config.resolved.json", to_json(experiment));

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };

  Simulation sim(experiment, std::move(plant));
  Recorder recorder(staging, sim.plant());
  double last_progress = -1.0;
  auto report = [&](const char* stage, bool force) {
    // The first report waits 0.2 s, so the real-time factor is not dominated by start-up.
    if (options.progress && (force || wall() - std::max(last_progress, 0.0) > 0.2)) {
      last_progress = wall();
      options.progress({sim.state().t, experiment.sim.duration, last_progress, stage});
    }
  };
  VisualOutput visuals(experiment, sim.plant(), [&](const render::FrameProgress& p) {
    if (p.stage == render::FrameProgress::Stage::Encoding) report("encoding", true);
  });
  try {
    visuals.begin(staging);  // fails now, not after the simulation, if rendering cannot work
  } catch (const std::exception& e) {
    fs::remove_all(staging);
    throw std::runtime_error(std::string("cannot render: ") + e.what() + " (run with --no-render to skip pictures)");
  }

  std::vector<Contact> contacts;
  const double sample_period = experiment.sim.sample_period;
  long next_sample = 0;  // index k of the next sample time k * sample_period
  auto sample_due = [&] { return sim.state().t >= static_cast<double>(next_sample) * sample_period - 1e-9; };
  auto take_sample = [&] {  // returns the polygon error, which the frames' HUD shows
    const Sample s = sim.sample();
    recorder.record(sim, s);
    visuals.on_sample(sim);
    return s.polygon_error;
  };
  double polygon_error = take_sample();
  ++next_sample;
  visuals.on_state(sim, polygon_error);
  while (!sim.done()) {
    sim.step();
    contacts.clear();
    sim.plant().drain_contacts(contacts);
    recorder.record_contacts(contacts);
    if (sample_due() || sim.done()) {
      polygon_error = take_sample();
      while (sample_due()) ++next_sample;
    }
    visuals.on_state(sim, polygon_error);
    report(visuals.frames() > 0 ? "simulating + rendering" : "simulating", false);
  }
  recorder.close();
  visuals.finish_frames();
  report("figures", true);
  visuals.write_figures(staging, recorder.samples());

  nlohmann::json metrics = recorder.metrics(sim, wall());
  metrics["frames"] = visuals.frames();
  write_json(staging / "metrics.json", metrics);

  // Replace the old output only now that the new one is complete.
  fs::remove_all(options.out_dir);
  fs::rename(staging, options.out_dir);
  return metrics;
}

}  // namespace polyform
