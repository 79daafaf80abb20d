#pragma once
// The figures computed from the state at each output sample (one row of timeseries.csv).
#include <Eigen/Core>

#include <string>

namespace polyform {

struct Sample {
  double t = 0.0;                       ///< s
  double polygon_error = 0.0;           ///< of the active robots; NaN when fewer than 3
  double polygon_radius = 0.0;          ///< m, mean distance of the active robots to their centroid
  std::string shape;                    ///< "outer+inner"
  double min_robot_distance = 0.0;      ///< m, centre to centre over present robots; inf if < 2
  double min_obstacle_clearance = 0.0;  ///< m, footprint to obstacle surface; inf without obstacles
  double energy = 0.0;                  ///< H of the law's agents (paper (28))
  double tracking_error_max = 0.0;      ///< m, max |robot - virtual agent| over active robots (virtual feed; else 0)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();    ///< q_c (m)
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();      ///< q_g (m)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< of the active robots (m)
  int active = 0;                                      ///< robots taking part in the formation
};

}  // namespace polyform
