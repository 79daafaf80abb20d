#include "polyform/metrics/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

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

double brute_min_pair(const std::vector<Eigen::Vector2d>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t j = i + 1; j < pts.size(); ++j) best = std::min(best, (pts[i] - pts[j]).norm());
  }
  return best;
}

// The fast path must give the definition's number exactly, on the sets that break sweeps:
// ties (integer lattices), coincident points, lines along either axis, huge spreads.
TEST(MinPairDistance, SameNumberAsTheDefinitionOnRandomSets) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> lattice(0, 40);
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 2 + trial % 150;
    std::vector<Eigen::Vector2d> pts;
    const int kind = trial % 6;
    for (int i = 0; i < n; ++i) {
      switch (kind) {
        case 0: pts.emplace_back(1000.0 * unit(rng), 1000.0 * unit(rng)); break;
        case 1: pts.emplace_back(lattice(rng), lattice(rng)); break;  // ties and duplicates
        case 2: pts.emplace_back(3.0, 20.0 * i + unit(rng)); break;   // one vertical line
        case 3: pts.emplace_back(20.0 * i * unit(rng), -7.0); break;  // one horizontal line
        case 4: {                                                     // clusters 1e-6 m wide, 1e9 m apart
          const double far = (i % 3) * 1e9;
          pts.emplace_back(far + 1e-6 * unit(rng), -far + 1e-6 * unit(rng));
          break;
        }
        default: pts.emplace_back(std::ldexp(unit(rng), lattice(rng) - 20), std::ldexp(unit(rng), lattice(rng) - 20));
      }
    }
    if (trial % 7 == 0) pts.push_back(pts[static_cast<std::size_t>(trial) % pts.size()]);  // an exact duplicate
    const double fast = min_pair_distance(pts);
    const double brute = brute_min_pair(pts);
    ASSERT_EQ(fast, brute) << "trial " << trial << " kind " << kind << " n " << pts.size();
  }
}

TEST(MinPairDistance, CoincidentPointsAreZeroAndTwoPointsTheirDistance) {
  EXPECT_EQ(min_pair_distance(std::vector<Eigen::Vector2d>{{5, 5}, {1, 1}, {5, 5}}), 0.0);
  EXPECT_EQ(min_pair_distance(std::vector<Eigen::Vector2d>{{0, 0}, {3, 4}}), 5.0);
  EXPECT_TRUE(std::isinf(min_pair_distance(std::vector<Eigen::Vector2d>{})));
}

}  // namespace
}  // namespace polyform
