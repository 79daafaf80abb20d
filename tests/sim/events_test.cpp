// Events and goals on the point-mass model: joins, failures, a moving goal.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "polyform/models/point_mass_plant.hpp"
#include "polyform/run/run.hpp"
#include "polyform/sim/simulation.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json base(double duration) {
  return {{"sim", {{"model", "point-mass"}, {"duration", duration}}}, {"render", {{"enabled", false}}}};
}

TEST(Events, AJoiningRobotAppearsAtItsPositionAndJoinsTheGroup) {
  nlohmann::json doc = base(150);
  doc["robots"] = {{"count", 5}};
  doc["events"] = nlohmann::json::parse(R"([{"time": 30, "type": "join", "position": [0, -40]}])");
  const Experiment e = load_experiment(doc);
  Simulation sim(e, std::make_unique<PointMassPlant>());
  while (sim.state().robots.size() == 5) sim.step();
  ASSERT_EQ(sim.state().robots.size(), 6U);
  EXPECT_NEAR(sim.state().t, 30.0, 1e-9);
  EXPECT_EQ(sim.state().robots[5].q, Eigen::Vector2d(0, -40));
  EXPECT_EQ(sim.state().robots[5].p, Eigen::Vector2d(0, 0));
  while (!sim.done()) sim.step();
  const Sample s = sim.sample();
  EXPECT_EQ(s.active, 6);
  EXPECT_LT((sim.state().robots[5].q - e.goal.position).norm(), 40.0);  // it went to the group at the goal
}

TEST(Events, AJoinWaitsUntilItsPlaceIsClear) {
  nlohmann::json doc = base(150);
  doc["robots"] = {{"count", 5}};
  // Where robot 0 is at t = 30 s without the join: the join's place is taken then.
  Eigen::Vector2d taken;
  {
    const Experiment e = load_experiment(doc);
    Simulation sim(e, std::make_unique<PointMassPlant>());
    while (sim.state().t < 30.0 - 1e-9) sim.step();
    taken = sim.state().robots[0].q;
    ASSERT_GT(sim.state().robots[0].p.norm(), 0.5);  // moving through it
  }
  doc["events"] = {{{"time", 30}, {"type", "join"}, {"position", {taken.x(), taken.y()}}}};
  const Experiment e = load_experiment(doc);
  Simulation sim(e, std::make_unique<PointMassPlant>());
  while (sim.state().robots.size() == 5 && !sim.done()) sim.step();
  ASSERT_EQ(sim.state().robots.size(), 6U);
  EXPECT_GT(sim.state().t, 30.0);  // it waited
  for (int id = 0; id < 5; ++id) EXPECT_GE((sim.state().robots[id].q - taken).norm(), e.robots.min_spacing) << id;
  // The state's log says when it took effect, and when it was set for.
  ASSERT_EQ(sim.state().fired.size(), 1U);
  EXPECT_EQ(sim.state().fired[0].kind, Event::Kind::Join);
  EXPECT_EQ(sim.state().fired[0].robot, 5);
  EXPECT_EQ(sim.state().fired[0].t, sim.state().t);
  EXPECT_EQ(sim.state().fired[0].scheduled, 30.0);
  while (!sim.done()) sim.step();
  EXPECT_EQ(sim.sample().active, 6);
}

TEST(Events, EventsCsvHasEachEventWhenItTookEffect) {
  // A failure at 5 s, then a join at 10 s onto the place robot 1 passes through then: the join
  // waits, and events.csv says when it entered, as trajectory.csv shows it.
  nlohmann::json doc = base(40);
  doc["robots"] = {{"count", 5}};
  doc["events"] = {{{"time", 5}, {"type", "fail"}, {"robot", 0}}};
  Eigen::Vector2d taken;
  {
    const Experiment e = load_experiment(doc);
    Simulation sim(e, std::make_unique<PointMassPlant>());
    while (sim.state().t < 10.0 - 1e-9) sim.step();
    taken = sim.state().robots[1].q;
    ASSERT_GT(sim.state().robots[1].p.norm(), 0.5);
  }
  doc["events"].push_back({{"time", 10}, {"type", "join"}, {"position", {taken.x(), taken.y()}}});
  const auto dir = testing::temp_dir("events-csv");
  const Experiment e = load_experiment(doc);
  RunOptions options;
  options.out_dir = dir / "run";
  (void)run_experiment(e, options);

  std::ifstream in(dir / "run" / "events.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,robot,kind,scheduled");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    rows.push_back(f);
  }
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_NEAR(std::stod(rows[0][0]), 5.0, 1e-9);
  EXPECT_EQ(rows[0][1], "0");
  EXPECT_EQ(rows[0][2], "fail");
  EXPECT_EQ(std::stod(rows[0][3]), 5.0);
  const double joined = std::stod(rows[1][0]);
  EXPECT_GT(joined, 10.0);  // it waited
  EXPECT_EQ(rows[1][1], "5");
  EXPECT_EQ(rows[1][2], "join");
  EXPECT_EQ(std::stod(rows[1][3]), 10.0);
  // Robot 5's first row in trajectory.csv is the first sample at or after it joined.
  std::ifstream trajectory(dir / "run" / "trajectory.csv");
  double first = -1.0;
  for (std::string line; first < 0.0 && std::getline(trajectory, line);) {
    if (line.find(",5,") != std::string::npos && line.find(',') == line.find(",5,")) first = std::stod(line);
  }
  EXPECT_GE(first, joined - 1e-9);
  EXPECT_LT(first, joined + e.sim.sample_period);
}

// Smallest distance from any other robot to robot 0 after it fails (failure scenario).
double closest_to_failed_robot(const char* policy, unsigned seed) {
  const auto doc = testing::scenario_doc("printed_failure", {{"law", {{"failed_robots", policy}}},
                                                             {"sim", {{"model", "point-mass"}}},
                                                             {"robots", {{"placement", {{"seed", seed}}}}}});
  const Experiment e = load_experiment(doc);
  Simulation sim(e, std::make_unique<PointMassPlant>());
  double closest = 1e9;
  while (!sim.done()) {
    sim.step();
    if (sim.state().robots[0].active) continue;
    for (std::size_t i = 1; i < sim.state().robots.size(); ++i) {
      closest = std::min(closest, (sim.state().robots[i].q - sim.state().robots[0].q).norm());
    }
  }
  return closest;
}

TEST(Events, OthersKeepClearOfAFailedRobotOnlyWhenItIsAnObstacle) {
  // Measured with seed 2: 11.3 m as an obstacle; 0.73 m when it is left out of the law.
  EXPECT_GT(closest_to_failed_robot("obstacle", 2), 10.0);
  EXPECT_LT(closest_to_failed_robot("ignore", 2), 1.0);
}

// On the virtual feed a failed robot brakes to rest past the point where its agent stopped; it
// tracks nothing then, and the tracking error is the active robots' alone.
TEST(Events, AFailedRobotIsNotCountedInTheTrackingError) {
  const Experiment e = load_experiment(testing::scenario_doc(
      "hexagon", {{"events", nlohmann::json::parse(R"([{"time": 20, "type": "fail", "robot": 2}])")},
                  {"sim", {{"model", "bullet"}, {"duration", 30}}},
                  {"render", {{"enabled", false}}}}));
  Simulation sim(e);
  ASSERT_TRUE(sim.virtual_feed());
  while (!sim.done()) sim.step();
  const auto& s = sim.state();
  ASSERT_FALSE(s.robots[2].active);
  const double failed_off = (s.robots[2].q - s.agents[2].q).norm();
  double active_max = 0.0;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (s.robots[i].active) active_max = std::max(active_max, (s.robots[i].q - s.agents[i].q).norm());
  }
  EXPECT_GT(failed_off, active_max);  // so counting it would change the figure
  EXPECT_DOUBLE_EQ(sim.sample().tracking_error_max, active_max);
}

TEST(Goal, AMovingGoalIsFollowed) {
  nlohmann::json doc = base(200);
  doc["goal"] = {{"position", {0, 0}}, {"velocity", {0.5, 0.25}}};
  const Experiment e = load_experiment(doc);
  Simulation sim(e, std::make_unique<PointMassPlant>());
  while (!sim.done()) sim.step();
  const Sample s = sim.sample();
  EXPECT_LT((s.goal - Eigen::Vector2d(100, 50)).norm(), 1e-6);
  EXPECT_LT((s.centre - s.goal).norm(), 1.0);
  EXPECT_LT((s.centroid - s.goal).norm(), 3.0);
}

}  // namespace
}  // namespace polyform
