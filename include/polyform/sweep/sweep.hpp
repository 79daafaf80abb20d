#pragma once
// A sweep end to end: check the output folder, run the missing runs of this process's share
// in the process pool, and build the summary from what the folder holds. The `polyform sweep`
// command is a thin shell around run_sweep and collect_sweep; docs/sweeps.md is the reference.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "polyform/sweep/runner.hpp"
#include "polyform/sweep/summary.hpp"
#include "polyform/sweep/sweep_dir.hpp"
#include "polyform/sweep/sweep_spec.hpp"

namespace polyform::sweep {

/// Exit codes of `polyform sweep`.
inline constexpr int kExitOk = 0;        ///< every run of the share is ok or a recorded failure
inline constexpr int kExitFailure = 1;   ///< some worker could not finish its run (I/O, crash, killed)
inline constexpr int kExitBadInput = 2;  ///< bad sweep file, bad option, or an unusable --out
inline constexpr int kExitMissing = 3;   ///< --collect: some runs are not complete yet

/// One share of a sweep split into `of` tasks (a Slurm array task): runs i with i % of == index.
struct Task {
  std::size_t index = 0;
  std::size_t of = 1;
};

struct SweepOptions {
  std::filesystem::path out;  ///< the sweep's folder
  unsigned jobs = 0;          ///< worker processes; 0: available_cpus()
  std::optional<Task> task;   ///< run only this share and write no summary
  bool progress = false;      ///< progress line on stderr
  /// Non-zero (a signal's number) once the sweep is asked to stop: no run starts after it, the
  /// running ones are stopped (run_pool), and the summary covers what is complete.
  const std::atomic<int>* stop = nullptr;
};

struct SweepResult {
  std::size_t total = 0;                        ///< runs in this process's share (the whole sweep without a task)
  std::size_t skipped = 0;                      ///< already complete when it started
  std::size_t ran = 0;                          ///< attempted now
  std::size_t ok = 0, failed = 0, missing = 0;  ///< state of the share's runs at the end
  std::vector<Outcome> errors;                  ///< workers that did not finish (redone by a rerun)
  std::vector<RunDigest> records;               ///< all runs, when the summary was written
  bool summary_written = false;
  int stopped_by = 0;  ///< the signal that stopped the sweep (0: it ran to the end)
};

/// The default folder of a sweep: renders/sweeps/<name>.
std::filesystem::path default_out_dir(const Sweep& sweep);

/// The run indices of the share (all runs without a task).
std::vector<std::size_t> share_of(const Sweep& sweep, const std::optional<Task>& task);

/// Checks `out` (SweepDir::check: refuses a folder holding anything but this sweep) and claims
/// it (creates it, writes sweep.json). Whatever else prepares the folder (the Slurm submission
/// writing DIR/sweep.sbatch) must call this first: a non-empty folder without sweep.json is
/// refused. Throws ConfigError with path "--out".
void claim_out_dir(const Sweep& sweep, const std::filesystem::path& out);

/// Checks and claims the folder, locks it (ConfigError with path "--out" if another sweep or
/// another process on the same share holds it), clears stale leftovers of the share's
/// incomplete runs, runs them, and without a task writes the summary files.
SweepResult run_sweep(const Sweep& sweep, const SweepOptions& options);

/// Builds the summary files from whatever runs are complete in `out` (no run is started,
/// nothing is cleaned); `missing` says how many are not.
SweepResult collect_sweep(const Sweep& sweep, const std::filesystem::path& out);

}  // namespace polyform::sweep
