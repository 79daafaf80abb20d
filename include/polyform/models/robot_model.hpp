#pragma once
// A differential-drive robot model file (assets/robots/<name>.json): what the body is made of,
// what its motors can do (geometry/robot_body.hpp), and the gains of its low-level controller
// (control/). Read here, where both halves are known, so that the physics needs no control.
// Each field's key, unit, range and meaning is in its walk, visit_robot_model
// (src/models/robot_model.cpp), and in the table in docs/physics.md that is generated from it.
#include <nlohmann/json.hpp>

#include <string>

#include "polyform/control/acceleration_cap.hpp"
#include "polyform/control/diff_drive_commander.hpp"
#include "polyform/control/drive_model.hpp"
#include "polyform/control/feedback_linearization.hpp"
#include "polyform/control/wheel_torques.hpp"
#include "polyform/physics/robot_body.hpp"

namespace polyform {

class FieldVisitor;

struct RobotModel {
  std::string name = "diff_drive";
  std::string description;

  /// The file's sections chassis, wheels, caster and motor.
  RobotBody body;

  /// The file's `controller` section: the control layer's own parameters, whose fields the
  /// section holds side by side.
  struct Controller {
    SpeedLoopGains speed_loop;
    DflParams dfl;
    double acceleration_margin = 0.75;
    /// Turning on the spot and following a unicycle agent.
    CommanderParams commander;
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

/// The one walk over every field of a robot model file, in file order (json/field_visitor.hpp):
/// parse_robot_model, to_json and the table in docs/physics.md are its visitors. The checks
/// between fields (the geometry) are parse_robot_model's.
void visit_robot_model(FieldVisitor& visitor, RobotModel& model);
/// The table of the robot model file's fields in docs/physics.md (tests/models/robot_model_test.cpp
/// fails when the two differ).
[[nodiscard]] std::string robot_model_field_table();

/// The controller's view of the body and its gains.
[[nodiscard]] DriveModel drive_model(const RobotModel& model);
[[nodiscard]] TractionModel traction_model(const RobotModel& model, double ground_friction, double gravity);

}  // namespace polyform
