// The polyform executable as a user meets it: exit codes, messages, output folders.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform {
namespace {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result run_cli(const std::string& args, const std::filesystem::path& cwd) {
  const testing::ShellResult s = testing::run_polyform(args, cwd);
  return {s.code, s.output};
}

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(Cli, HelpAndVersion) {
  const auto dir = testing::temp_dir("cli-help");
  const Result help = run_cli("--help", dir);
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("polyform run [CONFIG]"), std::string::npos);
  EXPECT_NE(help.output.find("Exit codes"), std::string::npos);
  const Result version = run_cli("--version", dir);
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.output.rfind("polyform ", 0), 0U);
}

TEST(Cli, RunWithoutArgumentsRunsTheDefaultExperiment) {
  const auto dir = testing::temp_dir("cli-default");
  const Result r = run_cli("run --no-render --duration 20", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"trajectory.csv", "timeseries.csv", "metrics.json", "config.resolved.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "renders" / "hexagon" / f)) << f;
  }
  EXPECT_NE(r.output.find("shape"), std::string::npos);
  const auto m = read_json_file((dir / "renders" / "hexagon" / "metrics.json").string());
  EXPECT_EQ(m["model"], "bullet");  // physical robots by default
}

TEST(Cli, BadInputExitsWithTwoAndLeavesTheOutputFolderAlone) {
  const auto dir = testing::temp_dir("cli-bad");
  std::filesystem::create_directories(dir / "out");
  write(dir / "out" / "config.resolved.json", "previous run");
  struct Case {
    std::string text;
    std::string expect;
  };
  for (const Case& c : {Case{"{\"robots\": {\"count\": 6,}}", "line 1, column"},
                        Case{"{\"robots\": {\"cuont\": 6}}", "/robots/cuont: unknown key"},
                        Case{"{\"obstacles\": [{\"radius\": -2}]}", "/obstacles/0/radius: expected a number > 0"},
                        Case{"{\"events\": [{\"type\": \"fail\", \"robot\": 9, \"time\": 1}]}", "/events/0/robot"},
                        Case{"{}", "/plan/max_acceleration: the plan is unlimited"}}) {
    write(dir / "bad.json", c.text);
    const Result r = run_cli("run bad.json --out out", dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    EXPECT_EQ(testing::read_file(dir / "out" / "config.resolved.json"), "previous run");
    EXPECT_FALSE(std::filesystem::exists(dir / "out.partial"));
  }
  write(dir / "model.json", R"({"robots": {"model": "no_such_robot"}, "plan": {"max_acceleration": "robot"}})");
  const Result model = run_cli("run model.json --out out", dir);
  EXPECT_EQ(model.code, 2) << model.output;
  EXPECT_NE(model.output.find("no_such_robot"), std::string::npos) << model.output;
  EXPECT_EQ(run_cli("validate model.json", dir).code, 2);
  EXPECT_EQ(run_cli("run --bogus", dir).code, 2);
  EXPECT_EQ(run_cli("run --duration abc", dir).code, 2);
  EXPECT_EQ(run_cli("run missing.json", dir).code, 2);
  EXPECT_EQ(run_cli("frobnicate", dir).code, 2);
}

TEST(Cli, ProfilePrintsWhereTheTimeWentAndWritesItToo) {
  const auto dir = testing::temp_dir("cli-profile");
  const Result r = run_cli("run --no-render --no-view --duration 1 --out out --profile", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("where the time went"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("physics: 120 steps on"), std::string::npos) << r.output;  // 1 s at 120 Hz
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "profile.json"));
  const Result quiet = run_cli("run --no-render --no-view --duration 1 --out out --profile --quiet", dir);
  ASSERT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_EQ(quiet.output, "");
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "profile.json"));
}

TEST(Cli, RefusesToReplaceAFolderThatIsNotAnOutput) {
  const auto dir = testing::temp_dir("cli-foreign");
  std::filesystem::create_directories(dir / "mine");
  write(dir / "mine" / "thesis.tex", "precious");
  const Result r = run_cli("run --model point-mass --no-render --duration 1 --out mine", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(testing::read_file(dir / "mine" / "thesis.tex"), "precious");
}

TEST(Cli, ValidatePrintsTheResolvedExperiment) {
  const auto dir = testing::temp_dir("cli-validate");
  write(dir / "e.json", R"({"robots": {"count": 4}, "plan": {"max_acceleration": "unlimited"}})");
  const Result r = run_cli("validate e.json", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"k_f1\": 6.1317"), std::string::npos);
}

TEST(Cli, NonFiniteStateExitsWithOneNamingRobotAndTime) {
  const auto dir = testing::temp_dir("cli-nan");
  write(dir / "e.json", R"({"law": {"k_c1": 1e306}, "sim": {"model": "point-mass"}, "render": {"enabled": false}})");
  const Result r = run_cli("run e.json --out out", dir);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("robot 0 has a non-finite state at t = "), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace polyform

namespace polyform {
namespace {

TEST(Cli, ARenderedRunWritesFramesVideoAndFigures) {
  const auto dir = testing::temp_dir("cli-render");
  const Result r = run_cli("run --model point-mass --duration 2 --width 320 --height 180 --fps 10 --out out", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  // 2 s at 10 fps: 21 frames in the video, and by default a PNG of one frame per simulated second.
  for (const char* f : {"video.mp4", "trajectories.png", "plots.png", "frames/frame_000000.png",
                        "frames/frame_000010.png", "frames/frame_000020.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frames" / "frame_000001.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frames" / "frame_000021.png"));
  const auto m = read_json_file((dir / "out" / "metrics.json").string());
  EXPECT_EQ(m["frames"], 21);
  EXPECT_EQ(m["png_frames"], 3);
  EXPECT_NE(r.output.find("21 frames, 3 PNGs"), std::string::npos) << r.output;
}

TEST(Cli, PngEveryZeroWritesEveryFrame) {
  const auto dir = testing::temp_dir("cli-png-every");
  const Result r =
      run_cli("run --model point-mass --duration 2 --width 320 --height 180 --fps 10 --png-every 0 --out out", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (int i = 0; i <= 20; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "frames" / name)) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frames" / "frame_000021.png"));
  EXPECT_EQ(read_json_file((dir / "out" / "metrics.json").string())["png_frames"], 21);
}

TEST(Cli, TheSummaryReadsWell) {
  const auto dir = testing::temp_dir("cli-summary");
  const Result r = run_cli("run --model point-mass --no-render --out out", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  // The default hexagon on point masses (seed 1): formed at 16.0 s, no obstacles.
  EXPECT_NE(r.output.find("  shape 6+0, polygon error "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(", formed at 16.0 s, side 20.00 m\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  closest robots 6.75 m apart at 0.0 s, no obstacles, goal error 0.00 m\n"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("none"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace polyform

namespace polyform {
namespace {

TEST(Cli, CompareGivesThePathDeviationBetweenTwoRuns) {
  const auto dir = testing::temp_dir("cli-compare");
  // The printed law's hexagon, whose ideal agents are unlimited (the default experiment's plan is not).
  const std::string printed = (testing::source_dir() / "configs" / "printed_hexagon.json").string();
  ASSERT_EQ(run_cli("run " + printed + " --no-render --duration 10 --out bullet --quiet", dir).code, 0);
  ASSERT_EQ(run_cli("run " + printed + " --no-render --duration 10 --model point-mass --out ideal --quiet", dir).code,
            0);
  const Result same = run_cli("compare ideal ideal", dir);
  ASSERT_EQ(same.code, 0) << same.output;
  EXPECT_EQ(nlohmann::json::parse(same.output)["max_m"], 0.0);
  const Result r = run_cli("compare bullet ideal", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["robots"].size(), 6U);
  EXPECT_EQ(j["rows_compared"], 101 * 6);
  // Virtual feed: the robots track the ideal agents, lagging by up to 18.6 m at t = 3.3 s.
  EXPECT_NEAR(j["max_m"].get<double>(), 18.6, 0.5);
  EXPECT_EQ(run_cli("compare bullet", dir).code, 2);
  EXPECT_EQ(run_cli("compare bullet nowhere", dir).code, 2);
}

// Issue 24, defect 12: numbers on the command line are decimal ("0x10" ran 16 s).
TEST(Cli, NumbersAreDecimal) {
  const auto dir = testing::temp_dir("cli-numbers");
  const Result r = run_cli("run --model point-mass --no-render --duration 0x10 --quiet --out x", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--duration expects a number, got \"0x10\""), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
}

TEST(Cli, ThreadsAreARunOptionInRange) {
  const auto dir = testing::temp_dir("cli-threads");
  const Result r = run_cli("run --model point-mass --no-render --duration 1 --threads 0 --quiet --out x", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--threads expects an integer in 1 ... 64, got 0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  EXPECT_EQ(run_cli("run --model point-mass --no-render --duration 1 --threads 1 --quiet --out y", dir).code, 0);
}

// Issue 24, defect 9: a last row cut short inside y was read as a shorter number (exit 0, a
// spurious deviation); runs of different lengths were compared over their overlap silently.
TEST(Cli, CompareRefusesARowCutShortAndSaysWhatItLeftOut) {
  const auto dir = testing::temp_dir("cli-compare-cut");
  const std::string printed = (testing::source_dir() / "configs" / "printed_hexagon.json").string();
  ASSERT_EQ(run_cli("run " + printed + " --no-render --duration 5 --model point-mass --out a --quiet", dir).code, 0);
  ASSERT_EQ(run_cli("run " + printed + " --no-render --duration 4 --model point-mass --out short --quiet", dir).code,
            0);
  std::filesystem::create_directories(dir / "cut");
  std::string csv = testing::read_file(dir / "a" / "trajectory.csv");
  csv.pop_back();  // the last newline
  const auto last = csv.rfind('\n');
  const auto y = csv.find(',', csv.find(',', csv.find(',', last + 1) + 1) + 1);  // the comma before y
  csv.resize(y + 3);                                                             // "y" cut after two characters
  std::ofstream(dir / "cut" / "trajectory.csv") << csv;
  const Result cut = run_cli("compare a cut", dir);
  EXPECT_EQ(cut.code, 2) << cut.output;
  EXPECT_NE(cut.output.find("a row cut short"), std::string::npos) << cut.output;
  const Result shorter = run_cli("compare a short", dir);
  ASSERT_EQ(shorter.code, 0) << shorter.output;
  EXPECT_NE(shorter.output.find("have no counterpart"), std::string::npos) << shorter.output;
}

}  // namespace
}  // namespace polyform

namespace polyform {
namespace {

TEST(Cli, TwoProcessesGiveByteIdenticalBulletOutputs) {
  const auto dir = testing::temp_dir("cli-det");
  const std::string config = (testing::source_dir() / "configs" / "printed_obstacle.json").string();
  for (const char* out : {"a", "b"}) {
    ASSERT_EQ(run_cli("run " + config + " --no-render --duration 25 --quiet --out " + out, dir).code, 0);
  }
  for (const char* f : {"trajectory.csv", "timeseries.csv", "contacts.csv"}) {
    const std::string a = testing::read_file(dir / "a" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, testing::read_file(dir / "b" / f)) << f;
  }
}

}  // namespace
}  // namespace polyform
