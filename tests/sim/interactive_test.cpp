// Simulation::set_goal and Simulation::fail between steps (what the Python module calls) do
// exactly what the experiment's goal and fail events do.
#include <gtest/gtest.h>

#include <stdexcept>

#include "polyform/models/point_mass_plant.hpp"
#include "polyform/run/run.hpp"
#include "polyform/sim/simulation.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

void expect_same_states(const State& a, const State& b) {
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].q, b.robots[i].q) << "robot " << i;
    EXPECT_EQ(a.robots[i].p, b.robots[i].p) << "robot " << i;
    EXPECT_EQ(a.robots[i].theta, b.robots[i].theta) << "robot " << i;
    EXPECT_EQ(a.robots[i].active, b.robots[i].active) << "robot " << i;
  }
  EXPECT_EQ(a.centre.q_c, b.centre.q_c);
  EXPECT_EQ(a.goal, b.goal);
}

nlohmann::json point_mass(const char* config, double duration) {
  return testing::scenario_doc(
      config, {{"sim", {{"model", "point-mass"}, {"duration", duration}}}, {"render", {{"enabled", false}}}});
}

TEST(Interactive, SetGoalAtTheStartIsTheSameRunAsThatGoalInTheFile) {
  nlohmann::json doc = point_mass("hexagon", 30);
  const Experiment original = load_experiment(doc);
  doc["goal"]["position"] = {-40.0, 60.0};
  const Experiment moved = load_experiment(doc);
  Simulation a(original);
  Simulation b(moved);
  a.set_goal({-40.0, 60.0});
  EXPECT_EQ(a.state().goal, Eigen::Vector2d(-40.0, 60.0));
  while (!a.done()) {
    a.step();
    b.step();
  }
  expect_same_states(a.state(), b.state());
}

TEST(Interactive, SetGoalMidRunTurnsTheGroupAround) {
  const Experiment e = load_experiment(point_mass("hexagon", 200));
  Simulation sim(e);
  while (sim.state().t < 60.0 - 1e-9) sim.step();
  const Eigen::Vector2d back{-90.0, -90.0};  // where the robots started
  sim.set_goal(back);
  EXPECT_EQ(sim.state().goal, back);
  while (!sim.done()) sim.step();
  EXPECT_EQ(sim.state().goal, back);
  const Sample s = sim.sample();
  // Measured: the hexagon forms around the new goal, centroid about 0.2 m from it at 200 s.
  EXPECT_LT((s.centroid - back).norm(), 0.5);
  EXPECT_EQ(s.shape, "6+0");
  EXPECT_LT(s.polygon_error, 0.01);
}

TEST(Interactive, FailNowIsTheSameRunAsAFailEventAtThisTime) {
  for (const char* model : {"point-mass", "bullet"}) {
    nlohmann::json doc = point_mass("hexagon", 50);
    doc["sim"]["model"] = model;
    const Experiment plain = load_experiment(doc);
    doc["events"] = nlohmann::json::parse(R"([{"time": 20, "type": "fail", "robot": 2}])");
    const Experiment with_event = load_experiment(doc);
    Simulation a(plain);
    Simulation b(with_event);
    while (a.state().t < 20.0 - 1e-9) {
      a.step();
      b.step();
    }
    a.fail(2);
    EXPECT_FALSE(a.state().robots[2].active) << model;
    expect_same_states(a.state(), b.state());
    while (!a.done()) {
      a.step();
      b.step();
    }
    expect_same_states(a.state(), b.state());
    EXPECT_EQ(a.sample().active, 5) << model;
  }
}

TEST(Interactive, FailRefusesUnknownAndFailedRobots) {
  const Experiment e = load_experiment(point_mass("hexagon", 10));
  Simulation sim(e);
  EXPECT_THROW(sim.fail(6), std::out_of_range);
  EXPECT_THROW(sim.fail(-1), std::out_of_range);
  sim.fail(0);
  EXPECT_THROW(sim.fail(0), std::invalid_argument);
}

}  // namespace
}  // namespace polyform
