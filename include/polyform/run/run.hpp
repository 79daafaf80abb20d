#pragma once
// Running one experiment end to end: plant, loop, outputs; the CLI's `run` is a thin shell
// around run_experiment.
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/models/plant.hpp"
#include "polyform/physics/world_options.hpp"

namespace polyform {

struct RunProfile;  // polyform/run/run_profile.hpp

/// What must hold for the video before simulating (ffmpeg when a video is asked for). Throws
/// ConfigError.
void preflight(const Experiment& experiment);

/// A run stopped by a signal at a sample boundary: what was recorded up to then is flushed into
/// the staging folder, which is kept with `interrupted.json` (docs/outputs.md).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, double sim_time, const std::filesystem::path& staging);
  [[nodiscard]] int signal() const { return signal_; }

 private:
  int signal_;
};

struct Progress {
  double sim_time = 0.0;   ///< s
  double duration = 0.0;   ///< s
  double wall_time = 0.0;  ///< s
  std::string stage;       ///< "simulating", "rendering", "encoding", ...
};

struct RunOptions {
  std::filesystem::path out_dir;                   ///< replaced as a whole only when the run succeeds
  std::function<void(const Progress&)> progress;   ///< called a few times a second; may be empty
  std::function<void(const std::string&)> notice;  ///< e.g. "removed a stale DIR.partial"; may be empty
  const std::atomic<int>* stop_signal = nullptr;   ///< nonzero: stop at the next sample (a signal number)
  /// Makes the law to run instead of the one law.name names (a Python law); may be empty.
  std::function<std::unique_ptr<Law>()> law;
  /// Called with the staging folder once every output is written, before it replaces out_dir
  /// (the CLI writes view.html there); may be empty. What it throws fails the run like a write.
  std::function<void(const std::filesystem::path&)> before_commit;
  /// When set: where the run's wall time went is timed into it and written to profile.json.
  RunProfile* profile = nullptr;
  /// Threads stepping the Bullet world (WorldOptions::threads): any count, the same results.
  int threads = WorldOptions{}.threads;
};

/// Runs the experiment and writes the outputs into options.out_dir (via the locked staging
/// folder `<out_dir>.partial` of OutputDir, swapped in at the end). Returns metrics.json's
/// content. Throws ConfigError (bad input), OutputError (an output folder that cannot be used),
/// Interrupted, RunError (failure while running) or std::runtime_error (I/O, e.g. a full disk).
nlohmann::json run_experiment(const Experiment& experiment, const RunOptions& options);

}  // namespace polyform
