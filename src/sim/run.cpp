#include "polyform/sim/run.hpp"

#include <chrono>
#include <fstream>

#include "polyform/experiment/config_error.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/models/point_mass_plant.hpp"
#include "polyform/sim/recorder.hpp"
#include "polyform/sim/simulation.hpp"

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
    case ModelKind::Bullet: break;
  }
  throw ConfigError("/sim/model", "the bullet model is not available in this build");
}

void preflight(const Experiment& experiment, const fs::path& out_dir) {
  if (!replaceable(out_dir)) {
    throw ConfigError("", "output folder " + out_dir.string() +
                              " exists and is not a polyform output folder (no config.resolved.json); "
                              "choose another with --out");
  }
  (void)experiment;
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
  std::vector<Contact> contacts;
  const double sample_period = experiment.sim.sample_period;
  long next_sample = 0;  // index k of the next sample time k * sample_period
  auto sample_due = [&] { return sim.state().t >= static_cast<double>(next_sample) * sample_period - 1e-9; };
  double last_progress = -1.0;

  while (true) {
    if (sample_due()) {
      recorder.record(sim, sim.sample());
      while (sample_due()) ++next_sample;
    }
    if (sim.done()) break;
    sim.step();
    contacts.clear();
    sim.plant().drain_contacts(contacts);
    recorder.record_contacts(contacts);
    if (options.progress && wall() - last_progress > 0.2) {
      last_progress = wall();
      options.progress({sim.state().t, experiment.sim.duration, last_progress, "simulating"});
    }
  }
  if (recorder.samples().back().t < sim.state().t) recorder.record(sim, sim.sample());  // always end on t = duration
  recorder.close();

  nlohmann::json metrics = recorder.metrics(sim, wall());
  write_json(staging / "metrics.json", metrics);

  // Replace the old output only now that the new one is complete.
  fs::remove_all(options.out_dir);
  fs::rename(staging, options.out_dir);
  return metrics;
}

}  // namespace polyform
