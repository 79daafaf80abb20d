// `polyform sweep` as a user meets it: exit codes, messages, the output folder, determinism of
// the summary whatever --jobs and however the runs were shared out, failing runs.
#include <gtest/gtest.h>

#include "sweep/sweep_support.hpp"

namespace polyform::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(SweepCli, BadSweepFilesExitTwoWithThePathAndWriteNothing) {
  const auto dir = temp_dir("sweep-bad");
  const std::string base = (source_dir() / "configs" / "printed_hexagon.json").string();
  struct Case {
    std::string text;
    std::string expect;
  };
  for (const Case& c :
       {Case{"{\"base\": \"" + base + "\", \"seeds\": [1,]}", "s.json: (document): malformed JSON at line 1, column"},
        Case{"{\"base\": \"" + base + "\", \"axes\": {\"/law/k_c1\": [0.2, -1]}}",
             "s.json: /axes/~1law~1k_c1/1: /law/k_c1 = -1 makes a bad experiment"},
        Case{"{\"base\": \"" + base + "\", \"seeds\": {\"from\": 1, \"to\": \"x\"}}", "s.json: /seeds/to"},
        Case{"{\"base\": \"missing.json\"}", "s.json: /base: "},
        Case{"{\"base\": \"" + base + "\", \"render\": 1}", "s.json: /render: expected"}}) {
    write_text(dir / "s.json", c.text);
    const CliResult r = polyform_cli("sweep s.json --out out", dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, c.expect)) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.text;
  }
  EXPECT_EQ(polyform_cli("sweep", dir).code, 2);
  EXPECT_EQ(polyform_cli("sweep s.json --jobs 0", dir).code, 2);
  EXPECT_EQ(polyform_cli("sweep s.json --task 2 --of 2", dir).code, 2);
  EXPECT_EQ(polyform_cli("sweep s.json --task 0", dir).code, 2);
  EXPECT_EQ(polyform_cli("sweep s.json --bogus", dir).code, 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
  const CliResult help = polyform_cli("--help", dir);
  EXPECT_TRUE(contains(help.output, "polyform sweep SWEEP")) << help.output;
  EXPECT_TRUE(contains(help.output, "--collect")) << help.output;
}

TEST(SweepCli, OutputFolderOfSomethingElseIsRefused) {
  const auto dir = temp_dir("sweep-refuse");
  write_text(dir / "s.json", small_sweep("printed_hexagon", 2, 5.0).dump());
  fs::create_directories(dir / "busy");
  write_text(dir / "busy" / "notes.txt", "mine");
  const CliResult other = polyform_cli("sweep s.json --out busy", dir);
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_TRUE(contains(other.output, "not a sweep's output folder")) << other.output;
  EXPECT_EQ(read_file(dir / "busy" / "notes.txt"), "mine");

  ASSERT_EQ(polyform_cli("sweep s.json --out out --quiet", dir).code, 0);
  const std::string before = read_file(dir / "out" / "summary.csv");
  json changed = small_sweep("printed_hexagon", 2, 5.0);
  changed["overrides"]["/sim/duration"] = 6.0;
  write_text(dir / "t.json", changed.dump());
  const CliResult mixed = polyform_cli("sweep t.json --out out", dir);
  EXPECT_EQ(mixed.code, 2) << mixed.output;
  EXPECT_TRUE(contains(mixed.output, "holds the results of another sweep")) << mixed.output;
  EXPECT_EQ(read_file(dir / "out" / "summary.csv"), before);
  EXPECT_EQ(polyform_cli("sweep t.json --out out --collect", dir).code, 2);
}

TEST(SweepCli, SummaryIsTheSameWhateverJobsAndShares) {
  const auto dir = temp_dir("sweep-jobs");
  write_text(dir / "s.json", small_sweep("printed_hexagon", 5, 20.0).dump());
  const CliResult serial = polyform_cli("sweep s.json --out serial --jobs 1", dir);
  ASSERT_EQ(serial.code, 0) << serial.output;
  EXPECT_TRUE(contains(serial.output, "10 runs: 10 ok, 0 failed, 0 missing")) << serial.output;
  EXPECT_TRUE(contains(serial.output, "| /law/k_c1 | runs | failed | formed |")) << serial.output;
  const CliResult parallel = polyform_cli("sweep s.json --out parallel --jobs 2 --quiet", dir);
  ASSERT_EQ(parallel.code, 0) << parallel.output;
  EXPECT_EQ(parallel.output, "");
  for (int task = 0; task < 3; ++task) {
    const CliResult t =
        polyform_cli("sweep s.json --out shared --jobs 2 --task " + std::to_string(task) + " --of 3", dir);
    ASSERT_EQ(t.code, 0) << t.output;
    if (task == 0) {
      EXPECT_FALSE(fs::exists(dir / "shared" / "summary.csv"));  // tasks write no summary
    }
    if (task < 2) {
      const CliResult early = polyform_cli("sweep s.json --out shared --collect", dir);
      EXPECT_EQ(early.code, 3) << early.output;
      EXPECT_TRUE(contains(early.output, "missing runs (")) << early.output;
    }
  }
  const CliResult collect = polyform_cli("sweep s.json --out shared --collect", dir);
  ASSERT_EQ(collect.code, 0) << collect.output;
  const std::string csv = read_file(dir / "serial" / "summary.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 11);
  EXPECT_EQ(csv.find("wall_time"), std::string::npos);
  for (const char* other : {"parallel", "shared"}) {
    for (const char* f : {"summary.csv", "summary.md", "summary.json"}) {
      EXPECT_EQ(read_file(dir / other / f), read_file(dir / "serial" / f)) << other << "/" << f;
    }
  }
  EXPECT_TRUE(contains(read_file(dir / "serial" / "timings.csv"), "run_id,status,wall_time_s\n0000,ok,"));
  // Each run folder is an ordinary run output whose config.resolved.json reproduces it alone.
  const auto resolved = read_json_file((dir / "serial" / "runs" / "0007" / "config.resolved.json").string());
  EXPECT_EQ(resolved["robots"]["placement"]["seed"], 3);
  EXPECT_EQ(resolved["law"]["k_c1"], 1.151);
  const CliResult again = polyform_cli("run runs/0007/config.resolved.json --out alone --quiet", dir / "serial");
  ASSERT_EQ(again.code, 0) << again.output;
  auto strip = [](json m) {
    m.erase("wall_time_s");
    return m;
  };
  EXPECT_EQ(strip(read_json_file((dir / "serial" / "alone" / "metrics.json").string())),
            strip(read_json_file((dir / "serial" / "runs" / "0007" / "metrics.json").string())));
}

TEST(SweepCli, FailingRunIsRecordedAndTheSweepFinishes) {
  const auto dir = temp_dir("sweep-fail");
  json s = small_sweep("printed_hexagon", 2, 10.0);
  s["axes"] = {{"/law/k_g1", {0.229, 1e300}}};  // the centre point's state overflows at once
  write_text(dir / "s.json", s.dump());
  const CliResult r = polyform_cli("sweep s.json --out out --jobs 2", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "4 runs: 2 ok, 2 failed, 0 missing")) << r.output;
  EXPECT_TRUE(contains(r.output, "0002 (/law/k_g1 = 1e+300, seed = 1): the centre point has a non-finite state"))
      << r.output;
  const std::string csv = read_file(dir / "out" / "summary.csv");
  EXPECT_TRUE(contains(csv, "\n0003,1e+300,2,failed,the centre point has a non-finite state at t = ")) << csv;
  EXPECT_TRUE(contains(csv, "\n0001,0.229,2,ok,,")) << csv;
  EXPECT_TRUE(fs::exists(dir / "out" / "runs" / "0003" / "failure.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "runs" / "0003" / "config.resolved.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "runs" / "0003" / "metrics.json"));
  const json summary = read_json_file((dir / "out" / "summary.json").string());
  EXPECT_EQ(summary["groups"][1]["failed"], 2);
  EXPECT_EQ(summary["groups"][1]["formed_fraction"], 0.0);
  EXPECT_TRUE(contains(read_file(dir / "out" / "summary.md"), "Failed runs:"));
  // A recorded failure is a result: the same command does not redo it.
  const CliResult again = polyform_cli("sweep s.json --out out", dir);
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(contains(again.output, "(0 run now, 4 already complete)")) << again.output;
  EXPECT_EQ(read_file(dir / "out" / "summary.csv"), csv);
}

}  // namespace
}  // namespace polyform::testing
