#pragma once
// The low-level layer: desired (v, omega) and their rates -> wheel torques by computed torque
// on the coupled model of DriveModel, with speed feedback, then saturation at the motor limit.
#include "polyform/control/drive_model.hpp"
#include "polyform/control/feedback_linearization.hpp"

namespace polyform {

/// The robot model file's `controller.k_v` and `k_omega` (their meaning: its walk,
/// src/models/robot_model.cpp, and docs/physics.md).
struct SpeedLoopGains {
  double k_v = 8.0;      ///< 1/s
  double k_omega = 8.0;  ///< 1/s
};

struct WheelTorques {
  double left = 0.0;   ///< N m, about the left axle (positive drives forward)
  double right = 0.0;  ///< N m
  /// >= 1: how much the unsaturated pair was scaled down to fit the motor limit (1 = none).
  double scale = 1.0;
};

/// Computed torque: v_dot_c = cmd.v_dot + k_v (cmd.v - v), omega_dot_c likewise, then
///   tau_R + tau_L = r (M_e v_dot_c - m_d omega^2),  tau_R - tau_L = (r / b)(J_e omega_dot_c + m_d v omega),
/// scaled together (ratio kept) so that neither exceeds tau_max. `v`, `omega` are measured.
[[nodiscard]] WheelTorques wheel_torques(const DriveModel& model, const SpeedLoopGains& gains,
                                         const UnicycleCommand& cmd, double v, double omega);

}  // namespace polyform
