// configs/ring_hexagon.json and the gain rule's ring law for fifteen robots (law.gamma "ring",
// not the paper's printed law) on the point-mass model: a regular polygon of the requested side
// from random starts in the paper's placement box, robots never closer than their 3 m start.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "polyform/formation/gain_rule.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

// Side of the regular polygon fitted to the robots' last positions in trajectory.csv:
// 2 R sin(pi/N), R the mean distance to their centroid.
double final_side(const std::filesystem::path& dir) {
  std::istringstream traj(testing::read_file(dir / "trajectory.csv"));
  std::string line;
  std::getline(traj, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(traj, line)) {
    std::istringstream row(line);
    std::vector<double> cells;
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    rows.push_back(cells);
  }
  const double t_end = rows.back()[0];
  std::vector<Eigen::Vector2d> q;
  for (const auto& r : rows) {
    if (r[0] == t_end) q.emplace_back(r[2], r[3]);
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& x : q) c += x / static_cast<double>(q.size());
  double R = 0.0;
  for (const auto& x : q) R += (x - c).norm() / static_cast<double>(q.size());
  return 2.0 * R * std::sin(std::numbers::pi / static_cast<double>(q.size()));
}

nlohmann::json point_mass(nlohmann::json doc, unsigned seed) {
  doc.merge_patch({{"sim", {{"model", "point-mass"}}},
                   {"render", {{"enabled", false}}},
                   {"robots", {{"placement", {{"seed", seed}}}}}});
  return doc;
}

void expect_ring_polygon(const nlohmann::json& m, const std::filesystem::path& dir, int n, unsigned seed) {
  EXPECT_EQ(m["shape_final"], std::to_string(n) + "+0") << "seed " << seed;
  EXPECT_LT(m["polygon_error_final"].get<double>(), 0.02) << "seed " << seed;
  EXPECT_NEAR(final_side(dir), 20.0, 0.02 * 20.0) << "seed " << seed;
  EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0) << "seed " << seed;
}

TEST(RingScenarios, HexagonOfSide20FormsWithin30s) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto dir = testing::temp_dir("ring-hexagon") / "out";
    const auto m = testing::run_doc(point_mass(testing::scenario_doc("ring_hexagon"), seed), dir);
    expect_ring_polygon(m, dir, 6, seed);
    EXPECT_LT(m["formation_time_s"].get<double>(), 30.0) << "seed " << seed;  // measured 6.8 ... 27.2 s
  }
}

TEST(RingScenarios, FifteenRobotsWithTheRuledGainsFormOneRing) {
  GainRequest rq;
  rq.robots = 15;
  rq.side = 20.0;
  const GainResult g = derive_gains(rq);
  ASSERT_TRUE(g.ok) << g.reason;
  Experiment e;
  e.law = g.law;
  nlohmann::json doc = testing::scenario_doc("ring_hexagon");
  doc["robots"]["count"] = 15;
  doc["law"] = to_json(e)["law"];
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const auto dir = testing::temp_dir("ring-fifteen") / "out";
    expect_ring_polygon(testing::run_doc(point_mass(doc, seed), dir), dir, 15, seed);
  }
}

}  // namespace
}  // namespace polyform
