// Contacts read from Bullet's manifolds: robot-robot and robot-obstacle onsets, never ground.
#include "polyform/physics/contact_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/diff_drive_body.hpp"
#include "support/robots.hpp"

namespace polyform {
namespace {

using testing::model;
using testing::pose;

void run(BulletWorld& world, const std::vector<DiffDriveBody*>& bodies, double seconds, ContactTracker& tracker) {
  const int n = static_cast<int>(std::lround(seconds / world.time_step()));
  for (int k = 0; k < n; ++k) {
    for (auto* b : bodies) b->apply_torques(world.time_step());
    world.step();
    tracker.update(world.dispatcher(), world.time());
  }
}

void print_onsets(const char* what, const WorldSpec& spec, const std::vector<ContactOnset>& out) {
  std::printf("%.0f Hz, %d iterations, %s: %zu onsets, first at %.3f s\n", spec.rate_hz, spec.solver_iterations, what,
              out.size(), out.empty() ? -1.0 : out[0].time);
}

// The full model (WorldSpec::full_model(), 240 Hz): contacts must be found there too.
WorldSpec full() { return WorldSpec::full_model(); }

void check_two_robots(const WorldSpec& spec) {
  BulletWorld world(spec);
  ContactTracker tracker;
  DiffDriveBody a(world, model().body, 0, pose(-4.0, 0.0, 0.0));
  DiffDriveBody b(world, model().body, 1, pose(4.0, 0.0, std::numbers::pi));
  DiffDriveBody lone(world, model().body, 2, pose(0.0, 30.0, 0.0));  // drives alone: only ground contact
  a.set_wheel_torques(100.0, 100.0);
  b.set_wheel_torques(100.0, 100.0);
  lone.set_wheel_torques(100.0, 100.0);
  run(world, {&a, &b, &lone}, 0.5, tracker);
  std::vector<ContactOnset> out;
  tracker.drain(out);
  EXPECT_TRUE(out.empty());
  run(world, {&a, &b, &lone}, 2.5, tracker);
  tracker.drain(out);
  // Measured: the first impact at 1.85 s (at the defaults the one onset; with the full model the
  // chassis bounce apart on their hinged wheels and the motors, still pushing, make a second
  // impact). A contact that chattered every physics step would give hundreds.
  print_onsets("head-on", spec, out);
  ASSERT_GE(out.size(), 1u);
  EXPECT_LE(out.size(), 3u);
  for (const auto& c : out) {
    EXPECT_EQ(c.robot, 0);
    EXPECT_TRUE(c.with_robot);
    EXPECT_EQ(c.other, 1);
  }
  // Both noses start 4 - 1.3 = 2.7 m from x = 0; at a = 2 tau/(r M_e) = 1.587 m/s^2 they meet
  // at sqrt(2 * 2.7 / 1.587) = 1.84 s.
  EXPECT_NEAR(out[0].time, 1.84, 0.05);
  EXPECT_EQ(world.steps(), std::lround(3.0 * spec.rate_hz));
}

TEST(ContactTracker, TwoRobotsDrivenIntoEachOtherAreRecorded) { check_two_robots(WorldSpec{}); }
TEST(ContactTracker, TwoRobotsDrivenIntoEachOtherAreRecordedFullModel) { check_two_robots(full()); }

void check_obstacle(const WorldSpec& spec) {
  BulletWorld world(spec);
  Cylinder far;
  far.centre = {100.0, 100.0};
  Cylinder wall;
  wall.centre = {10.0, 0.0};
  wall.radius = 3.0;
  world.add_obstacle(far, 0);
  world.add_obstacle(wall, 1);
  ContactTracker tracker;
  DiffDriveBody a(world, model().body, 4, pose(0.0, 0.0, 0.0));
  a.set_wheel_torques(100.0, 100.0);
  run(world, {&a}, 4.0, tracker);
  std::vector<ContactOnset> out;
  tracker.drain(out);
  // Measured: impact at 2.69 s (2.68 s with the full model), a bounce, a second impact.
  print_onsets("into an obstacle", spec, out);
  ASSERT_GE(out.size(), 1u);
  EXPECT_LE(out.size(), 3u);
  for (const auto& c : out) {
    EXPECT_EQ(c.robot, 4);
    EXPECT_FALSE(c.with_robot);
    EXPECT_EQ(c.other, 1);
  }
  // Nose at 1.3 m, obstacle face at 7 m: 5.7 m at 1.587 m/s^2 takes 2.68 s.
  EXPECT_NEAR(out[0].time, 2.68, 0.05);
}

TEST(ContactTracker, RobotDrivenAtAnObstacleRecordsItsIndex) { check_obstacle(WorldSpec{}); }
TEST(ContactTracker, RobotDrivenAtAnObstacleRecordsItsIndexFullModel) { check_obstacle(full()); }

}  // namespace
}  // namespace polyform
