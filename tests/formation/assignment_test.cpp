// The Hungarian assignment against trying every permutation.
#include "polyform/formation/assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace polyform {
namespace {

std::vector<double> random_costs(int n, std::mt19937& rng, bool integers) {
  std::uniform_real_distribution<double> real(0.0, 100.0);
  std::uniform_int_distribution<int> small(0, 4);  // many ties
  std::vector<double> c(static_cast<std::size_t>(n * n));
  for (double& x : c) x = integers ? small(rng) : real(rng);
  return c;
}

bool is_permutation(std::vector<int> columns) {
  std::sort(columns.begin(), columns.end());
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] != static_cast<int>(i)) return false;
  }
  return true;
}

TEST(Assignment, MatchesBruteForceOnSmallRandomMatrices) {
  std::mt19937 rng(7);
  for (int n = 1; n <= 7; ++n) {
    for (int trial = 0; trial < 40; ++trial) {
      const std::vector<double> c = random_costs(n, rng, trial % 2 == 1);
      const std::vector<int> hungarian = min_cost_assignment(c, n);
      ASSERT_EQ(hungarian.size(), static_cast<std::size_t>(n));
      EXPECT_TRUE(is_permutation(hungarian)) << "n " << n << " trial " << trial;
      const std::vector<int> brute = min_cost_assignment_brute_force(c, n);
      EXPECT_NEAR(assignment_cost(c, hungarian), assignment_cost(c, brute), 1e-9) << "n " << n << " trial " << trial;
    }
  }
}

TEST(Assignment, DistancesToPolygonVertices) {
  // Robots a little off the vertices of a square, listed out of order: each gets its own vertex.
  const std::vector<std::pair<double, double>> vertex{{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const std::vector<std::pair<double, double>> robot{{0.1, -0.9}, {-1.2, 0.1}, {0.9, 0.2}, {0.0, 1.1}};
  std::vector<double> c;
  for (const auto& r : robot) {
    for (const auto& v : vertex) c.push_back(std::hypot(r.first - v.first, r.second - v.second));
  }
  EXPECT_EQ(min_cost_assignment(c, 4), (std::vector<int>{3, 2, 0, 1}));
}

TEST(Assignment, EmptyAndWrongSizes) {
  EXPECT_TRUE(min_cost_assignment({}, 0).empty());
  const std::vector<double> three(3, 1.0);
  EXPECT_THROW((void)min_cost_assignment(three, 2), std::invalid_argument);
}

}  // namespace
}  // namespace polyform
