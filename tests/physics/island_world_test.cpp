// The island index (physics.islands "indexed") and the shared-out step (physics.threads) against
// Bullet's own island callback and solver on one thread: the same worlds step to bit-identical
// states, also when robots collide (islands of several robots) and next to an obstacle.
#include "polyform/physics/island_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "support/collision_world.hpp"

namespace polyform {
namespace {

using testing::Outcome;

// The same world with the island options and threads to compare; the rest as WorldSpec's
// defaults. `aabb_prediction`: the broadphase boxes' reach ahead.
Outcome run(WorldSpec::Islands islands, int threads, double aabb_prediction = 0.0,
            WorldSpec::SolverRows rows = WorldSpec::SolverRows::Interleaved) {
  WorldSpec spec;
  spec.islands = islands;
  spec.threads = threads;
  spec.aabb_prediction = aabb_prediction;
  spec.solver_rows = rows;
  return testing::run_collisions(spec);
}

using testing::expect_identical;

TEST(IslandWorld, BitIdenticalToBulletsOwnIslandCallbackOnAnyNumberOfThreads) {
  const auto stock = run(WorldSpec::Islands::Bullet, 1, 0.0, WorldSpec::SolverRows::Bullet);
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

// The default physics' broadphase boxes reach three half-extents ahead of a moving body
// (WorldSpec::aabb_prediction), so that a box leaves its place in the tree, which then has to be
// updated and searched for new pairs, far less often. The shared-out step stays bit-identical to
// Bullet's with it. It changes which pairs exist, and with them the order in which Bullet sorts
// each island's contacts (an unstable sort over all of them): robots that meet nobody follow
// other rounding of the same solve, tens of micrometres apart after 3 s.
TEST(IslandWorld, ABroadphaseReachingAheadMovesFewerBoxes) {
  const auto with = run(WorldSpec::Islands::Bullet, 1, 3.0, WorldSpec::SolverRows::Bullet);
  expect_identical(with, run(WorldSpec::Islands::Indexed, 2, 3.0));
  const auto without = run(WorldSpec::Islands::Bullet, 1);
  // Measured: 35961 box moves without the reach, 1983 with it; loners 0.103 mm apart.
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
