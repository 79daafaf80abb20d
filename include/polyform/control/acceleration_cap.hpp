#pragma once
// The largest acceleration |u| of the controlled point that the motors and traction allow,
// and the cap applied to the formation law's command before the linearization.
#include <Eigen/Core>

#include "polyform/control/drive_model.hpp"

namespace polyform {

struct AccelerationLimits {
  double torque = 0.0;        ///< m/s^2, worst direction of u, motor torque limit
  double traction = 0.0;      ///< m/s^2, braking with load transfer to the caster
  double tip_forward = 0.0;   ///< m/s^2, accelerating until the caster unloads
  double tip_sideways = 0.0;  ///< m/s^2, turning until the inner wheel unloads
  double margin = 0.75;       ///< fraction of the smallest limit kept as the cap
  double cap = 0.0;           ///< m/s^2, margin * min(torque, traction, tip_forward, tip_sideways)
};

/// Derives the limits (see docs/physics.md, "Acceleration cap"). `margin` in (0, 1] leaves
/// torque for the feedback terms of the low-level layer.
[[nodiscard]] AccelerationLimits acceleration_limits(const DriveModel& drive, const TractionModel& traction,
                                                     double margin);

/// u scaled down to norm `cap` when it is longer (direction kept).
[[nodiscard]] Eigen::Vector2d cap_acceleration(const Eigen::Vector2d& u, double cap);

/// Tracking: feedforward + s * feedback with the largest s in [0, 1] that keeps the norm within
/// `cap`: the reference's own acceleration is kept and only the correction is limited (a
/// feedforward longer than the cap is itself scaled down). Scaling the whole sum instead lets
/// a robot that lags a curving reference settle on a wider orbit behind it.
[[nodiscard]] Eigen::Vector2d cap_tracking_acceleration(const Eigen::Vector2d& feedforward,
                                                        const Eigen::Vector2d& feedback, double cap);

}  // namespace polyform
