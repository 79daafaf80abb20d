#include "polyform/render/demo_scene.hpp"

#include <cmath>
#include <numbers>

namespace polyform::render {

RobotBody demo_robot_body() {
  RobotBody b = nominal_point_mass_body();
  b.chassis.length = 1.2;
  b.chassis.width = 0.8;
  b.wheels.width = 0.12;
  b.wheels.track_width = 0.94;
  return b;
}

SceneFrame make_demo_scene(int robots, double time) {
  SceneFrame f;
  f.time = time;
  f.polygon_error = 0.0412;
  const Eigen::Vector2d dir = Eigen::Vector2d(1.0, 1.0).normalized();
  const Eigen::Vector2d centre = Eigen::Vector2d(-40.0, -40.0) + 2.0 * time * dir;
  f.centre = centre;
  f.goal = Eigen::Vector2d(80.0, 80.0);
  f.obstacles.push_back(Cylinder{centre + Eigen::Vector2d(30.0, 14.0), 6.0, 3.0});
  const double heading = std::atan2(dir.y(), dir.x());
  constexpr double kSpacing = 12.0;  // m between neighbours on a ring
  int placed = 0;
  for (int ring = 0; placed < robots; ++ring) {
    const double radius = kSpacing * (ring + 1);
    const int on_ring =
        std::min(robots - placed, static_cast<int>(std::floor(2.0 * std::numbers::pi * radius / kSpacing)));
    for (int k = 0; k < on_ring; ++k, ++placed) {
      const double a = 2.0 * std::numbers::pi * (static_cast<double>(k) + 0.5 * ring) / static_cast<double>(on_ring);
      RobotView r;
      r.id = placed;
      r.x = centre.x() + radius * std::cos(a);
      r.y = centre.y() + radius * std::sin(a);
      r.theta = heading + 0.3 * std::sin(3.0 * a + time);
      r.active = placed != 2;
      r.body = demo_robot_body();
      f.robots.push_back(r);
      Trail t;
      t.robot_id = r.id;
      for (int i = 200; i >= 0; --i) {  // dense, like positions kept at every frame
        const double back = 0.1 * static_cast<double>(i);
        const double wiggle = 0.8 * std::sin(0.3 * back + a);
        t.points.emplace_back(r.x - back * dir.x() - wiggle * dir.y(), r.y - back * dir.y() + wiggle * dir.x());
      }
      f.trails.push_back(std::move(t));
      if (ring == 0 && r.active) {
        f.polygon.emplace_back(r.x, r.y);
      }
    }
  }
  f.hud_lines.push_back(std::to_string(robots) + " robots");
  return f;
}

}  // namespace polyform::render
