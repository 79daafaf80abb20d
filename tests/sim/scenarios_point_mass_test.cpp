// The paper's four experiments on the ideal point-mass model, with its printed gains.
// These assert what the simulation does (measured; see docs/paper.md, "Results"), not what the
// paper reports: the literal law does not give the paper's figures.
#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <vector>

#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json point_mass(const std::string& name, unsigned seed = 1) {
  return testing::scenario_doc(name, {{"sim", {{"model", "point-mass"}}},
                                      {"render", {{"enabled", false}}},
                                      {"robots", {{"placement", {{"seed", seed}}}}}});
}

TEST(PaperScenariosPointMass, HexagonEndsAsPentagonWithOneRobotInside) {
  const auto m = testing::run_doc(point_mass("printed_hexagon"), testing::temp_dir("pm-hex") / "out");
  EXPECT_EQ(m["shape_final"], "5+1");
  EXPECT_NEAR(m["polygon_error_final"].get<double>(), 0.275, 0.01);
  EXPECT_TRUE(m["formation_time_s"].is_null());
  EXPECT_LT(m["goal_error_m"].get<double>(), 0.1);  // the group does reach the goal
  EXPECT_GT(m["min_robot_distance_m"].get<double>(), 3.0);
}

TEST(PaperScenariosPointMass, HexagonOverSeedsIsNeverRegular) {
  // Measured over seeds 1..8: seven end "5+1", seed 2 ends "6+0" but irregular (error 0.27).
  int five_plus_one = 0;
  int regular = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const auto m = testing::run_doc(point_mass("printed_hexagon", seed), testing::temp_dir("pm-hex-seeds") / "out");
    five_plus_one += m["shape_final"] == "5+1" ? 1 : 0;
    regular += m["polygon_error_final"].get<double>() < 0.05 ? 1 : 0;
  }
  EXPECT_EQ(five_plus_one, 7);
  EXPECT_EQ(regular, 0);
}

TEST(PaperScenariosPointMass, FifteenRobotsEndInTwoLayers) {
  const auto m = testing::run_doc(point_mass("printed_fifteen"), testing::temp_dir("pm-15") / "out");
  EXPECT_EQ(m["shape_final"], "10+5");
  EXPECT_NEAR(m["polygon_error_final"].get<double>(), 0.40, 0.02);
  EXPECT_TRUE(m["formation_time_s"].is_null());
  EXPECT_GT(m["min_robot_distance_m"].get<double>(), 3.0);
}

TEST(PaperScenariosPointMass, ObstacleIsEnteredByTheFormation) {
  const auto m = testing::run_doc(point_mass("printed_obstacle"), testing::temp_dir("pm-obs") / "out");
  // The centre point crosses the obstacle at several m/s; the bounded repulsion does not stop
  // the robots: measured 0.40 m inside the 5 m circle with seed 1 (up to 4 m over seeds 1..12).
  const double clearance = m["min_obstacle_clearance_m"].get<double>();
  EXPECT_LT(clearance, 0.0);
  EXPECT_GT(clearance, -1.0);
  EXPECT_EQ(m["shape_final"], "5+1");
}

TEST(PaperScenariosPointMass, AfterAFailureTheOthersDoNotFormARegularPentagon) {
  const auto dir = testing::temp_dir("pm-fail") / "out";
  const auto m = testing::run_doc(point_mass("printed_failure"), dir);
  EXPECT_EQ(m["active_robots_final"], 5);
  EXPECT_EQ(m["shape_final"], "4+1");
  EXPECT_GT(m["polygon_error_final"].get<double>(), 0.3);
  // The failed robot stays where it stopped at t = 40 s, inactive, to the end.
  std::istringstream traj(testing::read_file(dir / "trajectory.csv"));
  std::string line;
  std::getline(traj, line);                   // header
  std::vector<std::array<double, 4>> robot0;  // t, x, y, active
  while (std::getline(traj, line)) {
    std::istringstream row(line);
    std::vector<double> cells;
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    if (cells[1] == 0.0) robot0.push_back({cells[0], cells[2], cells[3], cells[7]});
  }
  ASSERT_EQ(robot0.size(), 1501U);
  const auto& at_fail = robot0[400];
  ASSERT_DOUBLE_EQ(at_fail[0], 40.0);
  EXPECT_EQ(robot0[399][3], 1.0);
  for (std::size_t k = 400; k < robot0.size(); ++k) {
    EXPECT_EQ(robot0[k][1], at_fail[1]);
    EXPECT_EQ(robot0[k][2], at_fail[2]);
    EXPECT_EQ(robot0[k][3], 0.0);
  }
}

}  // namespace
}  // namespace polyform
