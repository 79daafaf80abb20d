#pragma once
// A run's output folder, replaced as a whole or not at all. The run writes into a staging folder
// `<out>.partial` beside it that holds a lock file; only when every output is written and closed
// is the staging folder swapped in. Nothing the user made is ever removed: `<out>` and
// `<out>.partial` are replaced only when they are polyform's own (docs/outputs.md).
#include <filesystem>
#include <functional>
#include <string>

namespace polyform {

/// The folder `out` names, made absolute and normal ("t2/" and "t2" are the same folder).
/// Throws ConfigError for an empty name, the root, or the current folder or one above it (a run
/// cannot replace the folder it is run from).
std::filesystem::path normalise_out_dir(const std::filesystem::path& out);

/// The name of the lock file in a staging folder (its presence marks the folder as polyform's).
inline constexpr const char* kStagingLockFile = ".polyform-run.lock";
/// Written into a staging folder left behind by an interrupted run.
inline constexpr const char* kInterruptedFile = "interrupted.json";
/// Written into a staging folder left behind by a run that failed (RunError).
inline constexpr const char* kFailedFile = "failed.json";
/// Written into a complete staging folder before a swap that is not atomic (two renames through
/// `<out>.replaced-PID`): a run killed between them is put in place by the next run of `out`.
inline constexpr const char* kCompleteFile = ".polyform-complete";

/// The renames of OutputDir::commit, replaceable so that tests can make each step fail (fault
/// injection). Each returns 0 or -1 with errno set, as the system calls do.
struct SwapCalls {
  std::function<int(const char* from, const char* to)> exchange;  ///< renameat2(RENAME_EXCHANGE)
  std::function<int(const char* from, const char* to)> rename;    ///< rename(2)
};
/// The calls in use: the system's unless a test replaced them.
SwapCalls& swap_calls();

class OutputDir {
 public:
  using Notice = std::function<void(const std::string&)>;

  /// Claims `<out>.partial` for a new run of `out` (normalised). A stale staging folder (its run
  /// was killed or interrupted) is removed, and `notice` says so. Throws ConfigError when `out`
  /// or `<out>.partial` holds something that is not polyform's, when another run is writing
  /// `out` now, or when the folder cannot be created.
  OutputDir(const std::filesystem::path& out, const Notice& notice);
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  OutputDir(OutputDir&&) = delete;
  OutputDir& operator=(OutputDir&&) = delete;
  /// Removes the staging folder unless the run was committed or marked interrupted.
  ~OutputDir();

  [[nodiscard]] const std::filesystem::path& staging() const { return staging_; }
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

  /// Puts the staging folder in place of the target; the earlier run is removed only after the
  /// new one is in place. Every file in staging must be closed. Where the swap cannot be done in
  /// one step and its second step fails, the earlier run is put back and the new one kept in
  /// staging (std::runtime_error says where each is).
  void commit();
  /// Keeps the staging folder (unlocked: the next run of this folder removes it), with a marker
  /// file (kInterruptedFile, kFailedFile) saying why and when.
  void keep(const char* marker, const std::string& json_text);

 private:
  void release_lock();
  /// A swap of two renames stopped between them (the run was killed): `target_` is missing, the
  /// earlier run is in `<out>.replaced-PID` and the complete new one in staging. Finishes it.
  void finish_broken_swap(const Notice& notice);

  std::filesystem::path target_;
  std::filesystem::path staging_;
  int lock_fd_ = -1;
  bool keep_ = false;
};

}  // namespace polyform
