// `polyform new` as a user meets it: a whole experiment that validates, runs, and never
// overwrites or half-writes a file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
  // The same law as `polyform gains` prints for that polygon.
  const auto gains = stdout_of("gains --robots 7 --side 12", dir);
  ASSERT_EQ(gains.code, 0);
  EXPECT_EQ(to_json(e)["law"], nlohmann::json::parse(gains.output)["law"]);
  // It runs (briefly, on point masses here; the bullet scenario tests run such files in full).
  const auto run = run_polyform("run seven.json --model point-mass --duration 5 --no-render --quiet --out out", dir);
  EXPECT_EQ(run.code, 0) << run.output;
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
