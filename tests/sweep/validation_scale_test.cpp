// Validating a big sweep costs bytes per run, not kilobytes: issue 24, defect 6 (100,000 seeds
// took 3.35 GB and 33 s before the first run, since every run's document and experiment were
// kept; 1,000,000, the most a sweep may have, ran out of memory).
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "sweep/sweep_support.hpp"

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX declares it nowhere

namespace polyform::sweep {
namespace {

struct Measured {
  int code = -1;
  double seconds = 0;
  long peak_kb = 0;  // the child's peak resident set
};

// `polyform ARGS` in a child of its own, waited for with wait4 so that its peak memory is its own;
// its stdout and stderr go to `output`.
Measured measure_polyform(const std::vector<std::string>& args, const std::filesystem::path& output) {
  std::vector<std::string> argv = {POLYFORM_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  cargv.reserve(argv.size() + 1);
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&io, STDOUT_FILENO, STDERR_FILENO);
  Measured m;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, cargv[0], &io, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (spawned != 0) return m;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return m;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  m.peak_kb = usage.ru_maxrss;
  return m;
}

TEST(SweepScale, AHundredThousandSeedsAreValidatedInLittleMemory) {
  const auto dir = testing::temp_dir("sweep-scale");
  nlohmann::json doc = testing::small_sweep();
  doc["seeds"] = {{"from", 0}, {"to", 49999}};  // with the two k_c1 values: 100,000 runs
  testing::write_text(dir / "big.json", doc.dump());
  // --collect of a folder holding no sweep: the whole sweep is validated, then refused (exit 2).
  const Measured m = measure_polyform(
      {"sweep", (dir / "big.json").string(), "--collect", "--out", (dir / "none").string()}, dir / "output.txt");
  const std::string output = testing::read_file(dir / "output.txt");
  EXPECT_EQ(m.code, 2) << output;
  EXPECT_NE(output.find("holds no sweep (no sweep.json): nothing to collect"), std::string::npos) << output;
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // A sanitized binary's shadow memory and slowdown are the sanitizer's, not the product's:
  // there only the behaviour is checked (scripts/sanitizers.sh; the Release suite checks the rest).
#else
  EXPECT_LT(m.peak_kb, 200 * 1024) << "peak RSS " << m.peak_kb / 1024 << " MB";
  EXPECT_LT(m.seconds, 8.0);
#endif
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace polyform::sweep
