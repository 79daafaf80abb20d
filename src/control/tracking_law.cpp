#include "polyform/control/tracking_law.hpp"

namespace polyform {

Eigen::Vector2d tracking_acceleration(const Eigen::Vector2d& q_d_ddot, const Eigen::Vector2d& q_d,
                                      const Eigen::Vector2d& p_d, const Eigen::Vector2d& q, const Eigen::Vector2d& p,
                                      double k_p, double k_d) {
  return q_d_ddot + k_p * (q_d - q) + k_d * (p_d - p);
}

}  // namespace polyform
