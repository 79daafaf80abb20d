// configs/paper_result_*.json: settings (not the paper's printed gains; k_c1 x5, r = 40 m and
// obstacle/failure changes, see each description) under which the paper's four results hold on
// the ideal point-mass model. Measured over seeds 1-48 (and 49-96) when the configs were made;
// here seeds 1-8.
#include <gtest/gtest.h>

#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json run_seed(const std::string& name, unsigned seed) {
  const auto doc = testing::scenario_doc(name, {{"sim", {{"model", "point-mass"}}},
                                                {"render", {{"enabled", false}}},
                                                {"robots", {{"placement", {{"seed", seed}}}}}});
  return testing::run_doc(doc, testing::temp_dir("paper-result") / "out");
}

void expect_regular(const nlohmann::json& m, const std::string& shape, unsigned seed) {
  EXPECT_EQ(m["shape_final"], shape) << "seed " << seed;
  EXPECT_LT(m["polygon_error_final"].get<double>(), 0.05) << "seed " << seed;
  EXPECT_FALSE(m["formation_time_s"].is_null()) << "seed " << seed;
  EXPECT_LT(m["goal_error_m"].get<double>(), 0.1) << "seed " << seed;
}

TEST(PaperResultScenarios, HexagonFormsFromEveryStart) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const auto m = run_seed("paper_result_hexagon", seed);
    expect_regular(m, "6+0", seed);
    EXPECT_LT(m["formation_time_s"].get<double>(), 60.0);  // measured median 26.7 s over 48 seeds
  }
}

TEST(PaperResultScenarios, FifteenRobotsFormOneRing) {
  for (unsigned seed = 1; seed <= 8; ++seed) expect_regular(run_seed("paper_result_fifteen", seed), "15+0", seed);
}

TEST(PaperResultScenarios, SurvivorsOfAFailureFormARegularPentagon) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const auto m = run_seed("paper_result_failure", seed);
    expect_regular(m, "5+0", seed);
    EXPECT_EQ(m["active_robots_final"], 5);
  }
}

TEST(PaperResultScenarios, ObstacleIsNotEnteredAndTheHexagonReforms) {
  double closest_pair = 1e9;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const auto m = run_seed("paper_result_obstacle", seed);
    expect_regular(m, "6+0", seed);
    EXPECT_GT(m["min_obstacle_clearance_m"].get<double>(), 0.0) << "seed " << seed;
    closest_pair = std::min(closest_pair, m["min_robot_distance_m"].get<double>());
  }
  // But the pass is not collision-free between robots: squeezed beside the obstacle, pairs come
  // within 1 m of each other in 14 of 48 seeds; in seeds 1-8 the closest is 0.55 m (seed 7),
  // while the robots started at least 3 m apart.
  EXPECT_LT(closest_pair, 1.0);
  EXPECT_GT(closest_pair, 0.3);
}

}  // namespace
}  // namespace polyform
