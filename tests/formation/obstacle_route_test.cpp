#include "polyform/formation/obstacle_route.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace polyform {
namespace {

ObstacleRoutes routes(const std::vector<Circle>& obstacles, double clearance = 0.0) {
  ObstacleRoutes r;
  r.reset(obstacles, 0.0, clearance);
  return r;
}

TEST(ObstacleRoute, AFreeSegmentIsTheStraightLine) {
  const ObstacleRoutes r = routes({{{0.0, 10.0}, 3.0}});
  EXPECT_FALSE(r.first_leg({-20.0, 0.0}, {20.0, 0.0}).has_value());
  EXPECT_FALSE(routes({}).first_leg({0.0, 0.0}, {5.0, 0.0}).has_value());
}

TEST(ObstacleRoute, AStoppedRobotIsNotGoneAround) {
  // law.failed_robots "neighbour": the barrier alone keeps robots off it.
  const ObstacleRoutes r = routes({{{0.0, 0.0}, 1.1, true}, {{0.0, 30.0}, 3.0}}, 2.0);
  ASSERT_EQ(r.discs().size(), 1u);
  EXPECT_FALSE(r.first_leg({-10.0, 0.0}, {10.0, 0.0}).has_value());
  EXPECT_TRUE(r.first_leg({-10.0, 30.0}, {10.0, 30.0}).has_value());
  EXPECT_TRUE(r.built_for(std::vector<Circle>{{{0.0, 0.0}, 1.1, true}, {{0.0, 30.0}, 3.0}}));
  EXPECT_FALSE(r.built_for(std::vector<Circle>{{{0.0, 0.0}, 1.1, false}, {{0.0, 30.0}, 3.0}}));
}

TEST(ObstacleRoute, ADiscInTheWayIsPassedAlongItsTangentOnTheShorterSide) {
  // Disc of radius 3 (1 + a clearance of 2) at the origin, q 10 m to its left, slightly below
  // the line through its centre: the way below is shorter, so the leg is the lower tangent.
  const ObstacleRoutes r = routes({{{0.0, 0.0}, 1.0}}, 2.0);
  const Eigen::Vector2d q(-10.0, -0.5);
  const auto leg = r.first_leg(q, {10.0, -0.5});
  ASSERT_TRUE(leg.has_value());
  EXPECT_NEAR(leg->norm(), 1.0, 1e-12);
  const Eigen::Vector2d v = -q;  // to the disc's centre
  const double alpha = std::asin(3.0 / v.norm());
  const double below = std::atan2(v.y(), v.x()) - alpha;
  EXPECT_NEAR(leg->x(), std::cos(below), 1e-9);
  EXPECT_NEAR(leg->y(), std::sin(below), 1e-9);
  // Mirrored above the line, the upper tangent.
  const auto up = r.first_leg({-10.0, 0.5}, {10.0, 0.5});
  ASSERT_TRUE(up.has_value());
  EXPECT_GT(up->y(), 0.0);
}

TEST(ObstacleRoute, ATargetInsideAnObstacleIsAimedAtFromItsNearSide) {
  const ObstacleRoutes r = routes({{{0.0, 0.0}, 3.0}});
  // From the far side the robot goes round (the target (1, 0) is moved out to (3, 0))...
  const auto round = r.first_leg({-10.0, 0.2}, {1.0, 0.0});
  ASSERT_TRUE(round.has_value());
  EXPECT_GT(round->y(), 0.2);
  // ... and from the near side the way is straight: the printed pull takes it in.
  EXPECT_FALSE(r.first_leg({10.0, 0.0}, {1.0, 0.0}).has_value());
}

TEST(ObstacleRoute, OverlappingDiscsArePassedAsOneAroundTheOuterDisc) {
  // Two discs overlapping once grown (gap 1 m, clearance 1 m each): a wall across y = 0 from
  // x = -1 to 7. From below the wall's left end, aiming at a point above its right part, the
  // way is round the left end (not between the discs, where there is no way).
  const ObstacleRoutes r = routes({{{0.0, 0.0}, 1.0}, {{4.0, 0.0}, 2.0}}, 1.0);
  EXPECT_EQ(r.group(0), r.group(1));
  const Eigen::Vector2d q(1.5, -12.0);
  const auto leg = r.first_leg(q, {2.5, 12.0});
  ASSERT_TRUE(leg.has_value());
  // The left tangent of disc 0 (radius 2) seen from q.
  const Eigen::Vector2d v = Eigen::Vector2d(0.0, 0.0) - q;
  const double left_edge = std::atan2(v.y(), v.x()) + std::asin(2.0 / v.norm());
  EXPECT_NEAR(std::atan2(leg->y(), leg->x()), left_edge, 1e-9);
  // Apart (clearance 0), the discs are separate groups, and the leg aims at the gap side of disc 0.
  const ObstacleRoutes apart = routes({{{0.0, 0.0}, 1.0}, {{4.0, 0.0}, 2.0}}, 0.0);
  EXPECT_NE(apart.group(0), apart.group(1));
}

TEST(ObstacleRoute, InsideAGrownDiscTheWayIsAlongItsEdge) {
  // q 2 m from the centre of a disc grown to 5 m, the target straight through it: the leg is
  // perpendicular to the radius, so the robot slides round instead of pressing in.
  const ObstacleRoutes r = routes({{{0.0, 0.0}, 1.0}}, 4.0);
  const auto leg = r.first_leg({-2.0, 0.0}, {10.0, 0.0});
  ASSERT_TRUE(leg.has_value());
  EXPECT_NEAR(leg->x(), 0.0, 1e-4);  // the disc is cut a hair inside q (1e-9 of its distance)
  EXPECT_NEAR(std::abs(leg->y()), 1.0, 1e-6);
  // Leaving the grown disc, the way out is free.
  EXPECT_FALSE(r.first_leg({-2.0, 0.0}, {-10.0, 0.0}).has_value());
}

TEST(ObstacleRoute, ADiscAcrossTheFirstLegIsPassedInItsTurn) {
  // A disc in the way and a second one where its lower tangent leads: the leg clears both.
  const ObstacleRoutes r = routes({{{0.0, 0.0}, 3.0}, {{-4.0, -5.0}, 1.5}});
  EXPECT_NE(r.group(0), r.group(1));
  const Eigen::Vector2d q(-12.0, -0.2);
  const auto leg = r.first_leg(q, {12.0, -0.2});
  ASSERT_TRUE(leg.has_value());
  // The leg is free of both discs all the way to the point abreast of the first.
  for (double s = 0.0; s <= 14.0; s += 0.05) {
    const Eigen::Vector2d p = q + s * *leg;
    EXPECT_GE((p - Eigen::Vector2d(0.0, 0.0)).norm(), 3.0 - 1e-9) << s;
    EXPECT_GE((p - Eigen::Vector2d(-4.0, -5.0)).norm(), 1.5 - 1e-9) << s;
  }
}

TEST(ObstacleRoute, ARobotClosedInByAGroupPassesItsDiscsOneByOne) {
  // Four discs whose grown circles overlap round a hole at the origin: from inside the hole the
  // whole group covers every direction, so the robot sets off through a gap, not round the group.
  std::vector<Circle> ring;
  for (int k = 0; k < 4; ++k) {
    const double a = k * std::numbers::pi / 2.0;
    ring.push_back({{10.0 * std::cos(a), 10.0 * std::sin(a)}, 4.0});
  }
  const ObstacleRoutes r = routes(ring, 4.0);  // grown to 8 m: neighbours 14.1 m apart overlap
  EXPECT_EQ(r.group(0), r.group(3));
  // Aiming at a point beyond the disc at (10, 0): the leg passes that disc on a side (into a
  // gap) and does not turn back.
  const auto leg = r.first_leg({0.0, 0.0}, {30.0, 0.0});
  ASSERT_TRUE(leg.has_value());
  EXPECT_GT(leg->x(), 0.0);
  EXPECT_GT(std::abs(leg->y()), 0.3);
}

// Whatever the layout, the robot and the target (inside discs, on a centre, in holes), a leg is a
// finite unit vector: the law multiplies it into the robots' commands.
TEST(ObstacleRoute, EveryLegIsAFiniteUnitVector) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-30.0, 30.0);
  std::uniform_real_distribution<double> size(0.5, 8.0);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<Circle> discs;
    const int k = 1 + trial % 6;
    for (int i = 0; i < k; ++i) discs.push_back({{coord(rng), coord(rng)}, size(rng)});
    const ObstacleRoutes r = routes(discs, trial % 3 == 0 ? 0.0 : 4.0);
    Eigen::Vector2d q(coord(rng), coord(rng));
    Eigen::Vector2d t(coord(rng), coord(rng));
    if (trial % 7 == 0) q = discs[0].centre;  // on a centre
    if (trial % 11 == 0) t = discs[k - 1].centre;
    const auto leg = r.first_leg(q, t);
    if (!leg) continue;
    ASSERT_TRUE(leg->allFinite()) << trial;
    EXPECT_NEAR(leg->norm(), 1.0, 1e-9) << trial;
  }
}

}  // namespace
}  // namespace polyform
