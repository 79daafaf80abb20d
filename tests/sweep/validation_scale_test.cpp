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

#include "polyform/sweep/sweep_spec.hpp"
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

// The summary keeps a digest of each run, not its metrics.json: issue 24 (--collect of 100,000
// runs peaked at 382 MB, 3.8 kB a run, since every run's metrics.json was held until the end).
// The growth of the peak from 2,000 to 12,000 runs is what the runs cost.
TEST(SweepScale, TheSummaryCostsBytesPerRun) {
  const auto dir = testing::temp_dir("sweep-summary-scale");
  auto collect = [&](int runs) {
    nlohmann::json doc = testing::small_sweep("printed_hexagon", runs / 2, 0.2);
    testing::write_text(dir / "big.json", doc.dump());
    const std::filesystem::path out = dir / ("out" + std::to_string(runs));
    // One run for real (it claims the folder and writes a run's metrics.json), then its copies.
    const Measured one = measure_polyform({"sweep", (dir / "big.json").string(), "--out", out.string(), "--task", "0",
                                           "--of", std::to_string(runs), "--quiet"},
                                          dir / "output.txt");
    EXPECT_EQ(one.code, 0) << testing::read_file(dir / "output.txt");
    const Sweep sweep = load_sweep(doc, "");
    const std::filesystem::path first = out / "runs" / sweep.runs.id(0) / "metrics.json";
    for (std::size_t i = 1; i < sweep.runs.size(); ++i) {
      const std::filesystem::path run = out / "runs" / sweep.runs.id(i);
      std::filesystem::create_directories(run);
      std::filesystem::copy_file(first, run / "metrics.json");
    }
    const Measured m = measure_polyform({"sweep", (dir / "big.json").string(), "--out", out.string(), "--collect"},
                                        dir / "output.txt");
    const std::string output = testing::read_file(dir / "output.txt");
    EXPECT_EQ(m.code, 0) << output;
    EXPECT_NE(output.find(std::to_string(runs) + " runs: " + std::to_string(runs) + " ok"), std::string::npos)
        << output;
    return m.peak_kb;
  };
  const long small = collect(2000);
  const long large = collect(12000);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  (void)small;
  (void)large;  // the sanitizer's shadow memory is not the product's (see above)
#else
  const double bytes_per_run = static_cast<double>(large - small) * 1024.0 / 10000.0;
  EXPECT_LT(bytes_per_run, 1000.0) << "peak RSS " << small / 1024 << " MB at 2,000 runs, " << large / 1024
                                   << " MB at 12,000";
#endif
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace polyform::sweep
