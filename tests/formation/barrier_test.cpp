#include "polyform/formation/barrier.hpp"

#include <gtest/gtest.h>

#include "polyform/formation/formation_law.hpp"

namespace polyform {
namespace {

// The barrier (range 6 m, gain 20) and nothing else: no pair potential, consensus or pull.
LawParams only_the_barrier() {
  LawParams p;
  p.barrier_range = 6.0;
  p.k_barrier = 20.0;
  p.k_f1 = 0.0;
  p.k_f2 = 0.0;
  p.k_c1 = 0.0;
  p.k_c2 = 0.0;
  return p;
}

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

// With barrier_braking the gap is shortened by the braking distance of the speed closing it:
// two robots 8 m apart (beyond the 6 m range) closing at 6 m/s, which need 7.7 m to stop at
// 2.33 m/s^2, are pushed apart; at rest, or parting, the law is the one without it.
TEST(Barrier, TheBrakingGapPushesClosingRobotsApartBeforeTheRange) {
  EXPECT_DOUBLE_EQ(Barrier::braking_gap(8.0, 6.0, 2.33), 8.0 - 36.0 / 4.66);
  EXPECT_EQ(Barrier::braking_gap(8.0, -6.0, 2.33), 8.0);
  EXPECT_EQ(Barrier::braking_gap(8.0, 6.0, 0.0), 8.0);
  const LawParams p = only_the_barrier();
  std::vector<Agent> agents(2);
  agents[1].q = {8.0, 0.0};
  const CentreState centre;
  std::vector<Eigen::Vector2d> without;
  std::vector<Eigen::Vector2d> with;
  auto u_of = [&](double braking, std::vector<Eigen::Vector2d>& u) {
    LawParams q = p;
    q.barrier_braking = braking;
    FormationLaw law(q);
    law.compute(agents, centre, {}, u);
  };
  agents[0].p = {3.0, 0.0};
  agents[1].p = {-3.0, 0.0};
  u_of(0.0, without);
  u_of(2.33, with);
  EXPECT_EQ(without[0], Eigen::Vector2d::Zero());
  EXPECT_LT(with[0].x(), -1.0);  // robot 0 pushed back, away from robot 1
  EXPECT_NEAR(with[0].x(), -with[1].x(), 1e-12);
  agents[0].p = Eigen::Vector2d::Zero();
  agents[1].p = Eigen::Vector2d::Zero();
  u_of(2.33, with);
  EXPECT_EQ(with[0], Eigen::Vector2d::Zero());
}

// law.barrier_reach: a pair beyond the sensing range r closing faster than it can stop within r
// is seen by the barrier alone (no pair potential, no consensus, not a neighbour); at rest, or
// with the reach within r, the law is the one without it, bit for bit.
TEST(Barrier, BeyondTheSensingRangeTheBarrierAloneSeesAPairThatClosesFast) {
  LawParams p;  // the paper's terms as well
  p.r = 8.4;
  p.d = 8.0;
  p.distance_units = LawParams::DistanceUnits::Metric;
  p.barrier_range = 3.6;
  p.k_barrier = 20.0;
  p.barrier_braking = 2.33;
  std::vector<Agent> agents(2);
  agents[1].q = {12.0, 0.0};
  agents[0].p = {4.0, 0.0};  // closing at 8 m/s: 13.7 m to stop at 2.33 m/s^2
  agents[1].p = {-4.0, 0.0};
  const CentreState centre{{6.0, 30.0}, {0.0, 0.0}};
  auto u_of = [&](double reach, std::vector<Eigen::Vector2d>& u) {
    LawParams q = p;
    q.barrier_reach = reach;
    FormationLaw law(q);
    law.compute(agents, centre, {}, u);
    return law.neighbours().of(0).size();
  };
  std::vector<Eigen::Vector2d> without;
  std::vector<Eigen::Vector2d> with;
  std::vector<Eigen::Vector2d> within_r;
  EXPECT_EQ(u_of(0.0, without), 0U);
  EXPECT_EQ(u_of(18.5, with), 0U);  // not a neighbour
  EXPECT_EQ(u_of(8.0, within_r), 0U);
  EXPECT_EQ(within_r, without);
  // The difference is the barrier alone: along the pair's line, equal and opposite.
  const Eigen::Vector2d push = with[0] - without[0];
  const double f = Barrier(3.6, 20.0).force(Barrier::braking_gap(12.0, 8.0, 2.33));
  EXPECT_GT(f, 20.0);
  EXPECT_NEAR(push.x(), -f, 1e-9 * f);
  EXPECT_NEAR(push.y(), 0.0, 1e-12);
  EXPECT_NEAR((with[1] - without[1]).x(), f, 1e-9 * f);
  // At rest, beyond the range, the reach changes nothing.
  agents[0].p = agents[1].p = Eigen::Vector2d::Zero();
  u_of(0.0, without);
  u_of(18.5, with);
  EXPECT_EQ(with, without);
}

// law.failed_robots "neighbour": a stopped robot is kept off by the barrier alone, exactly as a
// live neighbour at rest is, and beyond the barrier's range by nothing (as a beta obstacle,
// the same circle pushes from up to d_beta away).
TEST(Barrier, AStoppedRobotIsKeptOffAsALiveNeighbourIsAndNoFurther) {
  LawParams p = only_the_barrier();
  p.barrier_braking = 2.33;
  const CentreState centre;
  for (const double x : {1.5, 4.0, 5.9}) {
    std::vector<Agent> pair(2);
    pair[0].p = {0.5, 0.2};
    pair[1].q = {x, 0.0};
    std::vector<Eigen::Vector2d> live;
    FormationLaw(p).compute(pair, centre, {}, live);
    const std::vector<Agent> one = {pair[0]};
    const std::vector<Circle> stopped = {{{x, 0.0}, 1.1, true}};
    std::vector<Eigen::Vector2d> u;
    FormationLaw(p).compute(one, centre, stopped, u);
    EXPECT_LT(u[0].x(), 0.0) << x;
    EXPECT_NEAR((u[0] - live[0]).norm(), 0.0, 1e-12) << x;
  }
  const std::vector<Agent> one(1);
  std::vector<Eigen::Vector2d> u;
  FormationLaw(p).compute(one, centre, std::vector<Circle>{{{8.0, 0.0}, 1.1, true}}, u);
  EXPECT_EQ(u[0], Eigen::Vector2d::Zero());
  FormationLaw(p).compute(one, centre, std::vector<Circle>{{{8.0, 0.0}, 1.1, false}}, u);
  EXPECT_LT(u[0].x(), 0.0);  // the same circle as a beta obstacle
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
  const std::vector<Circle> obstacles = {{{0.0, -4.0}, 1.0}, {{4.0, 3.0}, 1.1, true}};  // and a stopped robot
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
