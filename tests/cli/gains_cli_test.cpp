// `polyform gains` as a user meets it: pure JSON on stdout, the checks on stderr, exit codes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform {
namespace {

struct Result {
  int code = -1;
  std::string out;  // stdout only; stderr goes to `err_file`
  std::string err;
};

Result gains(const std::string& args) {
  const auto dir = testing::temp_dir("gains-cli");
  const auto err_file = dir / "stderr.txt";
  std::string cmd = "'";  // appended piece by piece: GCC 12 warns (-Wrestrict) on the one-line sum
  cmd += POLYFORM_BINARY;
  cmd += "' gains ";
  cmd += args;
  cmd += " 2>'";
  cmd += err_file.string();
  cmd += "'";
  const testing::ShellResult s = testing::run_shell(cmd);
  Result r;
  r.code = s.code;
  r.out = s.output;
  r.err = testing::read_file(err_file);
  return r;
}

TEST(GainsCli, PrintsTheLawAndThePlanThatLoadAndHoldTheHexagon) {
  const Result r = gains("--robots 6 --side 20 --check-sim");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json sections = nlohmann::json::parse(r.out);  // stdout is nothing but the JSON
  const nlohmann::json& law = sections["law"];
  EXPECT_EQ(law["gamma"], "ring");
  EXPECT_EQ(law["side"], 20.0);
  EXPECT_EQ(law["gamma_route"], "around_obstacles");
  EXPECT_EQ(law["route_clearance"], 8.5);   // the obstacles grown to d_beta = 10 m
  EXPECT_EQ(law["barrier_braking"], 2.33);  // the plan's agent cap, 0.6 x 3.89 m/s^2
  EXPECT_EQ(law["barrier_range"], 6.0);     // min(6 m, 0.45 S)
  // 3 m of spacing and two agents at 6 m/s head on, each braking at 2.33 m/s^2: 3 + 36 / 2.33.
  EXPECT_EQ(law["barrier_reach"], 18.5);
  EXPECT_EQ(sections.size(), 2U);
  // Pasted whole into an experiment on the robots, it loads with the plan they can follow.
  nlohmann::json doc = sections;
  doc["robots"] = {{"count", 6}};
  const Experiment e = load_experiment(doc);
  EXPECT_EQ(e.law.gamma, LawParams::Gamma::Ring);
  EXPECT_EQ(e.plan, followable_plan());
  // The law alone on the robots asks for an unlimited plan, which they cannot follow: refused.
  EXPECT_THROW((void)load_experiment({{"robots", {{"count", 6}}}, {"law", law}}), ConfigError);
  EXPECT_NE(r.err.find("linearisation: stable: 1 zero eigenvalue"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("simulation:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("plan: agents at 0.6 of the diff_drive robot's acceleration cap"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("FAILED"), std::string::npos) << r.err;
}

// Every N the rule covers and sides from the smallest diff_drive allows (5.79 m) to 200 m: a
// stable N-gon, confirmed by 60 s of ideal agents from a perturbed start. Small sides used to
// be refused when the rotation's residual, which grows with the gains, crossed an absolute bound.
TEST(GainsCli, AStableNGonForEveryCountAndSide) {
  for (int n : {3, 4, 5, 6, 7, 9, 12, 13, 18, 25, 33, 40}) {
    for (double side : {5.79, 8.0, 12.0, 30.0, 75.0, 200.0}) {
      const std::string args = "--robots " + std::to_string(n) + " --side " + std::to_string(side) + " --check-sim";
      const Result r = gains(args);
      EXPECT_EQ(r.code, 0) << args << '\n' << r.err;
      EXPECT_NE(r.err.find("linearisation: stable"), std::string::npos) << args;
      EXPECT_NE(r.err.find("closest pair"), std::string::npos) << args;
      EXPECT_EQ(r.err.find("FAILED"), std::string::npos) << args << '\n' << r.err;
    }
  }
}

// Sizes far outside the rule's reach are refused with the reason, not an internal error.
TEST(GainsCli, RefusesSidesBeyondTheRulesReach) {
  for (const char* args : {"--robots 6 --side 1e154", "--robots 6 --radius 1e308", "--robots 6 --side 2e4"}) {
    const Result r = gains(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find("above the largest the gain rule covers"), std::string::npos) << args << '\n' << r.err;
  }
  EXPECT_EQ(gains("--robots 6 --side 1e4").code, 0);
}

TEST(GainsCli, ASideBelowTheRobotModelsSmallestIsRefusedWithTheReason) {
  // diff_drive: footprint radius 1.393 m, so two radii plus robots.min_spacing (3 m) = 5.786 m.
  const Result r = gains("--robots 6 --side 5.5");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("below the smallest a diff_drive polygon allows, 5.786 m: two footprint radii"),
            std::string::npos)
      << r.err;
  // A closer spacing allows a smaller side; point-mass-like spacing 0 still keeps the bodies apart.
  EXPECT_EQ(gains("--robots 6 --side 5.5 --min-spacing 2").code, 0);
  EXPECT_EQ(gains("--robots 6 --side 2.7 --min-spacing 0").code, 2);
  EXPECT_EQ(gains("--robots 6 --side 20 --model no_such_robot").code, 2);
}

TEST(GainsCli, ThePrintedLawHasNoStableDecagonOfSide20) {
  const Result r = gains("--robots 10 --side 20 --law centre");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("no stable regular 10-gon"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("radial, wavenumber 5"), std::string::npos) << r.err;  // the zigzag
}

TEST(GainsCli, BadArgumentsAndHelp) {
  EXPECT_EQ(gains("--robots 2 --side 20").code, 2);
  EXPECT_EQ(gains("--robots 41 --side 20").code, 2);
  EXPECT_EQ(gains("--robots 6").code, 2);
  EXPECT_EQ(gains("--robots 6 --side 20 --radius 20").code, 2);
  EXPECT_EQ(gains("--robots 6 --side -1").code, 2);
  EXPECT_EQ(gains("--robots 6 --side 20 --law spiral").code, 2);
  const Result help = gains("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--check-sim"), std::string::npos);
}

}  // namespace
}  // namespace polyform
