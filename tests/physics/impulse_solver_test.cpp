// The solver's interleaved rows with AVX arithmetic (physics.solver_rows "interleaved", the
// default) against Bullet's solver: the same worlds step to bit-identical states, with robots
// colliding (islands of several robots, contact rows between robots) and one on an obstacle,
// on one thread and with the step shared out, with and without the broadphase boxes' reach.
#include "polyform/physics/impulse_solver.hpp"

#include <gtest/gtest.h>

#include "support/collision_world.hpp"

namespace polyform {
namespace {

using testing::expect_identical;
using testing::run_collisions;

WorldSpec spec(WorldSpec::SolverRows rows, int threads, double aabb_prediction = 0.0) {
  WorldSpec s;
  s.solver_rows = rows;
  s.threads = threads;
  s.aabb_prediction = aabb_prediction;
  return s;
}

TEST(ImpulseSolver, BitIdenticalToBulletsSolver) {
  const auto bullet = run_collisions(spec(WorldSpec::SolverRows::Bullet, 1));
  int robot_contacts = 0;
  for (const auto& c : bullet.contacts) robot_contacts += c.with_robot ? 1 : 0;
  ASSERT_GE(robot_contacts, 8);  // the scenario's pairs do collide
  expect_identical(bullet, run_collisions(spec(WorldSpec::SolverRows::Interleaved, 1)));
  expect_identical(bullet, run_collisions(spec(WorldSpec::SolverRows::Interleaved, 2)));
  expect_identical(run_collisions(spec(WorldSpec::SolverRows::Bullet, 1, 3.0)),
                   run_collisions(spec(WorldSpec::SolverRows::Interleaved, 2, 3.0)));
}

// The test above would pass with Bullet's order and code too: the solver does reorder (a
// robot's rows are no longer consecutive) and, on a processor with AVX, runs its own rows.
TEST(ImpulseSolver, ReordersRowsAndUsesItsOwnArithmetic) {
  BulletWorld world(spec(WorldSpec::SolverRows::Interleaved, 1));
  std::vector<std::unique_ptr<DiffDriveBody>> robots;
  robots.reserve(4);
  for (int i = 0; i < 4; ++i)
    robots.push_back(std::make_unique<DiffDriveBody>(world, testing::model(), i, testing::pose(10.0 * i, 0.0, 0.0)));
  for (int s = 0; s < 10; ++s) world.step();
  auto* solver = dynamic_cast<ImpulseSolver*>(world.dynamics().getConstraintSolver());
  ASSERT_NE(solver, nullptr);
  EXPECT_GT(solver->rows_moved(), 0);
  if (ImpulseSolver::has_avx()) {
    EXPECT_NE(solver->getActiveConstraintRowSolverGeneric(), solver->getScalarConstraintRowSolverGeneric());
    EXPECT_NE(solver->getActiveConstraintRowSolverLowerLimit(), solver->getScalarConstraintRowSolverLowerLimit());
  }
  BulletWorld stock(spec(WorldSpec::SolverRows::Bullet, 1));
  EXPECT_EQ(dynamic_cast<ImpulseSolver*>(stock.dynamics().getConstraintSolver()), nullptr);
}

}  // namespace
}  // namespace polyform
