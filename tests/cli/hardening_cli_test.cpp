// Never lose a result, never report success for something not written, refuse bad input the same
// way: each case reproduces a report of issue 11 with the command a user typed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_polyform;

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A short point-mass run without pictures: the fastest complete run.
const std::string kQuick = "run '" + (testing::source_dir() / "configs" / "printed_hexagon.json").string() +
                           "' --model point-mass --no-render --quiet --duration 3";

long count_lines(const fs::path& p) {
  const std::string s = read_file(p);
  return static_cast<long>(std::count(s.begin(), s.end(), '\n'));
}

// Item 1.
TEST(Hardening, AUsersFolderNamedLikeTheStagingFolderIsNeverRemoved) {
  const auto dir = testing::temp_dir("hard-partial");
  fs::create_directories(dir / "mine.partial");
  write(dir / "mine.partial" / "thesis.tex", "chapter 1");
  const auto r = run_polyform(kQuick + " --out mine", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("mine.partial exists and was not made by polyform"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "mine.partial" / "thesis.tex"), "chapter 1");
  EXPECT_FALSE(fs::exists(dir / "mine"));
}

// Item 2.
TEST(Hardening, ATrailingSlashNamesTheSameFolder) {
  const auto dir = testing::temp_dir("hard-slash");
  ASSERT_EQ(run_polyform(kQuick + " --out t2", dir).code, 0);
  const auto r = run_polyform(kQuick + " --out t2/", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "t2" / "metrics.json"));
  EXPECT_TRUE(fs::exists(dir / "t2" / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / "t2" / ".partial"));
  EXPECT_FALSE(fs::exists(dir / "t2.partial"));
}

// Item 3.
TEST(Hardening, TheCurrentFolderIsNeverTheOutputFolder) {
  const auto dir = testing::temp_dir("hard-dot");
  ASSERT_EQ(run_polyform(kQuick + " --out run", dir).code, 0);
  write(dir / "run" / "notes.txt", "mine");
  const std::string before = read_file(dir / "run" / "metrics.json");
  const auto dot = run_polyform(kQuick + " --out .", dir / "run");
  EXPECT_EQ(dot.code, 2) << dot.output;
  EXPECT_NE(dot.output.find("is the current folder"), std::string::npos) << dot.output;
  EXPECT_EQ(read_file(dir / "run" / "metrics.json"), before);
  EXPECT_EQ(read_file(dir / "run" / "notes.txt"), "mine");
  const auto parent = run_polyform(kQuick + " --out ..", dir / "run");
  EXPECT_EQ(parent.code, 2) << parent.output;

  const auto empty = run_polyform(kQuick + " --out ''", dir);
  EXPECT_EQ(empty.code, 2) << empty.output;
  EXPECT_FALSE(fs::exists(dir / ".partial"));

  write(dir / "dot.json", R"({"name": "."})");
  const auto named = run_polyform("run dot.json --no-render", dir);
  EXPECT_EQ(named.code, 2) << named.output;
  EXPECT_NE(named.output.find("/name"), std::string::npos) << named.output;
  EXPECT_EQ(run_polyform("validate dot.json", dir).code, 2);
}

// Item 4: a write refused by the system (here the file-size limit, as a full disk would) is a
// failure naming the reason, and the earlier run stays as it was.
TEST(Hardening, AFailedWriteKeepsTheEarlierRun) {
  const auto dir = testing::temp_dir("hard-full");
  ASSERT_EQ(run_polyform(kQuick + " --out run --duration 60", dir).code, 0);
  const std::string before = read_file(dir / "run" / "metrics.json");
  const std::string trajectory = read_file(dir / "run" / "trajectory.csv");
  // 64 blocks of 512 bytes: trajectory.csv (about 85 kB) cannot be written whole.
  const auto r = testing::run_shell("cd '" + dir.string() + "' && bash -c \"ulimit -f 64; trap '' XFSZ; '" +
                                    std::string(POLYFORM_BINARY) + "' " + kQuick + " --out run --duration 60\" 2>&1");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "run" / "metrics.json"), before);
  EXPECT_EQ(read_file(dir / "run" / "trajectory.csv"), trajectory);
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
}

TEST(Hardening, OutputsThatCannotFitAreRefusedBeforeTheRun) {
  const auto dir = testing::temp_dir("hard-space");
  // 200 robots for 1e7 s (the longest duration allowed): about 3 TB of CSV.
  write(dir / "long.json", R"({"robots": {"count": 200, "placement": {"kind": "random", "centre": [0, 0],
      "half_extent": [200, 200]}}, "sim": {"model": "point-mass", "duration": 1e7}})");
  const auto r = run_polyform("run long.json --no-render --out run", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("would take about"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "run"));
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
  const auto v = run_polyform("validate '" + (testing::source_dir() / "configs" / "hexagon.json").string() + "'", dir);
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("a run writes about"), std::string::npos) << v.output;
}

// A run that keeps writing until it is stopped (about 2 s of wall time per 10,000 simulated s, so
// 1e5 s outlasts the test). Its outputs are estimated at about 1 GB, which must fit on the disk: at
// 1e6 s the 10 GB estimate was refused up front on a machine with 9 GB free.
// With SIGINT and SIGTERM as a terminal gives them (a test started from a background shell
// inherits them ignored), or SIGINT ignored as a background job of a script has it.
pid_t start_long_run(const fs::path& dir, const std::string& out, bool sigint_ignored = false) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGINT, sigint_ignored ? SIG_IGN : SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::chdir(dir.c_str());
    const std::string config = (testing::source_dir() / "configs" / "printed_hexagon.json").string();
    ::execl(POLYFORM_BINARY, POLYFORM_BINARY, "run", config.c_str(), "--model", "point-mass", "--no-render", "--quiet",
            "--duration", "1e5", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

bool wait_for(const fs::path& p) {
  for (int i = 0; i < 500 && !fs::exists(p); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return fs::exists(p);
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Item 5 and interruption: a second run on a folder being written is refused; SIGINT stops the
// first at a sample boundary and keeps what it recorded; the next run removes it and says so.
TEST(Hardening, ASecondRunIsRefusedAndAnInterruptedRunKeepsWholeSamples) {
  const auto dir = testing::temp_dir("hard-lock");
  const pid_t first = start_long_run(dir, "run");
  ASSERT_TRUE(wait_for(dir / "run.partial" / "trajectory.csv"));
  const auto second = run_polyform(kQuick + " --out run", dir);
  EXPECT_EQ(second.code, 2) << second.output;
  EXPECT_NE(second.output.find("another polyform run (pid " + std::to_string(first) + ") is writing run now"),
            std::string::npos)
      << second.output;

  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(first, SIGINT);
  EXPECT_EQ(wait_exit(first), 128 + SIGINT);
  EXPECT_FALSE(fs::exists(dir / "run"));
  const fs::path partial = dir / "run.partial";
  const auto marker = read_json_file((partial / "interrupted.json").string());
  EXPECT_EQ(marker["signal"], "SIGINT");
  const long samples = marker["samples"].get<long>();
  EXPECT_GT(samples, 0);
  // Every file ends on a whole sample: a header, then 6 rows (trajectory) or 1 row per sample.
  EXPECT_EQ(count_lines(partial / "timeseries.csv"), samples + 1);
  EXPECT_EQ(count_lines(partial / "trajectory.csv"), 6 * samples + 1);
  const std::string ts = read_file(partial / "timeseries.csv");
  EXPECT_EQ(ts.back(), '\n');

  const auto next = run_polyform(kQuick + " --out run", dir);
  EXPECT_EQ(next.code, 0) << next.output;
  EXPECT_NE(next.output.find("run.partial, left by a run interrupted by SIGINT at t = "), std::string::npos)
      << next.output;
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_TRUE(fs::exists(dir / "run" / "metrics.json"));
}

// A run started with SIGINT ignored (`polyform run ... &` in a script) keeps ignoring it, as a
// sweep does; SIGTERM still stops it at a sample boundary.
TEST(Hardening, ARunStartedWithSigintIgnoredKeepsIgnoringIt) {
  const auto dir = testing::temp_dir("hard-ign");
  const pid_t run = start_long_run(dir, "run", true);
  ASSERT_TRUE(wait_for(dir / "run.partial" / "trajectory.csv"));
  ::kill(run, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  int status = 0;
  EXPECT_EQ(::waitpid(run, &status, WNOHANG), 0);  // still running
  ::kill(run, SIGTERM);
  EXPECT_EQ(wait_exit(run), 128 + SIGTERM);
}

// SIGINT to a sweep: no run starts after it, the running worker is stopped, the summary covers
// what is complete, and the sweep says how far it got and how to go on (it used to print nothing).
TEST(Hardening, AnInterruptedSweepSaysHowFarItGot) {
  const auto dir = testing::temp_dir("hard-sweep-int");
  // Runs of 1e6 s (minutes each) that write little (a sample every 100 s).
  write(dir / "long.json", R"({"name": "long", "base": {"sim": {"model": "point-mass", "duration": 1e6,
      "sample_period": 100}, "robots": {"count": 3}}, "seeds": [1, 2, 3]})");
  const pid_t sweep = ::fork();
  if (sweep == 0) {
    ::signal(SIGINT, SIG_DFL);
    ::chdir(dir.c_str());
    const int fd = ::open("out.txt", O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execl(POLYFORM_BINARY, POLYFORM_BINARY, "sweep", "long.json", "--jobs", "1", "--out", "sw",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_TRUE(wait_for(dir / "sw" / "runs" / "0000.partial" / "trajectory.csv"));
  ::kill(sweep, SIGINT);  // the sweep process alone, not its worker
  EXPECT_EQ(wait_exit(sweep), 128 + SIGINT);
  const std::string out = read_file(dir / "out.txt");
  EXPECT_NE(out.find("polyform: sweep stopped by SIGINT: 0 of 3 runs complete; rerun the same command to run the "
                     "other 3"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("3 runs: 0 ok, 0 failed, 3 missing"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "sw" / "summary.csv"));
  EXPECT_FALSE(fs::exists(dir / "sw" / "runs" / "0001.partial"));  // nothing started after it
}

TEST(Hardening, AKilledRunsStagingFolderIsRemovedByTheNextRun) {
  const auto dir = testing::temp_dir("hard-kill");
  const pid_t first = start_long_run(dir, "run");
  ASSERT_TRUE(wait_for(dir / "run.partial" / "trajectory.csv"));
  ::kill(first, SIGKILL);
  EXPECT_EQ(wait_exit(first), -SIGKILL);
  const auto next = run_polyform(kQuick + " --out run", dir);
  EXPECT_EQ(next.code, 0) << next.output;
  EXPECT_NE(next.output.find("left by a run that stopped before finishing"), std::string::npos) << next.output;
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
}

// Item 6, end to end on the physical model (it used to fail at the join with exit 1).
TEST(Hardening, JoinsListedOutOfTimeOrderRunOnBothModels) {
  const auto dir = testing::temp_dir("hard-join");
  write(dir / "join.json", R"({"robots": {"count": 3, "placement": {"kind": "explicit",
      "poses": [[0, 0], [10, 0], [0, 10]]}}, "sim": {"duration": 1.5}, "plan": {"max_acceleration": "unlimited"},
      "events": [{"type": "join", "time": 1.0, "position": [30, 30]},
                 {"type": "join", "time": 0.5, "position": [-30, -30]},
                 {"type": "fail", "time": 1.2, "robot": 3}]})");
  for (const char* model : {"bullet", "point-mass"}) {
    const auto r =
        run_polyform(std::string("run join.json --no-render --quiet --out ") + model + " --model " + model, dir);
    ASSERT_EQ(r.code, 0) << model << r.output;
    // Robot 3 joined first, at (-30, -30), and is the one that fails.
    const std::string traj = read_file(dir / model / "trajectory.csv");
    EXPECT_NE(traj.find("\n0.5,3,-30,-30,"), std::string::npos) << model;
    EXPECT_NE(traj.find("\n1,4,30,30,"), std::string::npos) << model;
    const auto m = read_json_file((dir / model / "metrics.json").string());
    EXPECT_EQ(m["active_robots_final"], 4) << model;
  }
}

// Item 7.
TEST(Hardening, ValidateAndRunAgreeOnTheNumberOfPhysicsSteps) {
  const auto dir = testing::temp_dir("hard-dt");
  write(dir / "dt.json", R"({"sim": {"dt": 0.016666667, "duration": 0.5}, "plan": {"max_acceleration": "unlimited"}})");
  EXPECT_EQ(run_polyform("validate dt.json", dir).code, 0);
  const auto r = run_polyform("run dt.json --no-render --quiet --out run", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
  write(dir / "bad.json", R"({"sim": {"dt": 0.017, "duration": 0.5}})");
  EXPECT_EQ(run_polyform("validate bad.json", dir).code, 2);
  EXPECT_EQ(run_polyform("run bad.json --no-render --out bad", dir).code, 2);
}

// Items 8 and 9, and the small ones of item 10.
TEST(Hardening, MalformedDocumentsAreBadInputBeforeAnythingRuns) {
  const auto dir = testing::temp_dir("hard-docs");
  struct Case {
    std::string text;
    std::string expect;
  };
  for (const Case& c :
       {Case{"{\"sim\": {\"duration\": 1e400}}", "big.json: (document): bad JSON at line 1, column 22"},
        Case{"null", "expected an experiment object"},
        Case{"{\"robots\": {\"count\": 3, \"count\": 4}}", "appears twice"},
        Case{"{\"robots\": {\"placement\": {\"seed\": 18446744073709551615}}}", "got 18446744073709551615"}}) {
    write(dir / "big.json", c.text);
    for (const char* cmd : {"validate big.json", "run big.json --no-render --out out"}) {
      const auto r = run_polyform(cmd, dir);
      EXPECT_EQ(r.code, 2) << cmd << ' ' << c.text << r.output;
      EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_FALSE(fs::exists(dir / "out.partial"));
  }
  // A folder that cannot be made is bad input, found before the robots are loaded.
  const auto proc = run_polyform(kQuick + " --out /proc/polyform/run", dir);
  EXPECT_EQ(proc.code, 2) << proc.output;
  EXPECT_NE(proc.output.find("cannot create the folder /proc/polyform"), std::string::npos) << proc.output;
}

}  // namespace
}  // namespace polyform
