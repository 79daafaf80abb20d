// The solver's interleaved rows with AVX arithmetic (WorldOptions::solver_rows Interleaved, the
// default) against Bullet's solver: the same worlds step to bit-identical states, with robots
// colliding (islands of several robots, contact rows between robots) and one on an obstacle,
// on one thread and with the step shared out, with and without the broadphase boxes' reach;
// and, in a plain Bullet world, stacked boxes and hinged pairs with the scalar and the AVX rows.
#include "polyform/physics/impulse_solver.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "support/collision_world.hpp"

namespace polyform {
namespace {

using testing::expect_identical;
using testing::run_collisions;

testing::Outcome collide(WorldOptions::SolverRows rows, int threads, double aabb_prediction = 0.0) {
  WorldSpec s;
  s.aabb_prediction = aabb_prediction;
  return run_collisions(s, {threads, WorldOptions::Islands::Indexed, rows});
}

TEST(ImpulseSolver, BitIdenticalToBulletsSolver) {
  const auto bullet = collide(WorldOptions::SolverRows::Bullet, 1);
  int robot_contacts = 0;
  for (const auto& c : bullet.contacts) robot_contacts += c.with_robot ? 1 : 0;
  ASSERT_GE(robot_contacts, 8);  // the scenario's pairs do collide
  expect_identical(bullet, collide(WorldOptions::SolverRows::Interleaved, 1));
  expect_identical(bullet, collide(WorldOptions::SolverRows::Interleaved, 2));
  expect_identical(collide(WorldOptions::SolverRows::Bullet, 1, 3.0),
                   collide(WorldOptions::SolverRows::Interleaved, 2, 3.0));
}

// The test above would pass with Bullet's order and code too: the solver does reorder (a
// robot's rows are no longer consecutive) and, on a processor with AVX, runs its own rows.
TEST(ImpulseSolver, ReordersRowsAndUsesItsOwnArithmetic) {
  BulletWorld world(WorldSpec{}, {1, WorldOptions::Islands::Indexed, WorldOptions::SolverRows::Interleaved});
  std::vector<std::unique_ptr<DiffDriveBody>> robots;
  robots.reserve(4);
  for (int i = 0; i < 4; ++i)
    robots.push_back(
        std::make_unique<DiffDriveBody>(world, testing::model().body, i, testing::pose(10.0 * i, 0.0, 0.0)));
  for (int s = 0; s < 10; ++s) world.step();
  auto* solver = dynamic_cast<ImpulseSolver*>(world.dynamics().getConstraintSolver());
  ASSERT_NE(solver, nullptr);
  EXPECT_GT(solver->rows_moved(), 0);
  EXPECT_EQ(solver->avx_rows(), ImpulseSolver::has_avx());
  if (ImpulseSolver::has_avx()) {
    EXPECT_NE(solver->getActiveConstraintRowSolverGeneric(), solver->getScalarConstraintRowSolverGeneric());
    EXPECT_NE(solver->getActiveConstraintRowSolverLowerLimit(), solver->getScalarConstraintRowSolverLowerLimit());
  }
  BulletWorld stock(WorldSpec{}, {1, WorldOptions::Islands::Indexed, WorldOptions::SolverRows::Bullet});
  EXPECT_EQ(dynamic_cast<ImpulseSolver*>(stock.dynamics().getConstraintSolver()), nullptr);
}

// Without robots, the solver alone in a plain Bullet world: boxes dropped in columns onto the
// ground and onto each other (contacts between moving bodies, friction in two directions) and
// pairs of boxes on hinges, with Bullet's solver, the interleaved scalar rows and the
// interleaved AVX rows. States compared bit for bit.
struct Stack {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  btBoxShape box_shape{btVector3(0.5, 0.4, 0.3)};
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> joints;

  explicit Stack(std::unique_ptr<btSequentialImpulseConstraintSolver> s) : solver(std::move(s)) {
    world = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, &broadphase, solver.get(), &configuration);
    world->setGravity(btVector3(0, 0, -9.81));
    world->getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    world->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
    add(0.0, nullptr, btVector3(0, 0, 0), 0.0);
    for (int column = 0; column < 6; ++column)
      for (int level = 0; level < 3; ++level)
        add(2.0, &box_shape, btVector3(3.0 * column + 0.1 * level, 0.05 * level, 0.4 + 0.7 * level), 0.2 * level);
    for (int pair = 0; pair < 4; ++pair) {
      btRigidBody* a = add(1.0, &box_shape, btVector3(3.0 * pair, 5.0, 0.5), 0.0);
      btRigidBody* b = add(1.0, &box_shape, btVector3(3.0 * pair + 1.2, 5.0, 0.9), 0.3);
      joints.push_back(std::make_unique<btHingeConstraint>(*a, *b, btVector3(0.6, 0, 0), btVector3(-0.6, 0, 0),
                                                           btVector3(0, 1, 0), btVector3(0, 1, 0)));
      world->addConstraint(joints.back().get(), true);
    }
  }
  ~Stack() {
    for (auto& j : joints) world->removeConstraint(j.get());
    for (auto& b : bodies) world->removeRigidBody(b.get());
  }
  Stack(const Stack&) = delete;
  Stack& operator=(const Stack&) = delete;

  btRigidBody* add(double mass, btCollisionShape* shape, const btVector3& at, double yaw) {
    btVector3 inertia(0, 0, 0);
    if (shape == nullptr) shape = &ground_shape;
    if (mass > 0.0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(at);
    info.m_startWorldTransform.setRotation(btQuaternion(btVector3(0, 0, 1), yaw));
    info.m_friction = 0.7;
    bodies.push_back(std::make_unique<btRigidBody>(info));
    bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(bodies.back().get());
    return bodies.back().get();
  }

  std::vector<std::array<double, 13>> run() {
    for (int s = 0; s < 240; ++s) {
      bodies[1 + 3 * (s % 6)]->applyCentralImpulse(btVector3(0.4, 0.2, 0.0));  // keep the stacks moving
      world->stepSimulation(1.0 / 120.0, 0, 1.0 / 120.0);
    }
    std::vector<std::array<double, 13>> out;
    for (const auto& b : bodies) {
      const btTransform& t = b->getWorldTransform();
      const btQuaternion q = t.getRotation();
      out.push_back({t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z(), q.x(), q.y(), q.z(), q.w(),
                     b->getLinearVelocity().x(), b->getLinearVelocity().y(), b->getLinearVelocity().z(),
                     b->getAngularVelocity().x(), b->getAngularVelocity().y(), b->getAngularVelocity().z()});
    }
    return out;
  }
};

TEST(ImpulseSolver, BitIdenticalOnStackedBoxesAndHingesWithScalarAndAvxRows) {
  const auto bullet = Stack(std::make_unique<btSequentialImpulseConstraintSolver>()).run();
  Stack scalar_stack(std::make_unique<ImpulseSolver>(false));
  const auto scalar = scalar_stack.run();
  const auto avx = Stack(std::make_unique<ImpulseSolver>(true)).run();
  EXPECT_GT(static_cast<const ImpulseSolver&>(*scalar_stack.solver).rows_moved(), 0);
  // The boxes did meet: the top box of the first column moved.
  EXPECT_GT(std::abs(bullet[3][0] - 0.2), 1e-3);
  EXPECT_EQ(bullet, scalar);
  EXPECT_EQ(bullet, avx);
}

}  // namespace
}  // namespace polyform
