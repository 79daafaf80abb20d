#include "polyform/formation/formation_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "polyform/formation/barrier.hpp"
#include "polyform/formation/sigma.hpp"

namespace polyform {
namespace {

std::vector<Agent> random_agents(int n, double spread, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-spread, spread);
  std::uniform_real_distribution<double> vel(-2.0, 2.0);
  std::vector<Agent> a(static_cast<std::size_t>(n));
  for (auto& x : a) {
    x.q = {pos(rng), pos(rng)};
    x.p = {vel(rng), vel(rng)};
  }
  return a;
}

// Gradient of `f(agents)` with respect to agent i's position, by central differences.
template <class F>
Eigen::Vector2d numeric_gradient(std::vector<Agent> agents, std::size_t i, F f) {
  const double h = 1e-6;
  Eigen::Vector2d g;
  for (int k = 0; k < 2; ++k) {
    const double q0 = agents[i].q[k];
    agents[i].q[k] = q0 + h;
    const double up = f(agents);
    agents[i].q[k] = q0 - h;
    const double down = f(agents);
    agents[i].q[k] = q0;
    g[k] = (up - down) / (2 * h);
  }
  return g;
}

TEST(FormationLaw, UAlphaIsMinusKf1GradVAlpha) {
  for (double h : {0.2, 0.9}) {
    LawParams p;
    p.h_alpha = h;
    FormationLaw law(p);
    auto agents = random_agents(12, 30.0, 7);
    for (auto& a : agents) a.p.setZero();  // consensus term off: u_alpha is the gradient part
    FormationTerms terms;
    law.compute_terms(agents, CentreState{}, {}, terms);
    FormationLaw probe(p);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const Eigen::Vector2d grad = numeric_gradient(
          agents, i, [&](const std::vector<Agent>& a) { return probe.energy(a, CentreState{}, {}).V_alpha; });
      EXPECT_LT((terms.u_alpha[i] + p.k_f1 * grad).norm(), 1e-5 * (1.0 + terms.u_alpha[i].norm())) << "agent " << i;
    }
  }
}

TEST(FormationLaw, UnitDirectionIsNotTheGradient) {
  // The paper's words (n_ij a unit vector) give a different, non-gradient field.
  LawParams p;
  p.n_ij = LawParams::PairDirection::Unit;
  FormationLaw law(p);
  std::vector<Agent> agents(2);
  agents[1].q = {5.0, 0.0};
  FormationTerms terms;
  law.compute_terms(agents, CentreState{}, {}, terms);
  const double phi = law.potentials().phi_alpha(sigma_norm(5.0, p.epsilon));
  EXPECT_NEAR(terms.u_alpha[0].x(), p.k_f1 * phi, 1e-12);
  EXPECT_NEAR(terms.u_alpha[0].y(), 0.0, 1e-15);
}

TEST(FormationLaw, UBetaIsMinusKo1GradVBetaOutsideACircle) {
  LawParams p;
  p.k_o2 = 0.0;
  FormationLaw law(p);
  const std::vector<Circle> obstacles = {{{0.0, 10.0}, 5.0}};
  std::vector<Agent> agents(1);
  for (const Eigen::Vector2d& q :
       {Eigen::Vector2d(3.0, 2.0), Eigen::Vector2d(-10.0, 14.0), Eigen::Vector2d(0.0, -3.0)}) {
    agents[0].q = q;
    FormationTerms terms;
    law.compute_terms(agents, CentreState{}, obstacles, terms);
    const Eigen::Vector2d grad = numeric_gradient(
        agents, 0, [&](const std::vector<Agent>& a) { return law.energy(a, CentreState{}, obstacles).V_beta; });
    EXPECT_GT(terms.u_beta[0].norm(), 1e-3);
    EXPECT_LT((terms.u_beta[0] + p.k_o1 * grad).norm(), 1e-6) << q.transpose();
    // Repulsive: points away from the obstacle's centre.
    EXPECT_GT(terms.u_beta[0].dot(q - obstacles[0].centre), 0.0);
  }
}

TEST(FormationLaw, InsideAnObstaclePushOutPushesOutAndLiteralPullsIn) {
  const std::vector<Circle> obstacles = {{{0.0, 0.0}, 5.0}};
  std::vector<Agent> agents(1);
  agents[0].q = {3.0, 0.0};
  FormationTerms terms;
  LawParams p;
  FormationLaw(p).compute_terms(agents, CentreState{}, obstacles, terms);
  EXPECT_GT(terms.u_beta[0].x(), 0.0);
  p.obstacle_interior = LawParams::ObstacleInterior::Literal;
  FormationLaw(p).compute_terms(agents, CentreState{}, obstacles, terms);
  EXPECT_LT(terms.u_beta[0].x(), 0.0);
}

TEST(FormationLaw, UGammaIsTheQuadraticAttraction) {
  LawParams p;
  FormationLaw law(p);
  std::vector<Agent> agents(1);
  agents[0].q = {10.0, -4.0};
  agents[0].p = {1.0, 2.0};
  const CentreState c{{1.0, 1.0}, {0.5, 0.0}};
  FormationTerms terms;
  law.compute_terms(agents, c, {}, terms);
  const Eigen::Vector2d expected = -p.k_c1 * (agents[0].q - c.q_c) - p.k_c2 * (agents[0].p - c.p_c);
  EXPECT_LT((terms.u_gamma[0] - expected).norm(), 1e-12);
}

TEST(FormationLaw, RingOptionIsMinusGradOfItsEnergy) {
  // At rest and without obstacles u = -grad(k_f1 V_alpha + k_c1 V_gamma) with the ring's V_gamma.
  LawParams p;
  p.gamma = LawParams::Gamma::Ring;
  p.side = 20.0;
  p.r = p.d = 21.0;
  p.k_c1 = 0.8;
  FormationLaw law(p);
  auto agents = random_agents(8, 40.0, 11);
  for (auto& a : agents) a.p.setZero();
  const CentreState c{{3.0, -2.0}, {0.0, 0.0}};
  std::vector<Eigen::Vector2d> u;
  law.compute(agents, c, {}, u);
  FormationLaw probe(p);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Eigen::Vector2d grad = numeric_gradient(agents, i, [&](const std::vector<Agent>& a) {
      const Energy e = probe.energy(a, c, {});
      return e.H - e.kinetic;
    });
    EXPECT_LT((u[i] + grad).norm(), 1e-5 * (1.0 + u[i].norm())) << "agent " << i;
  }
  // V_gamma is 1/2 sum (rho_i - R_ref)^2 with R_ref from the active count.
  const double R_ref = law.ring_reference(8).R_ref;
  double V = 0.0;
  for (const auto& a : agents) V += 0.5 * std::pow((a.q - c.q_c).norm() - R_ref, 2);
  EXPECT_NEAR(law.energy(agents, c, {}).V_gamma, V, 1e-9 * V);
}

TEST(FormationLaw, RingTermPullsToTheRingAndMatchesTheCentreVelocity) {
  LawParams p;
  p.gamma = LawParams::Gamma::Ring;
  p.side = 20.0;
  p.r = p.d = 21.0;
  FormationLaw law(p);
  std::vector<Agent> agents = {{{5.0, 0.0}, {1.0, 0.0}}, {{-30.0, 0.0}, {0.0, 0.0}}, {{0.0, 0.0}, {0.0, 0.0}}};
  const CentreState c{{0.0, 0.0}, {0.0, 2.0}};
  FormationTerms terms;
  law.compute_terms(agents, c, {}, terms);
  const RingReference& ring = law.ring_reference(3);
  EXPECT_NEAR(ring.R, 20.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(ring.R_ref, ring.R - ring.F_out / p.k_c1, 1e-12);
  EXPECT_GT(ring.F_out, 0.0);  // ring neighbours at 20 m < d repel the vertex outward
  const Eigen::Vector2d damping0 = -p.k_c2 * (agents[0].p - c.p_c);
  EXPECT_LT((terms.u_gamma[0] - (p.k_c1 * (ring.R_ref - 5.0) * Eigen::Vector2d(1, 0) + damping0)).norm(), 1e-12);
  const Eigen::Vector2d damping1 = -p.k_c2 * (agents[1].p - c.p_c);
  EXPECT_LT((terms.u_gamma[1] - (p.k_c1 * (30.0 - ring.R_ref) * Eigen::Vector2d(1, 0) + damping1)).norm(), 1e-12);
  // At the centre point itself the direction is undefined: only the velocity term.
  EXPECT_LT((terms.u_gamma[2] + p.k_c2 * (agents[2].p - c.p_c)).norm(), 1e-12);
}

TEST(FormationLaw, RingOptionNeedsASideAndKc1) {
  LawParams p;
  p.gamma = LawParams::Gamma::Ring;
  EXPECT_THROW(FormationLaw{p}, std::invalid_argument);
  p.side = 20.0;
  p.k_c1 = 0.0;
  EXPECT_THROW(FormationLaw{p}, std::invalid_argument);
}

TEST(FormationLaw, CompleteAdjacencyEqualsExplicitSum) {
  LawParams p;
  p.adjacency = LawParams::Adjacency::Complete;
  p.k_f1 = 0.0;
  FormationLaw law(p);
  const auto agents = random_agents(9, 100.0, 3);
  FormationTerms terms;
  law.compute_terms(agents, CentreState{}, {}, terms);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const auto& a : agents) sum += a.p - agents[i].p;
    EXPECT_LT((terms.u_alpha[i] - p.k_f2 * sum).norm(), 1e-12);
  }
}

// compute_terms evaluates each pair once for both of its agents; the result must be the
// per-entry definition (every agent's neighbours in ascending order, each term computed from
// its own q_ij) to the last bit, barrier and consensus included, on lattices (exact ties of
// coordinates) and on random sets.
TEST(FormationLaw, PairsComputedOnceGiveThePerEntrySumsExactly) {
  LawParams params;
  params.barrier_range = 6.0;
  params.k_barrier = 20.1;
  for (const auto adjacency : {LawParams::Adjacency::Binary, LawParams::Adjacency::Bump}) {
    params.adjacency = adjacency;
    FormationLaw law(params);
    std::vector<std::vector<Agent>> sets = {random_agents(400, 120.0, 3), random_agents(60, 15.0, 4)};
    std::vector<Agent> grid(100);  // a 5 m square lattice: exact ties of coordinates
    for (int i = 0; i < 100; ++i) {
      const int row = i / 10;
      grid[static_cast<std::size_t>(i)] = {Eigen::Vector2d(5.0 * (i % 10), 5.0 * row), Eigen::Vector2d(0.1 * i, 0.0)};
    }
    sets.push_back(grid);
    for (const auto& agents : sets) {
      FormationTerms terms;
      law.compute_terms(agents, CentreState{}, {}, terms);
      const Barrier barrier(params.barrier_range, params.k_barrier);
      const double r = law.potentials().distances().r_m;
      for (std::size_t i = 0; i < agents.size(); ++i) {
        Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
        Eigen::Vector2d consensus = Eigen::Vector2d::Zero();
        Eigen::Vector2d u = Eigen::Vector2d::Zero();
        for (std::size_t j = 0; j < agents.size(); ++j) {
          const Eigen::Vector2d q_ij = agents[j].q - agents[i].q;
          if (j == i || !(q_ij.squaredNorm() < r * r)) continue;
          gradient += law.pair_gradient(q_ij);
          if (const double f = barrier.force(q_ij.norm()); f > 0.0) u -= f * q_ij.normalized();
          consensus += law.potentials().a_ij(sigma_norm(q_ij, params.epsilon)) * (agents[j].p - agents[i].p);
        }
        u += params.k_f1 * gradient + params.k_f2 * consensus;
        ASSERT_EQ(terms.u_alpha[i].x(), u.x()) << i;
        ASSERT_EQ(terms.u_alpha[i].y(), u.y()) << i;
      }
    }
  }
}

// The law keeps its neighbour lists across calls (a Verlet list). Over many steps of motion that
// makes pairs enter and leave the range, agents joining and leaving, its outputs must be those of
// a law that searches the grid afresh (a new one each step) to the last bit, and its lists the
// brute-force search's.
TEST(FormationLaw, ReusedNeighbourListsGiveTheFreshSearchsOutputsExactly) {
  LawParams params;
  params.barrier_range = 6.0;
  params.k_barrier = 20.1;
  params.k_c1 = 0.001;
  FormationLaw law(params);
  auto agents = random_agents(250, 120.0, 8);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> kick(0.0, 0.3);
  std::vector<Eigen::Vector2d> u;
  std::vector<Eigen::Vector2d> u_fresh;
  NeighbourLists brute;
  std::vector<Eigen::Vector2d> q;
  const CentreState centre{{5.0, -3.0}, {0.2, 0.1}};
  const std::vector<Circle> obstacles = {{{30.0, 30.0}, 8.0}};
  constexpr double kDt = 0.1;
  for (int step = 0; step < 400; ++step) {
    if (step == 100) agents.push_back({agents[20].q + Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d::Zero()});
    if (step == 200) agents.erase(agents.begin() + 40);
    law.compute(agents, centre, obstacles, u);
    FormationLaw fresh(params);
    fresh.compute(agents, centre, obstacles, u_fresh);
    ASSERT_EQ(u.size(), u_fresh.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      ASSERT_EQ(u[i].x(), u_fresh[i].x()) << "step " << step << ", agent " << i;
      ASSERT_EQ(u[i].y(), u_fresh[i].y()) << "step " << step << ", agent " << i;
    }
    q.resize(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) q[i] = agents[i].q;
    find_neighbours_brute_force(q, law.potentials().distances().r_m, brute);
    ASSERT_EQ(law.neighbours().offset, brute.offset) << "step " << step;
    ASSERT_EQ(law.neighbours().index, brute.index) << "step " << step;
    // The energy reads the same lists; a sample between steps must not disturb them.
    if (step % 50 == 0) {
      EXPECT_EQ(law.energy(agents, centre, obstacles).H, fresh.energy(agents, centre, obstacles).H);
    }
    for (auto& a : agents) {
      a.p += Eigen::Vector2d(kick(rng), kick(rng));
      a.p *= 0.98;
      a.q += a.p * kDt;
    }
  }
  EXPECT_GT(law.verlet().searches(), 5);
  EXPECT_LT(law.verlet().searches(), law.verlet().calls() / 2);
}

TEST(BetaAgent, ProjectsOntoTheCircle) {
  const Circle c{{0.0, 10.0}, 5.0};
  const Eigen::Vector2d q(12.0, 10.0);
  const Eigen::Vector2d p(3.0, 4.0);
  const BetaAgent b = beta_agent(c, q, p);
  EXPECT_LT((b.q_hat - Eigen::Vector2d(5.0, 10.0)).norm(), 1e-12);
  // Velocity projected on the tangent and scaled by mu = R/||q - y|| = 5/12.
  EXPECT_LT((b.p_hat - Eigen::Vector2d(0.0, 4.0 * 5.0 / 12.0)).norm(), 1e-12);
  EXPECT_FALSE(b.inside);
  for (double angle = 0.0; angle < 6.28; angle += 0.5) {
    const Eigen::Vector2d x = c.centre + 9.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    EXPECT_NEAR((beta_agent(c, x, p).q_hat - c.centre).norm(), c.radius, 1e-12);
  }
}

TEST(CentrePoint, ReachesTheGoalAndMatchesItsVelocity) {
  const LawParams p;
  CentreState c{{-90.0, -90.0}, {0.0, 0.0}};
  const Eigen::Vector2d q_g(80.0, 80.0);
  const double dt = 0.01;
  double peak = 0.0;
  for (int k = 0; k < 20000; ++k) {  // 200 s
    c.p_c += centre_acceleration(c, q_g, Eigen::Vector2d::Zero(), p.k_g1, p.k_g2) * dt;
    c.q_c += c.p_c * dt;
    peak = std::max(peak, c.p_c.norm());
  }
  EXPECT_LT((c.q_c - q_g).norm(), 0.01);
  EXPECT_LT(c.p_c.norm(), 0.001);
  // The paper's k_g1, k_g2 make it peak at about 13.2 m/s (measured independently in the notes).
  EXPECT_NEAR(peak, 13.2, 0.2);

  // A moving goal: the centre ends up travelling with it.
  CentreState m{{0.0, 0.0}, {0.0, 0.0}};
  const Eigen::Vector2d v_g(1.0, -0.5);
  for (int k = 0; k < 30000; ++k) {
    const Eigen::Vector2d g = v_g * (k * dt);
    m.p_c += centre_acceleration(m, g, v_g, p.k_g1, p.k_g2) * dt;
    m.q_c += m.p_c * dt;
  }
  EXPECT_LT((m.p_c - v_g).norm(), 1e-3);
}

}  // namespace
}  // namespace polyform
