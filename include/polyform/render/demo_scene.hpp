#pragma once
// A synthetic but complete frame (robots on rings around the centre point, one failed, an
// obstacle, the goal, trails, the polygon), shared by the tests, the benchmark and the docs.
#include "polyform/render/scene.hpp"

namespace polyform::render {

/// `robots` robots about 12 m apart moving north-east at time `time` (s); robot 2 (if any)
/// has failed. Deterministic.
[[nodiscard]] SceneFrame make_demo_scene(int robots, double time = 10.0);
/// The body the demo scene's robots are drawn with (1.2 x 0.8 m chassis, 0.94 m track).
[[nodiscard]] RobotBody demo_robot_body();

}  // namespace polyform::render
