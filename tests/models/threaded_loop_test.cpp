// The work shared over the physics world's threads in a closed loop, on 300 robots driven by the
// paper's law (above the 256 from which it is shared): each robot's control in BulletPlant
// between steps, and the physics step's shared parts. Two threads step to the same bits as one;
// scripts/sanitizers.sh runs this under TSan, which fails it on a data race between the items.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "polyform/formation/formation_law.hpp"
#include "polyform/models/bullet_plant.hpp"
#include "support/robots.hpp"

namespace polyform {
namespace {

constexpr int kRobots = 300;
constexpr double kDt = 1.0 / 60.0;

std::vector<RobotState> run(int threads, int steps) {
  const Experiment e;
  WorldOptions options;
  options.threads = threads;
  BulletPlant plant(e, testing::model(), options);
  for (int i = 0; i < kRobots; ++i) {  // 20 x 15 robots 6 m apart, headings all round
    const int row = i / 20;
    const int column = i % 20;
    plant.add_robot(i, testing::pose(6.0 * column, 6.0 * row, 0.7 * i));
  }
  FormationLaw law(e.law);
  std::vector<RobotState> states;
  std::vector<Agent> agents(kRobots);
  std::vector<Eigen::Vector2d> u;
  std::vector<Command> commands(kRobots);
  const CentreState centre{Eigen::Vector2d(57.0, 42.0), Eigen::Vector2d::Zero()};
  for (int step = 0; step < steps; ++step) {
    plant.sense(states);
    for (std::size_t i = 0; i < agents.size(); ++i) agents[i] = {states[i].q, states[i].p};
    law.compute(agents, centre, {}, u);
    for (std::size_t i = 0; i < commands.size(); ++i) commands[i].u = u[i];
    plant.advance(commands, kDt);
  }
  plant.sense(states);
  return states;
}

TEST(ThreadedLoop, ThreeHundredRobotsUnderTheLawStepOnTwoThreadsAsOnOne) {
  const auto one = run(1, 30);
  const auto two = run(2, 30);
  ASSERT_EQ(one.size(), two.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].q, two[i].q) << "robot " << i;
    EXPECT_EQ(one[i].p, two[i].p) << "robot " << i;
    moved = std::max(moved, two[i].p.norm());
  }
  EXPECT_GT(moved, 0.05);  // the law drove them (m/s): the controllers had work
}

}  // namespace
}  // namespace polyform
