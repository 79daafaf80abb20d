#include "polyform/render/axis_ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polyform::render {
namespace {

TEST(AxisTicks, ExpandsToWholeSteps) {
  const Ticks t = nice_ticks(0.3, 9.3, 5, true);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 10.0);
  EXPECT_EQ(t.values, (std::vector<double>{0.0, 2.0, 4.0, 6.0, 8.0, 10.0}));
}

TEST(AxisTicks, KeepsTheRangeWithoutExpand) {
  const Ticks t = nice_ticks(-97.0, 83.0, 9, false);
  EXPECT_DOUBLE_EQ(t.step, 20.0);
  EXPECT_DOUBLE_EQ(t.values.front(), -80.0);
  EXPECT_DOUBLE_EQ(t.values.back(), 80.0);
  EXPECT_DOUBLE_EQ(t.lo, -97.0);
}

TEST(AxisTicks, FlatAndInvalidRangesStillGiveTicks) {
  EXPECT_GE(nice_ticks(5.0, 5.0, 4, true).values.size(), 2U);
  EXPECT_GE(nice_ticks(std::nan(""), 1.0, 4, true).values.size(), 2U);
}

TEST(AxisTicks, FormatsWithTheStepsDecimals) {
  EXPECT_EQ(format_tick(20.0, 20.0), "20");
  EXPECT_EQ(format_tick(0.25, 0.05), "0.25");
  EXPECT_EQ(format_tick(-1.5, 0.5), "-1.5");
  EXPECT_EQ(format_tick(2000000.0, 1000000.0), "2e+06");
}

}  // namespace
}  // namespace polyform::render
