#pragma once
// A sweep's output folder: its layout, the state of each run as the disk says, the sweep's
// identity (sweep.json), and the locks that keep two processes off the same runs.
//
//   DIR/sweep.json          identity: name, hash of the resolved sweep, run count, axes
//   DIR/runs/<id>/          a run: complete with metrics.json (status ok) or failure.json (failed)
//   DIR/runs/<id>.partial/  a run being written (or interrupted); never counted
//   DIR/summary.csv, summary.md, summary.json, timings.csv
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "polyform/sweep/sweep_spec.hpp"

namespace polyform::sweep {

enum class RunStatus { Ok, Failed, Missing };
const char* to_string(RunStatus status);

/// What the disk says about one run. (The NOLINT: the implicit move goes through nlohmann::json's
/// noexcept move, whose invariant assertion clang-tidy 14 counts as a possible throw.)
struct RunRecord {  // NOLINT(bugprone-exception-escape)
  RunStatus status = RunStatus::Missing;
  std::string message;                ///< failed: the run's error (a non-finite state ...)
  nlohmann::json metrics;             ///< ok: metrics.json
  std::optional<double> wall_time_s;  ///< ok or failed: how long the run took
};

class SweepDir {
 public:
  explicit SweepDir(std::filesystem::path root) : root_(std::move(root)) {}

  [[nodiscard]] const std::filesystem::path& root() const { return root_; }
  [[nodiscard]] std::filesystem::path run_dir(const std::string& id) const;
  [[nodiscard]] std::filesystem::path staging_dir(const std::string& id) const;

  /// Throws ConfigError (path "--out") when the folder exists and holds something other than
  /// this sweep: a file, a non-empty folder without sweep.json, or another sweep's results.
  /// Writes nothing.
  void check(const Sweep& sweep) const;
  /// Creates the folder and writes sweep.json if it is not there yet (after check()).
  void claim(const Sweep& sweep) const;

  /// The run's state. A run is complete only when runs/<id>/ holds a metrics.json with the
  /// run's `steps` and `sim_time_s` (or a failure.json with its message) that parses: both
  /// appear only by renaming a finished staging folder.
  [[nodiscard]] RunRecord read(const std::string& id) const;
  /// Removes what an interrupted attempt at the run left: runs/<id>.partial, and runs/<id>/
  /// unless it is complete. Call only for runs this process owns.
  void clear(const std::string& id) const;
  /// Records a failed run: failure.json goes into its staging folder (which holds the outputs
  /// up to the failure), then the folder is renamed to runs/<id>/.
  void record_failure(const std::string& id, const std::string& message, double wall_time_s) const;

 private:
  std::filesystem::path root_;
};

/// An advisory lock (flock) on a file, released when the object is destroyed.
class FileLock {
 public:
  enum class Mode { Shared, Exclusive };
  /// nullopt when another process holds it in a conflicting mode. Throws on I/O errors.
  static std::optional<FileLock> try_lock(const std::filesystem::path& path, Mode mode);
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&&) = delete;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so that
/// readers see the old file or the new one, never a part.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);
/// The same for a file written a piece at a time by `write`.
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace polyform::sweep
