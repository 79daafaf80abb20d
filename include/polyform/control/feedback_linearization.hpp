#pragma once
// Oriolo's dynamic feedback linearization of the unicycle x' = v cos th, y' = v sin th,
// th' = omega: a compensator state xi with
//   xi' = u1 cos th + u2 sin th,   v = xi,   omega = (u2 cos th - u1 sin th) / xi,
// so that (x'', y'') = u. It is singular at xi = 0; how the start and the goal are handled is
// described with DflParams and in docs/physics.md.
#include <Eigen/Core>

namespace polyform {

/// The robot model file's `controller` section gives each field's meaning and range (its walk,
/// src/models/robot_model.cpp, and docs/physics.md); the comments here give units and what the
/// walk does not say.
struct DflParams {
  /// m/s. In the singular zone 1/xi is replaced by a bounded odd cubic and the compensator is
  /// pushed forward (see command()).
  double xi_epsilon = 1.0;
  /// m/s^2. A robot holds until |u| exceeds 2 * stop_acceleration (hysteresis).
  double stop_acceleration = 0.05;
  /// m/s. A small command at speed, as when an overdamped law creeps toward its goal, is not a stop.
  double stop_speed = 0.02;
  double stop_time = 0.5;  ///< s
  double max_lead = 1.0;   ///< m/s
  /// m. A smooth minimum; it matters only at low speed (at 8 m/s it allows 8 rad/s).
  double min_turn_radius = 1.0;
};

/// What the low-level layer is asked to produce.
struct UnicycleCommand {
  double v = 0.0;          ///< m/s, desired forward speed (= xi)
  double omega = 0.0;      ///< rad/s, desired yaw rate
  double v_dot = 0.0;      ///< m/s^2, xi'
  double omega_dot = 0.0;  ///< rad/s^2, omega' with u held constant over the step
  bool holding = false;    ///< true in the stop zone
};

class FeedbackLinearization {
 public:
  explicit FeedbackLinearization(const DflParams& params = {}, double xi0 = 0.0);

  /// The unicycle command for acceleration `u` (m/s^2) at heading `theta` (rad). Outside the
  /// singular zone this is the exact law. Inside (|xi| < xi_epsilon):
  ///   xi' = u_par + w |u_perp|,  w = 1 - |xi| / xi_epsilon   (a sideways command gets it moving),
  ///   omega = u_perp g(xi), g = 2 xi / eps^2 - xi^3 / eps^4     (0 at xi = 0: no spin on the spot;
  ///                                   g meets 1/xi with value and slope at |xi| = eps),
  ///   and everywhere omega is softly limited to |xi| / min_turn_radius (a smooth minimum),
  /// unless the stop zone holds it. Updates only the stop-zone flag.
  UnicycleCommand command(const Eigen::Vector2d& u, double theta);

  /// Integrates the compensator over `dt` with the rate the actuators achieved
  /// (`xi_dot_achieved` = v_dot / saturation scale), then keeps xi within max_lead of the
  /// measured speed `v_measured` (anti-windup).
  void advance(double xi_dot_achieved, double v_measured, double dt);

  [[nodiscard]] double xi() const { return xi_; }
  [[nodiscard]] bool holding() const { return holding_; }
  [[nodiscard]] const DflParams& params() const { return params_; }

 private:
  DflParams params_;
  double xi_ = 0.0;
  bool holding_ = false;
};

}  // namespace polyform
