#include "polyform/render/trail_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polyform::render {
namespace {

TEST(TrailRecorder, KeepsTheLastSecondsOldestFirst) {
  TrailRecorder rec(2.0, 0.0);
  for (int k = 0; k <= 50; ++k) {
    rec.add(7, 0.1 * k, Eigen::Vector2d(0.1 * k, 0.0));
  }
  const std::vector<Trail> trails = rec.trails(5.0);
  ASSERT_EQ(trails.size(), 1U);
  EXPECT_EQ(trails[0].robot_id, 7);
  EXPECT_NEAR(trails[0].points.front().x(), 3.0, 0.1 + 1e-9);
  EXPECT_DOUBLE_EQ(trails[0].points.back().x(), 5.0);
  EXPECT_LE(trails[0].points.size(), 22U);
}

TEST(TrailRecorder, SlowRobotsDoNotGrowTheirTrail) {
  TrailRecorder rec(100.0, 0.5);
  for (int k = 0; k < 1000; ++k) {
    rec.add(1, 0.01 * k, Eigen::Vector2d(0.001 * k, 0.0));  // 1 m in total
  }
  const std::vector<Trail> trails = rec.trails(10.0);
  ASSERT_EQ(trails.size(), 1U);
  EXPECT_LE(trails[0].points.size(), 4U);
  EXPECT_NEAR(trails[0].points.back().x(), 0.999, 1e-12);  // the newest position is exact
}

TEST(PolygonRing, OrdersActiveRobotsByAngle) {
  std::vector<RobotView> robots(5);
  const double xs[] = {1.0, -1.0, 0.0, 0.0, 5.0};
  const double ys[] = {0.0, 0.0, 1.0, -1.0, 5.0};
  for (int i = 0; i < 5; ++i) {
    robots[static_cast<std::size_t>(i)].x = xs[i];
    robots[static_cast<std::size_t>(i)].y = ys[i];
  }
  robots[4].active = false;
  const auto ring = polygon_ring(robots);
  ASSERT_EQ(ring.size(), 4U);
  // Counter-clockwise from -pi: (-1, 0) is at +pi so it comes last; (0, -1) first.
  EXPECT_EQ(ring[0], Eigen::Vector2d(0.0, -1.0));
  EXPECT_EQ(ring[1], Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(ring[2], Eigen::Vector2d(0.0, 1.0));
  EXPECT_EQ(ring[3], Eigen::Vector2d(-1.0, 0.0));
  EXPECT_TRUE(polygon_ring({robots[0]}).empty());
}

// One polygon is meant up to kMaxPolygonRobots active robots; a larger swarm gets no ring (a
// line through a thousand robots in angular order is a star, not a polygon).
TEST(PolygonRing, OnlyUpToTheLargestPolygonOfTheGainRule) {
  auto circle = [](std::size_t n) {
    std::vector<RobotView> robots(n);
    for (std::size_t i = 0; i < n; ++i) {
      robots[i].x = 50.0 * std::cos(0.1 * static_cast<double>(i));
      robots[i].y = 50.0 * std::sin(0.1 * static_cast<double>(i));
    }
    return robots;
  };
  EXPECT_EQ(polygon_ring(circle(kMaxPolygonRobots)).size(), kMaxPolygonRobots);
  EXPECT_TRUE(polygon_ring(circle(kMaxPolygonRobots + 1)).empty());
  EXPECT_TRUE(polygon_ring(circle(1000)).empty());
  auto one_failed = circle(kMaxPolygonRobots + 1);
  one_failed[3].active = false;  // the ring counts active robots only
  EXPECT_EQ(polygon_ring(one_failed).size(), kMaxPolygonRobots);
}

}  // namespace
}  // namespace polyform::render
