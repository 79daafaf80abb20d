#include "polyform/formation/formation_law.hpp"

#include "polyform/formation/sigma.hpp"

namespace polyform {

FormationLaw::FormationLaw(const LawParams& params) : params_(params), potentials_(params) {}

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

  for (std::size_t i = 0; i < n; ++i) {
    const Agent& ai = agents[i];
    // u_alpha = k_f1 sum phi_alpha(||q_j - q_i||_s) n_ij + k_f2 sum a_ij (p_j - p_i)   (12)
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
    Eigen::Vector2d consensus = Eigen::Vector2d::Zero();
    for (int j : lists_.of(static_cast<int>(i))) {
      const Eigen::Vector2d q_ij = agents[j].q - ai.q;
      const double z = sigma_norm(q_ij, eps);
      gradient += potentials_.phi_alpha(z) * n_ij(q_ij);
      if (!complete) consensus += potentials_.a_ij(z) * (agents[j].p - ai.p);
    }
    if (complete) consensus = p_sum - static_cast<double>(n) * ai.p;
    terms.u_alpha[i] = params_.k_f1 * gradient + params_.k_f2 * consensus;

    // u_beta = k_o1 sum phi_beta(||q_hat - q_i||_s) n_ik + k_o2 sum b_ik (p_hat - p_i)   (26)
    for (const Circle& obstacle : obstacles) {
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

    // u_gamma = -k_c1 (q_i - q_c) - k_c2 (p_i - p_c)   (14)
    terms.u_gamma[i] = -params_.k_c1 * (ai.q - centre.q_c) - params_.k_c2 * (ai.p - centre.p_c);
  }
}

Energy FormationLaw::energy(std::span<const Agent> agents, const CentreState& centre,
                            std::span<const Circle> obstacles) {
  update_neighbours(agents);
  Energy e;
  const double eps = params_.epsilon;
  const double d_beta_m = potentials_.distances().d_beta_m;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int j : lists_.of(static_cast<int>(i))) {
      if (static_cast<std::size_t>(j) > i)
        e.V_alpha += potentials_.psi_alpha(sigma_norm(agents[j].q - agents[i].q, eps));
    }
    for (const Circle& obstacle : obstacles) {
      const BetaAgent beta = beta_agent(obstacle, agents[i].q, agents[i].p);
      const double dist = (beta.q_hat - agents[i].q).norm();
      if (beta.inside) {
        e.V_beta += potentials_.psi_beta(0.0);  // H is no Lyapunov function inside an obstacle
      } else if (dist < d_beta_m) {
        e.V_beta += potentials_.psi_beta(sigma_norm(dist, eps));
      }
    }
    e.V_gamma += 0.5 * (agents[i].q - centre.q_c).squaredNorm();
    e.kinetic += 0.5 * agents[i].p.squaredNorm();
  }
  e.H = params_.k_f1 * e.V_alpha + params_.k_o1 * e.V_beta + params_.k_c1 * e.V_gamma + e.kinetic;
  return e;
}

}  // namespace polyform
