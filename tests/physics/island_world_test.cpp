// The island index (WorldOptions::islands Indexed) and the shared-out step (its threads) against
// Bullet's own island callback and solver on one thread: the same worlds step to bit-identical
// states, also when robots collide (islands of several robots) and next to an obstacle.
#include "polyform/physics/island_world.hpp"

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "polyform/physics/body_tag.hpp"
#include "support/collision_world.hpp"
#include "support/robot_grid.hpp"

namespace polyform {
namespace {

using testing::Outcome;

// The same world with the island options and threads to compare; the rest as WorldSpec's
// defaults. `aabb_prediction`: the broadphase boxes' reach ahead.
Outcome run(WorldOptions::Islands islands, int threads, double aabb_prediction = 0.0,
            WorldOptions::SolverRows rows = WorldOptions::SolverRows::Interleaved) {
  WorldSpec spec;
  spec.aabb_prediction = aabb_prediction;
  return testing::run_collisions(spec, {threads, islands, rows});
}

using testing::expect_identical;

std::vector<DiffDriveState> states_of(const std::vector<std::unique_ptr<DiffDriveBody>>& robots) {
  std::vector<DiffDriveState> out;
  out.reserve(robots.size());
  for (const auto& r : robots) out.push_back(r->state());
  return out;
}

TEST(IslandWorld, BitIdenticalToBulletsOwnIslandCallbackOnAnyNumberOfThreads) {
  const auto stock = run(WorldOptions::Islands::Bullet, 1, 0.0, WorldOptions::SolverRows::Bullet);
  const auto indexed = run(WorldOptions::Islands::Indexed, 1);
  // The scenario does what it is meant to: pairs collide (islands of two robots) and one robot
  // hits the obstacle.
  EXPECT_GE(stock.islands_max_robots, 2);
  int robot_contacts = 0;
  int obstacle_contacts = 0;
  for (const auto& c : stock.contacts) (c.with_robot ? robot_contacts : obstacle_contacts)++;
  EXPECT_GE(robot_contacts, 8);
  EXPECT_GE(obstacle_contacts, 1);
  expect_identical(stock, indexed);
  expect_identical(stock, run(WorldOptions::Islands::Indexed, 2));
  expect_identical(stock, run(WorldOptions::Islands::Indexed, 3));
}

// The default physics' broadphase boxes reach three half-extents ahead of a moving body
// (WorldSpec::aabb_prediction), so that a box leaves its place in the tree, which then has to be
// updated and searched for new pairs, far less often. The shared-out step stays bit-identical to
// Bullet's with it. It changes which pairs exist, and with them the order in which Bullet sorts
// each island's contacts (an unstable sort over all of them): robots that meet nobody follow
// other rounding of the same solve, tens of micrometres apart after 3 s.
TEST(IslandWorld, ABroadphaseReachingAheadMovesFewerBoxes) {
  const auto with = run(WorldOptions::Islands::Bullet, 1, 3.0, WorldOptions::SolverRows::Bullet);
  expect_identical(with, run(WorldOptions::Islands::Indexed, 2, 3.0));
  const auto without = run(WorldOptions::Islands::Bullet, 1);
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

// What a world of robots lacks, and the shared-out step then skips (the predictive-contact pass,
// the motion-state sync), runs when a body needs it: a ball with continuous collision detection
// and a motion state, thrown at the ground through 100 driving robots, steps bit-identically to
// Bullet's own world, and its motion state follows it; a box left at rest falls asleep in both.
struct BallRun {
  std::vector<DiffDriveState> robots;
  btTransform ball;
  btTransform shown;  // the ball's motion state
  int box_state = 0;  // the activation state of a box left at rest
};

BallRun run_with_ball(WorldOptions::Islands islands, int threads, WorldOptions::SolverRows rows) {
  BulletWorld world(WorldSpec{}, {threads, islands, rows});
  auto robots = testing::robot_grid(world, 100, 2.0);
  btSphereShape shape(0.15);
  btVector3 inertia(0.0, 0.0, 0.0);
  shape.calculateLocalInertia(1.0, inertia);
  btDefaultMotionState shown(btTransform(btQuaternion::getIdentity(), btVector3(-5.0, 9.0, 4.0)));
  btRigidBody ball(btRigidBody::btRigidBodyConstructionInfo(1.0, &shown, &shape, inertia));
  ball.setLinearVelocity(btVector3(40.0, 0.0, -25.0));  // 0.33 m per step: more than its radius
  ball.setCcdMotionThreshold(0.05);
  ball.setCcdSweptSphereRadius(0.1);
  world.dynamics().addRigidBody(&ball);
  // A box at rest on the ground, away from everything: its island falls asleep after 2 s.
  btBoxShape box_shape(btVector3(0.3, 0.3, 0.3));
  box_shape.calculateLocalInertia(2.0, inertia);
  btRigidBody box(btRigidBody::btRigidBodyConstructionInfo(2.0, nullptr, &box_shape, inertia));
  box.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(-30.0, -30.0, 0.3)));
  world.dynamics().addRigidBody(&box);
  testing::drive(world, robots, 300, 1.0, 1.3);
  BallRun out;
  out.robots = states_of(robots);
  out.ball = ball.getWorldTransform();
  shown.getWorldTransform(out.shown);
  out.box_state = box.getActivationState();
  world.dynamics().removeRigidBody(&box);
  world.dynamics().removeRigidBody(&ball);
  return out;
}

TEST(IslandWorld, PassesSkippedForRobotsRunWhenABodyNeedsThem) {
  const auto stock = run_with_ball(WorldOptions::Islands::Bullet, 1, WorldOptions::SolverRows::Bullet);
  const auto shared = run_with_ball(WorldOptions::Islands::Indexed, 2, WorldOptions::SolverRows::Interleaved);
  SCOPED_TRACE(testing::bullet_note());
  for (std::size_t i = 0; i < stock.robots.size(); ++i) {
    EXPECT_EQ(stock.robots[i].q, shared.robots[i].q) << "robot " << i;
    EXPECT_EQ(stock.robots[i].theta, shared.robots[i].theta) << "robot " << i;
  }
  EXPECT_EQ(stock.ball.getOrigin(), shared.ball.getOrigin());
  EXPECT_GT(shared.ball.getOrigin().z(), 0.0);                   // stopped by the ground, not through it
  EXPECT_EQ(shared.shown.getOrigin(), shared.ball.getOrigin());  // the motion state was kept up
  EXPECT_EQ(stock.box_state, ISLAND_SLEEPING);                   // islands fall asleep as in Bullet's world
  EXPECT_EQ(shared.box_state, ISLAND_SLEEPING);
}

// A ball resting on the ground among 100 driving robots, then tied to the ground by a joint that
// disables collisions between the two: the ground then has a list of bodies it does not collide
// with, and the shared-out narrow phase asks Bullet's needsCollision again, which now skips the
// pair. The ball stays on the ground in both worlds, bit-identically: Bullet no longer refreshes
// the pair's manifold, and the contact it last found still holds the ball up. (Answering without
// the lists would refresh it, and the two worlds part.)
struct TiedRun {
  std::vector<DiffDriveState> robots;
  btVector3 ball;
};

TiedRun run_with_tied_ball(WorldOptions::Islands islands, int threads, WorldOptions::SolverRows rows) {
  BulletWorld world(WorldSpec{}, {threads, islands, rows});
  auto robots = testing::robot_grid(world, 100, 2.0);
  btRigidBody* ground = nullptr;
  const auto& objects = world.dynamics().getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    if (objects[i]->getUserIndex() == static_cast<int>(BodyKind::Ground)) ground = btRigidBody::upcast(objects[i]);
  }
  EXPECT_NE(ground, nullptr);
  btSphereShape shape(0.15);
  btVector3 inertia(0.0, 0.0, 0.0);
  shape.calculateLocalInertia(1.0, inertia);
  btRigidBody ball(btRigidBody::btRigidBodyConstructionInfo(1.0, nullptr, &shape, inertia));
  ball.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(-20.0, -20.0, 0.15)));
  world.dynamics().addRigidBody(&ball);
  testing::drive(world, robots, 20, 1.0, 1.3);  // resting on the ground: the pair's algorithm exists
  // Then hung from a point 0.5 m below the ground's surface, under its centre.
  btPoint2PointConstraint tie(ball, *ground, btVector3(0.0, 0.0, 0.0), btVector3(-20.0, -20.0, -0.5));
  world.dynamics().addConstraint(&tie, true);
  testing::drive(world, robots, 220, 1.0, 1.3);
  TiedRun out{states_of(robots), ball.getWorldTransform().getOrigin()};
  world.dynamics().removeConstraint(&tie);
  world.dynamics().removeRigidBody(&ball);
  return out;
}

TEST(IslandWorld, ABodyTiedToTheGroundWithoutCollisionsStepsAsInBulletsWorld) {
  const auto stock = run_with_tied_ball(WorldOptions::Islands::Bullet, 1, WorldOptions::SolverRows::Bullet);
  const auto shared = run_with_tied_ball(WorldOptions::Islands::Indexed, 2, WorldOptions::SolverRows::Interleaved);
  SCOPED_TRACE(testing::bullet_note());
  for (std::size_t i = 0; i < stock.robots.size(); ++i)
    EXPECT_EQ(stock.robots[i].q, shared.robots[i].q) << "robot " << i;
  EXPECT_EQ(stock.ball, shared.ball);
  EXPECT_GT(stock.ball.z(), 0.1);  // held up by the contact found before the tie
}

TEST(IslandWorld, MergedIslandsAreDeterministicToo) {
  const auto a = run(WorldOptions::Islands::Merged, 1);
  const auto b = run(WorldOptions::Islands::Merged, 2);
  expect_identical(a, b);
  EXPECT_GE(a.contacts.size(), 9u);
}

}  // namespace
}  // namespace polyform
