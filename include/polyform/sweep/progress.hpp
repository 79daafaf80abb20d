#pragma once
// The sweep's progress line on a terminal: runs done / total, failures, estimated time left.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace polyform::sweep {

class ProgressLine {
 public:
  /// `total` runs in this process's share, of which `already` were complete before it started.
  /// Prints nothing unless `enabled` (the CLI enables it when stderr is a terminal).
  ProgressLine(std::size_t total, std::size_t already, bool enabled, std::FILE* out = stderr);

  /// After each run that ends: `failed` recorded failures, `errors` workers that did not finish.
  void update(std::size_t done, std::size_t failed, std::size_t errors);
  /// Ends the line (a newline) if anything was printed.
  void finish();

  /// The text of the line, e.g. "sweep: 37/100 runs done, 2 failed, about 41 s left".
  /// `elapsed_s` since the start; the time left is extrapolated from this process's own runs.
  [[nodiscard]] std::string text(std::size_t done, std::size_t failed, std::size_t errors, double elapsed_s) const;

 private:
  std::size_t total_;
  std::size_t already_;
  bool enabled_;
  bool printed_ = false;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
};

/// "41 s", "3 min 20 s", "2 h 05 min".
std::string format_duration(double seconds);

}  // namespace polyform::sweep
