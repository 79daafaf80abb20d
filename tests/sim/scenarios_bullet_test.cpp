// The paper's experiments on physical robots (Bullet, DFL, wheel torques): what the physics
// does, measured. Default feed "virtual": the law runs on ideal agents that the robots track,
// so tracking_error_* is how far each robot's path deviates from the point-mass model's.
#include <gtest/gtest.h>

#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json bullet(const std::string& name, const char* feed = "virtual") {
  const auto doc = testing::scenario_doc(
      name, {{"sim", {{"model", "bullet"}}}, {"physics", {{"feed", feed}}}, {"render", {{"enabled", false}}}});
  return testing::run_doc(doc, testing::temp_dir("bullet-" + name) / "out");
}

double num(const nlohmann::json& m, const char* key) { return m[key].get<double>(); }

TEST(PaperScenariosBullet, HexagonEndsAsOnPointMassesWithoutContacts) {
  const auto m = bullet("printed_hexagon");
  EXPECT_EQ(m["model"], "bullet");
  EXPECT_EQ(m["shape_final"], "5+1");
  EXPECT_NEAR(num(m, "polygon_error_final"), 0.275, 0.01);
  EXPECT_EQ(m["robot_contacts"], 0);
  EXPECT_EQ(m["obstacle_contacts"], 0);
  EXPECT_LT(num(m, "goal_error_m"), 0.2);
  // The ideal agents accelerate at ~5 g at the start; the robots (capped at 3.9 m/s^2 by their
  // motors and traction) fall behind by up to 18.6 m, RMS 2.3 m over the run, then catch up.
  EXPECT_NEAR(num(m, "tracking_error_max_m"), 18.6, 1.0);
  EXPECT_NEAR(num(m, "tracking_error_rms_m"), 2.34, 0.2);
}

TEST(PaperScenariosBullet, FifteenRobotsEndInTwoLayersWithoutContacts) {
  const auto m = bullet("printed_fifteen");
  EXPECT_EQ(m["shape_final"], "10+5");
  EXPECT_NEAR(num(m, "polygon_error_final"), 0.407, 0.02);
  EXPECT_EQ(m["robot_contacts"], 0);
  EXPECT_GT(num(m, "min_robot_distance_m"), 3.0);
}

TEST(PaperScenariosBullet, RobotsHitTheObstacle) {
  const auto m = bullet("printed_obstacle");
  // Bodies (footprint radius 1.39 m) reach 0.53 m into the 5 m cylinder: one contact (likewise,
  // 0.54 m in, with the velocity read as Bullet stores it, physics.velocity_sensing "step").
  EXPECT_LT(num(m, "min_obstacle_clearance_m"), 0.0);
  EXPECT_GE(m["obstacle_contacts"].get<int>(), 1);
  EXPECT_EQ(m["robot_contacts"], 0);
  EXPECT_EQ(m["shape_final"], "5+1");
}

TEST(PaperScenariosBullet, FailureLeavesFourPlusOne) {
  const auto m = bullet("printed_failure");
  EXPECT_EQ(m["active_robots_final"], 5);
  EXPECT_EQ(m["shape_final"], "4+1");
  EXPECT_GT(num(m, "polygon_error_final"), 0.3);
  EXPECT_EQ(m["robot_contacts"], 0);
}

TEST(PaperScenariosBullet, MeasuredFeedHexagonIsIrregularAndOffTheGoal) {
  const auto m = bullet("printed_hexagon", "measured");
  // As irregular as before robots at rest turned on the spot toward a command far off their
  // axis (measured 0.275; 0.273 and "6+0" before that change, at the former defaults, the full
  // model at 240 Hz): the shape's count of robots apart flips with so large an error.
  EXPECT_EQ(m["shape_final"], "5+1");
  EXPECT_NEAR(num(m, "polygon_error_final"), 0.278, 0.02);
  EXPECT_TRUE(m["formation_time_s"].is_null());
  EXPECT_EQ(m["robot_contacts"], 0);
  EXPECT_TRUE(m["tracking_error_max_m"].is_null());
}

TEST(PaperResultScenariosBullet, HexagonFormsOnPhysicalRobots) {
  for (const char* feed : {"virtual", "measured"}) {
    const auto m = bullet("paper_result_hexagon", feed);
    EXPECT_EQ(m["shape_final"], "6+0") << feed;
    EXPECT_LT(num(m, "polygon_error_final"), 0.05) << feed;
    EXPECT_LT(num(m, "formation_time_s"), 20.0) << feed;  // measured 10.2 s (virtual), 11.2 s (measured)
    EXPECT_EQ(m["robot_contacts"], 0) << feed;
  }
}

TEST(PaperResultScenariosBullet, ObstaclePassKeepsOutOfTheObstacleButTwoRobotsTouch) {
  const auto m = bullet("paper_result_obstacle");
  EXPECT_GT(num(m, "min_obstacle_clearance_m"), 0.0);
  EXPECT_EQ(m["obstacle_contacts"], 0);
  // Squeezed beside the obstacle (see the config's description): robots 3 and 4 touch at 14.9 s
  // (with the full model at 240 Hz, WorldSpec::full_model(), again at 16.1 s).
  EXPECT_EQ(m["robot_contacts"], 1);
  EXPECT_EQ(m["shape_final"], "6+0");
  // With the measured feed the same pass has no contact (measured: closest pair 3.16 m apart).
  const auto measured = bullet("paper_result_obstacle", "measured");
  EXPECT_EQ(measured["robot_contacts"], 0);
  EXPECT_GT(num(measured, "min_obstacle_clearance_m"), 0.0);
}

}  // namespace
}  // namespace polyform
