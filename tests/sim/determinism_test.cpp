#include <gtest/gtest.h>

#include "support/scenario.hpp"

namespace polyform {
namespace {

TEST(Determinism, SameConfigAndSeedGiveByteIdenticalOutputs) {
  const auto doc = testing::scenario_doc(
      "printed_failure", {{"sim", {{"model", "point-mass"}, {"duration", 60}}}, {"render", {{"enabled", false}}}});
  const auto a = testing::temp_dir("det-a");
  const auto b = testing::temp_dir("det-b");
  testing::run_doc(doc, a / "out");
  testing::run_doc(doc, b / "out");
  for (const char* file : {"trajectory.csv", "timeseries.csv", "config.resolved.json"}) {
    const std::string x = testing::read_file(a / "out" / file);
    EXPECT_GT(x.size(), 100U) << file;
    EXPECT_EQ(x, testing::read_file(b / "out" / file)) << file;
  }
  // A different seed gives a different run (the comparison above can fail).
  auto other = doc;
  other["robots"]["placement"]["seed"] = 2;
  testing::run_doc(other, b / "out");
  EXPECT_NE(testing::read_file(a / "out" / "trajectory.csv"), testing::read_file(b / "out" / "trajectory.csv"));
}

TEST(Determinism, BulletRunsAreByteIdenticalToo) {
  const auto doc = testing::scenario_doc(
      "printed_obstacle", {{"sim", {{"model", "bullet"}, {"duration", 30}}}, {"render", {{"enabled", false}}}});
  const auto a = testing::temp_dir("det-bullet-a");
  const auto b = testing::temp_dir("det-bullet-b");
  testing::run_doc(doc, a / "out");
  testing::run_doc(doc, b / "out");
  for (const char* file : {"trajectory.csv", "timeseries.csv", "contacts.csv"}) {
    EXPECT_EQ(testing::read_file(a / "out" / file), testing::read_file(b / "out" / file)) << file;
  }
  const std::string traj = testing::read_file(a / "out" / "trajectory.csv");
  EXPECT_EQ(traj.substr(0, traj.find('\n')), "t,robot,x,y,theta,vx,vy,active,ux,uy,tau_left,tau_right,xi");
}

TEST(Outputs, ColumnsAndMetricsContract) {
  const auto doc = testing::scenario_doc(
      "printed_hexagon", {{"sim", {{"model", "point-mass"}, {"duration", 5}}}, {"render", {{"enabled", false}}}});
  const auto dir = testing::temp_dir("contract") / "out";
  const auto m = testing::run_doc(doc, dir);
  const std::string traj = testing::read_file(dir / "trajectory.csv");
  EXPECT_EQ(traj.substr(0, traj.find('\n')), "t,robot,x,y,theta,vx,vy,active,ux,uy");
  const std::string ts = testing::read_file(dir / "timeseries.csv");
  EXPECT_EQ(ts.rfind("t,polygon_error,min_robot_distance,min_obstacle_clearance,energy,centre_x,centre_y", 0), 0U);
  // 5 s at 0.1 s: 51 samples, 6 rows each, plus the header.
  EXPECT_EQ(std::count(traj.begin(), traj.end(), '\n'), 51 * 6 + 1);
  for (const char* key : {"polygon_error_final", "formation_time_s", "shape_final", "min_robot_distance_m",
                          "min_obstacle_clearance_m", "goal_error_m", "sim_time_s", "wall_time_s", "steps"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(m["steps"], 300);
  EXPECT_DOUBLE_EQ(m["sim_time_s"].get<double>(), 5.0);
  const auto resolved = read_json_file((dir / "config.resolved.json").string());
  EXPECT_EQ(resolved["law"]["k_f1"], 6.1317);
  EXPECT_EQ(resolved["sim"]["duration"], 5);
  EXPECT_FALSE(std::filesystem::exists(dir.string() + ".partial"));
}

}  // namespace
}  // namespace polyform
