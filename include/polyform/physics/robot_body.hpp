#pragma once
// What the physics derives from a robot's body (geometry/robot_body.hpp): its mass properties
// and footprint. Lengths in m, masses in kg.
#include "polyform/geometry/robot_body.hpp"

namespace polyform {

/// Mass properties of the whole robot.
struct MassProperties {
  double mass = 0.0;                ///< kg, chassis + wheels
  double com_ahead = 0.0;           ///< m, whole centre of mass ahead of the axle midpoint
  double com_height = 0.0;          ///< m, above the ground
  double wheel_spin_inertia = 0.0;  ///< kg m^2, one wheel about its axle (m r^2 / 2)
  double wheel_tilt_inertia = 0.0;  ///< kg m^2, one wheel about a diameter (m (3 r^2 + w^2) / 12)
  double yaw_inertia = 0.0;         ///< kg m^2, whole robot about the vertical through the axle midpoint
};
[[nodiscard]] MassProperties mass_properties(const RobotBody& body);
/// Radius of the disc about the axle midpoint that holds every collision shape's footprint.
[[nodiscard]] double footprint_radius(const RobotBody& body);
/// Height of the chassis centre of mass above the ground.
[[nodiscard]] double chassis_com_height(const RobotBody& body);

}  // namespace polyform
