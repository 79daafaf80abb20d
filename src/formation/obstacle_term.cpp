#include "polyform/formation/obstacle_term.hpp"

#include "polyform/formation/sigma.hpp"

namespace polyform {

Eigen::Vector2d obstacle_term(const Agent& a, std::span<const Circle> obstacles, const LawParams& params,
                              const Potentials& potentials, const Barrier& barrier) {
  const double eps = params.epsilon;
  const double d_beta_m = potentials.distances().d_beta_m;
  Eigen::Vector2d u_beta = Eigen::Vector2d::Zero();
  // u_beta = k_o1 sum phi_beta(||q_hat - q_i||_s) n_ik + k_o2 sum b_ik (p_hat - p_i)   (26)
  for (const Circle& obstacle : obstacles) {
    if (obstacle.barrier_only) {  // a stopped robot: the pair barrier on the distance to its centre
      const Eigen::Vector2d from = a.q - obstacle.centre;
      const double dist = from.norm();
      if (dist > 0.0) {
        const double gap = Barrier::braking_gap(dist, -a.p.dot(from) / dist, params.barrier_braking);
        u_beta += barrier.force(gap) / dist * from;
      }
      continue;
    }
    if (barrier.on()) {  // the barrier, on the obstacle's circle grown by the margin
      const Eigen::Vector2d from = a.q - obstacle.centre;
      const double dist = from.norm();
      if (dist > 0.0) {
        const double gap = Barrier::braking_gap(dist - obstacle.radius - params.obstacle_margin, -a.p.dot(from) / dist,
                                                params.barrier_braking);
        u_beta += barrier.force(gap) / dist * from;
      }
    }
    const BetaAgent beta = beta_agent(obstacle, a.q, a.p);
    const Eigen::Vector2d q_ik = beta.q_hat - a.q;
    if (!beta.inside && q_ik.norm() >= d_beta_m) continue;
    const double z = sigma_norm(q_ik, eps);
    // Inside the circle the literal law pulls toward the centre; push_out mirrors n_ik so a
    // robot that has entered is pushed back out (see LawParams::ObstacleInterior).
    const bool mirror = beta.inside && params.obstacle_interior == LawParams::ObstacleInterior::PushOut;
    const Eigen::Vector2d n_ik = sigma_grad(mirror ? Eigen::Vector2d(-q_ik) : q_ik, eps);
    u_beta += params.k_o1 * potentials.phi_beta(z) * n_ik + params.k_o2 * potentials.b_ik(z) * (beta.p_hat - a.p);
  }
  return u_beta;
}

void add_obstacle_energy(const Agent& a, std::span<const Circle> obstacles, const LawParams& params,
                         const Potentials& potentials, const Barrier& barrier, Energy& e) {
  const double d_beta_m = potentials.distances().d_beta_m;
  for (const Circle& obstacle : obstacles) {
    if (obstacle.barrier_only) {
      if (barrier.on()) e.V_barrier += barrier.potential((a.q - obstacle.centre).norm());
      continue;
    }
    if (barrier.on()) {
      e.V_barrier += barrier.potential((a.q - obstacle.centre).norm() - obstacle.radius - params.obstacle_margin);
    }
    const BetaAgent beta = beta_agent(obstacle, a.q, a.p);
    const double dist = (beta.q_hat - a.q).norm();
    if (beta.inside) {
      e.V_beta += potentials.psi_beta(0.0);  // H is no Lyapunov function inside an obstacle
    } else if (dist < d_beta_m) {
      e.V_beta += potentials.psi_beta(sigma_norm(dist, params.epsilon));
    }
  }
}

}  // namespace polyform
