// The progress line's text: counts, failures, and the time left from this invocation's runs.
#include "polyform/sweep/progress.hpp"

#include <gtest/gtest.h>

namespace polyform::sweep {
namespace {

TEST(SweepProgress, LineCountsAndEstimatesTheTimeLeft) {
  const ProgressLine line(100, 20, false);
  EXPECT_EQ(line.text(20, 0, 0, 0.0), "sweep: 20/100 runs done");
  // 10 runs in 5 s by this invocation (the 20 before it do not count): 70 left take 35 s.
  EXPECT_EQ(line.text(30, 2, 0, 5.0), "sweep: 30/100 runs done, 2 failed, about 35 s left");
  EXPECT_EQ(line.text(99, 0, 1, 79.0), "sweep: 99/100 runs done, 1 not finished (worker errors), about 1 s left");
  EXPECT_EQ(line.text(100, 0, 0, 200.0), "sweep: 100/100 runs done, 3 min 20 s in all");
  EXPECT_EQ(format_duration(7530.0), "2 h 05 min");
  EXPECT_EQ(format_duration(-3.0), "0 s");
}

TEST(SweepProgress, DisabledLinePrintsNothing) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  ProgressLine off(4, 0, false, out);
  off.update(1, 0, 0);
  off.finish();
  EXPECT_EQ(std::ftell(out), 0L);
  ProgressLine on(4, 0, true, out);
  on.update(1, 0, 0);
  on.finish();
  EXPECT_GT(std::ftell(out), 0L);
  std::fclose(out);
}

}  // namespace
}  // namespace polyform::sweep
