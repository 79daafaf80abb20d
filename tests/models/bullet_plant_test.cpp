// BulletPlant: DFL tracking on physical robots, the start from rest and the stop at a point,
// contacts, failures and determinism. Figures quoted in comments were measured on this build
// (the default physics, 120 Hz, and the full model at 240 Hz; 60 Hz control,
// assets/robots/diff_drive.json, K_p = K_d = 4).
#include "polyform/models/bullet_plant.hpp"
#include "support/manoeuvres.hpp"
#include "support/robots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace polyform {
namespace {

constexpr double kDt = 1.0 / 60.0;

// Every accuracy check runs at the default physics (120 Hz, 10 iterations, the caster a support,
// one ground point per wheel, no gyroscopic term on the wheels) and, with the same bounds, at
// the full model (WorldSpec::full_model(): 240 Hz, every option at its most detailed).
WorldSpec full() { return WorldSpec::full_model(); }

void print_physics(const WorldSpec& p) { std::printf("%.0f Hz, %d iterations: ", p.rate_hz, p.solver_iterations); }

using testing::model;
using testing::pose;

using testing::ReferenceFn;

// What one robot did while tracking a reference with the virtual feed.
struct Run {
  double rms_after = 0.0;        // m, RMS position error for t >= transient
  double max_after = 0.0;        // m
  double max_torque_step = 0.0;  // N m, largest change of a wheel torque between control steps
  double max_torque_step_after_first = 0.0;
  double max_abs_omega_slow = 0.0;  // rad/s, largest |yaw rate| while |v| < 0.5 m/s
  double max_abs_omega = 0.0;
  double max_joint_error = 0.0;
  bool finite = true;
  RobotState last;
  double last_v = 0.0;
  bool holding = false;
};

// `physics`: the defaults or the full model (full()).
Run track(const ReferenceFn& ref, const Pose2& start, double duration, double transient, const WorldSpec& physics) {
  Experiment e;
  e.physics = physics;
  BulletPlant plant(e, model());
  plant.add_robot(0, start);
  std::vector<RobotState> states;
  std::vector<Command> commands(1);
  std::vector<double> extra;
  Run out;
  double sum2 = 0.0;
  int n2 = 0;
  double prev_l = 0.0;
  double prev_r = 0.0;
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int k = 0; k < steps; ++k) {
    const double t = k * kDt;
    plant.sense(states);
    const auto r = ref(t);
    const auto& s = states[0];
    if (!(s.q.allFinite() && s.p.allFinite() && std::isfinite(s.theta))) {
      out.finite = false;
      break;
    }
    const double err = (s.q - r.q).norm();
    if (t >= transient) {
      sum2 += err * err;
      ++n2;
      out.max_after = std::max(out.max_after, err);
    }
    const auto body = plant.diff_drive(0).state();
    out.max_abs_omega = std::max(out.max_abs_omega, std::abs(body.omega));
    if (std::abs(body.v) < 0.5) out.max_abs_omega_slow = std::max(out.max_abs_omega_slow, std::abs(body.omega));
    commands[0].has_reference = true;
    commands[0].u = r.a;
    commands[0].q_d = r.q;
    commands[0].p_d = r.p;
    plant.advance(commands, kDt);
    extra.clear();
    plant.extra_values(0, extra);
    if (!(std::isfinite(extra[0]) && std::isfinite(extra[1]) && std::isfinite(extra[2]))) out.finite = false;
    const double step = std::max(std::abs(extra[0] - prev_l), std::abs(extra[1] - prev_r));
    out.max_torque_step = std::max(out.max_torque_step, step);
    if (k > 0) out.max_torque_step_after_first = std::max(out.max_torque_step_after_first, step);
    prev_l = extra[0];
    prev_r = extra[1];
    out.max_joint_error = std::max(out.max_joint_error, plant.diff_drive(0).joint_error());
  }
  plant.sense(states);
  out.last = states[0];
  out.last_v = plant.diff_drive(0).state().v;
  out.holding = plant.dfl(0).holding();
  out.rms_after = n2 > 0 ? std::sqrt(sum2 / n2) : 0.0;
  return out;
}

// Shared by every run that starts from rest: no torque spikes after the first control step
// (the first one steps from 0 to the command), no pivoting at low speed, no joint drift.
// Measured: torque steps 8 to 47 N m per control step after the first, yaw rate below
// 0.5 m/s at most 0.49 rad/s (the DFL bound |xi| / min_turn_radius), joint error under 0.9 mm
// (0.88 mm at the defaults, under 0.7 mm with the full model).
void expect_smooth(const Run& r) {
  EXPECT_TRUE(r.finite);
  EXPECT_LE(r.max_torque_step_after_first, 0.25 * model().body.motor.torque_limit);  // 87.5 N m per 1/60 s
  EXPECT_LE(r.max_torque_step, model().body.motor.torque_limit);
  EXPECT_LE(r.max_abs_omega_slow, 0.55);  // 0.5 / min_turn_radius plus 10 % for the yaw loop's lag
  EXPECT_LT(r.max_joint_error, 1e-3);
}

void print(const char* what, const Run& r) {
  std::printf(
      "%s: RMS %.4f m, max %.4f m after transient; max torque step %.1f N m (%.1f after the first); "
      "max |omega| %.3f rad/s (%.3f below 0.5 m/s); joint error %.2e m\n",
      what, r.rms_after, r.max_after, r.max_torque_step, r.max_torque_step_after_first, r.max_abs_omega,
      r.max_abs_omega_slow, r.max_joint_error);
}

// R 30 m at 8 m/s needs 2.1 m/s^2 of the 3.9 m/s^2 cap for the circle itself. (R 20 m at
// 8 m/s needs 3.2 m/s^2: from rest the lagging robot then has too little acceleration left to
// catch up and orbits behind the reference with errors of tens of metres.)
void check_circle(const WorldSpec& physics) {
  const double R = 30.0;
  const auto r = track(testing::circle_path(R, 8.0), pose(R, 0.0, std::numbers::pi / 2), 40.0, 15.0, physics);
  print_physics(physics);
  print("circle R 30 m, 8 m/s", r);
  ASSERT_TRUE(r.finite);
  // Measured after 15 s: RMS 0.9 mm, max 0.9 mm (full model: 1.4 mm, 1.4 mm; with the velocity
  // sensed as Bullet stores it, physics.velocity_sensing "step", 3.0 mm at 240 Hz; with one
  // friction direction as well 4.8 and 5.2 mm at 240 Hz). Asserted about 3x the latter.
  EXPECT_LT(r.rms_after, 0.015);
  EXPECT_LT(r.max_after, 0.02);
  expect_smooth(r);
}

void check_figure_eight(const WorldSpec& physics) {
  // 60 x 30 m, peak 8.5 m/s at the crossing.
  const auto r =
      track(testing::figure_eight_path(30.0, 0.2), pose(0.0, 0.0, std::numbers::pi / 4), 50.0, 15.0, physics);
  print_physics(physics);
  print("figure-eight 60 x 30 m", r);
  ASSERT_TRUE(r.finite);
  // Measured after 15 s (one period is 31.4 s): RMS 10.6 mm, max 16.3 mm (full model: 10.5 mm,
  // 16.0 mm; with one friction direction and "step" sensing at 240 Hz 12.5 and 19.3 mm).
  // Asserted about 3x the latter.
  EXPECT_LT(r.rms_after, 0.04);
  EXPECT_LT(r.max_after, 0.06);
  expect_smooth(r);
}

// The accuracy figures at the default physics and, with the same bounds, at the full model.
TEST(BulletPlant, TracksACircleFromRest) { check_circle(WorldSpec{}); }
TEST(BulletPlant, TracksACircleFromRestFullModel) { check_circle(full()); }
TEST(BulletPlant, TracksAFigureEight) { check_figure_eight(WorldSpec{}); }
TEST(BulletPlant, TracksAFigureEightFullModel) { check_figure_eight(full()); }

void check_rest_to_rest(const WorldSpec& physics) {
  // 40 m in 10 s (peak 7.5 m/s), starting at rest with xi = 0 and ending at rest.
  const auto ref = testing::rest_to_rest_path({0.0, 0.0}, {1.0, 0.0}, 40.0, 10.0);
  const auto r = track(ref, pose(0.0, 0.0, 0.0), 20.0, 12.0, physics);
  print_physics(physics);
  print("rest-to-rest 40 m", r);
  std::printf("  final error %.4f m, speed %.2e m/s\n", (r.last.q - Eigen::Vector2d(40.0, 0.0)).norm(), r.last_v);
  ASSERT_TRUE(r.finite);
  // Measured: 3.6 mm RMS after 12 s, at rest 3.6 mm from the point, holding (stop zone); full
  // model: 3.5 mm, 3.5 mm.
  EXPECT_LT((r.last.q - Eigen::Vector2d(40.0, 0.0)).norm(), 0.01);
  EXPECT_LT(std::abs(r.last_v), 1e-3);
  EXPECT_TRUE(r.holding);
  expect_smooth(r);
}

// Measured: at rest 3.5 mm from the point (full model: 3.4 mm); yaw rate below 0.5 m/s at most
// 0.49 rad/s (0.49).
void check_sideways_start(const WorldSpec& physics) {
  // The goal lies 90 degrees to the left of the heading: the exact law would demand an
  // infinite yaw rate at t = 0. The robot must drive off forward and curve round.
  const auto ref = testing::rest_to_rest_path({0.0, 0.0}, {0.0, 1.0}, 40.0, 10.0);
  const auto r = track(ref, pose(0.0, 0.0, 0.0), 25.0, 15.0, physics);
  print_physics(physics);
  print("sideways start, 40 m", r);
  std::printf("  final error %.4f m, speed %.2e m/s\n", (r.last.q - Eigen::Vector2d(0.0, 40.0)).norm(), r.last_v);
  ASSERT_TRUE(r.finite);
  EXPECT_LT((r.last.q - Eigen::Vector2d(0.0, 40.0)).norm(), 0.01);
  EXPECT_LT(std::abs(r.last_v), 1e-3);
  EXPECT_TRUE(r.holding);
  expect_smooth(r);
}

TEST(BulletPlant, StartsFromRestAndStopsAtAPointSmoothly) { check_rest_to_rest(WorldSpec{}); }
TEST(BulletPlant, StartsFromRestAndStopsAtAPointSmoothlyFullModel) { check_rest_to_rest(full()); }
TEST(BulletPlant, StartsSidewaysFromRestWithoutSpinningAndStops) { check_sideways_start(WorldSpec{}); }
TEST(BulletPlant, StartsSidewaysFromRestWithoutSpinningAndStopsFullModel) { check_sideways_start(full()); }

// Measured feed with the paper's start-up demand (about 5 g) held for 6 s: the cap keeps the
// robot's acceleration at what the model allows and xi never runs away from the real speed.
TEST(BulletPlant, HugeCommandsAreCappedAndXiDoesNotWindUp) {
  Experiment e;
  BulletPlant plant(e, model());
  plant.add_robot(0, pose(0.0, 0.0, 0.0));
  const double cap = plant.limits().cap;
  std::vector<Command> commands(1);
  commands[0].u = 50.0 * Eigen::Vector2d(std::cos(0.6), std::sin(0.6));
  std::vector<RobotState> states;
  double max_lead = 0.0;
  double max_accel = 0.0;
  Eigen::Vector2d p_prev = Eigen::Vector2d::Zero();
  for (int k = 0; k < 360; ++k) {
    plant.advance(commands, kDt);
    plant.sense(states);
    ASSERT_TRUE(states[0].q.allFinite() && states[0].p.allFinite());
    max_lead = std::max(max_lead, std::abs(plant.dfl(0).xi() - plant.diff_drive(0).state().v));
    if (k > 0) max_accel = std::max(max_accel, (states[0].p - p_prev).norm() / kDt);
    p_prev = states[0].p;
  }
  std::printf("5 g demand: max |xi - v| %.4f m/s, max acceleration %.3f m/s^2 (cap %.3f), speed %.2f m/s\n", max_lead,
              max_accel, cap, states[0].p.norm());
  // Measured: max |xi - v| 0.0140 m/s, max acceleration 3.889 m/s^2 against the cap 3.889.
  EXPECT_LE(max_lead, 0.1);                              // the anti-windup clamp (1 m/s) is never needed
  EXPECT_LE(max_accel, 1.1 * cap);                       // the point's acceleration follows the capped command
  EXPECT_GT(states[0].p.norm(), 0.9 * cap * 6.0 - 3.0);  // and it does use the cap
}

TEST(BulletPlant, AdvanceRejectsAStepThatIsNotAWholeNumberOfPhysicsSteps) {
  Experiment e;
  BulletPlant plant(e, model());
  plant.add_robot(0, pose(0.0, 0.0, 0.0));
  std::vector<Command> commands(1);
  EXPECT_THROW(plant.advance(commands, 1.0 / 50.0), std::invalid_argument);  // 2.4 steps
  EXPECT_THROW(plant.advance(commands, 0.0), std::invalid_argument);
  std::vector<Command> two(2);
  EXPECT_THROW(plant.advance(two, kDt), std::invalid_argument);
  plant.advance(commands, 1.0 / 30.0);  // 4 steps
  EXPECT_EQ(plant.world().steps(), 4);
}

TEST(BulletPlant, ReportsColumnsFootprintAndGeometry) {
  Experiment e;
  BulletPlant plant(e, model());
  EXPECT_EQ(plant.extra_columns(), (std::vector<std::string>{"tau_left", "tau_right", "xi"}));
  EXPECT_NEAR(plant.footprint_radius(), std::hypot(1.3, 0.5), 1e-12);
  EXPECT_DOUBLE_EQ(plant.body().wheels.track_width, 1.3);
  EXPECT_NEAR(plant.limits().cap, 0.75 * plant.limits().torque, 1e-12);
}

// Measured feed: u applied directly, toward a point.
void drive_towards(BulletPlant& plant, const std::vector<Eigen::Vector2d>& targets, double seconds) {
  testing::drive_towards(plant, targets, seconds, kDt);
}

void check_contacts(const WorldSpec& physics) {
  BulletPlant plant(testing::contact_scene(physics), model());
  testing::run_contact_scene(plant, 8.0, kDt);
  std::vector<Contact> contacts;
  plant.drain_contacts(contacts);
  int robot = 0;
  int obstacle = 0;
  for (const auto& c : contacts) {
    std::printf("contact t=%.3f robot %d %s %d\n", c.time, c.robot,
                c.with == Contact::With::Robot ? "robot" : "obstacle", c.other);
    if (c.with == Contact::With::Robot) {
      ++robot;
      EXPECT_EQ(c.robot, 0);
      EXPECT_EQ(c.other, 1);
    } else {
      ++obstacle;
      EXPECT_EQ(c.robot, 2);
      EXPECT_EQ(c.other, 0);
    }
    EXPECT_GT(c.time, 0.5);
  }
  // Measured: first robot-robot contact at 2.12 s, robot-obstacle at 2.30 s; the PD command keeps
  // pushing, so the bodies bounce and touch again (4 onsets in 8 s at the defaults, 16 with the
  // full model). A contact that chattered every physics step would give hundreds (8 s = 960
  // steps at 120 Hz).
  EXPECT_GE(robot, 1);
  EXPECT_GE(obstacle, 1);
  EXPECT_LE(contacts.size(), 30u);
  ASSERT_FALSE(contacts.empty());
  EXPECT_NEAR(contacts.front().time, 2.12, 0.1);
  contacts.clear();
  plant.drain_contacts(contacts);
  EXPECT_TRUE(contacts.empty());  // drained
}

TEST(BulletPlant, RecordsRobotAndObstacleContacts) { check_contacts(WorldSpec{}); }
TEST(BulletPlant, RecordsRobotAndObstacleContactsFullModel) { check_contacts(full()); }

TEST(BulletPlant, FailedRobotBrakesToRestAndStays) {
  Experiment e;
  BulletPlant plant(e, model());
  plant.add_robot(0, pose(0.0, 0.0, 0.0));
  drive_towards(plant, {{200.0, 0.0}}, 4.0);
  std::vector<RobotState> states;
  plant.sense(states);
  EXPECT_GT(states[0].p.norm(), 8.0);
  plant.fail_robot(0);
  drive_towards(plant, {{200.0, 0.0}}, 6.0);  // commands are ignored now
  plant.sense(states);
  EXPECT_FALSE(states[0].active);
  EXPECT_LT(states[0].p.norm(), 0.01);
  const Eigen::Vector2d at = states[0].q;
  drive_towards(plant, {{200.0, 0.0}}, 2.0);
  plant.sense(states);
  EXPECT_LT((states[0].q - at).norm(), 1e-3);
}

// Everything that defines the state after a scenario with contacts, as raw bytes.
std::vector<double> scenario_state() {
  Experiment e;
  Cylinder o;
  o.centre = {0.0, 25.0};
  o.radius = 3.0;
  e.obstacles = {o};
  BulletPlant plant(e, model());
  plant.add_robot(0, pose(-10.0, 0.0, 0.1));
  plant.add_robot(1, pose(10.0, 0.5, 3.0));
  plant.add_robot(2, pose(0.0, 12.0, 1.4));
  drive_towards(plant, {{10.0, 0.0}, {-10.0, 0.0}, {0.0, 25.0}}, 6.0);
  std::vector<RobotState> states;
  plant.sense(states);
  std::vector<double> out;
  for (int i = 0; i < 3; ++i) {
    out.insert(out.end(), {states[i].q.x(), states[i].q.y(), states[i].p.x(), states[i].p.y(), states[i].theta});
    plant.extra_values(i, out);
  }
  std::vector<Contact> contacts;
  plant.drain_contacts(contacts);
  for (const auto& c : contacts) out.insert(out.end(), {c.time, double(c.robot), double(c.other)});
  return out;
}

TEST(BulletPlant, SameScenarioTwiceIsBitIdentical) {
  const auto a = scenario_state();
  const auto b = scenario_state();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(a.size(), 3u * 8u);  // at least one contact happened
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace polyform

namespace polyform {
namespace {

// Measured feed with a law like the paper's centre-point term, u = k_1 (g - q) - k_2 q' with
// k_1 = 0.2302 1/s^2, k_2 = 4.0155 1/s, from rest with the goal 45 degrees off the heading:
// it must come to rest near the goal, finite and smooth all the way. The stop zone holds once
// |u| < 0.05 m/s^2 at |xi| < 0.02 m/s and releases above 0.1 m/s^2, so at rest the robot may stay
// up to 0.1 / k_1 = 0.43 m from the goal: with this weak law that is the position tolerance.
// The law is overdamped (it creeps in with a time constant k_2 / k_1 = 17 s): 90 s are run.
TEST(BulletPlant, MeasuredFeedComesToRestAtTheGoal) {
  Experiment e;
  BulletPlant plant(e, model());
  plant.add_robot(0, pose(0.0, 0.0, 0.0));
  const Eigen::Vector2d goal(30.0, 30.0);
  std::vector<RobotState> states;
  std::vector<Command> commands(1);
  std::vector<double> extra;
  double prev_l = 0.0;
  double prev_r = 0.0;
  double max_step = 0.0;
  double max_omega_slow = 0.0;
  for (int k = 0; k < 60 * 90; ++k) {
    plant.sense(states);
    ASSERT_TRUE(states[0].q.allFinite() && states[0].p.allFinite());
    commands[0].u = 0.2302 * (goal - states[0].q) - 4.0155 * states[0].p;
    plant.advance(commands, kDt);
    extra.clear();
    plant.extra_values(0, extra);
    if (k > 0) max_step = std::max({max_step, std::abs(extra[0] - prev_l), std::abs(extra[1] - prev_r)});
    prev_l = extra[0];
    prev_r = extra[1];
    const auto s = plant.diff_drive(0).state();
    if (std::abs(s.v) < 0.5) max_omega_slow = std::max(max_omega_slow, std::abs(s.omega));
  }
  plant.sense(states);
  const double err = (states[0].q - goal).norm();
  std::printf(
      "measured feed to a goal: final error %.3f m, speed %.2e m/s, holding %d, max torque step %.1f N m, "
      "max |omega| below 0.5 m/s %.3f rad/s\n",
      err, states[0].p.norm(), int(plant.dfl(0).holding()), max_step, max_omega_slow);
  EXPECT_LT(err, 0.1 / 0.2302);
  EXPECT_LT(states[0].p.norm(), 1e-3);
  EXPECT_TRUE(plant.dfl(0).holding());
  EXPECT_LE(max_step, 0.25 * model().body.motor.torque_limit);
  EXPECT_LE(max_omega_slow, 0.55);
}

// A robot the controller holds (its stop zone) at rest falls asleep, as a braked one does, and
// stays exactly where it stopped: awake, the solve of its hinges and wheel friction does not
// settle at the default physics and it wanders (docs/physics.md, "Known limits"). Brought to rest
// at a goal on the measured feed, then told to stay (u = 0) for three minutes, then sent on.
void check_holding(const WorldSpec& physics) {
  Experiment e;
  e.physics = physics;
  BulletPlant plant(e, model());
  plant.add_robot(0, pose(0.0, 0.0, 0.0));
  std::vector<RobotState> states;
  std::vector<Command> commands(1);
  const auto drive_to = [&](const Eigen::Vector2d& goal, double seconds) {
    for (int k = 0; k < static_cast<int>(60 * seconds); ++k) {
      plant.sense(states);
      commands[0].u = 0.2302 * (goal - states[0].q) - 4.0155 * states[0].p;
      plant.advance(commands, kDt);
    }
    plant.sense(states);
  };
  drive_to({30.0, 30.0}, 90.0);
  ASSERT_TRUE(plant.dfl(0).holding());
  const Eigen::Vector2d stopped = states[0].q;
  const double heading = plant.diff_drive(0).state().theta;
  double drift = 0.0;
  double turn = 0.0;
  double hinge = 0.0;
  bool held = true;
  for (int k = 0; k < 60 * 180; ++k) {
    plant.sense(states);
    commands[0].u.setZero();  // stay
    plant.advance(commands, kDt);
    drift = std::max(drift, (states[0].q - stopped).norm());
    turn = std::max(turn, std::abs(plant.diff_drive(0).state().theta - heading));
    hinge = std::max(hinge, plant.diff_drive(0).joint_error());
    held = held && plant.dfl(0).holding();
  }
  std::printf("held 180 s: moved %.4f mm, turned %.4f mrad, hinge error %.3f mm\n", 1e3 * drift, 1e3 * turn,
              1e3 * hinge);
  EXPECT_TRUE(held);
  EXPECT_LT(drift, 1e-6);  // measured 0 (awake: 13.9 mm at the defaults, 11.8 mm at the full model)
  EXPECT_LT(turn, 1e-6);
  EXPECT_LT(hinge, 1e-3);  // 0.21 mm, 0.08 mm (awake: 1.87 mm, 0.71 mm)
  // Asleep it still answers a command: sent 5 m on, it wakes and drives there (this overdamped
  // law's time constant is 17 s: 0.46 m to go after 40 s).
  const Eigen::Vector2d next = stopped + Eigen::Vector2d(5.0, 0.0);
  drive_to(next, 40.0);
  std::printf("then sent 5 m on: %.3f m from the point after 40 s\n", (states[0].q - next).norm());
  EXPECT_LT((states[0].q - next).norm(), 0.6);
}

TEST(BulletPlant, AHoldingRobotStaysWhereItStopped) { check_holding(WorldSpec{}); }
TEST(BulletPlant, AHoldingRobotStaysWhereItStoppedFullModel) { check_holding(full()); }

// A robot that joins later enters at rest and is driven like the others.
TEST(BulletPlant, JoiningRobotEntersAtRestAndMoves) {
  Experiment e;
  BulletPlant plant(e, model());
  plant.add_robot(0, pose(0.0, 0.0, 0.0));
  drive_towards(plant, {{50.0, 0.0}}, 1.0);
  plant.add_robot(1, pose(0.0, 20.0, 0.0));
  std::vector<RobotState> states;
  plant.sense(states);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_NEAR(states[1].q.y(), 20.0, 1e-9);
  EXPECT_LT(states[1].p.norm(), 1e-9);
  EXPECT_THROW(plant.add_robot(3, pose(0.0, 40.0, 0.0)), std::invalid_argument);
  drive_towards(plant, {{50.0, 0.0}, {50.0, 20.0}}, 3.0);
  plant.sense(states);
  EXPECT_GT(states[1].q.x(), 5.0);
  EXPECT_NEAR(states[1].q.y(), 20.0, 0.05);
}

}  // namespace
}  // namespace polyform
