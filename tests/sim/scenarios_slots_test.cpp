// The slots law (law.name "slots", the textbook baseline) with the shipped configs' plan limits,
// barrier and robots (configs/hexagon.json, failure.json): on point masses and Bullet six robots
// form the regular hexagon of side 20 m in free space, and after a failure the five others are
// given the pentagon's slots and form it. Margins are over what was measured (in comments).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "polyform/formation/slots_law.hpp"
#include "polyform/sim/simulation.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json slots(const std::string& config, const std::string& model, unsigned seed,
                     const std::string& feed = "virtual") {
  return testing::scenario_doc(config, {{"law", {{"name", "slots"}}},
                                        {"sim", {{"model", model}}},
                                        {"physics", {{"feed", feed}}},
                                        {"render", {{"enabled", false}}},
                                        {"robots", {{"placement", {{"seed", seed}}}}}});
}

nlohmann::json run(const nlohmann::json& doc, const std::string& label) {
  return testing::run_doc(doc, testing::temp_dir(label) / "out");
}

void expect_regular(const nlohmann::json& m, int n, double error, const std::string& what) {
  EXPECT_EQ(m["shape_final"], std::to_string(n) + "+0") << what;
  EXPECT_LE(m["polygon_error_final"].get<double>(), error) << what;
  EXPECT_NEAR(m["polygon_side_final_m"].get<double>(), 20.0, 20.0 * error) << what;
}

TEST(SlotsScenarios, SixPointMassesFormTheHexagonInFreeSpace) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto m = run(slots("hexagon", "point-mass", seed), "slots-hex");
    const std::string what = "seed " + std::to_string(seed);
    expect_regular(m, 6, 1e-9, what);                                 // measured 3e-15 .. 1e-15: exact at rest
    EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0) << what;  // 3.08 m (seed 3), the 3 m start
    EXPECT_LE(m["formation_time_s"].get<double>(), 15.0) << what;     // 6.3 .. 11.7 s
  }
}

TEST(SlotsScenarios, SixBulletRobotsFormTheHexagonInFreeSpace) {
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const std::string what = "seed " + std::to_string(seed);
    const auto m = run(slots("hexagon", "bullet", seed), "slots-hex-bullet");
    expect_regular(m, 6, 1e-4, what);  // measured 1.03e-5, 1.55e-5 (seed 3: 1.31e-5)
    EXPECT_EQ(m["robot_contacts"].get<int>(), 0) << what;
    EXPECT_LE(m["formation_time_s"].get<double>(), 15.0) << what;  // 6.6, 7.8 s
    // The measured feed: the law reads the robots themselves.
    const auto measured = run(slots("hexagon", "bullet", seed, "measured"), "slots-hex-measured");
    expect_regular(measured, 6, 1e-3, what + " measured");  // 1.9e-4, 3.0e-6 (seed 3: 4.0e-6)
    EXPECT_EQ(measured["robot_contacts"].get<int>(), 0) << what;
  }
}

TEST(SlotsScenarios, AFailureAssignsThePentagonsSlotsAndItForms) {
  // Robot 0 fails at t = 40 s, on the way: the five others are given the pentagon's slots.
  const Experiment e = load_experiment(slots("failure", "point-mass", 1));
  Simulation sim(e);
  auto& law = dynamic_cast<SlotsLaw&>(sim.law());
  while (sim.state().t < 39.0) sim.step();
  EXPECT_EQ(law.assignments(), 1);
  while (!sim.done()) sim.step();
  EXPECT_EQ(law.assignments(), 2);
  EXPECT_EQ(law.assignment().size(), 5U);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const std::string what = "seed " + std::to_string(seed);
    const auto m = run(slots("failure", "point-mass", seed), "slots-fail");
    expect_regular(m, 5, 1e-9, what);
    EXPECT_LE(m["formation_time_s"].get<double>(), 70.0) << what;  // 47.3, 52.6, 47.2 s (the failure at 40 s)
  }
  const auto bullet = run(slots("failure", "bullet", 1), "slots-fail-bullet");
  expect_regular(bullet, 5, 1e-4, "bullet");  // measured 1.6e-5
  EXPECT_EQ(bullet["robot_contacts"].get<int>(), 0);
}

TEST(SlotsScenarios, AJoinAssignsTheHexagonsSlotsAndItForms) {
  // configs/join.json: five robots, a sixth joins at (40, 40) at t = 80 s.
  const Experiment e = load_experiment(slots("join", "point-mass", 1));
  Simulation sim(e);
  auto& law = dynamic_cast<SlotsLaw&>(sim.law());
  while (!sim.done()) sim.step();
  EXPECT_EQ(law.assignments(), 2);
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const auto m = run(slots("join", "point-mass", seed), "slots-join");
    expect_regular(m, 6, 1e-9, "seed " + std::to_string(seed));  // measured exact, formed at 90.8 s
  }
}

TEST(SlotsScenarios, AFailureInFormationLeavesTheFailedRobotOnTheNewPolygonsWay) {
  // What the slots law does not do: its pentagon keeps the hexagon's orientation, and a robot
  // that fails on its vertex lies 3 m from a pentagon vertex. As an obstacle (d_beta 10 m) it
  // holds that slot's robot off (measured error 0.033); kept off by the barrier alone (6 m) it
  // does not, and the pentagon is exact (7e-14).
  nlohmann::json doc = slots("failure", "point-mass", 1);
  doc["law"]["failed_robots"] = "obstacle";  // configs/failure.json's is "neighbour"
  doc["sim"]["duration"] = 250;
  doc["events"] = nlohmann::json::parse(R"([{"type": "fail", "time": 130, "robot": 0}])");
  const auto as_obstacle = run(doc, "slots-late-obstacle");
  EXPECT_EQ(as_obstacle["shape_final"], "5+0");
  EXPECT_GE(as_obstacle["polygon_error_final"].get<double>(), 0.01);
  doc["law"]["failed_robots"] = "neighbour";
  const auto as_neighbour = run(doc, "slots-late-neighbour");
  expect_regular(as_neighbour, 5, 1e-9, "neighbour");
}

}  // namespace
}  // namespace polyform
