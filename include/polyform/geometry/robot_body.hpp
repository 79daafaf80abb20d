#pragma once
// The body of a differential-drive robot: what the physics builds (physics/diff_drive_body.hpp),
// what the frames and the replay page draw, and the physical half of a robot model file
// (models/robot_model.hpp reads it). One type for all of them. Each field's meaning and range
// is in the robot model file's walk (visit_robot_model, src/models/robot_model.cpp) and in
// docs/physics.md; the comments here give the units (the coefficients of friction have none).

namespace polyform {

struct RobotBody {
  struct Chassis {
    double length = 2.0;             ///< m
    double width = 1.0;              ///< m
    double height = 0.4;             ///< m
    double mass = 300.0;             ///< kg
    double offset = 0.3;             ///< m
    double ground_clearance = 0.15;  ///< m
    double friction = 0.0;
  } chassis;

  struct Wheels {
    double radius = 0.35;      ///< m
    double width = 0.2;        ///< m
    double mass = 20.0;        ///< kg, each
    double track_width = 1.3;  ///< m
    double friction = 0.9;
  } wheels;

  struct Caster {
    double position = 1.1;  ///< m
    double radius = 0.15;   ///< m
  } caster;

  struct Motor {
    double torque_limit = 350.0;  ///< N m per wheel
    double brake_torque = 350.0;  ///< N m per wheel
  } motor;
};

/// The small nominal body the point-mass model is drawn with (it has no body of its own).
[[nodiscard]] inline RobotBody nominal_point_mass_body() {
  RobotBody b;
  b.chassis.length = 1.0;
  b.chassis.width = 0.6;
  b.chassis.height = 0.3;
  b.chassis.offset = 0.0;
  b.wheels.radius = 0.25;
  b.wheels.width = 0.1;
  b.wheels.track_width = 0.8;
  return b;
}

}  // namespace polyform
