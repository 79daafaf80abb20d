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

// A robot held at rest for minutes (a command just under the stop threshold) and then asked to
// move: xi had decayed into the denormals, where omega' was 0/0 (a Bullet run of 20 robots ended
// "non-finite state" at 296.6 s).
TEST(FeedbackLinearization, AfterALongHoldTheCommandIsFinite) {
  FeedbackLinearization dfl({}, 0.01);
  const double dt = 1.0 / 60.0;
  for (int k = 0; k < 60 * 400; ++k) {
    const auto cmd = dfl.command({0.03, 0.035}, -2.2);
    ASSERT_TRUE(cmd.holding) << k;
    dfl.advance(cmd.v_dot, 0.0, dt);
  }
  EXPECT_EQ(dfl.xi(), 0.0);
  const auto cmd = dfl.command({0.08, 0.09}, -2.2);
  EXPECT_FALSE(cmd.holding);
  EXPECT_TRUE(std::isfinite(cmd.v) && std::isfinite(cmd.v_dot) && std::isfinite(cmd.omega) &&
              std::isfinite(cmd.omega_dot));
}

TEST(FeedbackLinearization, AwayFromZeroTheLinearizedSystemIsADoubleIntegrator) {
  // xi0 = 6 m/s, outside the singular zone (epsilon 1 m/s) for the whole second (xi' = u_par
  // keeps it above 3 m/s): the exact law, so the point moves as q0 + p0 t + u t^2 / 2. The
  // turning-radius limit is made negligible (1 mm) here: it is tested on its own below.
  DflParams exact;
  exact.min_turn_radius = 1e-3;
  FeedbackLinearization dfl(exact, 6.0);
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

TEST(FeedbackLinearization, AtRestTheCommandIsFiniteAndDoesNotSpin) {
  FeedbackLinearization dfl;
  for (double angle = -3.0; angle <= 3.01; angle += 0.5) {
    const Eigen::Vector2d u = 4.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const auto cmd = dfl.command(u, 0.0);
    EXPECT_TRUE(std::isfinite(cmd.omega) && std::isfinite(cmd.omega_dot) && std::isfinite(cmd.v_dot));
    EXPECT_EQ(cmd.omega, 0.0);  // no yaw at zero speed
    // Along the heading the exact xi' = u_par; a sideways part also pushes forward.
    EXPECT_DOUBLE_EQ(cmd.v_dot, 4.0 * (std::cos(angle) + std::abs(std::sin(angle))));
    EXPECT_FALSE(cmd.holding);
  }
  // Straight to the left: the exact law has xi' = 0 and omega = infinity; here it drives off.
  EXPECT_DOUBLE_EQ(dfl.command({0.0, 4.0}, 0.0).v_dot, 4.0);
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

TEST(FeedbackLinearization, LowSpeedTurnsAreCurvesNotPivots) {
  // |omega| < |xi| / min_turn_radius (1 m): a curve of radius above 1 m at any speed.
  const Eigen::Vector2d u(0.0, 3.9);
  for (double xi : {0.05, 0.2, 0.5, 0.9, 1.5, 3.0}) {
    FeedbackLinearization dfl(DflParams{}, xi);
    const auto cmd = dfl.command(u, 0.0);
    EXPECT_LT(std::abs(cmd.omega), xi / 1.0) << xi;
    EXPECT_GT(cmd.omega, 0.0);
  }
  // At 8 m/s the limit changes omega by (omega_u / omega_m)^2 / 2 = (0.49 / 8)^2 / 2 = 0.19 %.
  FeedbackLinearization fast(DflParams{}, 8.0);
  EXPECT_NEAR(fast.command(u, 0.0).omega / (3.9 / 8.0), 1.0, 0.002);
}

// omega_dot is the time derivative of omega along xi' (u held): checked by finite differences
// across the singular zone, including xi = 0 (where omega' is the limit, not 0).
TEST(FeedbackLinearization, YawRateDerivativeMatchesFiniteDifferences) {
  const Eigen::Vector2d u(0.8, 2.5);
  for (double xi0 : {0.0, 0.3, 0.95, 1.2, 4.0}) {
    FeedbackLinearization a(DflParams{}, xi0);
    const double theta = 0.2;
    const auto c0 = a.command(u, theta);
    const double h = 1e-6;
    FeedbackLinearization b(DflParams{}, xi0 + c0.v_dot * h);
    const auto c1 = b.command(u, theta + c0.omega * h);
    EXPECT_NEAR((c1.omega - c0.omega) / h, c0.omega_dot, 1e-4 * std::max(1.0, std::abs(c0.omega_dot))) << xi0;
  }
}

TEST(FeedbackLinearization, StopZoneHoldsWithHysteresis) {
  FeedbackLinearization dfl(DflParams{}, 0.015);
  auto cmd = dfl.command({0.03, 0.02}, 1.0);  // |u| 0.036 < stop_acceleration 0.05, |xi| < stop_speed 0.02
  EXPECT_TRUE(cmd.holding);
  EXPECT_EQ(cmd.omega, 0.0);
  EXPECT_DOUBLE_EQ(cmd.v_dot, -0.015 / 0.5);            // xi decays with stop_time
  EXPECT_TRUE(dfl.command({0.08, 0.0}, 1.0).holding);   // 0.08 < 2 stop_acceleration: still holding
  EXPECT_FALSE(dfl.command({0.12, 0.0}, 1.0).holding);  // released
  EXPECT_FALSE(dfl.command({0.08, 0.0}, 1.0).holding);  // not re-entered above stop_acceleration
  // A small command while creeping (0.05 m/s, inside the singular zone) is not a stop.
  FeedbackLinearization creeping(DflParams{}, 0.05);
  EXPECT_FALSE(creeping.command({0.03, 0.0}, 0.0).holding);
}

TEST(FeedbackLinearization, AdvanceKeepsXiNearTheMeasuredSpeed) {
  FeedbackLinearization dfl(DflParams{}, 2.0);
  dfl.advance(100.0, 2.0, 0.1);     // would be 12 m/s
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
  DflParams params;
  params.min_turn_radius = 1e-3;  // see above
  FeedbackLinearization dfl(params);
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
