#include "polyform/formation/agents.hpp"

namespace polyform {

BetaAgent beta_agent(const Circle& obstacle, const Eigen::Vector2d& q, const Eigen::Vector2d& p) {
  const Eigen::Vector2d from_centre = q - obstacle.centre;
  const double dist = from_centre.norm();
  BetaAgent out;
  out.inside = dist < obstacle.radius;
  if (dist == 0.0) {  // at the very centre every boundary point is closest; pick +x, at rest
    out.q_hat = obstacle.centre + Eigen::Vector2d(obstacle.radius, 0.0);
    return out;
  }
  const double mu = obstacle.radius / dist;
  const Eigen::Vector2d a = from_centre / dist;
  const Eigen::Matrix2d P = Eigen::Matrix2d::Identity() - a * a.transpose();
  out.q_hat = mu * q + (1.0 - mu) * obstacle.centre;
  out.p_hat = mu * P * p;
  return out;
}

Eigen::Vector2d centre_acceleration(const CentreState& c, const Eigen::Vector2d& q_g, const Eigen::Vector2d& p_g,
                                    double k_g1, double k_g2) {
  return -k_g1 * (c.q_c - q_g) - k_g2 * (c.p_c - p_g);
}

}  // namespace polyform
