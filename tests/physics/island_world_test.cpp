// The island index (physics.islands "indexed") and the shared-out step (physics.threads) against
// Bullet's own island callback on one thread: the same worlds step to bit-identical states, also
// when robots collide (islands of several robots) and next to an obstacle.
#include "polyform/physics/island_world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/contact_tracker.hpp"
#include "polyform/physics/diff_drive_body.hpp"
#include "support/robots.hpp"

namespace polyform {
namespace {

using testing::model;
using testing::pose;

struct Outcome {
  std::vector<DiffDriveState> states;
  std::vector<ContactOnset> contacts;
  int islands_max_robots = 0;  // most robots seen in one simulation island
  long tree_updates = 0;       // moves of a body's box in the broadphase tree
};

// Eight pairs of robots driven head-on into each other (each pair one island while touching),
// eight loners that turn, one robot driven at an obstacle, and 80 more loners on a grid, so that
// the world has more than the 256 bodies from which a step is shared out; torques change every
// 0.25 s. `aabb_prediction`: WorldSpec's, the broadphase boxes' reach ahead.
Outcome run(WorldSpec::Islands islands, int threads, double aabb_prediction = 0.0) {
  WorldSpec spec;
  spec.islands = islands;
  spec.threads = threads;
  spec.aabb_prediction = aabb_prediction;
  BulletWorld world(spec);
  CylinderSpec obstacle;
  obstacle.centre = {0.0, -40.0};
  obstacle.radius = 3.0;
  world.add_obstacle(obstacle, 0);
  std::vector<std::unique_ptr<DiffDriveBody>> bodies;
  int id = 0;
  for (int k = 0; k < 8; ++k) {
    const double y = 20.0 * k;
    bodies.push_back(std::make_unique<DiffDriveBody>(world, model(), id++, pose(-4.0, y, 0.0)));
    bodies.push_back(std::make_unique<DiffDriveBody>(world, model(), id++, pose(4.0, y + 0.3 * k, std::numbers::pi)));
    bodies.push_back(std::make_unique<DiffDriveBody>(world, model(), id++, pose(40.0, y, 0.5 * k)));
  }
  for (int k = 0; k < 80; ++k) {
    const int row = k / 10;  // grid of 10 columns
    bodies.push_back(
        std::make_unique<DiffDriveBody>(world, model(), id++, pose(80.0 + 20.0 * (k % 10), 20.0 * row, 0.3 * k)));
  }
  bodies.push_back(std::make_unique<DiffDriveBody>(world, model(), id++, pose(0.0, -50.0, 0.5 * std::numbers::pi)));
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

void expect_identical(const Outcome& a, const Outcome& b) {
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

TEST(IslandWorld, BitIdenticalToBulletsOwnIslandCallbackOnAnyNumberOfThreads) {
  const auto stock = run(WorldSpec::Islands::Bullet, 1);
  const auto indexed = run(WorldSpec::Islands::Indexed, 1);
  // The scenario does what it is meant to: pairs collide (islands of two robots) and one robot
  // hits the obstacle.
  EXPECT_GE(stock.islands_max_robots, 2);
  int robot_contacts = 0;
  int obstacle_contacts = 0;
  for (const auto& c : stock.contacts) (c.with_robot ? robot_contacts : obstacle_contacts)++;
  EXPECT_GE(robot_contacts, 8);
  EXPECT_GE(obstacle_contacts, 1);
  expect_identical(stock, indexed);
  expect_identical(stock, run(WorldSpec::Islands::Indexed, 2));
  expect_identical(stock, run(WorldSpec::Islands::Indexed, 3));
}

// The swarm settings' broadphase boxes reach three half-extents ahead of a moving body
// (WorldSpec::aabb_prediction), so that a box leaves its place in the tree, which then has to be
// updated and searched for new pairs, far less often. The shared-out step stays bit-identical to
// Bullet's with it. It changes which pairs exist, and with them the order in which Bullet sorts
// each island's contacts (an unstable sort over all of them): robots that meet nobody follow
// other rounding of the same solve, tens of micrometres apart after 3 s.
TEST(IslandWorld, ABroadphaseReachingAheadMovesFewerBoxes) {
  const auto with = run(WorldSpec::Islands::Bullet, 1, 3.0);
  expect_identical(with, run(WorldSpec::Islands::Indexed, 2, 3.0));
  const auto without = run(WorldSpec::Islands::Bullet, 1);
  // Measured: 40450 box moves without the reach, 2017 with it; loners 0.058 mm apart.
  std::printf("broadphase tree updates in 3 s: %ld without the reach, %ld with it\n", without.tree_updates,
              with.tree_updates);
  EXPECT_LT(with.tree_updates, without.tree_updates / 10);
  double loners = 0.0;  // robots 24 on, the grid 20 m apart, but the last (driven at the obstacle)
  for (std::size_t i = 24; i + 1 < with.states.size(); ++i)
    loners = std::max(loners, (with.states[i].q - without.states[i].q).norm());
  std::printf("robots that meet nobody: at most %.3e m apart\n", loners);
  EXPECT_LT(loners, 5e-4);
}

TEST(IslandWorld, MergedIslandsAreDeterministicToo) {
  const auto a = run(WorldSpec::Islands::Merged, 1);
  const auto b = run(WorldSpec::Islands::Merged, 2);
  expect_identical(a, b);
  EXPECT_GE(a.contacts.size(), 9u);
}

}  // namespace
}  // namespace polyform
