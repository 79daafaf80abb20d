#pragma once
// A robot's pose on the ground plane: shared by experiments (where robots start), the physics
// (where a body is placed) and the plants, none of which owns it.
#include <Eigen/Core>

namespace polyform {

struct Pose2 {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m
  double theta = 0.0;                                  ///< rad, heading from +x

  bool operator==(const Pose2&) const = default;
};

}  // namespace polyform
