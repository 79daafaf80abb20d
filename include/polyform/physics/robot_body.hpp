#pragma once
// The body of a differential-drive robot, as the physics builds it (diff_drive_body.hpp): the
// physical half of a robot model file (models/robot_model.hpp reads the file). Lengths in m,
// masses in kg, torques in N m.

namespace polyform {

struct RobotBody {
  /// A box; its centre is also the chassis centre of mass.
  struct Chassis {
    double length = 2.0;             ///< m, along the heading
    double width = 1.0;              ///< m
    double height = 0.4;             ///< m
    double mass = 300.0;             ///< kg
    double offset = 0.3;             ///< m, box centre ahead of the axle midpoint (d)
    double ground_clearance = 0.15;  ///< m, underside above the ground
    double friction = 0.0;           ///< Coulomb coefficient of the chassis and its caster
  } chassis;

  /// Two driven wheels (spheres for contact, solid-cylinder inertia).
  struct Wheels {
    double radius = 0.35;      ///< m
    double width = 0.2;        ///< m
    double mass = 20.0;        ///< kg, each
    double track_width = 1.3;  ///< m, between wheel centres (2 b)
    double friction = 0.9;     ///< Coulomb coefficient (multiplied by the ground's)
  } wheels;

  /// One passive caster under the chassis, ahead of the axle, modelled as a frictionless ball.
  struct Caster {
    double position = 1.1;  ///< m, contact point ahead of the axle midpoint (c)
    double radius = 0.15;   ///< m
  } caster;

  struct Motor {
    double torque_limit = 350.0;  ///< N m per wheel
    double brake_torque = 350.0;  ///< N m per wheel, holding brake of a failed robot
  } motor;
};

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
