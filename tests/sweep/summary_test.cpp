// The summary files from run records: columns, quoting, per-combination statistics.
#include "polyform/sweep/summary.hpp"
#include "polyform/sweep/sweep_dir.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "sweep/sweep_support.hpp"

namespace polyform::sweep {
namespace {

using nlohmann::json;

// Issue 24, defect 10: a metrics.json of `{}` counted as a complete run (resume never redid it).
TEST(SweepSummary, ARunIsCompleteOnlyWithTheMetricsARunWrites) {
  const auto dir = testing::temp_dir("sweep-dir-complete");
  const SweepDir sweep_dir(dir);
  auto metrics = [&](const std::string& id, const std::string& text) {
    std::filesystem::create_directories(sweep_dir.run_dir(id));
    testing::write_text(sweep_dir.run_dir(id) / "metrics.json", text);
  };
  metrics("0000", "{}");
  metrics("0001", R"({"steps": "6000", "sim_time_s": 100})");
  metrics("0002", R"({"steps": 6000, "sim_time_s": 100, "shape_final": "6+0", "model": "bullet"})");
  // Text where a run writes numbers, or a nested value: not a run's file, so not copied into summary.csv.
  metrics("0003", R"({"steps": 6000, "sim_time_s": 100, "formation_time_s": "soon"})");
  metrics("0004", R"({"steps": 6000, "sim_time_s": 100, "min_robot_distance_m": [3]})");
  EXPECT_EQ(sweep_dir.read("0000").status, RunStatus::Missing);
  EXPECT_EQ(sweep_dir.read("0001").status, RunStatus::Missing);
  EXPECT_EQ(sweep_dir.read("0002").status, RunStatus::Ok);
  EXPECT_EQ(sweep_dir.read("0003").status, RunStatus::Missing);
  EXPECT_EQ(sweep_dir.read("0004").status, RunStatus::Missing);
  std::filesystem::remove_all(dir);
}

TEST(SweepSummary, PercentileInterpolatesBetweenRanks) {
  EXPECT_FALSE(percentile({}, 0.5).has_value());
  EXPECT_DOUBLE_EQ(*percentile({5.0}, 0.9), 5.0);
  EXPECT_DOUBLE_EQ(*percentile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(*percentile({1.0, 2.0, 3.0, 4.0}, 0.9), 3.7);  // numpy.percentile(..., 90)
  EXPECT_DOUBLE_EQ(*percentile({1.0, 2.0, 3.0}, 1.0), 3.0);
}

TEST(SweepSummary, CsvFieldsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
}

// Two combinations (k_c1) of three seeds; records made up to exercise every statistic.
struct Fixture {
  Sweep sweep;
  std::vector<RunRecord> records;
  SweepDigest digest;
};

Fixture fixture() {
  const json doc = {
      {"base", testing::scenario_doc("printed_hexagon")}, {"seeds", {1, 2, 3}}, {"axes", {{"/law/k_c1", {0.2, 1.0}}}}};
  Fixture f{load_sweep(doc, ""), {}, {}};
  auto ok = [](json formation, double dist, json clearance, json contacts, double goal) {
    RunRecord r;
    r.status = RunStatus::Ok;
    r.metrics = {{"formation_time_s", formation},
                 {"min_robot_distance_m", dist},
                 {"min_obstacle_clearance_m", clearance},
                 {"robot_contacts", contacts},
                 {"obstacle_contacts", contacts},
                 {"goal_error_m", goal},
                 {"shape_final", "6+0"},
                 {"wall_time_s", 0.5},
                 {"nested", {{"ignored", 1}}}};
    r.wall_time_s = 0.5;
    return r;
  };
  RunRecord failed;
  failed.status = RunStatus::Failed;
  failed.message = "robot 0 has a non-finite state, at t = 1 s";
  failed.wall_time_s = 0.1;
  f.records = {ok(10.0, 3.0, nullptr, nullptr, 0.1),
               ok(nullptr, 2.0, nullptr, nullptr, 0.3),
               failed,
               ok(20.0, 4.0, -0.5, 2, 0.2),
               ok(30.0, 1.5, 0.7, 1, 0.4),
               RunRecord{}};
  for (const RunRecord& r : f.records) f.digest.add(r);
  return f;
}

TEST(SweepSummary, GroupStatistics) {
  const Fixture f = fixture();
  const auto g = group_stats(f.sweep, f.digest.runs);
  ASSERT_EQ(g.size(), 2U);
  EXPECT_EQ(g[0].runs, 3U);
  EXPECT_EQ(g[0].ok, 2U);
  EXPECT_EQ(g[0].failed, 1U);
  EXPECT_EQ(g[0].formed, 1U);
  EXPECT_DOUBLE_EQ(*g[0].formed_fraction, 1.0 / 3.0);  // a failed run did not form
  EXPECT_DOUBLE_EQ(*g[0].formation_time_median, 10.0);
  EXPECT_DOUBLE_EQ(*g[0].min_robot_distance, 2.0);
  EXPECT_FALSE(g[0].min_obstacle_clearance.has_value());
  EXPECT_FALSE(g[0].robot_contacts.has_value());
  EXPECT_DOUBLE_EQ(*g[0].goal_error_median, 0.2);
  EXPECT_EQ(g[1].missing, 1U);
  EXPECT_DOUBLE_EQ(*g[1].formed_fraction, 1.0);
  EXPECT_DOUBLE_EQ(*g[1].formation_time_median, 25.0);
  EXPECT_DOUBLE_EQ(*g[1].formation_time_p90, 29.0);
  EXPECT_DOUBLE_EQ(*g[1].min_robot_distance, 1.5);
  EXPECT_DOUBLE_EQ(*g[1].min_obstacle_clearance, -0.5);
  EXPECT_EQ(*g[1].robot_contacts, 3);
  EXPECT_EQ(*g[1].obstacle_contacts, 3);
}

TEST(SweepSummary, CsvHasFixedColumnsAndNoWallTime) {
  const Fixture f = fixture();
  std::ostringstream stream;
  summary_csv(
      f.sweep, f.digest.columns, [&](std::size_t i) { return f.records[i]; }, stream);
  const std::string csv = stream.str();
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header,
            "run_id,/law/k_c1,seed,status,message,formation_time_s,goal_error_m,min_obstacle_clearance_m,"
            "min_robot_distance_m,obstacle_contacts,robot_contacts,shape_final");
  EXPECT_NE(csv.find("\n0001,0.2,2,ok,,,0.3,,2.0,,,6+0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0002,0.2,3,failed,\"robot 0 has a non-finite state, at t = 1 s\",,,,,,,\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n0005,1.0,3,missing,,,,,,,,\n"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("wall_time"), std::string::npos);
  EXPECT_EQ(timings_csv(f.sweep, f.digest.runs),
            "run_id,status,wall_time_s\n0000,ok,0.5\n0001,ok,0.5\n0002,failed,0.1\n0003,ok,0.5\n0004,ok,0.5\n"
            "0005,missing,\n");

  const json j = summary_json(f.sweep, f.digest.runs);
  EXPECT_EQ(j["ok"], 4);
  EXPECT_EQ(j["missing"], json({"0005"}));
  EXPECT_EQ(j["failed"][0]["id"], "0002");
  EXPECT_EQ(j["groups"][1]["values"]["/law/k_c1"], 1.0);
  EXPECT_EQ(j["groups"][1]["formation_time_p90_s"], 29.0);
  const std::string table = summary_table(f.sweep, f.digest.runs);
  EXPECT_NE(table.find("| 0.2 | 3 | 1 | 0.33 (1/3) | 10.0 / 10.0 | 2.00 | - | - / - | 0.200 |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| 1.0 | 2 of 3 | 0 | 1.00 (2/2) | 25.0 / 29.0 | 1.50 | -0.50 | 3 / 3 | 0.300 |"),
            std::string::npos)
      << table;
}

}  // namespace
}  // namespace polyform::sweep
