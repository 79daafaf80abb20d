// `polyform new` as a user meets it: a whole experiment that validates, runs, and never
// overwrites or half-writes a file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "polyform/experiment/load.hpp"
#include "polyform/json/json_reader.hpp"
#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform {
namespace {

namespace fs = std::filesystem;
using testing::run_polyform;

// `polyform ARGS` in `cwd` with stdout alone (stderr dropped); appended piece by piece: GCC 12
// warns (-Wrestrict) on the one-line sum.
testing::ShellResult stdout_of(const std::string& args, const fs::path& cwd) {
  std::string cmd = "cd '";
  cmd += cwd.string();
  cmd += "' && '";
  cmd += POLYFORM_BINARY;
  cmd += "' ";
  cmd += args;
  cmd += " 2>/dev/null";
  return testing::run_shell(cmd);
}

// One robot of the hexagon `new --seed` writes fails: the event-grid cases below.
struct FailureCase {
  int seed;
  int robot;
  double time;  ///< s
};

// The hexagon `polyform new --robots 6 --side 20 --seed SEED` writes, on the measured feed, with
// c.robot failing at c.time and the run ending 60 s later; empty if `new` failed.
nlohmann::json hexagon_with_failure(const FailureCase& c, const fs::path& dir) {
  std::string args = "new --robots 6 --side 20 --seed ";
  args += std::to_string(c.seed);
  const auto made = stdout_of(args, dir);
  if (made.code != 0) return {};
  nlohmann::json doc = nlohmann::json::parse(made.output);
  doc["events"] = {{{"time", c.time}, {"type", "fail"}, {"robot", c.robot}}};
  doc["sim"]["duration"] = c.time + 60.0;
  doc["physics"] = {{"feed", "measured"}};
  doc["render"] = {{"enabled", false}};
  return doc;
}

TEST(NewCli, WritesAWholeExperimentWithTheLawAndThePlanOfGains) {
  const auto dir = testing::temp_dir("new-cli");
  const auto r = run_polyform("new --robots 7 --side 12 --obstacle 0,5,4 --goal 60,-40 --seed 5 --out seven.json", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote seven.json"), std::string::npos) << r.output;
  const Experiment e = load_experiment_file((dir / "seven.json").string());
  EXPECT_EQ(e.robots.count, 7);
  EXPECT_EQ(e.robots.placement.seed, 5U);
  EXPECT_EQ(e.goal.position, Eigen::Vector2d(60, -40));
  ASSERT_EQ(e.obstacles.size(), 1U);
  EXPECT_EQ(e.obstacles[0].radius, 4.0);
  EXPECT_EQ(e.plan, followable_plan());
  EXPECT_EQ(e.law.gamma, LawParams::Gamma::Ring);
  EXPECT_EQ(e.law.side, 12.0);
  EXPECT_EQ(e.sim.model, ModelKind::Bullet);
  EXPECT_EQ(e.tracking.feed, TrackingSpec::Feed::Measured);  // closed loop: no agent to lag behind
  const auto virtual_feed = stdout_of("new --robots 7 --side 12 --feed virtual", dir);
  ASSERT_EQ(virtual_feed.code, 0);
  EXPECT_EQ(nlohmann::json::parse(virtual_feed.output)["physics"]["feed"], "virtual");
  // The same law as `polyform gains` prints for that polygon.
  const auto gains = stdout_of("gains --robots 7 --side 12", dir);
  ASSERT_EQ(gains.code, 0);
  EXPECT_EQ(to_json(e)["law"], nlohmann::json::parse(gains.output)["law"]);
  // It runs (briefly, on point masses here; the bullet scenario tests run such files in full).
  const auto run = run_polyform("run seven.json --model point-mass --duration 5 --no-render --quiet --out out", dir);
  EXPECT_EQ(run.code, 0) << run.output;
}

// Polygons far smaller than the paper's, down to near the smallest diff_drive allows, as a user
// writes them with `polyform new`, on the physical robots with both feeds. Measured (seeds 21,
// 22): every run regular with the requested side, no contact, closest pair 3.22 m (9-gon of
// side 12 m) to 4.85 m; the virtual feed's worst tracking error 0.27 ... 0.42 m but 1.85 and
// 4.58 m for the hexagon of side 8 m from seeds 21 and 22 (small polygons are where the unicycle
// agents' robots still lag, docs/formation.md).
TEST(NewCli, TheRobotsFormTheSmallPolygonsItWrites) {
  const auto dir = testing::temp_dir("new-cli-small");
  struct Polygon {
    int n;
    double side;
  };
  for (const Polygon& p : {Polygon{4, 6.0}, Polygon{6, 8.0}, Polygon{9, 12.0}}) {
    std::string file = "n";  // appended piece by piece: GCC 12 warns (-Wrestrict) on the one-line sum
    file += std::to_string(p.n);
    file += ".json";
    std::string args = "new --robots ";
    args += std::to_string(p.n);
    args += " --side ";
    args += std::to_string(p.side);
    args += " --out ";
    args += file;
    const auto made = run_polyform(args, dir);
    ASSERT_EQ(made.code, 0) << made.output;
    nlohmann::json doc = read_json_file((dir / file).string());
    for (const char* feed : {"virtual", "measured"}) {
      for (int seed : {21, 22}) {
        doc["physics"] = {{"feed", feed}};
        doc["render"] = {{"enabled", false}};
        doc["robots"]["placement"]["seed"] = seed;
        const auto m = testing::run_doc(doc, dir / "out");
        std::string what = file;
        what += " ";
        what += feed;
        what += " seed ";
        what += std::to_string(seed);
        EXPECT_EQ(m["shape_final"], std::to_string(p.n) + "+0") << what;
        EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02) << what;
        EXPECT_NEAR(m["polygon_side_final_m"].get<double>(), p.side, 0.02 * p.side) << what;
        EXPECT_EQ(m["robot_contacts"], 0) << what;
        EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0) << what;
      }
    }
  }
}

// A gate of two posts (r 5) across the path at the origin, 0.6 of the ring's diameter wide
// (24 m between the posts for the hexagon of side 20 m): `new` writes the pull around the
// obstacles, and the robots pass and re-form on both feeds.
TEST(NewCli, TheRobotsPassAGateNarrowerThanTheRingAndReform) {
  const auto dir = testing::temp_dir("new-cli-gate");
  const auto made = run_polyform(
      "new --robots 6 --side 20 --obstacle 12.021,-12.021,5 --obstacle -12.021,12.021,5 --out gate.json", dir);
  ASSERT_EQ(made.code, 0) << made.output;
  nlohmann::json doc = read_json_file((dir / "gate.json").string());
  EXPECT_EQ(doc["law"]["gamma_route"], "around_obstacles");
  for (const char* feed : {"virtual", "measured"}) {
    for (int seed : {31, 32}) {
      doc["physics"] = {{"feed", feed}};
      doc["render"] = {{"enabled", false}};
      doc["robots"]["placement"]["seed"] = seed;
      const auto m = testing::run_doc(doc, dir / "out");
      std::string what = feed;
      what += " seed ";
      what += std::to_string(seed);
      EXPECT_EQ(m["shape_final"], "6+0") << what;
      EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02) << what;
      EXPECT_EQ(m["robot_contacts"], 0) << what;
      EXPECT_EQ(m["obstacle_contacts"], 0) << what;
      EXPECT_GE(m["min_obstacle_clearance_m"].get<double>(), 0.5) << what;
    }
  }
}

// Robot 2 of the hexagon `new` writes fails at 70 s, on the ring by then: `new` writes
// law.failed_robots "neighbour", so only the barrier keeps the others off it, and the pentagon
// is exact 60 s later on both feeds (measured: error 0.0006 ... 0.0034). As a beta obstacle (the
// paper's treatment) its reach holds the survivors off their places: error 0.045.
TEST(NewCli, AFailedRobotOnTheRingIsPassedAndThePentagonReforms) {
  const auto dir = testing::temp_dir("new-cli-fail");
  const auto made = run_polyform("new --robots 6 --side 20 --out fail.json", dir);
  ASSERT_EQ(made.code, 0) << made.output;
  nlohmann::json doc = read_json_file((dir / "fail.json").string());
  EXPECT_EQ(doc["law"]["failed_robots"], "neighbour");
  doc["events"] = nlohmann::json::parse(R"([{"time": 70, "type": "fail", "robot": 2}])");
  doc["sim"]["duration"] = 130.0;
  doc["render"] = {{"enabled", false}};
  for (int seed : {31, 33}) {
    doc["robots"]["placement"]["seed"] = seed;
    for (const char* feed : {"virtual", "measured"}) {
      doc["physics"] = {{"feed", feed}};
      const auto m = testing::run_doc(doc, dir / "out");
      std::string what = feed;
      what += " seed ";
      what += std::to_string(seed);
      EXPECT_EQ(m["shape_final"], "5+0") << what;
      EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02) << what;
      EXPECT_NEAR(m["polygon_side_final_m"].get<double>(), 20.0, 0.4) << what;
      EXPECT_EQ(m["robot_contacts"], 0) << what;
      EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0) << what;
    }
    nlohmann::json paper = doc;
    paper["physics"] = {{"feed", "virtual"}};
    paper["law"]["failed_robots"] = "obstacle";
    const auto m = testing::run_doc(paper, dir / "out");
    EXPECT_GT(m["polygon_error_final"].get<double>(), 0.04) << "obstacle, seed " << seed;
  }
}

// A robot fails as the hexagon `new` writes arrives at the goal (event grid seeds 6336 and 6310,
// robot 5 at 68.9 s and robot 3 at 74.6 s, measured feed): the stopped robot ends on or next to
// the new ring. With the printed centre point, which crept the last 15-25 m for a minute, and
// the rule's earlier 0.15 1/s, the pentagon's error 60 s later was 0.159 and 0.066 (at the former
// defaults, the full model at 240 Hz); with the ruled centre point (a double pole at 0.2 1/s) and
// 0.2 1/s it is 0.0066 and 0.0047 (measured).
TEST(NewCli, AFailureNearTheGoalReformsWithinAMinute) {
  const auto dir = testing::temp_dir("new-cli-late-fail");
  for (const FailureCase& c : {FailureCase{6336, 5, 68.9}, FailureCase{6310, 3, 74.6}}) {
    const nlohmann::json doc = hexagon_with_failure(c, dir);
    ASSERT_FALSE(doc.is_null()) << c.seed;
    const auto m = testing::run_doc(doc, dir / "out");
    EXPECT_EQ(m["shape_final"], "5+0") << c.seed;
    EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02) << c.seed;
    EXPECT_NEAR(m["polygon_side_final_m"].get<double>(), 20.0, 0.4) << c.seed;
    EXPECT_EQ(m["robot_contacts"], 0) << c.seed;
  }
}

// On the measured feed a robot at rest whose command points far off its axis turns on the spot
// toward it. Without that, survivors of these failures (event grid seeds 6016 and 6044, robot 0
// or 4 failing at 103.4 s and 104.4 s) stood rocking beside their places, error 0.033 and 0.025
// 60 s after (at the former defaults, the full model at 240 Hz); with it 0.0031 and 0.0035
// (measured).
TEST(NewCli, OnTheMeasuredFeedARobotTurnsOnTheSpotToReachItsPlace) {
  const auto dir = testing::temp_dir("new-cli-turn");
  for (const FailureCase& c : {FailureCase{6016, 0, 103.4}, FailureCase{6044, 4, 104.4}}) {
    const nlohmann::json doc = hexagon_with_failure(c, dir);
    ASSERT_FALSE(doc.is_null()) << c.seed;
    const auto m = testing::run_doc(doc, dir / "out");
    EXPECT_EQ(m["shape_final"], "5+0") << c.seed;
    EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02) << c.seed;
    EXPECT_EQ(m["robot_contacts"], 0) << c.seed;
  }
}

// On the virtual feed a slow robot off its agent's place (more than 5 cm) drives there before
// it turns with the agent. With the centre point at the goal early (the printed k_g1 and
// k_g2 = 1.67, its slow pole at 0.15 1/s instead of the printed 0.058 1/s) the agents of this square stand still while
// their headings follow the law's small residual command; robots that turned with them stayed
// 0.17-0.36 m off their places for good (error 0.041 and 0.033 at 150 s, at the former defaults,
// the full model at 240 Hz), and drive there now (0.0080 and 0.0052, measured).
TEST(NewCli, OnTheVirtualFeedARobotOffItsPlaceDrivesThere) {
  const auto dir = testing::temp_dir("new-cli-place");
  const auto made = stdout_of("new --robots 4 --side 6", dir);
  ASSERT_EQ(made.code, 0);
  nlohmann::json doc = nlohmann::json::parse(made.output);
  doc["law"]["k_g1"] = 0.229;
  doc["law"]["k_g2"] = 1.67;
  doc["physics"] = {{"feed", "virtual"}};
  doc["render"] = {{"enabled", false}};
  for (int seed : {21, 22}) {
    doc["robots"]["placement"]["seed"] = seed;
    const auto m = testing::run_doc(doc, dir / "out");
    EXPECT_EQ(m["shape_final"], "4+0") << seed;
    EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02) << seed;
    EXPECT_EQ(m["robot_contacts"], 0) << seed;
  }
}

// A slow robot off its place may turn on the spot up to 0.5 m/s, not only below 0.1 m/s. With
// robot 5 of this hexagon failing at 69.7 s (event grid seed 6311, the law 1.02 x as stiff as
// `new` writes; at the former defaults, the full model at 240 Hz), robot 2 ended 1 m beside its
// agent at rest and circled it for good at 0.2-0.74 m/s: the linearization's turning radius
// (1 m) kept it off, and its forward push in the singular zone kept it above 0.1 m/s (tracking
// error 0.55-1.49 m, polygon error 0.028 at the end). Now it stops, turns and drives there:
// 0.014 m off its agent at the end, error 0.0019 (measured).
TEST(NewCli, OnTheVirtualFeedARobotDoesNotCircleItsPlace) {
  const auto dir = testing::temp_dir("new-cli-orbit");
  const auto made = stdout_of("new --robots 6 --side 20 --seed 6311", dir);
  ASSERT_EQ(made.code, 0);
  nlohmann::json doc = nlohmann::json::parse(made.output);
  for (const auto& [key, value] : {std::pair{"k_f1", 88.844}, std::pair{"k_c1", 1.5428}, std::pair{"k_o1", 134.33},
                                   std::pair{"k_barrier", 134.33}, std::pair{"k_g1", 0.04}, std::pair{"k_g2", 0.4}})
    doc["law"][key] = value;
  doc["events"] = nlohmann::json::parse(R"([{"time": 69.7, "type": "fail", "robot": 5}])");
  doc["sim"]["duration"] = 159.7;
  doc["physics"] = {{"feed", "virtual"}};
  doc["render"] = {{"enabled", false}};
  const auto dir_out = dir / "out";
  const auto m = testing::run_doc(doc, dir_out);
  EXPECT_EQ(m["shape_final"], "5+0");
  EXPECT_LE(m["polygon_error_final"].get<double>(), 0.005);
  EXPECT_EQ(m["robot_contacts"], 0);
  // The last 30 s: every robot within 0.2 m of its agent (it was up to 1.49 m).
  std::ifstream csv(dir_out / "timeseries.csv");
  std::string line;
  std::getline(csv, line);
  auto fields = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  const auto header = fields(line);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t t_col = column("t");
  const std::size_t err_col = column("tracking_error_max");
  ASSERT_LT(err_col, header.size());
  double worst = 0.0;
  int rows = 0;
  while (std::getline(csv, line)) {
    const auto f = fields(line);
    if (std::stod(f.at(t_col)) < 129.7) continue;
    worst = std::max(worst, std::stod(f.at(err_col)));
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_LT(worst, 0.2);
}

// A robot joining at a random place (event grid seed 6344, twelve robots on the measured feed)
// was put 2.51 m from robot 1, which drove at 4 m/s toward the place: they touched 0.27 s later
// (closest 1.81 m; at the former defaults, the full model at 240 Hz). The join now waits until
// its place is clear, and nobody touches (measured: closest pair 3.29 m).
TEST(NewCli, AJoiningRobotEntersWhenItsPlaceIsClear) {
  const auto dir = testing::temp_dir("new-cli-join");
  const auto made = stdout_of("new --robots 12 --side 20 --seed 6344", dir);
  ASSERT_EQ(made.code, 0);
  nlohmann::json doc = nlohmann::json::parse(made.output);
  doc["events"] =
      nlohmann::json::parse(R"([{"time": 42.9, "type": "join", "position": [28.66, 50.03], "theta": -1.716}])");
  doc["sim"]["duration"] = 140.0;
  doc["physics"] = {{"feed", "measured"}};
  doc["render"] = {{"enabled", false}};
  const auto m = testing::run_doc(doc, dir / "out");
  EXPECT_EQ(m["shape_final"], "13+0");
  EXPECT_LE(m["polygon_error_final"].get<double>(), 0.02);
  EXPECT_EQ(m["robot_contacts"], 0);
  EXPECT_GE(m["min_robot_distance_m"].get<double>(), 3.0);
}

TEST(NewCli, RefusesWhatWouldNotRunAndWritesNothing) {
  const auto dir = testing::temp_dir("new-cli-bad");
  // An obstacle over the whole start box: the loader's own message, exit 2, no file.
  auto r = run_polyform("new --robots 6 --side 20 --obstacle -90,-90,30 --out x.json", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("would not validate"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.json"));
  EXPECT_FALSE(fs::exists(dir / "x.json.tmp"));
  // Below the smallest side, and no stable polygon: nothing written either.
  EXPECT_EQ(run_polyform("new --robots 6 --side 4 --out x.json", dir).code, 2);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
  EXPECT_EQ(run_polyform("new --robots 10 --side 20 --law centre --out x.json", dir).code, 3);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
  // Bad arguments, and an existing file is never overwritten.
  EXPECT_EQ(run_polyform("new --robots 6 --side 20 --obstacle 1,2", dir).code, 2);
  EXPECT_EQ(run_polyform("new --robots 6 --side 20 --goal 1", dir).code, 2);
  EXPECT_EQ(run_polyform("new --robots 6 --side 20 --feed ideal", dir).code, 2);
  EXPECT_EQ(run_polyform("new --side 20", dir).code, 2);
  std::ofstream(dir / "mine.json") << "precious";
  EXPECT_EQ(run_polyform("new --robots 6 --side 20 --out mine.json", dir).code, 2);
  EXPECT_EQ(testing::read_file(dir / "mine.json"), "precious");
  // Without --out the experiment goes to stdout.
  r = stdout_of("new --robots 4 --side 30", dir);
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(load_experiment(nlohmann::json::parse(r.output)).robots.count, 4);
  const auto help = run_polyform("new --help", dir);
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--obstacle X,Y,R"), std::string::npos);
}

}  // namespace
}  // namespace polyform
