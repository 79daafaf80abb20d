// The slots law: its equilibrium, its assignment and re-assignment, and u = -grad H at rest.
#include "polyform/formation/slots_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "polyform/formation/barrier.hpp"
#include "polyform/formation/obstacle_term.hpp"
#include "polyform/formation/polygon.hpp"
#include "polyform/formation/potentials.hpp"

namespace polyform {
namespace {

LawParams slots_params() {
  LawParams p;
  p.name = "slots";
  p.side = 20.0;
  p.r = 25.0;
  return p;
}

TEST(SlotsLaw, TheSlotsAreTheRegularPolygonOfTheSide) {
  const SlotsLaw law(slots_params());
  EXPECT_EQ(law.side(), 20.0);
  EXPECT_NEAR((law.slot(0, 6) - law.slot(1, 6)).norm(), 20.0, 1e-12);
  EXPECT_NEAR(law.slot(0, 6).x(), 20.0, 1e-12);  // the hexagon's circumradius is its side
  EXPECT_EQ(law.slot(0, 1), Eigen::Vector2d::Zero());
  LawParams no_side = slots_params();
  no_side.side = 0.0;
  no_side.d = 15.0;
  EXPECT_NEAR(SlotsLaw(no_side).side(), 15.0, 1e-12);  // d in metres
}

TEST(SlotsLaw, EachRobotTakesItsNearestSlotAndTheHexagonAtRestIsAnEquilibrium) {
  SlotsLaw law(slots_params());
  const CentreState centre{{5, -3}, {0, 0}};
  std::vector<Agent> agents = regular_polygon(6, 20.0, centre.q_c);
  std::swap(agents[1], agents[4]);  // listed out of order
  std::vector<Eigen::Vector2d> u;
  law.compute(agents, centre, {}, u);
  EXPECT_EQ(law.assignment(), (std::vector<int>{0, 4, 2, 3, 1, 5}));
  for (const auto& ui : u) EXPECT_LT(ui.norm(), 1e-12);
  EXPECT_LT(law.energy(agents, centre, {}).H, 1e-20);
}

TEST(SlotsLaw, AFailureOrAJoinAssignsTheSlotsAgain) {
  SlotsLaw law(slots_params());
  const CentreState centre;
  std::vector<Agent> agents = regular_polygon(6, 20.0);
  std::vector<int> ids{0, 1, 2, 3, 4, 5};
  std::vector<Eigen::Vector2d> u;
  for (int step = 0; step < 3; ++step) {
    law.context({ids, step, 0.1 * step});
    law.compute(agents, centre, {}, u);
  }
  EXPECT_EQ(law.assignments(), 1);
  // Robot 2 fails: five robots, five slots of the pentagon of side 20 m.
  agents.erase(agents.begin() + 2);
  ids.erase(ids.begin() + 2);
  law.context({ids, 3, 0.3});
  law.compute(agents, centre, {}, u);
  EXPECT_EQ(law.assignments(), 2);
  std::vector<int> sorted = law.assignment();
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_NEAR((law.slot(0, 5) - law.slot(1, 5)).norm(), 20.0, 1e-12);
  // One fails and another joins at once: the count stays, the roster does not.
  ids[0] = 6;
  law.context({ids, 4, 0.4});
  law.compute(agents, centre, {}, u);
  EXPECT_EQ(law.assignments(), 3);
  // Without a roster (the law used alone) a new count assigns again too.
  SlotsLaw alone(slots_params());
  alone.compute(agents, centre, {}, u);
  agents.pop_back();
  alone.compute(agents, centre, {}, u);
  EXPECT_EQ(alone.assignments(), 2);
}

TEST(SlotsLaw, AtRestTheLawIsMinusTheGradientOfItsPotential) {
  // No damping terms at rest, no barrier: u_i = -d/dq_i (k_p V_gamma + k_e V_alpha).
  LawParams p = slots_params();
  p.slots.k_e = 0.3;
  SlotsLaw law(p);
  const CentreState centre{{1, 2}, {0, 0}};
  std::vector<Agent> agents = regular_polygon(5, 17.0, centre.q_c);
  agents[0].q += Eigen::Vector2d(2.0, -1.0);
  agents[3].q += Eigen::Vector2d(-1.5, 0.5);
  std::vector<Eigen::Vector2d> u;
  law.compute(agents, centre, {}, u);
  const double h = 1e-6;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<Agent> plus = agents;
      std::vector<Agent> minus = agents;
      plus[i].q[axis] += h;
      minus[i].q[axis] -= h;
      const double grad = (law.energy(plus, centre, {}).H - law.energy(minus, centre, {}).H) / (2 * h);
      EXPECT_NEAR(u[i][axis], -grad, 1e-6) << i << " " << axis;
    }
  }
  EXPECT_EQ(law.assignments(), 1);  // the perturbed states keep the assignment
}

TEST(SlotsLaw, VelocitiesAreMatchedWithTheCentreAndTheNeighbours) {
  LawParams p = slots_params();
  SlotsLaw law(p);
  const CentreState centre{{0, 0}, {1, 0}};
  std::vector<Agent> agents = regular_polygon(3, polygon_radius(3, 20.0));
  agents[0].p = {1, 1};  // the others move with the centre
  for (std::size_t i = 1; i < agents.size(); ++i) agents[i].p = centre.p_c;
  std::vector<Eigen::Vector2d> u;
  law.compute(agents, centre, {}, u);
  // Robot 0: -k_v (0, 1) + k_w (two neighbours at (0, -1) each).
  EXPECT_NEAR(u[0].y(), -p.slots.k_v - 2 * p.slots.k_w, 1e-12);
  EXPECT_NEAR(u[1].y(), p.slots.k_w, 1e-12);
}

TEST(SlotsLaw, ObstaclesAndTheBarrierAreThePaperLawsTerms) {
  LawParams p = slots_params();
  p.barrier_range = 6.0;
  p.k_barrier = 20.0;
  SlotsLaw law(p);
  const CentreState centre;
  // Two robots 4 m apart on their slots' line, an obstacle beside one.
  std::vector<Agent> agents{{{-2, 0}, {0, 0}}, {{2, 0}, {0, 0}}};
  const std::vector<Circle> obstacles{{{2, 8}, 3.0}};
  std::vector<Eigen::Vector2d> with;
  std::vector<Eigen::Vector2d> without;
  law.compute(agents, centre, obstacles, with);
  SlotsLaw bare(slots_params());
  bare.compute(agents, centre, {}, without);
  // The pair barrier, 20 (6/4 - 1) = 10 m/s^2 apart, and the paper's obstacle term (26).
  const Potentials potentials(p);
  const Barrier barrier(p.barrier_range, p.k_barrier);
  const Eigen::Vector2d apart(10.0, 0.0);
  const Eigen::Vector2d beta0 = obstacle_term(agents[0], obstacles, p, potentials, barrier);
  const Eigen::Vector2d beta1 = obstacle_term(agents[1], obstacles, p, potentials, barrier);
  EXPECT_LT((with[0] - without[0] - (-apart + beta0)).norm(), 1e-9);
  EXPECT_LT((with[1] - without[1] - (apart + beta1)).norm(), 1e-9);
  EXPECT_LT(beta1.y(), -1.0);  // pushed off the obstacle
}

TEST(SlotsLaw, ASideIsNeeded) {
  LawParams p = slots_params();
  p.side = 0.0;
  p.d = 0.0;
  EXPECT_THROW(SlotsLaw{p}, std::invalid_argument);
}

}  // namespace
}  // namespace polyform
