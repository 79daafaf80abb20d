#include "polyform/experiment/experiment.hpp"

#include <algorithm>
#include <cmath>

namespace polyform {

int Experiment::total_robots() const {
  const auto joins =
      std::count_if(events.begin(), events.end(), [](const Event& e) { return e.kind == Event::Kind::Join; });
  return robots.count + static_cast<int>(joins);
}

std::optional<int> PhysicsSpec::substeps(double dt) const {
  const double n = dt * rate_hz;
  const double rounded = std::round(n);
  if (!std::isfinite(n) || rounded < 1.0 || rounded > 1e6 || std::abs(n - rounded) > 1e-6 * rounded)
    return std::nullopt;
  return static_cast<int>(rounded);
}

}  // namespace polyform
