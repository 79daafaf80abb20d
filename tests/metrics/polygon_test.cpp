#include "polyform/metrics/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace polyform {
namespace {

std::vector<Eigen::Vector2d> regular(int k, double radius, double phase, Eigen::Vector2d c) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < k; ++i) {
    const double a = phase + 2 * std::numbers::pi * i / k;
    out.push_back(c + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

TEST(PolygonError, ZeroForRegularPolygonsInAnyOrderAndPhase) {
  for (int k : {3, 5, 6, 15}) {
    auto pts = regular(k, 17.0, 0.37 * k, {80, 80});
    std::reverse(pts.begin(), pts.end());
    const PolygonFit fit = fit_polygon(pts);
    EXPECT_NEAR(fit.error, 0.0, 1e-12) << k;
    EXPECT_NEAR(fit.radius, 17.0, 1e-9);
    EXPECT_EQ(formation_shape(pts), std::to_string(k) + "+0");
  }
}

TEST(PolygonError, KnownValueForOneDisplacedVertex) {
  auto pts = regular(6, 10.0, 0.0, {0, 0});
  pts[0] = {12.0, 0.0};  // moved 2 m outward
  const PolygonFit fit = fit_polygon(pts);
  EXPECT_GT(fit.error, 0.05);
  EXPECT_LT(fit.error, 0.2);
}

TEST(PolygonError, PentagonWithCentreRobotIsFivePlusOne) {
  auto pts = regular(5, 20.0, 0.1, {0, 0});
  pts.emplace_back(0.5, -0.3);
  EXPECT_EQ(formation_shape(pts), "5+1");
  EXPECT_GT(fit_polygon(pts).error, 0.3);
}

TEST(PolygonError, UndefinedBelowThreeRobots) {
  const std::vector<Eigen::Vector2d> two = {{0, 0}, {1, 0}};
  EXPECT_TRUE(std::isnan(fit_polygon(two).error));
}

TEST(MinPairDistance, MatchesBruteForce) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(std::fmod(i * 37.1, 211.0), std::fmod(i * 91.7, 173.0));
  double brute = 1e300;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t j = i + 1; j < pts.size(); ++j) brute = std::min(brute, (pts[i] - pts[j]).norm());
  }
  EXPECT_DOUBLE_EQ(min_pair_distance(pts), brute);
  EXPECT_TRUE(std::isinf(min_pair_distance(std::vector<Eigen::Vector2d>{{1, 1}})));
}

}  // namespace
}  // namespace polyform
