// The output folder is replaced as a whole or not at all, and nothing the user made is removed.
#include "polyform/run/output_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "polyform/run/output_error.hpp"
#include "polyform/run/output_file.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string refusal(const fs::path& out) {
  try {
    OutputDir d(out, nullptr);
  } catch (const OutputError& e) {
    return e.what();
  }
  return {};
}

TEST(OutputDir, CommitReplacesAnEarlierRunOnlyAtTheEnd) {
  const auto root = testing::temp_dir("outdir-commit");
  const fs::path out = root / "run";
  fs::create_directories(out);
  write(out / "config.resolved.json", "old");
  {
    OutputDir d(out, nullptr);
    EXPECT_EQ(d.staging(), fs::path(out.string() + ".partial"));
    EXPECT_TRUE(fs::exists(d.staging() / kStagingLockFile));
    write(d.staging() / "config.resolved.json", "new");
    EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "old");  // untouched until commit
    d.commit();
  }
  EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "new");
  EXPECT_FALSE(fs::exists(out / kStagingLockFile));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);  // nothing left beside
}

TEST(OutputDir, AnAbandonedRunLeavesNothing) {
  const auto root = testing::temp_dir("outdir-abandon");
  { OutputDir d(root / "run", nullptr); }
  EXPECT_TRUE(fs::is_empty(root));
}

TEST(OutputDir, TrailingSlashAndDotNameTheSameFolder) {
  const auto root = testing::temp_dir("outdir-slash");
  EXPECT_EQ(normalise_out_dir(root / "t2/"), root / "t2");
  EXPECT_EQ(normalise_out_dir(root / "t2/."), root / "t2");
  OutputDir d(root.string() + "/t2/", nullptr);
  EXPECT_EQ(d.staging(), root / "t2.partial");  // not t2/.partial, inside the folder it replaces
}

// A name the file system cannot hold (with the .partial and .replaced-PID suffixes a run adds)
// is refused before anything is made: it used to end in a raw filesystem error with an empty
// parent folder left behind.
TEST(OutputDir, RefusesNamesTooLongForTheFileSystemBeforeMakingAnything) {
  const fs::path root = testing::temp_dir("out-long");
  const fs::path parent = root / "made";
  EXPECT_THROW(OutputDir(parent / std::string(250, 'a'), nullptr), OutputError);
  EXPECT_THROW(OutputDir(parent / std::string(256, 'b') / "run", nullptr), OutputError);
  std::string deep;
  for (int k = 0; k < 40; ++k) deep += std::string(100, 'c') + "/";
  EXPECT_THROW(OutputDir(parent / deep, nullptr), OutputError);
  EXPECT_FALSE(fs::exists(parent));
  EXPECT_NO_THROW(OutputDir(parent / std::string(231, 'd'), nullptr));
  fs::remove_all(root);
}

// A run killed between the two renames of a swap that is not atomic (a file system without
// RENAME_EXCHANGE) leaves no DIR: the earlier run in DIR.replaced-PID and, if the new one was
// complete, DIR.partial with the complete marker. The next run finishes the swap instead of
// deleting the new run as stale (and leaving the earlier one stranded).
TEST(OutputDir, TheNextRunFinishesASwapThatWasKilledHalfWay) {
  const fs::path root = testing::temp_dir("out-broken-swap");
  const fs::path dir = root / "run";
  auto leave = [&](bool complete) {
    fs::remove_all(root);
    fs::create_directories(root / "run.replaced-4242");
    write(root / "run.replaced-4242" / "metrics.json", "old");
    fs::create_directories(root / "run.partial");
    write(root / "run.partial" / "metrics.json", "new");
    write(root / "run.partial" / kStagingLockFile, "4243");
    if (complete) write(root / "run.partial" / kCompleteFile, "");
  };
  std::vector<std::string> notices;
  const OutputDir::Notice notice = [&](const std::string& n) { notices.push_back(n); };
  leave(true);
  { OutputDir next(dir, notice); }  // the next run of the folder, abandoned at once
  EXPECT_EQ(testing::read_file(dir / "metrics.json"), "new");
  EXPECT_FALSE(fs::exists(dir / kCompleteFile));
  EXPECT_FALSE(fs::exists(root / "run.replaced-4242"));
  ASSERT_FALSE(notices.empty());
  EXPECT_NE(notices.front().find("put in place the complete run"), std::string::npos) << notices.front();
  // Killed before the new run was complete: the earlier one goes back.
  leave(false);
  notices.clear();
  { OutputDir next(dir, notice); }
  EXPECT_EQ(testing::read_file(dir / "metrics.json"), "old");
  EXPECT_FALSE(fs::exists(root / "run.replaced-4242"));
  EXPECT_FALSE(fs::exists(root / "run.partial"));
  fs::remove_all(root);
}

// Fault injection at each step of the swap where the file system has no atomic exchange (NFS):
// whichever rename fails, a complete run stays at DIR (or the next run of DIR puts one there),
// the new run is never deleted, and the error says where each run is.
TEST(OutputDir, EachStepOfTheTwoRenameSwapCanFailAndNoRunIsLost) {
  const SwapCalls system = swap_calls();
  struct Restore {
    SwapCalls calls;
    ~Restore() { swap_calls() = calls; }
  } restore{system};
  const auto root = testing::temp_dir("outdir-inject");
  const fs::path out = root / "run";
  // The exchange is unsupported; rename number `fail` (1: the earlier run aside, 2: the new run
  // in, 3: the earlier run back) fails with EIO; returns commit's error ("" if none).
  auto attempt = [&](int fail, int also_fail = 0) {
    fs::remove_all(root);
    fs::create_directories(out);
    write(out / "config.resolved.json", "old");
    int calls = 0;
    swap_calls().exchange = [](const char*, const char*) {
      errno = EINVAL;
      return -1;
    };
    swap_calls().rename = [&, fail, also_fail](const char* from, const char* to) {
      ++calls;
      if (calls == fail || calls == also_fail) {
        errno = EIO;
        return -1;
      }
      return system.rename(from, to);
    };
    std::string error;
    {
      OutputDir d(out, nullptr);
      write(d.staging() / "config.resolved.json", "new");
      try {
        d.commit();
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    swap_calls() = system;
    return error;
  };
  const fs::path staging = out.string() + ".partial";

  EXPECT_EQ(attempt(0), "");  // no failure: the two renames replace the run
  EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "new");
  EXPECT_FALSE(fs::exists(out / kCompleteFile));

  std::string e = attempt(1);  // the earlier run cannot be moved aside: it stays, the new one is kept
  EXPECT_NE(e.find("cannot move the earlier run"), std::string::npos) << e;
  EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "old");
  EXPECT_EQ(testing::read_file(staging / "config.resolved.json"), "new");

  e = attempt(2);  // the new run cannot be moved in: the earlier one goes back
  EXPECT_NE(e.find("the earlier run is back in place"), std::string::npos) << e;
  EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "old");
  EXPECT_EQ(testing::read_file(staging / "config.resolved.json"), "new");
  { OutputDir next(out, nullptr); }  // the next run of the folder: the earlier run stays at DIR
  EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "old");

  e = attempt(2, 3);  // and cannot go back either: DIR is missing until the next run of it
  EXPECT_NE(e.find("the earlier run is in"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(testing::read_file(staging / "config.resolved.json"), "new");
  std::vector<std::string> notices;
  {
    OutputDir next(out, [&](const std::string& n) { notices.push_back(n); });
  }
  EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "new");  // the complete new run put in place
  ASSERT_FALSE(notices.empty());
  fs::remove_all(root);
}

// Fault injection for the syncs of the swap, with and without an atomic exchange: an fsync that
// fails before the new run is in place keeps it in staging and the earlier run at DIR; one that
// fails after (the parent folder's) leaves the new run at DIR and says it may not be durable.
TEST(OutputDir, EachSyncOfTheSwapCanFailAndNoRunIsLost) {
  const SwapCalls system = swap_calls();
  const std::function<int(int)> system_fsync = fsync_call();
  struct Restore {
    SwapCalls calls;
    std::function<int(int)> fsync;
    ~Restore() {
      swap_calls() = calls;
      fsync_call() = fsync;
    }
  } restore{system, system_fsync};
  const auto root = testing::temp_dir("outdir-inject-sync");
  const fs::path out = root / "run";
  const fs::path staging = out.string() + ".partial";
  // fsync number `fail` within commit fails with EIO; `atomic` chooses the exchange or the two
  // renames; returns (commit's error, the number of fsyncs commit made).
  auto attempt = [&](int fail, bool atomic) {
    fs::remove_all(root);
    fs::create_directories(out);
    write(out / "config.resolved.json", "old");
    std::string error;
    int calls = 0;
    {
      OutputDir d(out, nullptr);
      write(d.staging() / "config.resolved.json", "new");
      if (!atomic) {
        swap_calls().exchange = [](const char*, const char*) {
          errno = EINVAL;
          return -1;
        };
      }
      fsync_call() = [&, fail](int fd) {
        if (++calls == fail) {
          errno = EIO;
          return -1;
        }
        return system_fsync(fd);
      };
      try {
        d.commit();
      } catch (const std::exception& e) {
        error = e.what();
      }
      swap_calls() = system;
      fsync_call() = system_fsync;
    }
    return std::make_pair(error, calls);
  };

  for (const bool atomic : {true, false}) {
    SCOPED_TRACE(atomic ? "atomic exchange" : "two renames");
    const auto [none, syncs] = attempt(0, atomic);  // the staging folder, (the marker,) the parent
    EXPECT_EQ(none, "");
    EXPECT_EQ(syncs, atomic ? 2 : 3);
    EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "new");
    for (int fail = 1; fail < syncs; ++fail) {  // before the new run is in place
      SCOPED_TRACE("fsync " + std::to_string(fail));
      const std::string e = attempt(fail, atomic).first;
      EXPECT_NE(e.find("Input/output error"), std::string::npos) << e;
      EXPECT_NE(e.find("the new run is complete in " + staging.string()), std::string::npos) << e;
      EXPECT_NE(e.find("the earlier run unchanged in"), std::string::npos) << e;
      EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "old");
      EXPECT_EQ(testing::read_file(staging / "config.resolved.json"), "new");
    }
    const std::string e = attempt(syncs, atomic).first;  // the parent folder, after the swap
    EXPECT_NE(e.find("the new run is in " + out.string()), std::string::npos) << e;
    EXPECT_NE(e.find("may not survive a power cut"), std::string::npos) << e;
    EXPECT_EQ(testing::read_file(out / "config.resolved.json"), "new");
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_FALSE(fs::exists(out / kCompleteFile));
  }
  // With no earlier run (a plain rename), a failed sync of the staging folder keeps the new run.
  fs::remove_all(root);
  fs::create_directories(root);
  std::string error;
  {
    OutputDir d(out, nullptr);
    write(d.staging() / "config.resolved.json", "new");
    fsync_call() = [](int) {
      errno = EIO;
      return -1;
    };
    try {
      d.commit();
    } catch (const std::exception& e) {
      error = e.what();
    }
    fsync_call() = system_fsync;
  }
  EXPECT_NE(error.find("the new run is complete in"), std::string::npos) << error;
  EXPECT_EQ(testing::read_file(staging / "config.resolved.json"), "new");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(root);
}

TEST(OutputDir, RefusesTheCurrentFolderAndItsParents) {
  const auto root = testing::temp_dir("outdir-cwd");
  fs::create_directories(root / "a" / "b");
  const fs::path before = fs::current_path();
  fs::current_path(root / "a" / "b");
  const std::string here = refusal(".");
  const std::string parent = refusal("..");
  const std::string empty = refusal("");
  fs::current_path(before);
  EXPECT_NE(here.find("is the current folder"), std::string::npos) << here;
  EXPECT_NE(parent.find("is the current folder or contains it"), std::string::npos) << parent;
  EXPECT_NE(empty.find("empty"), std::string::npos) << empty;
  EXPECT_NE(refusal("/").find("root"), std::string::npos);
}

TEST(OutputDir, NeverRemovesAUsersFolderNamedLikeTheStagingFolder) {
  const auto root = testing::temp_dir("outdir-user-partial");
  fs::create_directories(root / "mine.partial");
  write(root / "mine.partial" / "thesis.tex", "x");
  const std::string e = refusal(root / "mine");
  EXPECT_NE(e.find("was not made by polyform"), std::string::npos) << e;
  EXPECT_EQ(testing::read_file(root / "mine.partial" / "thesis.tex"), "x");
  EXPECT_FALSE(fs::exists(root / "mine"));
}

TEST(OutputDir, NeverReplacesAUsersFolder) {
  const auto root = testing::temp_dir("outdir-user");
  fs::create_directories(root / "mine");
  write(root / "mine" / "thesis.tex", "x");
  EXPECT_NE(refusal(root / "mine").find("not a polyform output folder"), std::string::npos);
  EXPECT_EQ(testing::read_file(root / "mine" / "thesis.tex"), "x");
  EXPECT_FALSE(fs::exists(root / "mine.partial"));
}

// Issue 24, defect 11: a file put into a run's folder since (examples/analyse_run.py used to
// write analysis.png there) went without a word when the next run replaced the folder.
TEST(OutputDir, NeverReplacesAFolderHoldingFilesARunDidNotWrite) {
  const auto root = testing::temp_dir("outdir-theirs");
  const fs::path out = root / "run";
  fs::create_directories(out / "frames");
  for (const char* name : {"config.resolved.json", "metrics.json", "trajectory.csv", "video.mp4"})
    write(out / name, "");
  EXPECT_EQ(refusal(out), "");  // only a run's own files: replaced
  write(out / "analysis.png", "mine");
  const std::string why = refusal(out);
  EXPECT_NE(why.find("holds 1 file(s) a run did not write (analysis.png)"), std::string::npos) << why;
  EXPECT_EQ(testing::read_file(out / "analysis.png"), "mine");
  EXPECT_FALSE(fs::exists(root / "run.partial"));
}

TEST(OutputDir, ASecondRunIsRefusedWhileTheFirstHoldsTheFolder) {
  const auto root = testing::temp_dir("outdir-lock");
  OutputDir first(root / "run", nullptr);
  write(first.staging() / "trajectory.csv", "first");
  const std::string e = refusal(root / "run");
  EXPECT_NE(e.find("another polyform run (pid " + std::to_string(::getpid()) + ") is writing"), std::string::npos) << e;
  EXPECT_EQ(testing::read_file(first.staging() / "trajectory.csv"), "first");  // untouched
}

TEST(OutputDir, AStaleStagingFolderIsRemovedWithANotice) {
  const auto root = testing::temp_dir("outdir-stale");
  {
    OutputDir interrupted(root / "run", nullptr);
    write(interrupted.staging() / "trajectory.csv", "half");
    interrupted.keep(kInterruptedFile, R"({"signal": "SIGINT", "sim_time_s": 12.34})");
  }
  ASSERT_TRUE(fs::exists(root / "run.partial" / kInterruptedFile));  // kept, unlocked
  std::vector<std::string> notices;
  OutputDir next(root / "run", [&](const std::string& n) { notices.push_back(n); });
  ASSERT_EQ(notices.size(), 1U);
  EXPECT_NE(notices[0].find("interrupted by SIGINT at t = 12.3 s"), std::string::npos) << notices[0];
  EXPECT_FALSE(fs::exists(next.staging() / "trajectory.csv"));
}

}  // namespace
}  // namespace polyform
