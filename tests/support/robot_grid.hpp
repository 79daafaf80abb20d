#pragma once
// Shared by the physics-world tests: robots on a grid in a BulletWorld, driven under constant
// wheel torques.
#include <memory>
#include <vector>

#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/diff_drive_body.hpp"
#include "support/robots.hpp"

namespace polyform::testing {

// `count` robots on a grid of 10 columns, `spacing` m apart, robot i heading 0.1 i rad.
inline std::vector<std::unique_ptr<DiffDriveBody>> robot_grid(BulletWorld& world, int count, double spacing) {
  std::vector<std::unique_ptr<DiffDriveBody>> robots;
  for (int i = 0; i < count; ++i)
    robots.push_back(
        std::make_unique<DiffDriveBody>(world, model().body, i, pose(spacing * (i % 10), spacing * (i / 10), 0.1 * i)));
  return robots;
}

// `steps` physics steps with every robot's wheel torques at (left, right) N m.
inline void drive(BulletWorld& world, std::vector<std::unique_ptr<DiffDriveBody>>& robots, int steps, double left,
                  double right) {
  for (int s = 0; s < steps; ++s) {
    for (auto& r : robots) {
      r->set_wheel_torques(left, right);
      r->apply_torques(world.time_step());
    }
    world.step();
  }
}

}  // namespace polyform::testing
