// `polyform gains` as a user meets it: pure JSON on stdout, the checks on stderr, exit codes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "polyform/experiment/load.hpp"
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

TEST(GainsCli, PrintsALawSectionThatLoadsAndHoldsTheHexagon) {
  const Result r = gains("--robots 6 --side 20 --check-sim");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json law = nlohmann::json::parse(r.out);  // stdout is nothing but the JSON
  EXPECT_EQ(law["gamma"], "ring");
  EXPECT_EQ(law["side"], 20.0);
  const Experiment e = load_experiment({{"robots", {{"count", 6}}}, {"law", law}});
  EXPECT_EQ(e.law.gamma, LawParams::Gamma::Ring);
  EXPECT_NE(r.err.find("linearisation: stable: 1 zero eigenvalue"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("simulation:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": ok"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("FAILED"), std::string::npos) << r.err;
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
