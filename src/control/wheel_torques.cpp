#include "polyform/control/wheel_torques.hpp"

#include <algorithm>
#include <cmath>

namespace polyform {

WheelTorques wheel_torques(const DriveModel& model, const SpeedLoopGains& gains, const UnicycleCommand& cmd, double v,
                           double omega) {
  const double v_dot_c = cmd.v_dot + gains.k_v * (cmd.v - v);
  const double omega_dot_c = cmd.omega_dot + gains.k_omega * (cmd.omega - omega);
  const double sum = model.r * (model.M_e * v_dot_c - model.m_d * omega * omega);
  const double diff = (model.r / model.b) * (model.J_e * omega_dot_c + model.m_d * v * omega);
  WheelTorques out;
  out.right = 0.5 * (sum + diff);
  out.left = 0.5 * (sum - diff);
  const double peak = std::max(std::abs(out.left), std::abs(out.right));
  if (peak > model.tau_max) {
    out.scale = peak / model.tau_max;
    out.left /= out.scale;
    out.right /= out.scale;
  }
  return out;
}

}  // namespace polyform
