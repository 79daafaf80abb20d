#include "polyform/control/wheel_torques.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polyform {
namespace {

// Forward model of DriveModel: what accelerations a torque pair produces.
void forward(const DriveModel& m, double left, double right, double v, double omega, double& v_dot, double& omega_dot) {
  v_dot = ((left + right) / m.r + m.m_d * omega * omega) / m.M_e;
  omega_dot = (m.b * (right - left) / m.r - m.m_d * v * omega) / m.J_e;
}

TEST(WheelTorques, InvertsTheCoupledModel) {
  const DriveModel m;
  const SpeedLoopGains gains{3.0, 5.0};
  UnicycleCommand cmd;
  cmd.v = 6.2;
  cmd.omega = 0.35;
  cmd.v_dot = 0.8;
  cmd.omega_dot = -0.1;
  const double v = 6.0;
  const double omega = 0.3;
  const auto tau = wheel_torques(m, gains, cmd, v, omega);
  ASSERT_EQ(tau.scale, 1.0);
  double v_dot = 0.0;
  double omega_dot = 0.0;
  forward(m, tau.left, tau.right, v, omega, v_dot, omega_dot);
  EXPECT_NEAR(v_dot, 0.8 + 3.0 * 0.2, 1e-12);
  EXPECT_NEAR(omega_dot, -0.1 + 5.0 * 0.05, 1e-12);
  EXPECT_GT(tau.right, tau.left);  // turning left
}

TEST(WheelTorques, SaturationKeepsTheRatioAndReportsTheScale) {
  const DriveModel m;
  UnicycleCommand cmd;
  cmd.v_dot = 20.0;  // far beyond 350 N m
  cmd.omega_dot = 2.0;
  const auto free = wheel_torques(DriveModel{m.r, m.b, m.M_e, m.J_e, m.m_d, 1e9}, {}, cmd, 0.0, 0.0);
  const auto tau = wheel_torques(m, {}, cmd, 0.0, 0.0);
  EXPECT_NEAR(std::max(std::abs(tau.left), std::abs(tau.right)), m.tau_max, 1e-9);
  EXPECT_NEAR(tau.left / tau.right, free.left / free.right, 1e-12);
  EXPECT_NEAR(tau.scale, free.right / tau.right, 1e-12);
  EXPECT_GT(tau.scale, 1.0);
}

}  // namespace
}  // namespace polyform
