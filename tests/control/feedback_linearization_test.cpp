#include "polyform/control/feedback_linearization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "polyform/control/tracking_law.hpp"

namespace polyform {
namespace {

// An ideal unicycle driven by the compensator's (v, omega), integrated with small steps.
struct Unicycle {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();
  double theta = 0.0;
  double v = 0.0;
  void step(double omega, double dt) {
    // Midpoint heading: second-order accurate.
    const double mid = theta + 0.5 * omega * dt;
    q += v * dt * Eigen::Vector2d(std::cos(mid), std::sin(mid));
    theta += omega * dt;
  }
};

TEST(FeedbackLinearization, AwayFromZeroTheLinearizedSystemIsADoubleIntegrator) {
  // xi0 = 6 m/s, outside the singular zone (epsilon 1 m/s) for the whole second (xi' = u_par
  // keeps it above 3 m/s): the exact law, so the point moves as q0 + p0 t + u t^2 / 2.
  FeedbackLinearization dfl(DflParams{}, 6.0);
  Unicycle robot;
  robot.theta = 0.3;
  robot.v = 6.0;
  const Eigen::Vector2d p0 = 6.0 * Eigen::Vector2d(std::cos(0.3), std::sin(0.3));
  const Eigen::Vector2d u(1.5, -2.0);
  const double dt = 1e-4;
  for (int k = 0; k < 10000; ++k) {
    const auto cmd = dfl.command(u, robot.theta);
    robot.v = cmd.v;
    robot.step(cmd.omega, dt);
    dfl.advance(cmd.v_dot, robot.v, dt);
  }
  const Eigen::Vector2d expected = p0 + 0.5 * u;
  // First-order (Euler) integration of xi: the position error is |u| t dt / 2 = 1.25e-4 m.
  EXPECT_LT((robot.q - expected).norm(), 1.5e-4) << robot.q.transpose() << " vs " << expected.transpose();
}

TEST(FeedbackLinearization, AtRestTheCommandIsFiniteStartsForwardAndDoesNotSpin) {
  FeedbackLinearization dfl;
  for (double angle = -3.0; angle <= 3.01; angle += 0.5) {
    const Eigen::Vector2d u = 4.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const auto cmd = dfl.command(u, 0.0);
    EXPECT_TRUE(std::isfinite(cmd.omega) && std::isfinite(cmd.omega_dot) && std::isfinite(cmd.v_dot));
    EXPECT_EQ(cmd.omega, 0.0);         // no yaw at zero speed
    EXPECT_DOUBLE_EQ(cmd.v_dot, 4.0);  // always starts forward with the full |u|
    EXPECT_FALSE(cmd.holding);
  }
}

TEST(FeedbackLinearization, YawRateIsContinuousThroughZeroSpeed) {
  const Eigen::Vector2d u(0.0, 3.0);  // to the left of heading 0
  double previous = 0.0;
  for (int k = -100; k <= 100; ++k) {
    FeedbackLinearization dfl(DflParams{}, 0.01 * k);
    const double omega = dfl.command(u, 0.0).omega;
    // |d omega / d xi| <= |u| max|g'| = 3 * 2 / eps^2 = 6 per m/s: a step of 0.01 m/s changes
    // omega by at most 0.06 (1/xi would jump from +300 to -300 rad/s here).
    if (k > -100) {
      EXPECT_LE(std::abs(omega - previous), 0.06 + 1e-12) << k;
    }
    EXPECT_LE(std::abs(omega), 1.09 * 3.0 / 1.0);  // max g = (4/3) sqrt(2/3) / eps = 1.089 / eps
    previous = omega;
  }
}

TEST(FeedbackLinearization, StopZoneHoldsWithHysteresis) {
  FeedbackLinearization dfl(DflParams{}, 0.4);
  auto cmd = dfl.command({0.1, 0.05}, 1.0);  // |u| 0.11 < a_stop 0.2, |xi| < eps
  EXPECT_TRUE(cmd.holding);
  EXPECT_EQ(cmd.omega, 0.0);
  EXPECT_DOUBLE_EQ(cmd.v_dot, -0.4 / 0.5);  // xi decays with stop_time
  EXPECT_TRUE(dfl.command({0.3, 0.0}, 1.0).holding);    // 0.3 < 2 a_stop: still holding
  EXPECT_FALSE(dfl.command({0.5, 0.0}, 1.0).holding);   // released
  EXPECT_FALSE(dfl.command({0.3, 0.0}, 1.0).holding);   // not re-entered above a_stop
  FeedbackLinearization moving(DflParams{}, 3.0);
  EXPECT_FALSE(moving.command({0.1, 0.0}, 0.0).holding);  // small u at speed is not a stop
}

TEST(FeedbackLinearization, AdvanceKeepsXiNearTheMeasuredSpeed) {
  FeedbackLinearization dfl(DflParams{}, 2.0);
  dfl.advance(100.0, 2.0, 0.1);  // would be 12 m/s
  EXPECT_DOUBLE_EQ(dfl.xi(), 3.0);  // max_lead 1 m/s above the measured 2 m/s
  dfl.advance(-100.0, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(dfl.xi(), 1.0);
  dfl.advance(0.5, 1.0, 0.1);
  EXPECT_DOUBLE_EQ(dfl.xi(), 1.05);
}

// Closed loop on an ideal unicycle: the tracking law u = q_d'' + K_p e + K_d e' with the DFL
// converges onto a circle from a standing start (1 m off the circle, heading along it).
TEST(FeedbackLinearization, TrackingLawOnAnIdealUnicycleConvergesToACircle) {
  const double R = 20.0;
  const double w = 0.4;  // 8 m/s
  FeedbackLinearization dfl;
  Unicycle robot;
  robot.q = {R, -1.0};
  robot.theta = std::numbers::pi / 2;
  const double dt = 1e-3;
  double err = 0.0;
  for (int k = 0; k <= 30000; ++k) {
    const double t = k * dt;
    const Eigen::Vector2d q_d = R * Eigen::Vector2d(std::cos(w * t), std::sin(w * t));
    const Eigen::Vector2d p_d = R * w * Eigen::Vector2d(-std::sin(w * t), std::cos(w * t));
    const Eigen::Vector2d a_d = -w * w * q_d;
    const Eigen::Vector2d p = robot.v * Eigen::Vector2d(std::cos(robot.theta), std::sin(robot.theta));
    err = (robot.q - q_d).norm();  // at the same time t
    ASSERT_TRUE(std::isfinite(err));
    const auto u = tracking_acceleration(a_d, q_d, p_d, robot.q, p, 4.0, 4.0);
    const auto cmd = dfl.command(u, robot.theta);
    robot.v = cmd.v;
    robot.step(cmd.omega, dt);
    dfl.advance(cmd.v_dot, robot.v, dt);
  }
  std::printf("ideal unicycle, circle R 20 m at 8 m/s: error after 30 s %.3e m\n", err);
  EXPECT_LT(err, 1e-4);
}

}  // namespace
}  // namespace polyform
