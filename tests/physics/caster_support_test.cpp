// CasterSupport: a one-sided, frictionless support on the ground plane, one constraint row.
#include "polyform/physics/caster_support.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/diff_drive_body.hpp"
#include "support/robots.hpp"

namespace polyform {
namespace {

// A 10 kg box held by the support alone at its ball (radius 0.1 m, 0.2 m below its centre).
struct Block {
  btBoxShape shape{btVector3(0.2, 0.2, 0.2)};
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<CasterSupport> support;

  Block(BulletWorld& world, double z) {
    btVector3 inertia;
    shape.calculateLocalInertia(10.0, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(10.0, nullptr, &shape, inertia);
    info.m_startWorldTransform = btTransform(btQuaternion::getIdentity(), btVector3(0.0, 0.0, z));
    body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    // Only the support may hold it up: the box itself does not collide with the ground.
    world.dynamics().addRigidBody(body.get(), 0, 0);
    support = std::make_unique<CasterSupport>(*body, btVector3(0.0, 0.0, -0.2), 0.1);
    world.dynamics().addConstraint(support.get(), false);
  }
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;
  ~Block() = default;
};

void step(BulletWorld& world, double seconds) {
  const auto n = static_cast<int>(seconds / world.time_step());
  for (int k = 0; k < n; ++k) world.step();
}

TEST(CasterSupport, DoesNotPullWhileAboveTheGroundThenHolds) {
  WorldSpec spec;
  spec.caster = WorldSpec::Caster::Support;
  BulletWorld world(spec);
  Block block(world, 1.3);  // the ball's lowest point 1.0 m up
  EXPECT_DOUBLE_EQ(block.support->gap(), 1.0);
  step(world, 0.25);
  // Free fall (1.0 - g t^2 / 2 = 0.693 m; semi-implicit Euler lands within a step of it).
  EXPECT_NEAR(block.support->gap(), 1.0 - 0.5 * 9.81 * 0.25 * 0.25, 0.02);
  EXPECT_LT(block.body->getLinearVelocity().z(), -2.4);
  step(world, 1.0);
  // Landed and held: neither sunk nor bouncing.
  EXPECT_NEAR(block.support->gap(), 0.0, 1e-3);
  EXPECT_NEAR(block.body->getLinearVelocity().z(), 0.0, 1e-3);
  world.dynamics().removeConstraint(block.support.get());
  world.dynamics().removeRigidBody(block.body.get());
}

TEST(CasterSupport, ARobotStandsAsOnItsCasterBall) {
  double height[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    WorldSpec spec = WorldSpec::full_model();  // 240 Hz, Bullet's joint ERP: the hinges hold to 0.1 mm
    spec.caster = k == 0 ? WorldSpec::Caster::Contact : WorldSpec::Caster::Support;
    BulletWorld world(spec);
    DiffDriveBody body(world, testing::model().body, 0, testing::pose(0.0, 0.0, 0.0));
    step(world, 2.0);
    height[k] = body.chassis_height();
    EXPECT_LT(body.joint_error(), 1e-4);
    EXPECT_LT(body.state().p.norm(), 1e-4);  // at rest, not creeping
  }
  EXPECT_NEAR(height[1], height[0], 1e-3);
}

}  // namespace
}  // namespace polyform
