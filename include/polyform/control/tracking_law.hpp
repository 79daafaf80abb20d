#pragma once
// Oriolo, De Luca, Vendittelli (2002), trajectory tracking with the linearized unicycle:
// u = q_d'' + K_p (q_d - q) + K_d (q_d' - q').
#include <Eigen/Core>

namespace polyform {

[[nodiscard]] Eigen::Vector2d tracking_acceleration(const Eigen::Vector2d& q_d_ddot, const Eigen::Vector2d& q_d,
                                                    const Eigen::Vector2d& p_d, const Eigen::Vector2d& q,
                                                    const Eigen::Vector2d& p, double k_p, double k_d);

}  // namespace polyform
