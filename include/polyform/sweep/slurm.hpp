#pragma once
// A sweep on a Slurm cluster: `polyform sweep SWEEP.json --slurm` writes DIR/sweep.sbatch, a job
// array whose task I runs `polyform sweep SWEEP.json --out DIR --task I --of M`, and submits it
// with `sbatch`. The shared DIR is the only coordination; `--collect` builds the summary after.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace polyform::sweep {

/// A Slurm step that cannot be done; `exit_code()` is what `polyform` exits with (2: bad input
/// or no sbatch here, 1: sbatch refused or failed).
class SlurmError : public std::runtime_error {
 public:
  SlurmError(const std::string& message, int exit_code) : std::runtime_error(message), exit_code_(exit_code) {}
  [[nodiscard]] int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

/// Slurm's default MaxArraySize is 1001: array indices 0..1000.
inline constexpr std::size_t kSlurmMaxArrayTasks = 1000;

struct SlurmOptions {
  std::filesystem::path polyform_binary;  ///< absolute; see `this_executable()`
  std::filesystem::path sweep_file;       ///< absolute
  std::filesystem::path out_dir;          ///< absolute: DIR
  std::size_t runs = 0;                   ///< runs in the sweep (> 0)
  std::optional<std::size_t> chunk;       ///< runs per array task; default: 1 (more if > 1000 tasks)
  std::optional<std::string> partition;   ///< `#SBATCH --partition`; default: the cluster's
};

/// Runs per task actually used: `chunk` when given, else 1, raised when the array would have more
/// than kSlurmMaxArrayTasks tasks. Throws SlurmError (2) for chunk 0 or too many tasks.
std::size_t slurm_chunk(const SlurmOptions& options);

/// Array tasks M = ceil(runs / chunk).
std::size_t slurm_task_count(const SlurmOptions& options);

/// The text of DIR/sweep.sbatch. Throws SlurmError (2) for relative paths, for paths an sbatch
/// file cannot carry (whitespace, quotes, backslash, '%') or for an empty sweep.
std::string sbatch_script(const SlurmOptions& options);

/// Absolute path of the running program (/proc/self/exe).
std::filesystem::path this_executable();

/// Throws SlurmError (2) when `sbatch` is not on PATH, suggesting --no-submit (which would
/// write `script`).
void require_sbatch(const std::filesystem::path& script);

struct SlurmSubmission {
  std::filesystem::path script;       ///< DIR/sweep.sbatch
  std::size_t tasks = 0;              ///< M
  std::size_t chunk = 0;              ///< runs per task
  std::optional<std::string> job_id;  ///< when submitted; also in DIR/slurm/job_id
};

/// Creates DIR and DIR/slurm/ (the tasks' logs: DIR/slurm/<job>_<task>.out, .err), writes
/// DIR/sweep.sbatch and, when `submit`, runs `sbatch --parsable DIR/sweep.sbatch` and saves the job
/// id in DIR/slurm/job_id. Throws SlurmError: 2 when sbatch is not on PATH (suggesting
/// --no-submit), 1 when sbatch fails (with its message).
SlurmSubmission write_and_submit_sbatch(const SlurmOptions& options, bool submit);

}  // namespace polyform::sweep
