#include "polyform/formation/gain_rule.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <utility>

#include "polyform/formation/agents.hpp"
#include "polyform/formation/polygon.hpp"
#include "polyform/formation/sigma.hpp"

namespace polyform {
namespace {

TEST(GainRule, RingRuleNGonIsAStableEquilibriumForEveryN) {
  GainRequest rq;
  rq.side = 20.0;
  for (int n = 3; n <= 30; ++n) {
    rq.robots = n;
    const GainResult g = derive_gains(rq);
    EXPECT_TRUE(g.ok) << "N = " << n << ": " << g.reason;
    // Checked again here from the printed gains, not from the rule's own report.
    FormationLaw law(g.law);
    const auto polygon = regular_polygon(n, polygon_radius(n, 20.0));
    EXPECT_LT(equilibrium_residual(law, polygon), 1e-9) << "N = " << n;
    const StabilityVerdict v = classify(linearise(law, polygon), polygon);
    EXPECT_TRUE(v.stable) << "N = " << n;
    EXPECT_EQ(v.zero_modes, 1) << "N = " << n;
    EXPECT_GT(v.slowest_rate, 0.9 * rq.ring.target_rate) << "N = " << n;
    // The hierarchy: pair repulsion at 5 m at least eta x the ring pull at max(R, S).
    const double pull = g.law.k_c1 * std::max(g.radius, g.side);
    EXPECT_GE(g.law.k_f1 * pair_repulsion(law, 5.0), 0.999 * rq.ring.hierarchy * pull) << "N = " << n;
  }
}

TEST(GainRule, TheBarrierIsNotOutweighedByTheObstacleTerm) {
  GainRequest rq;
  for (const auto& [n, side] : {std::pair{4, 8.0}, std::pair{6, 20.0}, std::pair{13, 50.0}, std::pair{30, 120.0}}) {
    rq.robots = n;
    rq.side = side;
    const GainResult g = derive_gains(rq);
    ASSERT_TRUE(g.ok) << "N = " << n << ", S = " << side << ": " << g.reason;
    // In a gap the obstacle term pushes a robot toward the one across from it: the barrier
    // between them is at least as strong, and both outweigh a neighbour.
    EXPECT_GE(g.law.k_barrier, g.law.k_o1) << "N = " << n;
    EXPECT_GT(g.law.k_o1, g.law.k_f1) << "N = " << n;
    EXPECT_LT(g.law.barrier_range, 0.5 * side) << "N = " << n;
  }
}

// The ruled centre point (a double pole at centre_rate) from 200 m away at the plan's limits
// (0.5 m/s^2, 4 m/s): braking never asks more than the cap (v lambda / e = 0.294 m/s^2), it
// never passes the goal, and 60 s after it starts braking it is within 0.01 m (0.0018 m). The
// printed k_g1, k_g2 are still 2.06 m away then: their slow pole (0.059 1/s) creeps.
TEST(GainRule, TheRuledCentrePointArrivesUnderThePlansCapWithoutOvershoot) {
  constexpr double kCap = 0.5;    // m/s^2, the plan's centre_max_acceleration
  constexpr double kSpeed = 4.0;  // m/s, its centre_max_speed
  constexpr double dt = 0.01;
  struct Arrival {
    double peak_braking = 0.0;     // m/s^2 asked by eq. (10) while moving toward the goal
    double overshoot = 0.0;        // m past the goal
    double left_after_60s = -1.0;  // m from the goal 60 s after braking began
  };
  auto arrive = [&](double k_g1, double k_g2) {
    Arrival r;
    CentreState c{{-200.0, 0.0}, {0.0, 0.0}};
    const Eigen::Vector2d q_g = Eigen::Vector2d::Zero();
    double braking_since = -1.0;
    for (int k = 0; k < 40000 && r.left_after_60s < 0.0; ++k) {
      const Eigen::Vector2d a = centre_acceleration(c, q_g, Eigen::Vector2d::Zero(), k_g1, k_g2);
      if (c.p_c.x() > 0.0 && a.x() < 0.0) {
        r.peak_braking = std::max(r.peak_braking, -a.x());
        if (braking_since < 0.0) braking_since = k * dt;
      }
      c.p_c += (a.norm() > kCap ? Eigen::Vector2d(a * (kCap / a.norm())) : a) * dt;
      if (c.p_c.norm() > kSpeed) c.p_c *= kSpeed / c.p_c.norm();
      c.q_c += c.p_c * dt;
      r.overshoot = std::max(r.overshoot, c.q_c.x());
      if (braking_since >= 0.0 && k * dt >= braking_since + 60.0) r.left_after_60s = c.q_c.norm();
    }
    return r;
  };
  GainRequest rq;
  rq.robots = 6;
  rq.side = 20.0;
  const GainResult g = derive_gains(rq);
  ASSERT_TRUE(g.ok) << g.reason;
  EXPECT_DOUBLE_EQ(g.law.k_g1, rq.ring.centre_rate * rq.ring.centre_rate);
  EXPECT_DOUBLE_EQ(g.law.k_g2, 2.0 * rq.ring.centre_rate);
  const Arrival ruled = arrive(g.law.k_g1, g.law.k_g2);
  EXPECT_LT(ruled.peak_braking, kSpeed * rq.ring.centre_rate / std::numbers::e + 1e-3);
  EXPECT_LT(ruled.peak_braking, kCap);
  EXPECT_LT(ruled.overshoot, 1e-9);
  EXPECT_GE(ruled.left_after_60s, 0.0);
  EXPECT_LT(ruled.left_after_60s, 0.01);
  const LawParams printed;
  const Arrival creeping = arrive(printed.k_g1, printed.k_g2);
  EXPECT_GT(creeping.left_after_60s, 1.0);
}

TEST(GainRule, RadiusGivesTheSamePolygonAsItsSide) {
  GainRequest by_side;
  by_side.robots = 7;
  by_side.side = 15.0;
  GainRequest by_radius = by_side;
  by_radius.side = 0.0;
  by_radius.radius = polygon_radius(7, 15.0);
  const GainResult a = derive_gains(by_side);
  const GainResult b = derive_gains(by_radius);
  EXPECT_NEAR(b.side, 15.0, 1e-12);
  EXPECT_NEAR(a.law.k_f1, b.law.k_f1, 1e-9 * a.law.k_f1);
  EXPECT_THROW(derive_gains(GainRequest{}), std::invalid_argument);  // neither side nor radius
  by_side.robots = kGainRuleMaxRobots + 1;
  EXPECT_THROW(derive_gains(by_side), std::invalid_argument);
}

TEST(GainRule, RingLawReDerivesItsRingForANewCount) {
  // After a failure or a join the same gains hold the (N-1)- and (N+1)-gon of the same side.
  GainRequest rq;
  rq.robots = 6;
  rq.side = 20.0;
  const GainResult g = derive_gains(rq);
  FormationLaw law(g.law);
  for (int n : {5, 7}) {
    const RingReference& ring = law.ring_reference(n);
    EXPECT_NEAR(ring.R, 20.0 / (2.0 * std::sin(std::numbers::pi / n)), 1e-12);
    const auto polygon = regular_polygon(n, ring.R);
    EXPECT_LT(equilibrium_residual(law, polygon), 1e-9) << "N = " << n;
    EXPECT_TRUE(classify(linearise(law, polygon), polygon).stable) << "N = " << n;
  }
}

TEST(GainRule, PrintedLawAtItsNaturalHexagonIsNotStable) {
  const LawParams printed;
  const double R = natural_polygon_radius(printed, 6);
  ASSERT_GT(R, 0.0);
  EXPECT_NEAR(R, 12.0, 0.1);  // the notes' "radius about 12 m"
  FormationLaw law(printed);
  const auto hexagon = regular_polygon(6, R);
  EXPECT_LT(equilibrium_residual(law, hexagon), 1e-9);
  const StabilityVerdict v = classify(linearise(law, hexagon), hexagon);
  EXPECT_FALSE(v.stable);
  EXPECT_GT(v.slowest_eigenvalue.real(), 1e-3);  // a growing mode, not a marginal one
}

TEST(GainRule, CentreRuleReportsWhenNoStableNGonExists) {
  GainRequest rq;
  rq.family = LawParams::Gamma::Centre;
  rq.side = 20.0;
  rq.robots = 10;
  GainResult g = derive_gains(rq);
  EXPECT_FALSE(g.ok);
  EXPECT_NE(g.reason.find("no sensing range"), std::string::npos) << g.reason;
  EXPECT_GT(g.verdict.slowest_eigenvalue.real(), 0.0);  // the printed range's growing mode
  // A triangle is held by the printed law once k_c1 balances it.
  rq.robots = 3;
  g = derive_gains(rq);
  EXPECT_TRUE(g.ok) << g.reason;
  FormationLaw law(g.law);
  const auto triangle = regular_polygon(3, g.radius);
  EXPECT_LT(equilibrium_residual(law, triangle), 1e-9);
  EXPECT_NEAR(g.law.k_c1, law.outward_force(3, g.radius) / g.radius, 1e-15);
}

// Ideal agents of the ring rule from random starts in the paper's placement box (+-10 m, at
// least 3 m apart), centre point at rest at their centroid: a regular N-gon of side S within
// 2 %, no pair closer than 3 m. (The full scenario with the moving centre is in tests/sim.)
TEST(GainRule, RingRuleFormsFromRandomStarts) {
  for (int n : {4, 6, 10}) {
    GainRequest rq;
    rq.robots = n;
    rq.side = 20.0;
    const GainResult g = derive_gains(rq);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      std::mt19937_64 rng(seed);
      std::uniform_real_distribution<double> box(-10.0, 10.0);
      std::vector<Agent> agents;
      while (static_cast<int>(agents.size()) < n) {
        const Eigen::Vector2d q(box(rng), box(rng));
        bool clear = true;
        for (const auto& a : agents) clear &= (a.q - q).norm() >= 3.0;
        if (clear) agents.push_back({q, Eigen::Vector2d::Zero()});
      }
      CentreState centre;
      for (const auto& a : agents) centre.q_c += a.q / n;
      FormationLaw law(g.law);
      std::vector<Eigen::Vector2d> u;
      double closest = 1e9;
      const double dt = 1.0 / 60.0;
      for (int k = 0; k < 90 * 60; ++k) {  // 90 s
        law.compute(agents, centre, {}, u);
        for (int i = 0; i < n; ++i) {
          agents[i].p += u[i] * dt;
          agents[i].q += agents[i].p * dt;
        }
        for (int i = 0; i < n; ++i) {
          for (int j = i + 1; j < n; ++j) closest = std::min(closest, (agents[i].q - agents[j].q).norm());
        }
      }
      // Every robot on the ring of radius R around q_c, neighbours S apart in angle.
      std::vector<double> angle;
      for (const auto& a : agents) {
        const Eigen::Vector2d x = a.q - centre.q_c;
        EXPECT_NEAR(x.norm(), g.radius, 0.02 * g.radius) << "N = " << n << ", seed " << seed;
        angle.push_back(std::atan2(x.y(), x.x()));
      }
      std::sort(angle.begin(), angle.end());
      for (int i = 0; i < n; ++i) {
        const double gap = i + 1 < n ? angle[i + 1] - angle[i] : angle[0] + 2.0 * std::numbers::pi - angle[i];
        EXPECT_NEAR(gap, 2.0 * std::numbers::pi / n, 0.02 * 2.0 * std::numbers::pi / n) << "N = " << n;
      }
      EXPECT_GE(closest, 3.0) << "N = " << n << ", seed " << seed;
    }
  }
}

}  // namespace
}  // namespace polyform
