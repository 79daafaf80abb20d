#include "polyform/formation/neighbours.hpp"

#include <gtest/gtest.h>

#include <random>

namespace polyform {
namespace {

std::vector<Eigen::Vector2d> scatter(int n, double spread, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Eigen::Vector2d> q(static_cast<std::size_t>(n));
  for (auto& x : q) x = {u(rng), u(rng)};
  return q;
}

TEST(Neighbours, GridEqualsBruteForce) {
  struct Case {
    int n;
    double spread;
    double range;
  };
  for (const Case c : {Case{1, 10, 25}, Case{6, 10, 25}, Case{200, 150, 25}, Case{1000, 400, 25}, Case{300, 20, 3},
                       Case{50, 5000, 25}}) {
    auto q = scatter(c.n, c.spread, 11);
    q.push_back({1e6, -1e6});  // one far outlier stretches the grid
    NeighbourLists grid;
    NeighbourLists brute;
    find_neighbours(q, c.range, grid);
    find_neighbours_brute_force(q, c.range, brute);
    EXPECT_EQ(grid.offset, brute.offset) << c.n;
    EXPECT_EQ(grid.index, brute.index) << c.n;
  }
}

TEST(Neighbours, BoundaryIsExclusive) {
  const std::vector<Eigen::Vector2d> q = {{0, 0}, {25, 0}, {24.999, 0.0}};
  NeighbourLists lists;
  find_neighbours(q, 25.0, lists);
  ASSERT_EQ(lists.of(0).size(), 1U);
  EXPECT_EQ(lists.of(0)[0], 2);
}

}  // namespace
}  // namespace polyform
