#pragma once
// How big a robot is drawn on screen: true size when it is large enough to see, otherwise
// scaled up to a minimum pixel size, so a swarm seen from far away stays visible.
#include "polyform/render/scene.hpp"

namespace polyform::render {

/// The smallest on-screen length of a robot's body, px.
inline constexpr double kMinRobotPixels = 7.0;
/// Below this on-screen length a robot is drawn without its wheels and its shadow (they would
/// be a pixel or two, and they are most of the triangles), px.
inline constexpr double kDetailedRobotPixels = 18.0;
/// The shortest trail segment drawn: closer points on screen are merged, px.
inline constexpr double kTrailStepPixels = 2.0;

/// The robot's largest horizontal extent: chassis length or wheel-to-wheel width, m.
[[nodiscard]] double robot_extent(const RobotBody& body);
/// The factor (>= 1) the body is scaled by so that it is at least kMinRobotPixels long at
/// `pixels_per_metre`.
[[nodiscard]] double robot_draw_scale(const RobotBody& body, double pixels_per_metre);
/// Half the on-screen extent of the robot as drawn (scale included), px.
[[nodiscard]] double robot_radius_pixels(const RobotBody& body, double pixels_per_metre);

}  // namespace polyform::render
