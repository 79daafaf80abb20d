#include "polyform/control/acceleration_cap.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace polyform {

AccelerationLimits acceleration_limits(const DriveModel& drive, const TractionModel& traction, double margin) {
  assert(margin > 0.0 && margin <= 1.0);
  AccelerationLimits out;
  out.margin = margin;
  // Steady turning with |u| = a at angle phi to the heading needs, per wheel,
  // tau = (r/2)(M_e a cos(phi) +- (m_d / b) a sin(phi)); the worst phi gives
  // tau = (r/2) a sqrt(M_e^2 + (m_d/b)^2).
  const double coupled_mass = std::hypot(drive.M_e, drive.m_d / drive.b);
  out.torque = 2.0 * drive.tau_max / (drive.r * coupled_mass);
  // Only the driven wheels push; braking at a moves load to the caster:
  // N_wheels = m (g (c - d) - a h) / c, and m a <= mu N_wheels.
  const auto& t = traction;
  out.traction = t.mu * t.g * (t.c - t.d) / (t.c + t.mu * t.h);
  // Accelerating at a lifts the caster when m a h > m g d (moments about the wheel contacts).
  out.tip_forward = t.g * t.d / t.h;
  // Sideways: the tipping edge runs from a wheel contact (0, b) to the caster (c, 0); the
  // centre of mass (d, 0) lies e = b (c - d) / sqrt(b^2 + c^2) inside it.
  const double e = t.b * (t.c - t.d) / std::hypot(t.b, t.c);
  out.tip_sideways = t.g * e / t.h;
  out.cap = margin * std::min({out.torque, out.traction, out.tip_forward, out.tip_sideways});
  return out;
}

Eigen::Vector2d cap_acceleration(const Eigen::Vector2d& u, double cap) {
  const double n = u.norm();
  if (n <= cap) return u;
  return u * (cap / n);
}

Eigen::Vector2d cap_tracking_acceleration(const Eigen::Vector2d& feedforward, const Eigen::Vector2d& feedback,
                                          double cap) {
  Eigen::Vector2d sum = feedforward + feedback;
  if (sum.norm() <= cap) return sum;
  const double ff2 = feedforward.squaredNorm();
  if (ff2 >= cap * cap) return cap_acceleration(feedforward, cap);
  // |ff + s fb|^2 = cap^2: s^2 |fb|^2 + 2 s ff.fb + |ff|^2 - cap^2 = 0, the positive root
  // (|ff| < cap, so the constant term is negative and exactly one root is positive).
  const double fb2 = feedback.squaredNorm();
  const double dot = feedforward.dot(feedback);
  const double s = (-dot + std::sqrt(dot * dot - fb2 * (ff2 - cap * cap))) / fb2;
  return feedforward + std::min(s, 1.0) * feedback;
}

}  // namespace polyform
