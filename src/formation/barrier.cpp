#include "polyform/formation/barrier.hpp"

#include <algorithm>
#include <cmath>

namespace polyform {

double Barrier::potential(double s) const {
  if (!on() || s >= d_b_) return 0.0;
  const double g = std::max(s, kMinGap);
  // Below kMinGap the force is constant, so the potential continues linearly.
  const double below = s < kMinGap ? force(kMinGap) * (kMinGap - s) : 0.0;
  return k_ * (d_b_ * std::log(d_b_ / g) - d_b_ + g) + below;
}

}  // namespace polyform
