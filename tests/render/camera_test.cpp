#include "polyform/render/camera.hpp"

#include <gtest/gtest.h>

namespace polyform::render {
namespace {

SceneFrame two_robots() {
  SceneFrame f;
  RobotView a;
  a.id = 0;
  a.x = 10.0;
  a.y = 0.0;
  RobotView b = a;
  b.id = 1;
  b.x = 20.0;
  RobotView failed = a;
  failed.id = 2;
  failed.x = -100.0;
  failed.active = false;
  f.robots = {a, b, failed};
  return f;
}

TEST(Camera, FollowLooksAtTheActiveRobotsCentroid) {
  CameraOptions o;
  const View v = make_view(two_robots(), o, 640, 480);
  EXPECT_NEAR(v.target.x(), 15.0, 1e-9);
  EXPECT_NEAR(v.target.y(), 0.0, 1e-9);
  const auto p = project(v, Eigen::Vector3d(15.0, 0.0, 0.0));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 320.0, 1e-6);
  EXPECT_NEAR(p->y(), 240.0, 1e-6);
  EXPECT_GT(v.eye.z(), 0.0);
}

TEST(Camera, FollowRegionIsASquareAroundTheActiveRobots) {
  CameraOptions o;
  o.follow_min_size = 4.0;
  o.follow_margin = 2.0;
  const Box2 r = follow_region(two_robots(), o);
  // Centroid (15, 0); radius 5 m plus the body's reach (default body: ~0.58 m).
  EXPECT_NEAR(0.5 * (r.min.x() + r.max.x()), 15.0, 1e-9);
  EXPECT_NEAR(r.max.x() - r.min.x(), r.max.y() - r.min.y(), 1e-9);
  EXPECT_GT(r.max.x() - 15.0, 2.0 * 5.0);
  EXPECT_LT(r.max.x() - 15.0, 2.0 * 6.0);
  // A given framing replaces it.
  o.framing = Box2{Eigen::Vector2d(100.0, 100.0), Eigen::Vector2d(110.0, 110.0)};
  EXPECT_NEAR(make_view(two_robots(), o, 64, 64).target.x(), 105.0, 1e-9);
}

TEST(Camera, FixedFramesAllContentIncludingFailedRobots) {
  CameraOptions o;
  o.kind = CameraKind::Fixed;
  const SceneFrame f = two_robots();
  const Box2 box = content_bounds(f);
  EXPECT_LT(box.min.x(), -100.0);
  EXPECT_GT(box.max.x(), 20.0);
  const View v = make_view(f, o, 640, 480);
  for (const RobotView& r : f.robots) {
    const auto p = project(v, Eigen::Vector3d(r.x, r.y, 0.0));
    ASSERT_TRUE(p.has_value());
    EXPECT_GE(p->x(), 0.0);
    EXPECT_LE(p->x(), 640.0);
    EXPECT_GE(p->y(), 0.0);
    EXPECT_LE(p->y(), 480.0);
  }
}

TEST(Camera, TopDownGrowsTheFramingToTheAspect) {
  CameraOptions o;
  o.kind = CameraKind::TopDown;
  o.framing = Box2{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(10.0, 10.0)};
  const View v = make_view(SceneFrame{}, o, 400, 200);  // 2:1, so x spans 20 m
  const auto left = project(v, Eigen::Vector3d(-5.0, 5.0, 0.0));
  const auto top = project(v, Eigen::Vector3d(5.0, 10.0, 0.0));
  ASSERT_TRUE(left && top);
  EXPECT_NEAR(left->x(), 0.0, 1e-6);
  EXPECT_NEAR(top->y(), 0.0, 1e-6);
  EXPECT_TRUE(v.orthographic);
}

}  // namespace
}  // namespace polyform::render
