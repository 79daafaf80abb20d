#pragma once
// Running one experiment end to end: plant, loop, outputs; the CLI's `run` is a thin shell
// around run_experiment.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "polyform/experiment/experiment.hpp"
#include "polyform/models/plant.hpp"

namespace polyform {

/// The plant the experiment asks for (sim.model); loads and checks the robot model file.
/// Throws ConfigError on bad input (model file, robots overlapping given their footprint).
std::unique_ptr<Plant> make_plant(const Experiment& experiment);

/// Everything about the run that must hold before simulating (model file, output folder,
/// ffmpeg when a video is asked for). Throws ConfigError.
void preflight(const Experiment& experiment, const std::filesystem::path& out_dir);

struct Progress {
  double sim_time = 0.0;   ///< s
  double duration = 0.0;   ///< s
  double wall_time = 0.0;  ///< s
  std::string stage;       ///< "simulating", "rendering", "encoding", ...
};

struct RunOptions {
  std::filesystem::path out_dir;                  ///< replaced as a whole only when the run succeeds
  std::function<void(const Progress&)> progress;  ///< called a few times a second; may be empty
};

/// Runs the experiment and writes the outputs into options.out_dir (via a staging folder
/// `<out_dir>.partial`, renamed at the end). Returns metrics.json's content.
/// Throws ConfigError (bad input), RunError (failure while running) or std::runtime_error (I/O).
nlohmann::json run_experiment(const Experiment& experiment, const RunOptions& options);

}  // namespace polyform
