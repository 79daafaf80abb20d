#pragma once
// A differential-drive robot model file (assets/robots/<name>.json): what the body is made of,
// what its motors can do, and the gains of its low-level controller. docs/physics.md is the
// user-facing reference. Lengths in m, masses in kg, torques in N m.
#include <nlohmann/json.hpp>

#include <string>

#include "polyform/control/acceleration_cap.hpp"
#include "polyform/control/drive_model.hpp"
#include "polyform/control/feedback_linearization.hpp"
#include "polyform/control/wheel_torques.hpp"

namespace polyform {

struct RobotModel {
  std::string name = "diff_drive";
  std::string description;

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

  /// The controller tuned to this vehicle.
  struct Controller {
    double k_v = 8.0;                   ///< 1/s, speed loop
    double k_omega = 8.0;               ///< 1/s, yaw-rate loop
    double xi_epsilon = 1.0;            ///< m/s, DFL singular zone
    double stop_acceleration = 0.05;    ///< m/s^2, DFL stop zone: |u| below this ...
    double stop_speed = 0.02;           ///< m/s, ... and |xi| below this: hold at rest
    double stop_time = 0.5;             ///< s
    double max_lead = 1.0;              ///< m/s, anti-windup bound on xi - v
    double min_turn_radius = 1.0;       ///< m, |omega| <= |xi| / min_turn_radius
    double acceleration_margin = 0.75;  ///< fraction of the derived limit used as the cap
  } controller;
};

/// `<POLYFORM_ASSET_DIR>/robots/<name>.json`.
[[nodiscard]] std::string robot_model_path(const std::string& name);
/// Reads and validates a model file: unknown keys, wrong types, out-of-range values and
/// inconsistent geometry throw ConfigError carrying the JSON path and `path`.
[[nodiscard]] RobotModel load_robot_model(const std::string& path);
/// Parses an already-read document (`file` only names it in errors).
[[nodiscard]] RobotModel parse_robot_model(const nlohmann::json& j, const std::string& file);
/// The model as a document that parse_robot_model reads back to the same values.
[[nodiscard]] nlohmann::json to_json(const RobotModel& model);

/// Mass properties of the whole robot.
struct MassProperties {
  double mass = 0.0;                ///< kg, chassis + wheels
  double com_ahead = 0.0;           ///< m, whole centre of mass ahead of the axle midpoint
  double com_height = 0.0;          ///< m, above the ground
  double wheel_spin_inertia = 0.0;  ///< kg m^2, one wheel about its axle (m r^2 / 2)
  double wheel_tilt_inertia = 0.0;  ///< kg m^2, one wheel about a diameter (m (3 r^2 + w^2) / 12)
  double yaw_inertia = 0.0;         ///< kg m^2, whole robot about the vertical through the axle midpoint
};
[[nodiscard]] MassProperties mass_properties(const RobotModel& model);
[[nodiscard]] DriveModel drive_model(const RobotModel& model);
[[nodiscard]] TractionModel traction_model(const RobotModel& model, double ground_friction, double gravity);
[[nodiscard]] DflParams dfl_params(const RobotModel& model);
[[nodiscard]] SpeedLoopGains speed_loop_gains(const RobotModel& model);
/// Radius of the disc about the axle midpoint that holds every collision shape's footprint.
[[nodiscard]] double footprint_radius(const RobotModel& model);
/// Height of the chassis centre of mass above the ground.
[[nodiscard]] double chassis_com_height(const RobotModel& model);

}  // namespace polyform
