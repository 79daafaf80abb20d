#pragma once
// One frame of the world as the renderer sees it: plain data, filled by the simulation loop.
// Ground plane is z = 0, x east, y north; all lengths in metres, angles in radians.
#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "polyform/geometry/cylinder.hpp"
#include "polyform/geometry/robot_body.hpp"

namespace polyform::render {

struct RobotView {
  int id = 0;          ///< selects the robot's colour (robot_colour(id)) and its label
  double x = 0.0;      ///< m, axle midpoint
  double y = 0.0;      ///< m
  double theta = 0.0;  ///< rad, heading from +x
  bool active = true;  ///< false: failed, drawn grey
  RobotBody body = nominal_point_mass_body();
};

/// Recent positions of one robot, oldest first.
struct Trail {
  int robot_id = 0;
  std::vector<Eigen::Vector2d> points;  ///< m
};

struct SceneFrame {
  double time = 0.0;                                                ///< s, simulated
  double polygon_error = std::numeric_limits<double>::quiet_NaN();  ///< NaN: undefined, shown as "-"
  std::vector<RobotView> robots;
  std::vector<Cylinder> obstacles;
  std::optional<Eigen::Vector2d> goal;    ///< m
  std::optional<Eigen::Vector2d> centre;  ///< m, the moving centre point q_c
  std::vector<Trail> trails;
  /// The active robots' ring in angular order (closed: the last point joins the first), m.
  std::vector<Eigen::Vector2d> polygon;
  /// Extra heads-up lines drawn under the time and polygon error.
  std::vector<std::string> hud_lines;
};

}  // namespace polyform::render
