#pragma once
// Shared by the tests of the physics world's bit-identical speed-ups (island_world_test,
// impulse_solver_test): a world in which robots collide and one hits an obstacle, stepped
// under open-loop torques, and an exact comparison of two such runs.
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/contact_tracker.hpp"
#include "polyform/physics/diff_drive_body.hpp"
#include "support/bullet_version.hpp"
#include "support/robots.hpp"

namespace polyform::testing {

struct Outcome {
  std::vector<DiffDriveState> states;
  std::vector<ContactOnset> contacts;
  int islands_max_robots = 0;  // most robots seen in one simulation island
  long tree_updates = 0;       // moves of a body's box in the broadphase tree
};

// Eight pairs of robots driven head-on into each other (each pair one island while touching),
// eight loners that turn, one robot driven at an obstacle, and 80 more loners on a grid, so that
// the world has more than the 256 bodies from which a step is shared out; torques change every
// 0.25 s; 3 s at `spec`'s rate.
inline Outcome run_collisions(const WorldSpec& spec, const WorldOptions& options = {}) {
  BulletWorld world(spec, options);
  Cylinder obstacle;
  obstacle.centre = {0.0, -40.0};
  obstacle.radius = 3.0;
  world.add_obstacle(obstacle, 0);
  std::vector<std::unique_ptr<DiffDriveBody>> bodies;
  int id = 0;
  for (int k = 0; k < 8; ++k) {
    const double y = 20.0 * k;
    bodies.push_back(std::make_unique<DiffDriveBody>(world, model().body, id++, pose(-4.0, y, 0.0)));
    bodies.push_back(
        std::make_unique<DiffDriveBody>(world, model().body, id++, pose(4.0, y + 0.3 * k, std::numbers::pi)));
    bodies.push_back(std::make_unique<DiffDriveBody>(world, model().body, id++, pose(40.0, y, 0.5 * k)));
  }
  for (int k = 0; k < 80; ++k) {
    const int row = k / 10;  // grid of 10 columns
    bodies.push_back(
        std::make_unique<DiffDriveBody>(world, model().body, id++, pose(80.0 + 20.0 * (k % 10), 20.0 * row, 0.3 * k)));
  }
  bodies.push_back(
      std::make_unique<DiffDriveBody>(world, model().body, id++, pose(0.0, -50.0, 0.5 * std::numbers::pi)));
  ContactTracker tracker;
  Outcome out;
  std::vector<btVector3> leaf_min;  // per collision object, its box in the broadphase tree
  const int steps = static_cast<int>(std::lround(3.0 / world.time_step()));
  for (int s = 0; s < steps; ++s) {
    if (s % 60 == 0) {
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        // Loners (every third robot) turn; the others drive straight at their target.
        const double phase = 0.7 * static_cast<double>(i) + 0.01 * s;
        const double tau = 120.0 + 40.0 * std::sin(phase);
        const bool loner = i % 3 == 2 && i + 1 < bodies.size();
        bodies[i]->set_wheel_torques(tau, loner ? 120.0 + 40.0 * std::cos(phase) : tau);
      }
    }
    for (auto& b : bodies) b->apply_torques(world.time_step());
    world.step();
    tracker.update(world.dispatcher(), world.time());
    const auto& objects = world.dynamics().getCollisionObjectArray();
    leaf_min.resize(static_cast<std::size_t>(objects.size()), btVector3(0.0, 0.0, 0.0));
    for (int k = 0; k < objects.size(); ++k) {
      const auto* proxy = static_cast<const btDbvtProxy*>(objects[k]->getBroadphaseHandle());
      const btVector3 now = proxy->leaf->volume.Mins();
      if (now != leaf_min[static_cast<std::size_t>(k)]) ++out.tree_updates;
      leaf_min[static_cast<std::size_t>(k)] = now;
    }
    // Robots per island: chassis share an island tag when their robots touch.
    std::vector<int> per_tag;
    for (const auto& b : bodies) {
      const int tag = b->chassis().getIslandTag();
      if (tag < 0) continue;
      if (static_cast<std::size_t>(tag) >= per_tag.size()) per_tag.resize(static_cast<std::size_t>(tag) + 1, 0);
      out.islands_max_robots = std::max(out.islands_max_robots, ++per_tag[static_cast<std::size_t>(tag)]);
    }
  }
  for (const auto& b : bodies) out.states.push_back(b->state());
  tracker.drain(out.contacts);
  return out;
}

inline void expect_identical(const Outcome& a, const Outcome& b) {
  SCOPED_TRACE(bullet_note());  // the compared code repeats Bullet's operations
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    // Exact equality: the same floating-point operations in the same order.
    EXPECT_EQ(a.states[i].q, b.states[i].q) << "robot " << i;
    EXPECT_EQ(a.states[i].p, b.states[i].p) << "robot " << i;
    EXPECT_EQ(a.states[i].theta, b.states[i].theta) << "robot " << i;
    EXPECT_EQ(a.states[i].wheel_left, b.states[i].wheel_left) << "robot " << i;
    EXPECT_EQ(a.states[i].wheel_right, b.states[i].wheel_right) << "robot " << i;
  }
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].time, b.contacts[i].time);
    EXPECT_EQ(a.contacts[i].robot, b.contacts[i].robot);
    EXPECT_EQ(a.contacts[i].other, b.contacts[i].other);
  }
}

}  // namespace polyform::testing
