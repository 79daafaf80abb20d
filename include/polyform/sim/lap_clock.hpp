#pragma once
// Wall time between marks, each lap added to the part it closes (polyform run --profile). Off, it
// reads no clock, so an untimed run pays one branch per mark.
#include <chrono>

namespace polyform {

class LapClock {
 public:
  explicit LapClock(bool on) : on_(on), last_(on ? Clock::now() : Clock::time_point{}) {}

  /// Adds the seconds since the last mark to `part` (when on) and marks now.
  void lap(double& part) {
    if (!on_) return;
    const Clock::time_point now = Clock::now();
    part += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  /// Marks now without counting the time since the last mark (counted elsewhere, or in no part).
  void skip() {
    if (on_) last_ = Clock::now();
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool on_;
  Clock::time_point last_;
};

}  // namespace polyform
