#pragma once
// The state the formation law reads: double-integrator agents, the centre point, and
// circular obstacles (with their beta-agents, Olfati-Saber 2006, Lemma 3).
#include <Eigen/Core>

namespace polyform {

struct Agent {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();  ///< position q_i (m)
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< velocity p_i (m/s)
};

/// The centre point's state (q_c, p_c) (paper section 2.4).
struct CentreState {
  Eigen::Vector2d q_c = Eigen::Vector2d::Zero();  ///< m
  Eigen::Vector2d p_c = Eigen::Vector2d::Zero();  ///< m/s
};

/// A static circular obstacle (centre y, radius R) on the plane.
struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m
  double radius = 0.0;                               ///< m
  /// A stopped robot kept off as a live neighbour is, by the collision barrier on the distance
  /// to its centre alone: no beta-agent, no route around it (law.failed_robots "neighbour").
  bool barrier_only = false;
};

/// The beta-agent of an agent at (q, p) on a circle: the closest point of the boundary and
/// the projected velocity. mu = R/||q-y||, a = (q-y)/||q-y||, P = I - a a^T,
/// q_hat = mu q + (1-mu) y, p_hat = mu P p   (Olfati-Saber 2006, Lemma 3)
struct BetaAgent {
  Eigen::Vector2d q_hat = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_hat = Eigen::Vector2d::Zero();
  bool inside = false;  ///< the agent is inside the circle
};
BetaAgent beta_agent(const Circle& obstacle, const Eigen::Vector2d& q, const Eigen::Vector2d& p);

/// p_c' = -k_g1 (q_c - q_g) - k_g2 (p_c - p_g)   (paper (10))
Eigen::Vector2d centre_acceleration(const CentreState& c, const Eigen::Vector2d& q_g, const Eigen::Vector2d& p_g,
                                    double k_g1, double k_g2);

}  // namespace polyform
