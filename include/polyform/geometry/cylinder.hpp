#pragma once
// A static vertical cylinder standing on the ground: an experiment's obstacle, the body the
// physics builds for it and what the frames draw. One type for all three.
#include <Eigen/Core>

namespace polyform {

struct Cylinder {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m
  double radius = 5.0;                               ///< m
  double height = 3.0;                               ///< m

  bool operator==(const Cylinder&) const = default;
};

}  // namespace polyform
