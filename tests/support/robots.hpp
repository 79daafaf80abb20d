#pragma once
// Shared by the physical-robot tests: the shipped robot model and a pose shorthand.
#include "polyform/experiment/experiment.hpp"
#include "polyform/models/robot_model.hpp"

namespace polyform::testing {

inline RobotModel model() { return load_robot_model(robot_model_path("diff_drive")); }

inline Pose2 pose(double x, double y, double theta) {
  Pose2 p;
  p.position = {x, y};
  p.theta = theta;
  return p;
}

}  // namespace polyform::testing
