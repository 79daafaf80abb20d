// Actuation and contacts of a Bullet differential-drive robot, against the model it is built from.
#include "polyform/physics/diff_drive_body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "polyform/physics/bullet_world.hpp"
#include "support/robots.hpp"
#include "support/swarm.hpp"

namespace polyform {
namespace {

using testing::model;
using testing::pose;

// Runs `seconds` of physics with the torques held.
void run(BulletWorld& world, const std::vector<DiffDriveBody*>& bodies, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / world.time_step()));
  for (int k = 0; k < n; ++k) {
    for (auto* b : bodies) b->apply_torques(world.time_step());
    world.step();
  }
}

TEST(DiffDriveBody, StartsAtRestWhereItWasPut) {
  BulletWorld world(WorldSpec{});
  DiffDriveBody body(world, model(), 0, pose(3.0, -2.0, 0.7));
  auto s = body.state();
  EXPECT_NEAR(s.q.x(), 3.0, 1e-12);
  EXPECT_NEAR(s.q.y(), -2.0, 1e-12);
  EXPECT_NEAR(s.theta, 0.7, 1e-12);
  run(world, {&body}, 1.0);
  s = body.state();
  // Settling into the contacts moves it by well under a millimetre.
  EXPECT_NEAR(s.q.x(), 3.0, 1e-3);
  EXPECT_NEAR(s.q.y(), -2.0, 1e-3);
  EXPECT_NEAR(s.theta, 0.7, 1e-4);
  EXPECT_LT(s.p.norm(), 1e-3);
}

// Equal torques tau on both wheels: the model (drive_model) predicts
//   a = 2 tau / (r M_e)  (omega = 0, so no coupling terms).
// Tolerance: the only modelling differences are the wheels' penetration into the ground
// (rolling radius r - delta, delta below 1 mm as asserted here) and solver residuals; the
// acceleration scales as 1/r to first order, so 2 delta / r < 0.6 % bounds it; we allow 0.6 %.
void check_straight(const WorldSpec& spec) {
  const auto m = model();
  const auto d = drive_model(m);
  BulletWorld world(spec);
  DiffDriveBody body(world, m, 0, pose(0.0, 0.0, 0.0));
  run(world, {&body}, 0.5);  // settle
  const double tau = 150.0;
  body.set_wheel_torques(tau, tau);
  const auto s0 = body.state();
  const double t = 3.0;
  run(world, {&body}, t);
  const auto s1 = body.state();
  const double predicted = 2.0 * tau / (d.r * d.M_e);  // 2.381 m/s^2
  const double measured = (s1.v - s0.v) / t;
  EXPECT_NEAR(measured / predicted, 1.0, 0.006) << "measured " << measured << " predicted " << predicted;
  // Rolling without slip: wheel spin r * phi' equals v to 0.5 %.
  EXPECT_NEAR(d.r * s1.wheel_left / s1.v, 1.0, 0.005);
  EXPECT_NEAR(d.r * s1.wheel_right / s1.v, 1.0, 0.005);
  // Straight: no heading drift, no sideways motion (the prototype saw 0.03 deg over 10 s).
  EXPECT_LT(std::abs(s1.theta), 1e-3);
  EXPECT_LT(std::abs(s1.q.y()), 0.01);
  EXPECT_LT(body.joint_error(), 2e-3);
  ::testing::Test::RecordProperty("accel_ratio", std::to_string(measured / predicted));
  std::printf(
      "%.0f Hz, %d iterations, straight: predicted %.5f m/s^2, measured %.5f (ratio %.5f), heading %.2e rad, y %.2e m, "
      "joint %.2e m\n",
      spec.rate_hz, spec.solver_iterations, predicted, measured, measured / predicted, s1.theta, s1.q.y(),
      body.joint_error());
}

// At the default physics settings and, with the same bounds, at the swarm settings
// (configs/swarm_1000.json; docs/physics.md).
TEST(DiffDriveBody, EqualTorquesAccelerateStraightAtThePredictedRate) { check_straight(WorldSpec{}); }
TEST(DiffDriveBody, EqualTorquesAccelerateStraightAtThePredictedRateSwarm) { check_straight(testing::swarm_world()); }

TEST(DiffDriveBody, NoHeadingDriftAtSpeed) {
  BulletWorld world(WorldSpec{});
  DiffDriveBody body(world, model(), 0, pose(0.0, 0.0, 0.5));
  body.set_wheel_torques(250.0, 250.0);
  run(world, {&body}, 4.0);  // to about 15.9 m/s
  body.set_wheel_torques(0.0, 0.0);
  run(world, {&body}, 4.0);  // coast
  const auto s = body.state();
  EXPECT_GT(s.v, 13.0);
  EXPECT_LT(std::abs(s.theta - 0.5), 2e-3) << s.theta;
  // Distance off the straight line through the start along heading 0.5.
  const double off = -std::sin(0.5) * s.q.x() + std::cos(0.5) * s.q.y();
  EXPECT_LT(std::abs(off), 0.05);
  EXPECT_LT(body.joint_error(), 2e-3);
  std::printf("coasting at %.2f m/s after %.1f m: heading drift %.2e rad, off-line %.3e m, joint %.2e m\n", s.v,
              s.q.norm(), s.theta - 0.5, off, body.joint_error());
}

// Opposite torques +-T: at v = 0 the model gives J_e omega' = 2 b T / r. With the centre of
// mass d ahead of the axle the coupled model also pushes the axle forward, M_e v' = m_d omega^2
// (the prototype's "a spin is not a spin"), and slows the spin by m_d v omega / J_e.
// Measured: omega follows the coupled model to 6e-4 (1.23051 against 1.23127 rad/s at 1 s; the
// uncoupled J_e omega' = 2bT/r gives 1.3 % more), and the forward drift matches it to 1 %.
// (With one friction direction, physics.friction_directions = 1, Bullet let the axle creep
// sideways at about 2 cm/s instead of providing the full lateral force, and omega followed the
// uncoupled value to 1e-4.) Asserted: omega within 0.5 % of the coupled model's (less than half
// the coupling effect, so the uncoupled value fails), the drift within 10 % of it and under
// 0.1 m while the robot turns more than 0.6 rad.
TEST(DiffDriveBody, OppositeTorquesSpinInPlaceAsTheModelPredicts) {
  const auto m = model();
  const auto d = drive_model(m);
  BulletWorld world(WorldSpec{});
  DiffDriveBody body(world, m, 0, pose(0.0, 0.0, 0.0));
  run(world, {&body}, 0.5);
  const double T = 60.0;
  body.set_wheel_torques(-T, T);
  const auto s0 = body.state();
  double v = 0.0;
  double omega = 0.0;
  double yaw = 0.0;
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  const double h = world.time_step();
  for (int k = 0; k < 240; ++k) {  // 1 s
    body.apply_torques(h);
    world.step();
    const double v_dot = d.m_d * omega * omega / d.M_e;
    const double omega_dot = (2.0 * d.b * T / d.r - d.m_d * v * omega) / d.J_e;
    v += v_dot * h;
    omega += omega_dot * h;
    yaw += omega * h;
    drift += v * h * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  }
  const auto s1 = body.state();
  const double uncoupled = 2.0 * d.b * T / (d.r * d.J_e);
  EXPECT_NEAR(s1.omega / omega, 1.0, 0.005) << s1.omega << " vs " << omega << " (uncoupled " << uncoupled << ")";
  EXPECT_GT(s1.theta - s0.theta, 0.6);
  const double moved = (s1.q - s0.q).norm();
  EXPECT_NEAR(moved / drift.norm(), 1.0, 0.1) << moved << " vs " << drift.norm();
  EXPECT_LT(moved, 0.1);
  EXPECT_GT(s1.v, 0.0);  // forward, as the centrifugal term says
  std::printf("spin: omega %.5f rad/s (uncoupled %.5f, coupled %.5f), axle moved %.4f m (coupled model %.4f)\n",
              s1.omega, uncoupled, omega, moved, drift.norm());
}

// In a steady turn the sensed velocity points along the path at the sampling instant. The path
// is read from the poses alone: the central difference over the physics steps around it.
// Bullet's stored velocity is that of the step just taken and points half a step's yaw,
// omega h / 2, behind ("step" sensing); "instant" turns it by that much.
// Measured (about 6 m/s at 0.18 rad/s): instant -0.002 and -0.000 mrad off the path at 240 and
// 120 Hz; step -0.375 and -0.749 mrad, omega h / 2 to 0.2 %. Asserted to 2 % of omega h / 2.
double sensing_lag_over_half_step_yaw(WorldSpec spec, WorldSpec::VelocitySensing sensing) {
  spec.velocity_sensing = sensing;
  BulletWorld world(spec);
  DiffDriveBody body(world, model(), 0, pose(0.0, 0.0, 0.0));
  const double h = world.time_step();
  const double b = 0.5 * model().wheels.track_width;
  // A proportional speed and yaw-rate loop on the wheel torques: a steady turn whatever its
  // exact speed and rate.
  const auto step = [&] {
    const auto s = body.state();
    const double sum = 400.0 * (6.0 - s.v);
    const double diff = 4000.0 * b * (0.2 - s.omega);
    body.set_wheel_torques(0.5 * (sum - diff), 0.5 * (sum + diff));
    body.apply_torques(h);
    world.step();
  };
  for (int k = 0; k < static_cast<int>(std::lround(15.0 / h)); ++k) step();
  std::vector<DiffDriveState> states;
  for (int k = 0; k < 200; ++k) {
    states.push_back(body.state());
    step();
  }
  double lag = 0.0;
  double half_step_yaw = 0.0;
  for (std::size_t k = 1; k + 1 < states.size(); ++k) {
    const Eigen::Vector2d path = states[k + 1].q - states[k - 1].q;
    const Eigen::Vector2d& p = states[k].p;
    lag += std::atan2(path.x() * p.y() - path.y() * p.x(), path.dot(p));
    half_step_yaw += 0.5 * states[k].omega * h;
  }
  std::printf("%.0f Hz, %s: sensed velocity %+.4f mrad off the path (omega h / 2 = %.4f mrad)\n", spec.rate_hz,
              sensing == WorldSpec::VelocitySensing::Instant ? "instant" : "step",
              1e3 * lag / static_cast<double>(states.size() - 2),
              1e3 * half_step_yaw / static_cast<double>(states.size() - 2));
  return lag / half_step_yaw;
}

TEST(DiffDriveBody, SensedVelocityPointsAlongThePathInATurn) {
  for (const WorldSpec& spec : {WorldSpec{}, testing::swarm_world()}) {
    EXPECT_NEAR(sensing_lag_over_half_step_yaw(spec, WorldSpec::VelocitySensing::Instant), 0.0, 0.02);
    EXPECT_NEAR(sensing_lag_over_half_step_yaw(spec, WorldSpec::VelocitySensing::Step), -1.0, 0.02);
  }
}

TEST(DiffDriveBody, BrakeStopsAndHoldsARobot) {
  BulletWorld world(WorldSpec{});
  DiffDriveBody body(world, model(), 0, pose(0.0, 0.0, 0.0));
  body.set_wheel_torques(200.0, 200.0);
  run(world, {&body}, 3.0);
  EXPECT_GT(body.state().v, 9.0);
  body.engage_brake();
  body.set_wheel_torques(300.0, 300.0);  // ignored once braking
  run(world, {&body}, 6.0);
  const auto s = body.state();
  EXPECT_LT(std::abs(s.v), 0.01);
  const auto x = s.q.x();
  run(world, {&body}, 2.0);
  EXPECT_NEAR(body.state().q.x(), x, 1e-3);
  EXPECT_LE(std::abs(body.torque_left()), model().motor.brake_torque);
}

}  // namespace
}  // namespace polyform
