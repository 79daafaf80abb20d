// Interrupting a sweep: SIGKILL of the whole sweep or of one worker partway, then the same
// command again. No run may be lost, none run twice, and no incomplete run counted complete.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <thread>

#include "sweep/sweep_support.hpp"

namespace polyform::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

// Starts `polyform sweep ARGS` in `cwd` with its output to `log`; returns its pid.
pid_t spawn_sweep(const fs::path& cwd, const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(127);
    FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (out == nullptr || dup2(fileno(stdout), STDERR_FILENO) < 0) _exit(127);
    std::vector<char*> argv;
    std::string binary = POLYFORM_BINARY;
    std::string sweep = "sweep";
    argv.push_back(binary.data());
    argv.push_back(sweep.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::vector<pid_t> children(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> out;
  pid_t c = 0;
  while (in >> c) out.push_back(c);
  return out;
}

// Gone, or a zombie nobody reaps (PID 1 in a container may not).
bool gone(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] == 'Z';
}

std::size_t complete_runs(const fs::path& runs) {
  std::size_t n = 0;
  if (!fs::exists(runs)) return 0;
  for (const auto& e : fs::directory_iterator(runs)) {
    if (e.path().extension().empty() && fs::exists(e.path() / "metrics.json")) ++n;
  }
  return n;
}

// metrics.json's inode per complete run (not staging folders, which hold a metrics.json just
// before their rename): a run redone gets a new file.
std::map<std::string, ino_t> inodes(const fs::path& runs) {
  std::map<std::string, ino_t> out;
  for (const auto& e : fs::directory_iterator(runs)) {
    if (!e.path().extension().empty()) continue;
    struct stat st {};
    if (stat((e.path() / "metrics.json").c_str(), &st) == 0) out[e.path().filename().string()] = st.st_ino;
  }
  return out;
}

std::size_t count_of(const std::string& output, const std::string& before) {
  const auto at = output.find(before);
  return at == std::string::npos ? 9999 : std::stoul(output.substr(output.rfind('(', at) + 1));
}

// 24 runs of about 50 ms each (fifteen robots, point masses).
json resume_sweep() {
  json s = small_sweep("printed_fifteen", 12, 100.0);
  s["name"] = "resume";
  return s;
}

TEST(SweepResume, KilledSweepResumesWithoutLosingOrRepeatingRuns) {
  const auto dir = temp_dir("sweep-kill");
  write_text(dir / "s.json", resume_sweep().dump());
  const CliResult reference = polyform_cli("sweep s.json --out reference --jobs 2 --quiet", dir);
  ASSERT_EQ(reference.code, 0) << reference.output;

  const pid_t pid = spawn_sweep(dir, {"s.json", "--out", "out", "--jobs", "2"}, dir / "log1");
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (complete_runs(dir / "out" / "runs") < 6 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(1ms);
  }
  const std::vector<pid_t> workers = children(pid);
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), -SIGKILL);
  for (pid_t w : workers) {  // they die with the sweep (PR_SET_PDEATHSIG)
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (!gone(w) && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(1ms);
    EXPECT_TRUE(gone(w)) << "worker " << w << " outlived the sweep";
  }
  const fs::path runs = dir / "out" / "runs";
  const auto before = inodes(runs);
  ASSERT_GE(before.size(), 6U);
  ASSERT_LT(before.size(), 24U) << "the sweep finished before it was killed";
  // What interruptions leave, and what must not count: a staged run with its metrics already
  // written but not renamed, a folder without metrics.json, and a truncated metrics.json.
  std::vector<std::string> missing;
  for (int i = 0; i < 24; ++i) {
    char id[12];  // room for any int: GCC at -O1 cannot see that i < 24
    std::snprintf(id, sizeof id, "%04d", i);
    if (!before.contains(id)) missing.emplace_back(id);
  }
  ASSERT_GE(missing.size(), 3U);
  fs::create_directories(runs / (missing[0] + ".partial"));
  write_text(runs / (missing[0] + ".partial") / "metrics.json", "{}");
  fs::create_directories(runs / missing[1]);
  write_text(runs / missing[1] / "config.resolved.json", "{}");
  fs::create_directories(runs / missing[2]);
  write_text(runs / missing[2] / "metrics.json", "{\"steps\": 6");
  // And a stale staging folder beside a complete run: removed, the run kept.
  fs::create_directories(runs / (before.begin()->first + ".partial"));

  const pid_t again = spawn_sweep(dir, {"s.json", "--out", "out", "--jobs", "2"}, dir / "log2");
  ASSERT_EQ(wait_exit(again), 0) << read_file(dir / "log2");
  const std::string log = read_file(dir / "log2");
  EXPECT_EQ(count_of(log, " run now"), 24 - before.size()) << log;
  EXPECT_TRUE(log.find(std::to_string(before.size()) + " already complete") != std::string::npos) << log;
  const auto after = inodes(runs);
  EXPECT_EQ(after.size(), 24U);
  for (const auto& [id, ino] : before) EXPECT_EQ(after.at(id), ino) << "run " << id << " was redone";
  for (const auto& e : fs::directory_iterator(runs)) {
    EXPECT_EQ(e.path().extension(), "") << e.path() << " left behind";
  }
  for (const char* f : {"summary.csv", "summary.json", "summary.md"}) {
    EXPECT_EQ(read_file(dir / "out" / f), read_file(dir / "reference" / f)) << f;
  }
}

TEST(SweepResume, KilledWorkerIsReportedAndRedoneByTheNextRun) {
  const auto dir = temp_dir("sweep-worker");
  write_text(dir / "s.json", resume_sweep().dump());
  // A kill can land just after a worker finished; try again then (it is rare).
  for (int attempt = 0; attempt < 5; ++attempt) {
    fs::remove_all(dir / "out");
    const pid_t pid = spawn_sweep(dir, {"s.json", "--out", "out", "--jobs", "2"}, dir / "log1");
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    pid_t victim = 0;
    while (victim == 0 && std::chrono::steady_clock::now() < deadline) {
      if (complete_runs(dir / "out" / "runs") >= 3) {
        // The newest live worker: the oldest child is often the one whose run just completed,
        // exiting or a zombie, and killing it changes nothing.
        const auto kids = children(pid);
        for (auto k = kids.rbegin(); k != kids.rend() && victim == 0; ++k) {
          if (!gone(*k)) victim = *k;
        }
      }
      if (victim == 0) std::this_thread::sleep_for(1ms);
    }
    ASSERT_NE(victim, 0);
    kill(victim, SIGKILL);
    const int code = wait_exit(pid);
    const std::string log = read_file(dir / "log1");
    if (code == 0) continue;  // the worker had already finished its run (renamed its folder)
    EXPECT_EQ(code, 1) << log;
    EXPECT_NE(log.find("did not finish: worker killed by signal 9"), std::string::npos) << log;
    EXPECT_NE(log.find("23 ok, 0 failed, 1 missing"), std::string::npos) << log;
    const CliResult collect = polyform_cli("sweep s.json --out out --collect", dir);
    EXPECT_EQ(collect.code, 3) << collect.output;
    const CliResult again = polyform_cli("sweep s.json --out out --jobs 2", dir);
    EXPECT_EQ(again.code, 0) << again.output;
    EXPECT_NE(again.output.find("24 ok, 0 failed, 0 missing (1 run now, 23 already complete)"), std::string::npos)
        << again.output;
    return;
  }
  FAIL() << "no worker could be killed mid-run in 5 attempts";
}

}  // namespace
}  // namespace polyform::testing
