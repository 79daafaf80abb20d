#pragma once
// SIGINT and SIGTERM for `run` and `sweep`: the first asks the command to stop where it can keep
// what it has (a run at the next sample, a sweep after stopping its workers); a second one
// kills at once. A signal the command was started with ignored (a background job of a
// non-interactive shell, `nohup`) stays ignored, as the shell's convention has it.
#include <atomic>

namespace polyform::cli {

/// 0 until a stop signal arrives, then its number.
std::atomic<int>& stop_signal();
/// How a system call the signal interrupts goes on.
enum class Interrupted {
  Restart,  ///< carries on (a run writing to ffmpeg's pipe must not see EINTR)
  Return,   ///< returns EINTR, so that a sweep waiting in `waitpid` sees the request at once
};
/// Catches SIGINT and SIGTERM, unless they were ignored at start.
void catch_stop_signals(Interrupted calls);

}  // namespace polyform::cli
