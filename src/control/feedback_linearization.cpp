#include "polyform/control/feedback_linearization.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace polyform {

FeedbackLinearization::FeedbackLinearization(DflParams params, double xi0) : params_(params), xi_(xi0) {
  assert(params_.xi_epsilon > 0.0 && params_.stop_time > 0.0 && params_.max_lead > 0.0);
}

UnicycleCommand FeedbackLinearization::command(const Eigen::Vector2d& u, double theta) {
  const double eps = params_.xi_epsilon;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const double u_par = u.x() * c + u.y() * s;    // along the heading
  const double u_perp = u.y() * c - u.x() * s;   // to the left of it
  const double u_norm = u.norm();
  const bool singular = std::abs(xi_) < eps;

  // Stop zone (the goal): enter at rest-ish with a small command, leave with hysteresis.
  if (holding_) {
    holding_ = u_norm <= 2.0 * params_.a_stop;
  } else {
    holding_ = singular && u_norm < params_.a_stop;
  }

  UnicycleCommand out;
  out.v = xi_;
  out.holding = holding_;
  if (holding_) {
    out.v_dot = -xi_ / params_.stop_time;
    return out;
  }
  // 1/xi regularized inside the zone by the odd cubic g(xi) = 2 xi / eps^2 - xi^3 / eps^4,
  // which meets 1/xi with equal value and slope at |xi| = eps (C1), is 0 at xi = 0 and never
  // exceeds 1.09 / eps. Outside the zone g = 1/xi exactly.
  double g = 0.0;
  double g_prime = 0.0;
  if (singular) {
    const double e2 = eps * eps;
    g = xi_ * (2.0 - xi_ * xi_ / e2) / e2;
    g_prime = (2.0 - 3.0 * xi_ * xi_ / e2) / e2;
  } else {
    g = 1.0 / xi_;
    g_prime = -g * g;
  }
  const double w = singular ? 1.0 - std::abs(xi_) / eps : 0.0;
  out.v_dot = w * u_norm + (1.0 - w) * u_par;  // xi' (exact law when w = 0)
  out.omega = u_perp * g;
  // omega' with u constant over the step: u_perp' = -omega u_par.
  out.omega_dot = -out.omega * u_par * g + u_perp * g_prime * out.v_dot;
  return out;
}

void FeedbackLinearization::advance(double xi_dot_achieved, double v_measured, double dt) {
  xi_ += xi_dot_achieved * dt;
  xi_ = std::clamp(xi_, v_measured - params_.max_lead, v_measured + params_.max_lead);
}

}  // namespace polyform
