// One contact point per sphere on the ground (physics.ground_contact "single"), against Bullet's
// persistent manifold: a driven robot's wheels hold one point each where Bullet's hold several,
// and so does a caster ball inside the chassis' compound shape; each step's point takes over the
// last one's impulses; a sphere off the ground has none; and the pair gives the same motion
// whichever of its two objects comes first.
#include "polyform/physics/ground_contact.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "polyform/physics/body_tag.hpp"
#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/diff_drive_body.hpp"
#include "support/robots.hpp"

namespace polyform {
namespace {

WorldSpec spec(WorldSpec::GroundContact contact) {
  WorldSpec s;
  s.rate_hz = 120.0;
  s.ground_contact = contact;
  return s;
}

bool is_wheel(const btCollisionObject* object) {
  return object->getUserIndex() == static_cast<int>(BodyKind::Robot) &&
         object->getUserIndex3() == static_cast<int>(RobotPart::Wheel);
}

bool is_ground(const btCollisionObject* object) { return object->getUserIndex() == static_cast<int>(BodyKind::Ground); }

struct WheelPoints {
  int fewest = 1000;  // over the wheels' ground manifolds and the steps
  int most = 0;
};

// A robot driven straight from rest with equal torques for 3 s (to about 7 m/s).
WheelPoints drive(WorldSpec::GroundContact contact) {
  BulletWorld world(spec(contact));
  DiffDriveBody body(world, testing::model().body, 0, testing::pose(0.0, 0.0, 0.0));
  body.set_wheel_torques(150.0, 150.0);
  WheelPoints points;
  for (int k = 0; k < 360; ++k) {
    body.apply_torques(world.time_step());
    world.step();
    const btCollisionDispatcher& dispatcher = world.dispatcher();
    int wheels = 0;
    for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
      const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      const bool wheel_on_ground = (is_wheel(m->getBody0()) && is_ground(m->getBody1())) ||
                                   (is_ground(m->getBody0()) && is_wheel(m->getBody1()));
      if (!wheel_on_ground) continue;
      ++wheels;
      points.fewest = std::min(points.fewest, m->getNumContacts());
      points.most = std::max(points.most, m->getNumContacts());
    }
    EXPECT_EQ(wheels, 2);
  }
  EXPECT_GT(body.state().v, 5.0);
  return points;
}

TEST(GroundContact, KeepsOnePointPerWheelWhereBulletsManifoldHoldsSeveral) {
  const WheelPoints single = drive(WorldSpec::GroundContact::Single);
  EXPECT_EQ(single.fewest, 1);
  EXPECT_EQ(single.most, 1);
  const WheelPoints bullet = drive(WorldSpec::GroundContact::Bullet);
  EXPECT_GE(bullet.most, 3);  // the points the wheel has rolled off linger
}

// The caster ball as a contact is a sphere inside the chassis' compound shape, which asks the
// dispatcher for its children's algorithms: the ball is handled as a sphere on the ground too,
// with one point, and the robot stands and drives as with Bullet's manifolds (which hold one
// point for the ball as well: it slides, it does not roll).
TEST(GroundContact, TheCasterBallOfACompoundChassisHasOnePoint) {
  double height[2] = {0.0, 0.0};
  double speed[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    WorldSpec s = spec(k == 0 ? WorldSpec::GroundContact::Bullet : WorldSpec::GroundContact::Single);
    s.caster = WorldSpec::Caster::Contact;
    BulletWorld world(s);
    DiffDriveBody body(world, testing::model().body, 0, testing::pose(0.0, 0.0, 0.0));
    for (int i = 0; i < 240; ++i) world.step();  // settle
    height[k] = body.chassis_height();
    body.set_wheel_torques(100.0, 100.0);
    int most = 0;
    for (int i = 0; i < 240; ++i) {
      body.apply_torques(world.time_step());
      world.step();
      const btCollisionDispatcher& dispatcher = world.dispatcher();
      for (int j = 0; j < dispatcher.getNumManifolds(); ++j) {
        const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(j);
        const btCollisionObject* robot = is_ground(m->getBody0()) ? m->getBody1() : m->getBody0();
        if (robot->getUserIndex3() == static_cast<int>(RobotPart::Chassis)) most = std::max(most, m->getNumContacts());
      }
    }
    speed[k] = body.state().v;
    if (k == 1) {
      EXPECT_EQ(most, 1);  // the ball's; the box is clear of the ground
    }
    EXPECT_LT(body.joint_error(), 1e-3);
  }
  EXPECT_NEAR(height[1], height[0], 1e-4);
  EXPECT_NEAR(speed[1], speed[0], 0.01 * speed[0]);
  EXPECT_GT(speed[1], 2.0);
}

// A plain Bullet world with one ball rolling on the ground plane, the ball added first or last.
struct Ball {
  std::unique_ptr<btDefaultCollisionConfiguration> configuration = std::make_unique<btDefaultCollisionConfiguration>();
  GroundContact::CreateFunc on_plane{
      configuration->getCollisionAlgorithmCreateFunc(SPHERE_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE), false};
  GroundContact::CreateFunc under_sphere{
      configuration->getCollisionAlgorithmCreateFunc(STATIC_PLANE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE), true};
  std::unique_ptr<btCollisionDispatcher> dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  btStaticPlaneShape plane_shape{btVector3(0.0, 0.0, 1.0), 0.0};
  btSphereShape sphere_shape{0.1};
  std::unique_ptr<btRigidBody> plane;
  std::unique_ptr<btRigidBody> ball;

  static constexpr double kRadius = 0.1;  // m
  static constexpr double kSpeed = 4.0;   // m/s: the point of contact turns 3.3 cm a step

  Ball(bool ball_first, double height) {
    dispatcher->registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, &on_plane);
    dispatcher->registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE, &under_sphere);
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), &broadphase, &solver, configuration.get());
    world->setGravity(btVector3(0.0, 0.0, -9.81));
    btRigidBody::btRigidBodyConstructionInfo plane_info(0.0, nullptr, &plane_shape);
    plane = std::make_unique<btRigidBody>(plane_info);
    btVector3 inertia;
    sphere_shape.calculateLocalInertia(2.0, inertia);
    btRigidBody::btRigidBodyConstructionInfo ball_info(2.0, nullptr, &sphere_shape, inertia);
    ball_info.m_startWorldTransform.setIdentity();
    ball_info.m_startWorldTransform.setOrigin(btVector3(0.0, 0.0, kRadius + height));
    ball = std::make_unique<btRigidBody>(ball_info);
    ball->setActivationState(DISABLE_DEACTIVATION);
    ball->setLinearVelocity(btVector3(kSpeed, 0.0, 0.0));
    ball->setAngularVelocity(btVector3(0.0, kSpeed / kRadius, 0.0));  // rolling
    if (ball_first) world->addRigidBody(ball.get());
    world->addRigidBody(plane.get());
    if (!ball_first) world->addRigidBody(ball.get());
  }
  ~Ball() {
    world->removeRigidBody(ball.get());
    world->removeRigidBody(plane.get());
  }
  Ball(const Ball&) = delete;
  Ball& operator=(const Ball&) = delete;

  void step(int steps) {
    for (int k = 0; k < steps; ++k) world->stepSimulation(1.0 / 120.0, 0, 1.0 / 120.0);
  }
  [[nodiscard]] int manifolds() const { return dispatcher->getNumManifolds(); }
  [[nodiscard]] btPersistentManifold& manifold() const { return *dispatcher->getManifoldByIndexInternal(0); }
};

TEST(GroundContact, EachStepsPointTakesOverTheLastOnesImpulses) {
  Ball ball(false, 0.0);
  ball.step(30);
  ASSERT_EQ(ball.manifolds(), 1);
  btPersistentManifold& m = ball.manifold();
  ASSERT_EQ(m.getNumContacts(), 1);
  const btManifoldPoint before = m.getContactPoint(0);
  // The ball's weight over a step, carried by its one point.
  EXPECT_NEAR(before.m_appliedImpulse, 2.0 * 9.81 / 120.0, 0.02 * 2.0 * 9.81 / 120.0);
  // Collision detection alone (no solve): a new point, where the ball has turned, in place of
  // the old one, with its impulses.
  ball.world->performDiscreteCollisionDetection();
  ASSERT_EQ(m.getNumContacts(), 1);
  const btManifoldPoint& after = m.getContactPoint(0);
  EXPECT_GT((after.m_localPointA - before.m_localPointA).length(), m.getContactBreakingThreshold());
  EXPECT_EQ(after.m_appliedImpulse, before.m_appliedImpulse);
  EXPECT_EQ(after.m_appliedImpulseLateral1, before.m_appliedImpulseLateral1);
  EXPECT_EQ(after.m_appliedImpulseLateral2, before.m_appliedImpulseLateral2);
}

TEST(GroundContact, ASphereOffTheGroundHasNoPoint) {
  Ball ball(false, 0.5);
  ball.step(2);
  ASSERT_EQ(ball.manifolds(), 1);
  EXPECT_EQ(ball.manifold().getNumContacts(), 0);
  ball.step(60);  // falls half a metre in about 0.32 s, then rolls
  EXPECT_EQ(ball.manifold().getNumContacts(), 1);
  EXPECT_NEAR(ball.ball->getWorldTransform().getOrigin().z(), Ball::kRadius, 1e-3);
}

TEST(GroundContact, EitherWayRoundTheSameMotion) {
  Ball first(true, 0.0);
  Ball last(false, 0.0);
  first.step(120);
  last.step(120);
  ASSERT_EQ(first.manifold().getNumContacts(), 1);
  const btTransform& a = first.ball->getWorldTransform();
  const btTransform& b = last.ball->getWorldTransform();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.getOrigin()[i], b.getOrigin()[i]) << i;
    EXPECT_EQ(first.ball->getLinearVelocity()[i], last.ball->getLinearVelocity()[i]) << i;
    EXPECT_EQ(first.ball->getAngularVelocity()[i], last.ball->getAngularVelocity()[i]) << i;
  }
  EXPECT_GT(a.getOrigin().x(), 3.5);  // it rolled on, about 4 m in 1 s
}

// A pair handed a manifold to share adds to it with Bullet's own algorithm, which knows how; a
// pair without one gets the one-point algorithm.
TEST(GroundContact, APairWithAManifoldToShareGetsBulletsAlgorithm) {
  Ball ball(false, 0.0);
  const btCollisionObjectWrapper sphere(nullptr, &ball.sphere_shape, ball.ball.get(), ball.ball->getWorldTransform(),
                                        -1, -1);
  const btCollisionObjectWrapper plane(nullptr, &ball.plane_shape, ball.plane.get(), ball.plane->getWorldTransform(),
                                       -1, -1);
  btPersistentManifold* shared = ball.dispatcher->getNewManifold(ball.ball.get(), ball.plane.get());
  for (btPersistentManifold* given : {shared, static_cast<btPersistentManifold*>(nullptr)}) {
    btCollisionAlgorithmConstructionInfo info(ball.dispatcher.get(), 0);
    info.m_manifold = given;
    btCollisionAlgorithm* algorithm = ball.on_plane.CreateCollisionAlgorithm(info, &sphere, &plane);
    ASSERT_NE(algorithm, nullptr);
    EXPECT_EQ(dynamic_cast<GroundContact*>(algorithm) != nullptr, given == nullptr);
    algorithm->~btCollisionAlgorithm();
    ball.dispatcher->freeCollisionAlgorithm(algorithm);
  }
  ball.dispatcher->releaseManifold(shared);
}

}  // namespace
}  // namespace polyform
