#include "polyform/render/markers.hpp"

#include <algorithm>

namespace polyform::render {

double robot_extent(const RobotBody& body) {
  return std::max({body.chassis.length, body.wheels.track_width + body.wheels.width, 2.0 * body.wheels.radius});
}

double robot_draw_scale(const RobotBody& body, double pixels_per_metre) {
  const double pixels = robot_extent(body) * pixels_per_metre;
  return pixels > 0.0 ? std::max(1.0, kMinRobotPixels / pixels) : 1.0;
}

double robot_radius_pixels(const RobotBody& body, double pixels_per_metre) {
  return 0.5 * robot_extent(body) * pixels_per_metre * robot_draw_scale(body, pixels_per_metre);
}

}  // namespace polyform::render
