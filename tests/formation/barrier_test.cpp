#include "polyform/formation/barrier.hpp"

#include <gtest/gtest.h>

#include "polyform/formation/formation_law.hpp"

namespace polyform {
namespace {

TEST(Barrier, ForceIsMinusThePotentialsSlopeAndGrowsWithoutBoundAsTheGapCloses) {
  const Barrier b(6.0, 20.0);
  for (double s : {0.05, 0.5, 1.0, 3.0, 5.9}) {
    const double h = 1e-6;
    EXPECT_NEAR(b.force(s), -(b.potential(s + h) - b.potential(s - h)) / (2 * h), 1e-5 * (1 + b.force(s))) << s;
  }
  EXPECT_EQ(b.force(6.0), 0.0);
  EXPECT_EQ(b.potential(7.0), 0.0);
  EXPECT_GT(b.force(0.1), 10 * b.force(1.0));
  EXPECT_FALSE(Barrier(0.0, 20.0).on());
}

TEST(Barrier, TheLawWithTheBarrierIsStillTheNegativeGradientOfItsEnergy) {
  LawParams p;
  p.barrier_range = 6.0;
  p.k_barrier = 20.0;
  p.obstacle_margin = 1.5;
  p.k_f2 = 0.0;  // at rest only the potentials act: u = -grad H
  p.k_c2 = 0.0;
  p.k_o2 = 0.0;
  FormationLaw law(p);
  std::vector<Agent> agents(3);
  agents[0].q = {0.0, 0.0};
  agents[1].q = {2.5, 0.5};
  agents[2].q = {1.0, 3.0};
  const std::vector<Circle> obstacles = {{{0.0, -4.0}, 1.0}};
  const CentreState centre{{1.0, 1.0}, {0.0, 0.0}};
  std::vector<Eigen::Vector2d> u;
  law.compute(agents, centre, obstacles, u);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      const double h = 1e-6;
      auto shifted = agents;
      shifted[i].q[k] += h;
      const double up = law.energy(shifted, centre, obstacles).H;
      shifted[i].q[k] -= 2 * h;
      const double down = law.energy(shifted, centre, obstacles).H;
      EXPECT_NEAR(u[i][k], -(up - down) / (2 * h), 1e-4 * (1 + std::abs(u[i][k]))) << i << " " << k;
    }
  }
  EXPECT_GT(law.energy(agents, centre, obstacles).V_barrier, 0.0);
}

}  // namespace
}  // namespace polyform
