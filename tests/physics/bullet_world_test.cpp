// BulletWorld: taking every body out at once, and the step's phase times.
#include "polyform/physics/bullet_world.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "polyform/physics/diff_drive_body.hpp"
#include "support/robot_grid.hpp"

namespace polyform {
namespace {

// A 10 x 10 grid of robots 2 m apart (close enough for robot-robot pairs in the broadphase),
// driven for a while so that pairs, contact manifolds and solver state exist.
std::vector<std::unique_ptr<DiffDriveBody>> drive_grid(BulletWorld& world) {
  auto robots = testing::robot_grid(world, 100, 2.0);
  testing::drive(world, robots, 30, 1.0, 1.2);
  return robots;
}

TEST(BulletWorld, RemoveAllBodiesTakesEveryRobotOutAndLeavesAWorkingWorld) {
  BulletWorld world(WorldSpec{});
  world.add_obstacle(Cylinder{}, 0);
  auto robots = drive_grid(world);
  btDiscreteDynamicsWorld& dyn = world.dynamics();
  ASSERT_GT(dyn.getBroadphase()->getOverlappingPairCache()->getNumOverlappingPairs(), 300);
  ASSERT_GT(dyn.getDispatcher()->getNumManifolds(), 200);
  ASSERT_EQ(dyn.getNumConstraints(), 300);  // two hinges and a caster support per robot

  world.remove_all_bodies();
  EXPECT_EQ(dyn.getNumCollisionObjects(), 2);  // the ground and the obstacle
  EXPECT_EQ(dyn.getNumConstraints(), 0);
  EXPECT_EQ(dyn.getBroadphase()->getOverlappingPairCache()->getNumOverlappingPairs(), 0);
  EXPECT_EQ(dyn.getDispatcher()->getNumManifolds(), 0);  // every contact algorithm released
  for (const auto& r : robots) EXPECT_EQ(r->chassis().getBroadphaseHandle(), nullptr);
  robots.clear();  // the robots find themselves out of the world and leave it be

  // The world goes on: new robots drive, pairs and contacts come back.
  auto again = drive_grid(world);
  EXPECT_EQ(dyn.getNumCollisionObjects(), 302);
  EXPECT_GT(dyn.getDispatcher()->getNumManifolds(), 200);
  EXPECT_GT(again[0]->state().p.norm(), 0.0);
}

TEST(BulletWorld, TimesThePhasesOfItsStepsOnRequest) {
  BulletWorld world(WorldSpec{});
  auto robots = drive_grid(world);
  const IslandWorld::Phases* phases = world.phases();
  ASSERT_NE(phases, nullptr);
  EXPECT_EQ(phases->steps, 0);  // off until asked
  EXPECT_EQ(phases->step, 0.0);
  world.time_phases(true);
  for (int s = 0; s < 10; ++s) world.step();
  EXPECT_EQ(phases->steps, 10);
  const double parts = phases->predict + phases->boxes + phases->pairs + phases->islands + phases->solve_serial +
                       phases->solve_groups + phases->integrate;
  for (const double t : {phases->predict, phases->boxes, phases->pairs, phases->islands, phases->solve_serial,
                         phases->solve_groups, phases->integrate})
    EXPECT_GT(t, 0.0);
  EXPECT_LE(parts, phases->step);
  world.time_phases(false);
  EXPECT_EQ(phases->steps, 0);

  WorldOptions stock;
  stock.islands = WorldOptions::Islands::Bullet;
  EXPECT_EQ(BulletWorld(WorldSpec{}, stock).phases(), nullptr);  // Bullet's own world has none
}

}  // namespace
}  // namespace polyform
