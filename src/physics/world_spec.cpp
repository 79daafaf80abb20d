#include "polyform/physics/world_spec.hpp"

#include <cmath>

namespace polyform {

std::optional<int> WorldSpec::substeps(double dt) const {
  const double n = dt * rate_hz;
  const double rounded = std::round(n);
  if (!std::isfinite(n) || rounded < 1.0 || rounded > 1e6 || std::abs(n - rounded) > 1e-6 * rounded)
    return std::nullopt;
  return static_cast<int>(rounded);
}

}  // namespace polyform
