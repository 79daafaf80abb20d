// Actuation and contacts of a Bullet differential-drive robot, against the model it is built from.
#include "polyform/physics/diff_drive_body.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "polyform/physics/bullet_world.hpp"
#include "support/robots.hpp"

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
  DiffDriveBody body(world, model().body, 0, pose(3.0, -2.0, 0.7));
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

// A known limit (docs/physics.md, "Known limits"): a robot left standing at zero torque does not
// stay at rest. The solve of its hinges and two friction rows per wheel does not settle at 120 Hz
// and 10 iterations: the axles sit 1.4 mm out of their bearings (0.21 mm for the first
// seconds), and the robot creeps. It is the default physics' step and iterations: at the
// fidelity reference (3840 Hz, 160 iterations) the hinge error is 0.000 mm and the robot does
// not move. A braked robot (a failed one) would slide the same way, 2.2 m in 180 s, had it not
// fallen asleep (engage_brake). These tests pin what happens; the figures are printed.
struct Standing {
  double hinge_2s = 0.0;  // m, hinge error after 2 s
  double hinge = 0.0;     // m, at the end
  double drift = 0.0;     // m, distance from where it stood
  double speed = 0.0;     // m/s, at the end
  bool asleep = false;
};

Standing stand(const WorldSpec& spec, bool braked, double seconds) {
  BulletWorld world(spec);
  DiffDriveBody body(world, model().body, 0, pose(0.0, 0.0, 0.3));
  if (braked) body.engage_brake();
  Standing out;
  run(world, {&body}, 2.0);
  out.hinge_2s = body.joint_error();
  run(world, {&body}, seconds - 2.0);
  out.hinge = body.joint_error();
  out.drift = body.state().q.norm();
  out.speed = body.state().p.norm();
  out.asleep = body.chassis().getActivationState() == ISLAND_SLEEPING;
  std::printf(
      "%.0f Hz, %d friction directions, %s, %.0f s: hinge %.3f mm (2 s: %.3f mm), %.4f m from its place, %.2e m/s%s\n",
      spec.rate_hz, spec.friction_directions, braked ? "braked" : "zero torque", seconds, 1e3 * out.hinge,
      1e3 * out.hinge_2s, out.drift, out.speed, out.asleep ? ", asleep" : "");
  return out;
}

TEST(DiffDriveBody, KnownLimitARobotLeftStandingCreeps) {
  // Measured at the defaults, zero torque, 30 s: hinge 0.21 mm after 2 s, 1.45 mm from about 6 s
  // on; 5.6 mm from its place, moving at 3.6e-4 m/s and speeding up.
  const Standing free = stand(WorldSpec{}, false, 30.0);
  EXPECT_NEAR(free.hinge_2s, 2.1e-4, 0.2e-4);
  EXPECT_NEAR(free.hinge, 1.45e-3, 0.1e-3);
  EXPECT_GT(free.drift, 2e-3);
  EXPECT_LT(free.drift, 1e-2);
  EXPECT_FALSE(free.asleep);
  // With one friction direction per contact the hinges stay at 0.22 mm (it creeps all the same:
  // 10 mm in 30 s).
  WorldSpec one = WorldSpec{};
  one.friction_directions = 1;
  EXPECT_LT(stand(one, false, 30.0).hinge, 0.25e-3);
}

TEST(DiffDriveBody, ABrakedRobotFallsAsleepWhereItStopped) {
  // Measured, braked from rest, 180 s: asleep, 0.07 mm from its place at the defaults (awake it
  // would have slid 2.2 m), 0.00 mm at the full model (1.35 m).
  for (const WorldSpec& spec : {WorldSpec{}, WorldSpec::full_model()}) {
    const Standing s = stand(spec, true, 180.0);
    EXPECT_TRUE(s.asleep);
    EXPECT_LT(s.drift, 1e-3);
    EXPECT_EQ(s.speed, 0.0);
    EXPECT_LT(s.hinge, 0.25e-3);
  }
}

TEST(DiffDriveBody, ASleepingBrakedRobotIsPushedWhenHit) {
  BulletWorld world(WorldSpec{});
  DiffDriveBody failed(world, model().body, 0, pose(0.0, 0.0, 0.5 * std::numbers::pi));
  DiffDriveBody other(world, model().body, 1, pose(-12.0, 0.0, 0.0));
  failed.engage_brake();
  run(world, {&failed, &other}, 5.0);
  ASSERT_EQ(failed.chassis().getActivationState(), ISLAND_SLEEPING);
  other.set_wheel_torques(60.0, 60.0);  // drives into its side at a few m/s
  run(world, {&failed, &other}, 6.0);
  EXPECT_GT(failed.state().q.norm(), 0.2) << "it was not pushed";
  EXPECT_GT(other.state().q.x(), -2.0);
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
  DiffDriveBody body(world, m.body, 0, pose(0.0, 0.0, 0.0));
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

// At the default physics and, with the same bounds, at the full model (WorldSpec::full_model()).
TEST(DiffDriveBody, EqualTorquesAccelerateStraightAtThePredictedRate) { check_straight(WorldSpec{}); }
TEST(DiffDriveBody, EqualTorquesAccelerateStraightAtThePredictedRateFullModel) {
  check_straight(WorldSpec::full_model());
}

TEST(DiffDriveBody, NoHeadingDriftAtSpeed) {
  BulletWorld world(WorldSpec{});
  DiffDriveBody body(world, model().body, 0, pose(0.0, 0.0, 0.5));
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
// Measured: omega follows the coupled model to 4e-3 (1.23603 against 1.23155 rad/s at 1 s; the
// uncoupled J_e omega' = 2bT/r gives 1.3 % more), and the forward drift matches it to 1.3 %.
// (With one friction direction, physics.friction_directions = 1, Bullet let the axle creep
// sideways at about 2 cm/s instead of providing the full lateral force, and omega followed the
// uncoupled value to 1e-4.) Asserted: omega within 0.5 % of the coupled model's (less than half
// the coupling effect, so the uncoupled value fails), the drift within 10 % of it and under
// 0.1 m while the robot turns more than 0.6 rad.
TEST(DiffDriveBody, OppositeTorquesSpinInPlaceAsTheModelPredicts) {
  const auto m = model();
  const auto d = drive_model(m);
  BulletWorld world(WorldSpec{});
  DiffDriveBody body(world, m.body, 0, pose(0.0, 0.0, 0.0));
  run(world, {&body}, 0.5);
  const double T = 60.0;
  body.set_wheel_torques(-T, T);
  const auto s0 = body.state();
  double v = 0.0;
  double omega = 0.0;
  double yaw = 0.0;
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  const double h = world.time_step();
  const long steps = std::lround(1.0 / h);  // 1 s
  for (long k = 0; k < steps; ++k) {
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

// A steady turn under a proportional speed and yaw-rate loop on the wheel torques (the turn is
// steady whatever its exact speed and rate): the states at 200 physics steps after 20 s, and
// the mean differential torque the turn took there.
struct SteadyTurn {
  std::vector<DiffDriveState> states;
  double torque_difference = 0.0;  // N m, right minus left
};

SteadyTurn steady_turn(const WorldSpec& spec, double v, double omega) {
  BulletWorld world(spec);
  DiffDriveBody body(world, model().body, 0, pose(0.0, 0.0, 0.0));
  const double h = world.time_step();
  const double b = 0.5 * model().body.wheels.track_width;
  SteadyTurn out;
  double diff = 0.0;
  long steps = 0;
  const double limit = model().body.motor.torque_limit;
  const auto step = [&] {
    const auto s = body.state();
    // Speed and yaw rate ramped up over 10 s, torques within the motors' limit.
    const double ramp = std::min(1.0, static_cast<double>(steps++) * h / 10.0);
    const double sum = 400.0 * (ramp * v - s.v);
    diff = 4000.0 * b * (ramp * omega - s.omega);
    body.set_wheel_torques(std::clamp(0.5 * (sum - diff), -limit, limit),
                           std::clamp(0.5 * (sum + diff), -limit, limit));
    body.apply_torques(h);
    world.step();
  };
  for (int k = 0; k < static_cast<int>(std::lround(20.0 / h)); ++k) step();
  constexpr int kSteps = 200;
  for (int k = 0; k < kSteps; ++k) {
    out.states.push_back(body.state());
    step();
    out.torque_difference += diff / kSteps;
  }
  return out;
}

// In a steady turn the sensed velocity points along the path at the sampling instant. The path
// is read from the poses alone: the central difference over the physics steps around it.
// Bullet's stored velocity is that of the step just taken and points half a step's yaw,
// omega h / 2, behind ("step" sensing); "instant" extrapolates the last two steps' by half a step.
// Measured (6 m/s at 0.12 rad/s): instant +0.000 and +0.001 mrad off the path at 120 and 240 Hz;
// step -0.750 and -0.374 mrad, omega h / 2 to 0.3 %. Asserted to 2 % of omega h / 2.
double sensing_lag_over_half_step_yaw(WorldSpec spec, WorldSpec::VelocitySensing sensing) {
  spec.velocity_sensing = sensing;
  const auto states = steady_turn(spec, 6.0, 0.2).states;
  const double h = 1.0 / spec.rate_hz;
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
  for (const WorldSpec& spec : {WorldSpec{}, WorldSpec::full_model()}) {
    EXPECT_NEAR(sensing_lag_over_half_step_yaw(spec, WorldSpec::VelocitySensing::Instant), 0.0, 0.02);
    EXPECT_NEAR(sensing_lag_over_half_step_yaw(spec, WorldSpec::VelocitySensing::Step), -1.0, 0.02);
  }
}

// Under acceleration the sensed speed and yaw rate are those at the sampling instant, as read
// from the poses alone (central differences over the physics steps around it). Bullet's stored
// velocities are the last step's chords, half a step before the pose: a h / 2 slow under an
// acceleration a ("step"); "instant" extrapolates the last two by half a step. Measured (a robot
// from rest under 40 and 70 N m, 0.1-0.6 s): instant +0.004 of the half step's change in speed
// and +0.002 in yaw rate at 120 Hz (+0.004, +0.001 at 240 Hz), step -0.996 and -0.999 (-0.996,
// -0.999). Asserted to 5 % of it.
struct InstantLag {
  double speed = 0.0;     // mean (sensed - from the poses) / (a h / 2)
  double yaw_rate = 0.0;  // the same for omega
};

InstantLag sensing_lag_under_acceleration(WorldSpec spec, WorldSpec::VelocitySensing sensing) {
  spec.velocity_sensing = sensing;
  BulletWorld world(spec);
  DiffDriveBody body(world, model().body, 0, pose(0.0, 0.0, 0.0));
  const double h = world.time_step();
  body.set_wheel_torques(40.0, 70.0);
  std::vector<DiffDriveState> states;
  for (long k = 0; k < std::lround(0.6 / h); ++k) {
    states.push_back(body.state());
    body.apply_torques(h);
    world.step();
  }
  double speed_lag = 0.0;
  double yaw_lag = 0.0;
  double speed_half_step = 0.0;
  double yaw_half_step = 0.0;
  for (std::size_t k = static_cast<std::size_t>(std::lround(0.1 / h)); k + 1 < states.size(); ++k) {
    const double speed = (states[k + 1].q - states[k - 1].q).norm() / (2.0 * h);
    const double yaw_rate =
        std::remainder(states[k + 1].theta - states[k - 1].theta, 2.0 * std::numbers::pi) / (2.0 * h);
    speed_lag += states[k].p.norm() - speed;
    yaw_lag += states[k].omega - yaw_rate;
    speed_half_step += 0.25 * (states[k + 1].p.norm() - states[k - 1].p.norm());  // a h / 2
    yaw_half_step += 0.25 * (states[k + 1].omega - states[k - 1].omega);
  }
  std::printf("%.0f Hz, %s: speed %+.4f of a h / 2, yaw rate %+.4f of alpha h / 2\n", spec.rate_hz,
              sensing == WorldSpec::VelocitySensing::Instant ? "instant" : "step", speed_lag / speed_half_step,
              yaw_lag / yaw_half_step);
  return {speed_lag / speed_half_step, yaw_lag / yaw_half_step};
}

TEST(DiffDriveBody, SensedSpeedAndYawRateAreThoseAtTheSamplingInstantUnderAcceleration) {
  for (const WorldSpec& spec : {WorldSpec{}, WorldSpec::full_model()}) {
    const InstantLag instant = sensing_lag_under_acceleration(spec, WorldSpec::VelocitySensing::Instant);
    const InstantLag step = sensing_lag_under_acceleration(spec, WorldSpec::VelocitySensing::Step);
    EXPECT_NEAR(instant.speed, 0.0, 0.05);
    EXPECT_NEAR(instant.yaw_rate, 0.0, 0.05);
    EXPECT_NEAR(step.speed, -1.0, 0.05);
    EXPECT_NEAR(step.yaw_rate, -1.0, 0.05);
  }
}

// The differential torque a steady turn takes, against the model's m_d v omega (r / b): with
// Bullet's implicit gyroscopic term the spinning wheels (34 rad/s at 12 m/s) add a yaw drag in
// proportion to the physics step; without it the turn takes what the model says.
double turn_torque_over_model(WorldSpec spec, WorldSpec::WheelGyroscopic gyroscopic) {
  spec.wheel_gyroscopic = gyroscopic;
  const auto turn = steady_turn(spec, 12.0, 0.15);
  const auto d = drive_model(model());
  double model_difference = 0.0;
  for (const auto& s : turn.states) model_difference += d.r / d.b * d.m_d * s.v * s.omega;
  model_difference /= static_cast<double>(turn.states.size());
  const double ratio = turn.torque_difference / model_difference;
  std::printf("%.0f Hz, wheel gyroscopic %s: turn at %.2f m/s, %.4f rad/s took %.3f N m, the model %.3f (x %.5f)\n",
              spec.rate_hz, gyroscopic == WorldSpec::WheelGyroscopic::None ? "none" : "bullet", turn.states.back().v,
              turn.states.back().omega, turn.torque_difference, model_difference, ratio);
  return ratio;
}

// Measured (12 m/s at 0.12 rad/s): without the term the model's torque to 1e-5 (x 0.99999 at
// 120 Hz); with Bullet's x 1.0122 at 120 Hz and x 1.0064 at 240 Hz, the excess 1.9 times larger
// at the longer step.
TEST(DiffDriveBody, ATurnTakesTheModelsTorqueWithoutTheWheelsGyroscopicTerm) {
  const WorldSpec at_120;  // the defaults
  EXPECT_NEAR(turn_torque_over_model(at_120, WorldSpec::WheelGyroscopic::None), 1.0, 0.001);
  const double bullet_120 = turn_torque_over_model(at_120, WorldSpec::WheelGyroscopic::Bullet);
  const double bullet_240 = turn_torque_over_model(WorldSpec::full_model(), WorldSpec::WheelGyroscopic::Bullet);
  EXPECT_GT(bullet_120 - 1.0, 0.005);
  EXPECT_NEAR((bullet_120 - 1.0) / (bullet_240 - 1.0), 2.0, 0.3);  // in proportion to the step
}

TEST(DiffDriveBody, BrakeStopsAndHoldsARobot) {
  BulletWorld world(WorldSpec{});
  DiffDriveBody body(world, model().body, 0, pose(0.0, 0.0, 0.0));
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
  EXPECT_LE(std::abs(body.torque_left()), model().body.motor.brake_torque);
}

}  // namespace
}  // namespace polyform
