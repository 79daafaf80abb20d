#pragma once
// A robot's pose on the ground plane: where an experiment's robots start and where the
// plants place their bodies.
#include <Eigen/Core>

namespace polyform {

struct Pose2 {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m
  double theta = 0.0;                                  ///< rad, heading from +x

  bool operator==(const Pose2&) const = default;
};

}  // namespace polyform
