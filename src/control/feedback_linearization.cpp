#include "polyform/control/feedback_linearization.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace polyform {

FeedbackLinearization::FeedbackLinearization(const DflParams& params, double xi0) : params_(params), xi_(xi0) {
  assert(params_.xi_epsilon > 0.0 && params_.stop_time > 0.0 && params_.max_lead > 0.0 &&
         params_.min_turn_radius > 0.0);
}

UnicycleCommand FeedbackLinearization::command(const Eigen::Vector2d& u, double theta) {
  const double eps = params_.xi_epsilon;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const double u_par = u.x() * c + u.y() * s;   // along the heading
  const double u_perp = u.y() * c - u.x() * s;  // to the left of it
  const double u_norm = u.norm();               // for the stop zone
  const bool singular = std::abs(xi_) < eps;

  // Stop zone (the goal): enter at rest-ish with a small command, leave with hysteresis.
  if (holding_) {
    holding_ = u_norm <= 2.0 * params_.stop_acceleration;
  } else {
    holding_ = std::abs(xi_) < params_.stop_speed && u_norm < params_.stop_acceleration;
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
  // xi' (exact law when w = 0): inside the zone a sideways command also pushes forward, so
  // that the robot gets moving and can steer; along the heading (start, braking) it is exact.
  out.v_dot = u_par + w * std::abs(u_perp);
  // Turning radius bound, smooth: omega = omega_u omega_m / sqrt(omega_u^2 + omega_m^2) with
  // omega_u = u_perp g(xi) the linearizing yaw rate and omega_m = |xi| / min_turn_radius: never
  // above omega_m (a curve, not a pivot, at low speed), within (omega_u / omega_m)^2 / 2 of
  // omega_u elsewhere (0.2 % at 8 m/s on a 30 m circle).
  const double w_u = u_perp * g;
  const double w_m = std::abs(xi_) / params_.min_turn_radius;
  const double w_m_dot = (xi_ >= 0.0 ? 1.0 : -1.0) * out.v_dot / params_.min_turn_radius;
  const double S = w_u * w_u + w_m * w_m;
  if (S > 0.0) {
    out.omega = w_u * w_m / std::sqrt(S);
    // omega' with u held over the step: u_perp' = -theta' u_par, theta' = omega.
    const double w_u_dot = -out.omega * u_par * g + u_perp * g_prime * out.v_dot;
    out.omega_dot = (w_u_dot * w_m * w_m * w_m + w_m_dot * w_u * w_u * w_u) / (S * std::sqrt(S));
  } else {
    // xi = 0: omega = 0, and omega' is the limit xi -> 0 of the above, where omega_u and omega_m
    // both grow linearly with xi (omega_u ~ u_perp g'(0) xi, omega_m ~ |xi| / r_min).
    const double c_u = u_perp * g_prime;
    const double c_m = 1.0 / params_.min_turn_radius;
    out.omega = 0.0;
    out.omega_dot = c_u == 0.0 ? 0.0 : out.v_dot * c_u * c_m / std::hypot(c_u, c_m);
  }
  return out;
}

void FeedbackLinearization::advance(double xi_dot_achieved, double v_measured, double dt) {
  // m/s: a speed below any that matters. Holding decays xi geometrically and, left alone, into
  // the denormals, where omega' above comes out 0/0 (S^(3/2) underflows while S > 0).
  constexpr double kNegligibleSpeed = 1e-12;
  xi_ += xi_dot_achieved * dt;
  xi_ = std::clamp(xi_, v_measured - params_.max_lead, v_measured + params_.max_lead);
  if (std::abs(xi_) < kNegligibleSpeed) xi_ = 0.0;
}

}  // namespace polyform
