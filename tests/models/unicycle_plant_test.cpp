// UnicyclePlant: ideal agents that move as a differential-drive robot can (plan.agents
// "unicycle"): along their heading, forwards or backwards, turning at a bounded rate.
#include "polyform/models/unicycle_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace polyform {
namespace {

constexpr double kDt = 1.0 / 60.0;

struct One {
  UnicyclePlant plant;
  std::vector<RobotState> state;
  explicit One(double theta) {
    Pose2 pose;
    pose.position = {1.0, 2.0};
    pose.theta = theta;
    plant.add_robot(0, pose);
    plant.sense(state);
  }
  void step(const Eigen::Vector2d& u, int steps = 1) {
    Command c;
    c.u = u;
    for (int k = 0; k < steps; ++k) plant.advance({c}, kDt);
    plant.sense(state);
  }
};

TEST(UnicyclePlant, AccelerationAlongTheHeadingDrivesStraight) {
  One a(0.0);
  a.step({2.0, 0.0}, 60);
  EXPECT_NEAR(a.plant.speed(0), 2.0, 1e-9);
  EXPECT_NEAR(a.state[0].q.y(), 2.0, 1e-12);
  EXPECT_NEAR(a.state[0].theta, 0.0, 1e-12);
  EXPECT_NEAR(a.state[0].p.x(), 2.0, 1e-9);
}

TEST(UnicyclePlant, AtRestItTurnsOnTheSpotAtTheBoundedRateNeverSideways) {
  // Asked to go along +y while facing +x: it turns (at most 1 rad/s), and moves only along its
  // heading; the heading sought leans to its own velocity as it speeds up, so it settles slowly.
  One a(0.0);
  for (int k = 0; k < 600; ++k) {
    const double before = a.state[0].theta;
    const Eigen::Vector2d q_before = a.state[0].q;
    a.step({0.0, 1.0});
    EXPECT_LE(std::abs(a.state[0].theta - before), 1.0 * kDt + 1e-12);
    const Eigen::Vector2d moved = a.state[0].q - q_before;
    const Eigen::Vector2d h(std::cos(a.state[0].theta), std::sin(a.state[0].theta));
    EXPECT_NEAR(moved.x() * h.y() - moved.y() * h.x(), 0.0, 1e-12);  // no sideways step
  }
  EXPECT_GT(a.state[0].theta, 1.4);  // measured 1.48 rad after 10 s, never past +y
  EXPECT_LE(a.state[0].theta, 0.5 * std::numbers::pi);
  EXPECT_GT(a.state[0].p.y(), 5.0);
}

TEST(UnicyclePlant, ItReversesAlongItsLineWithoutTurning) {
  // Driving forwards and asked to go back the way it came: it slows, stops and backs up.
  One a(0.3);
  const Eigen::Vector2d h(std::cos(0.3), std::sin(0.3));
  a.step(2.0 * h, 60);
  a.step(-2.0 * h, 120);
  EXPECT_NEAR(a.state[0].theta, 0.3, 1e-12);
  EXPECT_NEAR(a.plant.speed(0), -2.0, 1e-9);
}

TEST(UnicyclePlant, ItsMotionIsWhatItAdvancesBy) {
  // motion() is the feed-forward a robot tracking the agent gets: the agent's own acceleration.
  One a(0.0);
  a.step({2.0, 0.0}, 60);  // 2 m/s along +x
  const Eigen::Vector2d u(0.5, 1.5);
  const UnicycleMotion m = a.plant.motion(0, u);
  const Eigen::Vector2d p0 = a.state[0].p;
  a.step(u);
  const Eigen::Vector2d fd = (a.state[0].p - p0) / kDt;
  EXPECT_NEAR((fd - m.acceleration).norm(), 0.0, 0.05);  // to first order in the step: v omega^2 dt / 2 and so on
  EXPECT_NEAR(m.v_dot, 0.5, 1e-12);
  EXPECT_GT(m.omega, 0.0);
  EXPECT_LE(m.omega, 1.0);
}

TEST(UnicyclePlant, AFailedAgentStops) {
  One a(0.0);
  a.step({2.0, 0.0}, 30);
  a.plant.fail_robot(0);
  const Eigen::Vector2d q = a.state[0].q;
  a.step({2.0, 0.0}, 30);
  EXPECT_FALSE(a.state[0].active);
  EXPECT_EQ(a.state[0].q, q);
  EXPECT_THROW(a.plant.add_robot(5, Pose2{}), std::invalid_argument);
}

}  // namespace
}  // namespace polyform
