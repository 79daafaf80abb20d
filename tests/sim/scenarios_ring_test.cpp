// The ring option with the gain rule's law and plan (configs/hexagon.json,
// fifteen.json, obstacle.json, failure.json; not the paper's printed law, which
// scenarios_point_mass_test.cpp and scenarios_bullet_test.cpp keep asserting) on a fixed set of
// seeds: a regular polygon of the requested side, no robots closer than their 3 m start, clear
// of obstacles, re-formed after a failure. The 100-start figures are in docs/REPRODUCTION.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json with(const std::string& config, const std::string& model, unsigned seed,
                    const std::string& feed = "virtual") {
  return testing::scenario_doc(config, {{"sim", {{"model", model}}},
                                        {"physics", {{"feed", feed}}},
                                        {"render", {{"enabled", false}}},
                                        {"robots", {{"placement", {{"seed", seed}}}}}});
}

nlohmann::json run(const nlohmann::json& doc, const std::string& label) {
  return testing::run_doc(doc, testing::temp_dir(label) / "out");
}

// The final shape: one regular polygon of `n` robots with side 20 m (within 2 %).
void expect_regular(const nlohmann::json& m, int n, const std::string& what) {
  EXPECT_EQ(m["shape_final"], std::to_string(n) + "+0") << what;
  EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02) << what;
  EXPECT_NEAR(m["polygon_side_final_m"].get<double>(), 20.0, 0.02 * 20.0) << what;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(RingScenarios, HexagonFormsFromTenStarts) {
  std::vector<double> times;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto m = run(with("hexagon", "point-mass", seed), "ring-hex");
    const std::string what = "seed " + std::to_string(seed);
    expect_regular(m, 6, what);
    EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0) << what;
    times.push_back(m["formation_time_s"].get<double>());
  }
  EXPECT_LE(median(times), 30.0);  // the paper's figure; measured 20.7 s for seeds 1-10
}

TEST(RingScenarios, FifteenRobotsFormOneRegular15Gon) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto m = run(with("fifteen", "point-mass", seed), "ring-15");
    const std::string what = "seed " + std::to_string(seed);
    expect_regular(m, 15, what);
    EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0) << what;
  }
}

TEST(RingScenarios, ObstacleLayoutsArePassedWithClearanceAndTheHexagonReforms) {
  const std::vector<nlohmann::json> layouts = {
      nlohmann::json::parse(R"([{"centre": [0, 10], "radius": 10}])"),
      nlohmann::json::parse(R"([{"centre": [-20, -30], "radius": 6}, {"centre": [30, 20], "radius": 8}])"),
      nlohmann::json::parse(
          R"([{"centre": [-40, -35], "radius": 5}, {"centre": [0, 10], "radius": 7}, {"centre": [40, 45], "radius": 5}])")};
  for (const auto& layout : layouts) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      nlohmann::json doc = with("obstacle", "point-mass", seed);
      doc["obstacles"] = layout;
      const auto m = run(doc, "ring-obs");
      const std::string what = layout.dump() + " seed " + std::to_string(seed);
      expect_regular(m, 6, what);
      EXPECT_GE(m["min_obstacle_clearance_m"].get<double>(), 0.5) << what;
      EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0) << what;
    }
  }
}

TEST(RingScenarios, SurvivorsOfAFailureFormARegularPentagonOfTheSameSide) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    nlohmann::json doc = with("failure", "point-mass", seed);
    doc["events"][0]["robot"] = static_cast<int>(seed % 6);  // a different robot fails each time
    const auto m = run(doc, "ring-fail");
    expect_regular(m, 5, "seed " + std::to_string(seed));
  }
}

TEST(RingScenarios, PhysicalRobotsFormTheHexagonWithoutContactsOnBothFeeds) {
  for (const char* feed : {"virtual", "measured"}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const auto m = run(with("hexagon", "bullet", seed, feed), "ring-bullet");
      const std::string what = std::string(feed) + " seed " + std::to_string(seed);
      expect_regular(m, 6, what);
      EXPECT_EQ(m["robot_contacts"], 0) << what;
    }
  }
}

TEST(RingScenarios, PhysicalRobotsPassTheObstacleClearOfItsFootprint) {
  const auto m = run(with("obstacle", "bullet", 1), "ring-bullet-obs");
  expect_regular(m, 6, "obstacle");
  EXPECT_EQ(m["robot_contacts"], 0);
  EXPECT_EQ(m["obstacle_contacts"], 0);
  EXPECT_GE(m["min_obstacle_clearance_m"].get<double>(), 0.5);  // counted from the footprint
}

TEST(RingScenarios, AligningFirstKeepsTheHexagonsRobotsNearTheirAgents) {
  // plan.align_time: the robots turn in place toward their agents' first command before the plan
  // moves; without it they start at rest facing the goal while the ring pulls their agents
  // sideways, which a differential-drive robot cannot follow from rest.
  // With the paper's double-integrator agents; unicycle agents (the shipped plan) turn on the
  // spot themselves and need no alignment (measured 0.17 m without it).
  nlohmann::json doc = with("hexagon", "bullet", 1);
  doc["sim"]["duration"] = 40;
  doc["plan"]["agents"] = "point";
  const auto aligned = run(doc, "ring-track");
  doc["plan"]["align_time"] = 0;
  const auto unaligned = run(doc, "ring-track-0");
  EXPECT_LT(aligned["tracking_error_max_m"].get<double>(), 1.0);    // measured 0.43 m
  EXPECT_GT(unaligned["tracking_error_max_m"].get<double>(), 5.0);  // measured 9.8 m
}

TEST(RingScenarios, UnicycleAgentsKeepTheRobotsNearTheirAgents) {
  // plan.agents: the paper's double-integrator agents reverse on the spot and move sideways as
  // the ring forms around the departing centre point, which a differential-drive robot cannot
  // follow; unicycle agents move only as it can. The same plan otherwise, on seeds 3, 11 and 12
  // (where the point agents' lag was largest with the full model at 240 Hz; at the defaults the
  // largest of 1-12 are seeds 5, 12 and 3, 8.7, 5.6 and 3.6 m). Measured: unicycle 0.26, 0.27,
  // 0.22 m; point 3.63, 2.25, 5.63 m; both regular without contacts.
  for (unsigned seed : {3U, 11U, 12U}) {
    nlohmann::json doc = with("hexagon", "bullet", seed);
    doc["plan"]["agents"] = "unicycle";
    const auto unicycle = run(doc, "ring-unicycle");
    doc["plan"]["agents"] = "point";
    const auto point = run(doc, "ring-point");
    const std::string what = "seed " + std::to_string(seed);
    for (const auto* m : {&unicycle, &point}) {
      expect_regular(*m, 6, what);
      EXPECT_EQ((*m)["robot_contacts"], 0) << what;
    }
    EXPECT_LT(unicycle["tracking_error_max_m"].get<double>(), 0.5) << what;
    EXPECT_GT(point["tracking_error_max_m"].get<double>(), 1.5) << what;
  }
}

}  // namespace
}  // namespace polyform
