#pragma once
// The collision barrier (an option beyond the paper): a repulsion that grows without bound as a
// gap closes, so bounded attractions can never press two robots, or a robot and an obstacle,
// together. f(s) = k (d_b / s - 1) for gaps s < d_b, potential psi(s) = k (d_b ln(d_b / s) - d_b + s),
// so that f = -psi'. Gaps below kMinGap (or negative: inside) are taken as kMinGap.
#include <algorithm>

namespace polyform {

class Barrier {
 public:
  static constexpr double kMinGap = 0.01;  ///< m

  Barrier(double range, double gain) : d_b_(range), k_(gain) {}
  [[nodiscard]] bool on() const { return d_b_ > 0.0 && k_ > 0.0; }
  /// Repulsion magnitude (m/s^2) at gap s (m); 0 at and beyond the range. Inline: once per pair.
  [[nodiscard]] double force(double s) const {
    if (!on() || s >= d_b_) return 0.0;
    return k_ * (d_b_ / std::max(s, kMinGap) - 1.0);
  }
  /// The gap s (m) less the distance needed to stop a closing speed (m/s, > 0 closing) at a
  /// deceleration `braking` (m/s^2; 0: the gap itself). Inline: once per pair.
  [[nodiscard]] static double braking_gap(double s, double closing, double braking) {
    return braking > 0.0 && closing > 0.0 ? s - closing * closing / (2.0 * braking) : s;
  }
  /// Potential (m^2/s^2) at gap s; 0 at and beyond the range, continuous with the force.
  [[nodiscard]] double potential(double s) const;

 private:
  double d_b_;
  double k_;
};

}  // namespace polyform
