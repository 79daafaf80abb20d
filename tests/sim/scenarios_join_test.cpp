// configs/join.json: a sixth robot joins a formed pentagon (law of paper_result_hexagon, not the
// paper's printed gains).
#include <gtest/gtest.h>

#include <sstream>

#include "support/scenario.hpp"

namespace polyform {
namespace {

// The timeseries row at time t (as written, e.g. "79.9").
std::string row_at(const std::string& timeseries, const std::string& t) {
  std::istringstream in(timeseries);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(t + ",", 0) == 0) return line;
  }
  return {};
}

TEST(JoinScenario, PentagonBecomesAHexagonOnPointMasses) {
  const auto dir = testing::temp_dir("join-pm") / "out";
  const auto m = testing::run_doc(
      testing::scenario_doc("join", {{"sim", {{"model", "point-mass"}}}, {"render", {{"enabled", false}}}}), dir);
  const std::string ts = testing::read_file(dir / "timeseries.csv");
  EXPECT_NE(row_at(ts, "79.9").find(",5,5+0,"), std::string::npos) << row_at(ts, "79.9");  // formed pentagon
  EXPECT_NE(row_at(ts, "80").find(",6,1+5,"), std::string::npos) << row_at(ts, "80");      // the newcomer, far out
  EXPECT_EQ(m["shape_final"], "6+0");
  EXPECT_LT(m["polygon_error_final"].get<double>(), 0.001);
  EXPECT_NEAR(m["formation_time_s"].get<double>(), 111.2, 1.0);  // 31 s after the join
}

TEST(JoinScenario, OnPhysicalRobotsTheHexagonIsBarelyFormedAt200s) {
  const auto dir = testing::temp_dir("join-bullet") / "out";
  const auto m = testing::run_doc(testing::scenario_doc("join", {{"render", {{"enabled", false}}}}), dir);
  EXPECT_EQ(m["shape_final"], "6+0");
  // Measured 0.0510 at the default physics (0.0566 with the full model at 240 Hz and the velocity
  // turned but not extrapolated to the sampling instant, 0.0619 with it as Bullet stores it).
  EXPECT_NEAR(m["polygon_error_final"].get<double>(), 0.051, 0.005);
  EXPECT_EQ(m["robot_contacts"], 0);
  // Before the join the robots sit on their ideal agents (7.4e-5 m). The re-forming after it
  // asks for slow moves of a metre or so from near rest, which the nonholonomic robots do not
  // track: they circle their agents, still 1.58 m off at t = 150 s (0.54-1.63 m from 120 s on;
  // 1.61 m and 0.59-1.63 m with the full model at 240 Hz before the sensing's extrapolation).
  const std::string ts = testing::read_file(dir / "timeseries.csv");
  auto tracking_at = [&](const std::string& t) {
    const std::string row = row_at(ts, t);
    return std::stod(row.substr(row.rfind(',') + 1));
  };
  EXPECT_LT(tracking_at("79.9"), 1e-3);
  EXPECT_NEAR(tracking_at("150"), 1.61, 0.1);
}

}  // namespace
}  // namespace polyform
