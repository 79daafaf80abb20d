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

WorldSpec WorldSpec::full_model() {
  WorldSpec w;
  w.rate_hz = 240.0;
  w.solver_iterations = 10;
  w.joint_erp = 0.2;
  w.aabb_prediction = 0.0;
  w.caster = Caster::Contact;
  w.ground_contact = GroundContact::Bullet;
  w.wheel_gyroscopic = WheelGyroscopic::Bullet;
  return w;
}

}  // namespace polyform
