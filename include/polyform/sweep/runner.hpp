#pragma once
// The process pool: each run executes in its own forked worker process (at most `jobs` at a
// time), which writes the run's folder and exits. A crash or a kill of one worker loses only
// that run's attempt; the worker dies with the sweep process (PR_SET_PDEATHSIG).
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "polyform/sweep/sweep_dir.hpp"
#include "polyform/sweep/sweep_spec.hpp"

namespace polyform::sweep {

/// How one attempt at a run ended.
struct Outcome {
  enum class Kind {
    Ok,      ///< runs/<id>/ holds its outputs and metrics.json
    Failed,  ///< the run failed (RunError: a non-finite state); recorded in runs/<id>/failure.json
    Error,   ///< the worker could not finish (I/O error, crash, killed before its folder was
             ///< renamed into place): nothing recorded, redo later
  };
  std::size_t index = 0;  ///< the run's index in Sweep::runs
  Kind kind = Kind::Ok;
  std::string message;     ///< Failed: the run's error; Error: what happened to the worker
  double wall_time_s = 0;  ///< fork to reaping, as the sweep process saw it
};

/// Runs sweep.runs[i] for every i in `todo` (in that order of starting) in at most `jobs`
/// worker processes, calling `on_done` in the sweep process as each one ends. The runs' folders
/// must have been cleared (SweepDir::clear). Once `*stop` is non-zero no run starts, the running
/// workers are sent SIGTERM, and what they leave is not an outcome (a rerun redoes it). Returns
/// the outcomes in the order they ended.
std::vector<Outcome> run_pool(const Sweep& sweep, const SweepDir& dir, const std::vector<std::size_t>& todo,
                              unsigned jobs, const std::function<void(const Outcome&)>& on_done = {},
                              const std::atomic<int>* stop = nullptr);

/// What a worker does: runs one run into its folder, recording a RunError as a failed run.
/// Returns the worker's exit status (0 ok, kWorkerFailed recorded failure); throws on anything
/// else. Exposed for tests; run_pool calls it in the child process.
int execute_run(const Sweep& sweep, const SweepDir& dir, std::size_t index);
inline constexpr int kWorkerFailed = 10;

/// The CPUs this process may use (its affinity mask: a Slurm allocation, taskset), at least 1.
unsigned available_cpus();

}  // namespace polyform::sweep
