// `polyform sweep --slurm`: the text of DIR/sweep.sbatch, its submission, and the round trip
// through a real Slurm (scripts/slurm-local.sh starts one on this machine): a 20-run sweep
// submitted as a job array must give the same summary.csv, byte for byte, as the same sweep run
// locally. Without sbatch or a responding node the round trip is skipped, never passed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "polyform/sweep/slurm.hpp"
#include "polyform/sweep/sweep_spec.hpp"
#include "support/shell.hpp"

namespace polyform::sweep {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& label) {
  const fs::path dir = fs::temp_directory_path() / ("polyform-test-" + label + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result shell(const std::string& cmd) {
  const testing::ShellResult s = testing::run_shell(cmd + " 2>&1");
  return {s.code, s.output};
}

std::string polyform(const std::string& args) { return "'" + std::string(POLYFORM_BINARY) + "' " + args; }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

SlurmOptions options(std::size_t runs, std::optional<std::size_t> chunk) {
  SlurmOptions o;
  o.polyform_binary = "/opt/polyform/bin/polyform";
  o.sweep_file = "/home/me/sweeps/hexagon_seeds.json";
  o.out_dir = "/scratch/me/hex";
  o.runs = runs;
  o.chunk = chunk;
  return o;
}

// Restores an environment variable when the test ends.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// ---- the sbatch file -------------------------------------------------------------------------

TEST(SlurmScript, IsAJobArrayWhoseTasksRunTheirShare) {
  const std::string text = sbatch_script(options(20, 5));
  const auto l = lines(text);
  ASSERT_FALSE(l.empty());
  EXPECT_EQ(l.front(), "#!/bin/bash");
  const std::set<std::string> set(l.begin(), l.end());
  for (const char* expected :
       {"#SBATCH --array=0-3", "#SBATCH --job-name=polyform-hexagon_seeds", "#SBATCH --ntasks=1",
        "#SBATCH --cpus-per-task=1", "#SBATCH --chdir=/scratch/me/hex",
        "#SBATCH --output=/scratch/me/hex/slurm/%A_%a.out", "#SBATCH --error=/scratch/me/hex/slurm/%A_%a.err"}) {
    EXPECT_EQ(set.count(expected), 1U) << expected << "\n" << text;
  }
  EXPECT_EQ(l.back(),
            "exec '/opt/polyform/bin/polyform' sweep '/home/me/sweeps/hexagon_seeds.json' --out '/scratch/me/hex' "
            "--task \"$SLURM_ARRAY_TASK_ID\" --of 4 --jobs 1");
  EXPECT_EQ(text.find("--partition"), std::string::npos) << "no partition unless asked: the cluster's default";
  EXPECT_EQ(text.back(), '\n');
}

TEST(SlurmScript, DirectivesComeBeforeTheFirstCommand) {
  // sbatch stops reading #SBATCH lines at the first line that is not a comment or blank.
  SlurmOptions o = options(7, 2);
  o.partition = "short";
  const auto l = lines(sbatch_script(o));
  bool command_seen = false;
  int directives = 0;
  for (const std::string& line : l) {
    if (line.rfind("#SBATCH", 0) == 0) {
      EXPECT_FALSE(command_seen) << line;
      ++directives;
    } else if (!line.empty() && line[0] != '#') {
      command_seen = true;
    }
  }
  EXPECT_EQ(directives, 8);
  EXPECT_TRUE(command_seen);
  const std::set<std::string> set(l.begin(), l.end());
  EXPECT_EQ(set.count("#SBATCH --partition=short"), 1U);
  EXPECT_EQ(set.count("#SBATCH --array=0-3"), 1U);  // ceil(7 / 2)
}

TEST(SlurmScript, TaskCountIsRunsOverChunkRoundedUp) {
  EXPECT_EQ(slurm_task_count(options(20, 5)), 4U);
  EXPECT_EQ(slurm_task_count(options(21, 5)), 5U);
  EXPECT_EQ(slurm_task_count(options(1, 5)), 1U);
  EXPECT_EQ(slurm_task_count(options(5, 100)), 1U);
  EXPECT_NE(sbatch_script(options(1, std::nullopt)).find("#SBATCH --array=0-0\n"), std::string::npos);
  // Default: one run per task, raised to stay within Slurm's default MaxArraySize.
  EXPECT_EQ(slurm_chunk(options(1000, std::nullopt)), 1U);
  EXPECT_EQ(slurm_task_count(options(1000, std::nullopt)), 1000U);
  EXPECT_EQ(slurm_chunk(options(2500, std::nullopt)), 3U);
  EXPECT_EQ(slurm_task_count(options(2500, std::nullopt)), 834U);
}

TEST(SlurmScript, EveryRunIsInExactlyOneTaskOfAtMostChunkRuns) {
  for (const std::size_t runs : {1U, 7U, 20U, 21U, 100U}) {
    for (const std::size_t chunk : {1U, 3U, 5U, 50U}) {
      const std::size_t tasks = slurm_task_count(options(runs, chunk));
      std::vector<int> seen(runs, 0);
      for (std::size_t t = 0; t < tasks; ++t) {
        const auto mine = share(runs, t, tasks);
        EXPECT_LE(mine.size(), chunk) << runs << " runs, chunk " << chunk << ", task " << t;
        EXPECT_FALSE(mine.empty()) << runs << " runs, chunk " << chunk << ", task " << t << ": an idle task";
        for (const std::size_t i : mine) ++seen.at(i);
      }
      for (std::size_t i = 0; i < runs; ++i) EXPECT_EQ(seen[i], 1) << runs << " runs, chunk " << chunk << ", run " << i;
    }
  }
}

TEST(SlurmScript, BadOptionsAreBadInput) {
  const auto expect_bad = [](const SlurmOptions& o, const std::string& expect) {
    try {
      (void)sbatch_script(o);
      ADD_FAILURE() << "accepted; expected: " << expect;
    } catch (const SlurmError& e) {
      EXPECT_EQ(e.exit_code(), 2) << e.what();
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  expect_bad(options(20, 0), "--chunk");
  expect_bad(options(0, 5), "no runs");
  expect_bad(options(5000, 2), "use --chunk 5");
  SlurmOptions o = options(20, 5);
  o.out_dir = "relative/dir";
  expect_bad(o, "absolute");
  o = options(20, 5);
  o.out_dir = "/scratch/my sweep";
  expect_bad(o, "cannot carry");
  o = options(20, 5);
  o.sweep_file = "/home/me/100%.json";
  expect_bad(o, "cannot carry");
  o = options(20, 5);
  o.partition = "short; rm -rf /";
  expect_bad(o, "--partition");
}

// ---- writing and submitting ------------------------------------------------------------------

SlurmOptions real_options(const fs::path& dir, std::size_t runs, std::size_t chunk) {
  SlurmOptions o;
  o.polyform_binary = POLYFORM_BINARY;
  o.sweep_file = dir / "sweep.json";
  o.out_dir = dir / "out";
  o.runs = runs;
  o.chunk = chunk;
  return o;
}

TEST(SlurmSubmit, NoSubmitWritesTheFileAndTheLogFolderOnly) {
  const fs::path dir = temp_dir("slurm-nosubmit");
  const SlurmSubmission s = write_and_submit_sbatch(real_options(dir, 9, 4), false);
  EXPECT_EQ(s.script, dir / "out" / "sweep.sbatch");
  EXPECT_EQ(s.tasks, 3U);
  EXPECT_EQ(s.chunk, 4U);
  EXPECT_FALSE(s.job_id.has_value());
  EXPECT_EQ(read_file(s.script), sbatch_script(real_options(dir, 9, 4)));
  EXPECT_TRUE(fs::is_directory(dir / "out" / "slurm"));
  EXPECT_FALSE(fs::exists(dir / "out" / "slurm" / "job_id"));
  fs::remove_all(dir);
}

TEST(SlurmSubmit, WithoutSbatchOnThePathItSaysSoAndSuggestsNoSubmit) {
  const fs::path dir = temp_dir("slurm-nosbatch");
  fs::create_directories(dir / "empty-bin");
  const ScopedEnv path("PATH", (dir / "empty-bin").string());
  try {
    (void)write_and_submit_sbatch(real_options(dir, 9, 4), true);
    ADD_FAILURE() << "submitted without sbatch";
  } catch (const SlurmError& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("sbatch not found"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--no-submit"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written when it cannot submit";
  fs::remove_all(dir);
}

// These two put a stand-in `sbatch` first on PATH to check how its answer is read; the real
// sbatch is exercised by SlurmRoundTrip below.
void fake_sbatch(const fs::path& bin, const std::string& body) {
  fs::create_directories(bin);
  write_file(bin / "sbatch", "#!/bin/sh\n" + body + "\n");
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
}

TEST(SlurmSubmit, TheJobIdIsPrintedBySbatchAndSavedInDir) {
  const fs::path dir = temp_dir("slurm-jobid");
  fake_sbatch(dir / "bin", "echo \"$@\" > '" + (dir / "args").string() + "'; echo '4711;cluster'");
  const ScopedEnv path("PATH", (dir / "bin").string() + ":/usr/bin:/bin");
  const SlurmSubmission s = write_and_submit_sbatch(real_options(dir, 9, 4), true);
  ASSERT_TRUE(s.job_id.has_value());
  EXPECT_EQ(*s.job_id, "4711");
  EXPECT_EQ(read_file(dir / "out" / "slurm" / "job_id"), "4711\n");
  EXPECT_EQ(read_file(dir / "args"), "--parsable " + (dir / "out" / "sweep.sbatch").string() + "\n");
  fs::remove_all(dir);
}

TEST(SlurmSubmit, ARefusalOfSbatchIsAFailureWithItsMessage) {
  const fs::path dir = temp_dir("slurm-refused");
  fake_sbatch(dir / "bin", "echo 'sbatch: error: invalid partition specified: nope' >&2; exit 1");
  const ScopedEnv path("PATH", (dir / "bin").string() + ":/usr/bin:/bin");
  try {
    (void)write_and_submit_sbatch(real_options(dir, 9, 4), true);
    ADD_FAILURE() << "a refused submission reported as submitted";
  } catch (const SlurmError& e) {
    EXPECT_EQ(e.exit_code(), 1);
    EXPECT_NE(std::string(e.what()).find("invalid partition specified: nope"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "slurm" / "job_id"));
  fs::remove_all(dir);
}

// ---- the command ---------------------------------------------------------------------------------

fs::path write_small_sweep(const fs::path& dir, int seeds) {
  write_file(dir / "sweep.json", R"({
  "name": "slurm_cli",
  "base": ")" + std::string(POLYFORM_SOURCE_DIR) +
                                     R"(/configs/printed_hexagon.json",
  "overrides": {"/sim/model": "point-mass", "/sim/duration": 20},
  "seeds": {"from": 1, "to": )" + std::to_string(seeds) +
                                     R"(}
})");
  return dir / "sweep.json";
}

TEST(SlurmCommand, NoSubmitClaimsDirAndWritesTheScriptOnly) {
  const fs::path dir = temp_dir("slurm-cli-nosubmit");
  const fs::path sweep = write_small_sweep(dir, 7);
  const Result r = shell(polyform("sweep '" + sweep.string() + "' --out '" + (dir / "out").string() +
                                  "' --slurm --no-submit --chunk 3 --partition short"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("7 runs in 3 Slurm array tasks of up to 3 runs"), std::string::npos) << r.output;
  const std::string script = read_file(dir / "out" / "sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos) << script;
  EXPECT_NE(script.find("exec '" + fs::canonical(POLYFORM_BINARY).string() + "' sweep '" + sweep.string() + "'"),
            std::string::npos)
      << script;
  EXPECT_TRUE(fs::exists(dir / "out" / "sweep.json")) << "the tasks find the sweep's identity";
  EXPECT_FALSE(fs::exists(dir / "out" / "slurm" / "job_id"));
  EXPECT_TRUE(fs::is_empty(dir / "out" / "runs")) << "--slurm runs nothing itself";
  fs::remove_all(dir);
}

TEST(SlurmCommand, WithoutSbatchItIsBadInputAndWritesNothing) {
  const fs::path dir = temp_dir("slurm-cli-nosbatch");
  const fs::path sweep = write_small_sweep(dir, 3);
  fs::create_directories(dir / "bin");
  fs::create_symlink("/bin/sh", dir / "bin" / "sh");
  // PATH holds only a shell: no sbatch.
  const Result r = shell("PATH='" + (dir / "bin").string() + "' " +
                         polyform("sweep '" + sweep.string() + "' --out '" + (dir / "out").string() + "' --slurm"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("sbatch not found"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--no-submit"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(SlurmCommand, SlurmFlagsAreCheckedBeforeAnythingIsWritten) {
  const fs::path dir = temp_dir("slurm-cli-flags");
  const fs::path sweep = write_small_sweep(dir, 3);
  const std::string base = polyform("sweep '" + sweep.string() + "' --out '" + (dir / "out").string() + "' ");
  for (const char* args : {"--chunk 2", "--partition short", "--no-submit", "--slurm --jobs 2", "--slurm --collect",
                           "--slurm --task 0 --of 2", "--slurm --no-submit --chunk 0", "--slurm --chunk"}) {
    const Result r = shell(base + args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << args;
  }
  fs::remove_all(dir);
}

// ---- the round trip through a real Slurm -------------------------------------------------------

// Why a real Slurm cannot be used here, or "" when it can.
std::string slurm_unavailable() {
  if (shell("command -v sbatch").code != 0)
    return "sbatch is not on PATH (scripts/slurm-local.sh starts a local Slurm)";
  if (shell("command -v squeue").code != 0) return "squeue is not on PATH";
  const Result nodes = shell("timeout 20 sinfo -h -N -o '%T'");
  for (const std::string& state : lines(nodes.output)) {
    if (state == "idle" || state == "mixed" || state == "allocated" || state == "completing") return "";
  }
  return "no Slurm node responds (sinfo: '" + nodes.output + "'; scripts/slurm-local.sh starts one)";
}

TEST(SlurmRoundTrip, AJobArrayGivesTheSameSummaryAsALocalSweep) {
  if (const std::string why = slurm_unavailable(); !why.empty()) GTEST_SKIP() << why;
  const auto started = std::chrono::steady_clock::now();
  // Next to the build, not in /tmp: on a real cluster the build folder is the shared one.
  const fs::path dir = fs::path(POLYFORM_BINARY).parent_path() / ("slurm-roundtrip-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file(dir / "sweep.json", R"({
  "name": "slurm_roundtrip",
  "base": ")" + std::string(POLYFORM_SOURCE_DIR) +
                                     R"(/configs/printed_hexagon.json",
  "overrides": {"/sim/model": "point-mass", "/sim/duration": 20},
  "seeds": {"from": 1, "to": 20}
})");
  const fs::path on_slurm = dir / "on-slurm";
  const fs::path local = dir / "local";

  const Result submit = shell(
      polyform("sweep '" + (dir / "sweep.json").string() + "' --out '" + on_slurm.string() + "' --slurm --chunk 5"));
  ASSERT_EQ(submit.code, 0) << submit.output;
  const std::string job = [&] {
    std::string id = read_file(on_slurm / "slurm" / "job_id");
    while (!id.empty() && id.back() == '\n') id.pop_back();
    return id;
  }();
  ASSERT_FALSE(job.empty()) << submit.output;
  EXPECT_NE(submit.output.find(job), std::string::npos) << "the job id is printed:\n" << submit.output;
  EXPECT_NE(read_file(on_slurm / "sweep.sbatch").find("#SBATCH --array=0-3\n"), std::string::npos);

  // Wait for the array: every task in a final state (squeue keeps finished jobs for MinJobAge).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(4);
  std::vector<std::string> states;
  for (;;) {
    const Result q = shell("squeue -h -t all -r -j " + job + " -o '%i %T'");
    states = lines(q.output);
    bool active = states.empty();  // not listed yet
    for (const std::string& s : states) {
      for (const char* a : {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED", "REQUEUED", "RESIZING"}) {
        if (s.find(a) != std::string::npos) active = true;
      }
    }
    if (!active) break;
    if (std::chrono::steady_clock::now() > deadline) {
      shell("scancel " + job);
      FAIL() << "job " << job << " did not finish within 4 minutes:\n" << q.output << shell("sinfo -N -l").output;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  ASSERT_EQ(states.size(), 4U) << "four array tasks";
  for (const std::string& s : states) {
    EXPECT_NE(s.find("COMPLETED"), std::string::npos) << s << "\n" << read_file(on_slurm / "slurm" / (job + "_0.err"));
  }
  for (int task = 0; task < 4; ++task) {
    const std::string log = job + "_" + std::to_string(task);
    EXPECT_TRUE(fs::exists(on_slurm / "slurm" / (log + ".out"))) << log;
    EXPECT_TRUE(fs::exists(on_slurm / "slurm" / (log + ".err"))) << log;
  }
  std::size_t run_folders = 0;
  for (const auto& entry : fs::directory_iterator(on_slurm / "runs")) {
    if (fs::exists(entry.path() / "metrics.json")) ++run_folders;
  }
  EXPECT_EQ(run_folders, 20U) << "the array tasks ran the 20 runs";

  const Result collect =
      shell(polyform("sweep '" + (dir / "sweep.json").string() + "' --out '" + on_slurm.string() + "' --collect"));
  ASSERT_EQ(collect.code, 0) << collect.output;
  const Result run_local =
      shell(polyform("sweep '" + (dir / "sweep.json").string() + "' --out '" + local.string() + "' --jobs 2"));
  ASSERT_EQ(run_local.code, 0) << run_local.output;

  const std::string summary = read_file(on_slurm / "summary.csv");
  EXPECT_EQ(lines(summary).size(), 21U) << "a header and 20 runs:\n" << summary;
  EXPECT_EQ(summary, read_file(local / "summary.csv"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "round trip through Slurm job " << job << ": " << seconds << " s\n";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polyform::sweep
