// law.gamma_route: a robot whose place on the ring lies straight behind an obstacle. The
// printed pull holds it there (the local minimum of potential fields); the pull around the
// obstacles brings it to its place.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/scenario.hpp"

namespace polyform {
namespace {

// configs/obstacle.json's law and plan; five robots on their hexagon around the goal at the
// origin, the sixth 45 m out on the x axis with an obstacle (33, 0) r 4 between it and its
// vertex (20, 0).
nlohmann::json behind_the_obstacle(const char* model, const char* route) {
  nlohmann::json poses = nlohmann::json::array();
  for (int k = 1; k <= 5; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    poses.push_back({20.0 * std::cos(a), 20.0 * std::sin(a)});
  }
  poses.push_back({45.0, 0.0});
  nlohmann::json doc = testing::scenario_doc("obstacle", {{"goal", {{"position", {0.0, 0.0}}}},
                                                          {"centre", {{"init", "goal"}}},
                                                          {"sim", {{"model", model}, {"duration", 60}}},
                                                          {"render", {{"enabled", false}}},
                                                          {"law", {{"gamma_route", route}, {"route_clearance", 8.5}}}});
  doc["robots"]["placement"] = {{"kind", "explicit"}, {"poses", poses}};
  doc["obstacles"] = {{{"centre", {33.0, 0.0}}, {"radius", 4.0}}};
  return doc;
}

TEST(ObstacleRouteScenario, TheRobotBehindTheObstacleIsHeldByThePrintedPullAndGoesAroundWithTheRoute) {
  const auto dir = testing::temp_dir("obstacle-route");
  for (const char* model : {"point-mass", "bullet"}) {
    const auto held = testing::run_doc(behind_the_obstacle(model, "straight"), dir / "held");
    EXPECT_EQ(held["shape_final"], "4+2") << model;  // five on the ring, one 8 m behind the obstacle
    EXPECT_GT(held["polygon_error_final"].get<double>(), 0.3) << model;
    const auto around = testing::run_doc(behind_the_obstacle(model, "around_obstacles"), dir / "around");
    EXPECT_EQ(around["shape_final"], "6+0") << model;
    EXPECT_LE(around["polygon_error_final"].get<double>(), 0.02) << model;
    EXPECT_LE(around["formation_time_s"].get<double>(), 40.0) << model;
    EXPECT_GE(around["min_obstacle_clearance_m"].get<double>(), 0.5) << model;
    EXPECT_GE(around["min_robot_distance_m"].get<double>(), 3.0) << model;
  }
}

}  // namespace
}  // namespace polyform
