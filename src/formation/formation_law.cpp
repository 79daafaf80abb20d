#include "polyform/formation/formation_law.hpp"

#include <cmath>
#include <stdexcept>

#include "polyform/formation/barrier.hpp"
#include "polyform/formation/polygon.hpp"
#include "polyform/formation/sigma.hpp"

namespace polyform {
namespace {
// Closer than this to q_c the ring term's direction e_i is undefined: its force term is zero.
constexpr double kRingCentreRadius = 1e-9;  // m
}  // namespace

FormationLaw::FormationLaw(const LawParams& params) : params_(params), potentials_(params) {
  if (params_.gamma == LawParams::Gamma::Ring) {
    if (!(params_.side > 0.0)) throw std::invalid_argument("law: gamma \"ring\" needs side > 0 (m)");
    if (!(params_.k_c1 > 0.0)) throw std::invalid_argument("law: gamma \"ring\" needs k_c1 > 0");
  }
}

void FormationLaw::update_neighbours(std::span<const Agent> agents) {
  positions_.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) positions_[i] = agents[i].q;
  find_neighbours(positions_, potentials_.distances().r_m, lists_);
}

Eigen::Vector2d FormationLaw::n_ij(const Eigen::Vector2d& q_ij) const {
  if (params_.n_ij == LawParams::PairDirection::SigmaGradient) return sigma_grad(q_ij, params_.epsilon);
  const double norm = q_ij.norm();
  return norm > 0.0 ? Eigen::Vector2d(q_ij / norm) : Eigen::Vector2d::Zero();
}

Eigen::Vector2d FormationLaw::pair_gradient(const Eigen::Vector2d& q_ij) const {
  return pair_gradient(q_ij, sigma_norm(q_ij, params_.epsilon));
}

Eigen::Vector2d FormationLaw::pair_gradient(const Eigen::Vector2d& q_ij, double z) const {
  return potentials_.phi_alpha(z) * n_ij(q_ij);
}

double FormationLaw::outward_force(int n, double radius) const {
  const std::vector<Agent> polygon = regular_polygon(n, radius);
  const double r_m = potentials_.distances().r_m;
  // The barrier too, where it reaches the ring (barrier_range above the side), so the N-gon stays exact.
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  double barrier_out = 0.0;
  for (int j = 1; j < n; ++j) {
    const Eigen::Vector2d q_ij = polygon[j].q - polygon[0].q;
    if (q_ij.squaredNorm() < r_m * r_m) gradient += pair_gradient(q_ij);  // the neighbour search's test
    if (const double f = barrier.force(q_ij.norm()); f > 0.0) barrier_out -= f * q_ij.normalized().x();
  }
  return params_.k_f1 * gradient.x() + barrier_out;  // vertex 0 is at (R, 0): its outward direction is +x
}

const RingReference& FormationLaw::ring_reference(int n) {
  auto it = rings_.find(n);
  if (it != rings_.end()) return it->second;
  RingReference ring;
  ring.n = n;
  if (n >= 2) {
    ring.R = polygon_radius(n, params_.side);
    ring.F_out = outward_force(n, ring.R);
    // Radial balance on a vertex: F_out - k_c1 (R - R_ref) = 0.
    ring.R_ref = ring.R - ring.F_out / params_.k_c1;
  }
  return rings_.emplace(n, ring).first->second;
}

void FormationLaw::compute(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
                           std::vector<Eigen::Vector2d>& u) {
  compute_terms(agents, centre, obstacles, terms_);
  u.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) u[i] = terms_.u_alpha[i] + terms_.u_beta[i] + terms_.u_gamma[i];
}

void FormationLaw::compute_terms(std::span<const Agent> agents, const CentreState& centre,
                                 std::span<const Circle> obstacles, FormationTerms& terms) {
  const std::size_t n = agents.size();
  terms.u_alpha.assign(n, Eigen::Vector2d::Zero());
  terms.u_beta.assign(n, Eigen::Vector2d::Zero());
  terms.u_gamma.assign(n, Eigen::Vector2d::Zero());
  update_neighbours(agents);
  const double eps = params_.epsilon;
  const bool complete = params_.adjacency == LawParams::Adjacency::Complete;
  Eigen::Vector2d p_sum = Eigen::Vector2d::Zero();
  if (complete) {
    for (const auto& a : agents) p_sum += a.p;
  }
  const double d_beta_m = potentials_.distances().d_beta_m;
  const bool ring = params_.gamma == LawParams::Gamma::Ring;
  const double R_ref = ring ? ring_reference(static_cast<int>(n)).R_ref : 0.0;
  const Barrier barrier(params_.barrier_range, params_.k_barrier);

  // Each pair's terms once, for both of its list entries: phi_alpha, n_ij, the barrier and a_ij
  // are symmetric in (i, j) and their vectors change sign exactly, so agent i's sums below,
  // taken in its list's order, are the same numbers as computing every entry afresh.
  const std::size_t entries = lists_.index.size();
  pair_gradient_.resize(entries);
  pair_barrier_.resize(entries);
  pair_barrier_on_.assign(entries, 0);
  pair_a_.resize(entries);
  cursor_.assign(lists_.offset.begin(), lists_.offset.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (int e = lists_.offset[i]; e < lists_.offset[i + 1]; ++e) {
      const int j = lists_.index[e];
      if (static_cast<std::size_t>(j) < i) continue;
      // The entry (j, i): list j holds its neighbours below j in ascending order, and they come
      // here in that order.
      const int r = cursor_[j]++;
      const Eigen::Vector2d q_ij = agents[j].q - agents[i].q;
      const double norm = q_ij.norm();
      const double z = sigma_norm(norm, eps);
      pair_gradient_[e] = pair_gradient(q_ij, z);
      pair_gradient_[r] = -pair_gradient_[e];
      if (barrier.on()) {
        if (const double f = barrier.force(norm); f > 0.0) {
          pair_barrier_[e] = f * q_ij.normalized();
          pair_barrier_[r] = -pair_barrier_[e];
          pair_barrier_on_[e] = pair_barrier_on_[r] = 1;
        }
      }
      pair_a_[e] = pair_a_[r] = complete ? 0.0 : potentials_.a_ij(z);
    }
  }

  for (std::size_t i = 0; i < n; ++i) {
    const Agent& ai = agents[i];
    // u_alpha = k_f1 sum phi_alpha(||q_j - q_i||_s) n_ij + k_f2 sum a_ij (p_j - p_i)   (12)
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
    Eigen::Vector2d consensus = Eigen::Vector2d::Zero();
    for (int e = lists_.offset[i]; e < lists_.offset[i + 1]; ++e) {
      gradient += pair_gradient_[e];
      if (pair_barrier_on_[e] != 0) terms.u_alpha[i] -= pair_barrier_[e];
      if (!complete) consensus += pair_a_[e] * (agents[lists_.index[e]].p - ai.p);
    }
    if (complete) consensus = p_sum - static_cast<double>(n) * ai.p;
    terms.u_alpha[i] += params_.k_f1 * gradient + params_.k_f2 * consensus;

    // u_beta = k_o1 sum phi_beta(||q_hat - q_i||_s) n_ik + k_o2 sum b_ik (p_hat - p_i)   (26)
    for (const Circle& obstacle : obstacles) {
      if (barrier.on()) {  // the barrier, on the obstacle's circle grown by the margin
        const Eigen::Vector2d from = ai.q - obstacle.centre;
        const double dist = from.norm();
        if (dist > 0.0)
          terms.u_beta[i] += barrier.force(dist - obstacle.radius - params_.obstacle_margin) / dist * from;
      }
      const BetaAgent beta = beta_agent(obstacle, ai.q, ai.p);
      const Eigen::Vector2d q_ik = beta.q_hat - ai.q;
      if (!beta.inside && q_ik.norm() >= d_beta_m) continue;
      const double z = sigma_norm(q_ik, eps);
      // Inside the circle the literal law pulls toward the centre; push_out mirrors n_ik so a
      // robot that has entered is pushed back out (see LawParams::ObstacleInterior).
      const bool mirror = beta.inside && params_.obstacle_interior == LawParams::ObstacleInterior::PushOut;
      const Eigen::Vector2d n_ik = sigma_grad(mirror ? Eigen::Vector2d(-q_ik) : q_ik, eps);
      terms.u_beta[i] +=
          params_.k_o1 * potentials_.phi_beta(z) * n_ik + params_.k_o2 * potentials_.b_ik(z) * (beta.p_hat - ai.p);
    }

    const Eigen::Vector2d from_centre = ai.q - centre.q_c;
    const Eigen::Vector2d damping = -params_.k_c2 * (ai.p - centre.p_c);
    if (!ring) {
      // u_gamma = -k_c1 (q_i - q_c) - k_c2 (p_i - p_c)   (14)
      terms.u_gamma[i] = -params_.k_c1 * from_centre + damping;
    } else {
      // u_gamma = -k_c1 (rho_i - R_ref) e_i - k_c2 (p_i - p_c)   (14), ring option
      const double rho = from_centre.norm();
      terms.u_gamma[i] = damping;
      if (rho >= kRingCentreRadius) terms.u_gamma[i] -= params_.k_c1 * (rho - R_ref) / rho * from_centre;
    }
  }
}

Energy FormationLaw::energy(std::span<const Agent> agents, const CentreState& centre,
                            std::span<const Circle> obstacles) {
  update_neighbours(agents);
  Energy e;
  const double eps = params_.epsilon;
  const double d_beta_m = potentials_.distances().d_beta_m;
  const bool ring = params_.gamma == LawParams::Gamma::Ring;
  const double R_ref = ring ? ring_reference(static_cast<int>(agents.size())).R_ref : 0.0;
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int j : lists_.of(static_cast<int>(i))) {
      if (static_cast<std::size_t>(j) <= i) continue;
      e.V_alpha += potentials_.psi_alpha(sigma_norm(agents[j].q - agents[i].q, eps));
      if (barrier.on()) e.V_barrier += barrier.potential((agents[j].q - agents[i].q).norm());
    }
    for (const Circle& obstacle : obstacles) {
      if (barrier.on()) {
        e.V_barrier +=
            barrier.potential((agents[i].q - obstacle.centre).norm() - obstacle.radius - params_.obstacle_margin);
      }
      const BetaAgent beta = beta_agent(obstacle, agents[i].q, agents[i].p);
      const double dist = (beta.q_hat - agents[i].q).norm();
      if (beta.inside) {
        e.V_beta += potentials_.psi_beta(0.0);  // H is no Lyapunov function inside an obstacle
      } else if (dist < d_beta_m) {
        e.V_beta += potentials_.psi_beta(sigma_norm(dist, eps));
      }
    }
    if (!ring) {
      e.V_gamma += 0.5 * (agents[i].q - centre.q_c).squaredNorm();  // (17)
    } else {
      const double off_ring = (agents[i].q - centre.q_c).norm() - R_ref;  // (17), ring option
      e.V_gamma += 0.5 * off_ring * off_ring;
    }
    e.kinetic += 0.5 * agents[i].p.squaredNorm();
  }
  e.H = params_.k_f1 * e.V_alpha + params_.k_o1 * e.V_beta + params_.k_c1 * e.V_gamma + e.V_barrier + e.kinetic;
  return e;
}

}  // namespace polyform
