#include "polyform/formation/neighbours.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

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

void expect_same(const NeighbourLists& got, const NeighbourLists& want, const std::string& where) {
  ASSERT_EQ(got.offset, want.offset) << where;
  ASSERT_EQ(got.index, want.index) << where;
}

// Random motion for many steps at a speed that makes the lists go stale every few dozen steps;
// pairs keep crossing the range, both ways. Every step's lists must be the brute-force search's.
TEST(VerletNeighbours, EqualBruteForceEveryStepUnderRandomMotion) {
  constexpr double kRange = 25.0;
  constexpr double kSkin = 5.0;
  for (const unsigned seed : {1U, 2U, 3U}) {
    auto q = scatter(300, 150.0, seed);
    std::mt19937_64 rng(seed + 100);
    std::normal_distribution<double> kick(0.0, 0.05);
    std::vector<Eigen::Vector2d> v(q.size(), Eigen::Vector2d::Zero());
    VerletNeighbours verlet(kSkin);
    NeighbourLists got;
    NeighbourLists want;
    NeighbourLists before;
    long crossings = 0;
    for (int step = 0; step < 600; ++step) {
      verlet.update(q, kRange, got);
      find_neighbours_brute_force(q, kRange, want);
      expect_same(got, want, "seed " + std::to_string(seed) + ", step " + std::to_string(step));
      if (step > 0 && (before.index != want.index)) ++crossings;
      before = want;
      for (std::size_t i = 0; i < q.size(); ++i) {
        v[i] += Eigen::Vector2d(kick(rng), kick(rng));
        v[i] *= 0.99;
        q[i] += v[i];
      }
    }
    EXPECT_GT(crossings, 300) << "pairs should enter and leave the range often";
    EXPECT_EQ(verlet.calls(), 600);
    EXPECT_GT(verlet.searches(), 5) << "the lists should go stale";
    EXPECT_LT(verlet.searches(), 300) << "and be reused most of the time";
  }
}

// Two agents that each move just under half the skin toward each other: from just outside
// range + skin they stay out of range (no search needed), from just inside they come within
// range and must be found without a search; a little further and the lists are searched again.
TEST(VerletNeighbours, HalfTheSkinIsTheLimitOfReuse) {
  constexpr double kRange = 25.0;
  constexpr double kSkin = 4.0;
  const double step = 0.5 * kSkin - 1e-3;
  NeighbourLists got;
  NeighbourLists want;
  {
    VerletNeighbours verlet(kSkin);
    std::vector<Eigen::Vector2d> q = {{0.0, 0.0}, {kRange + kSkin + 1e-6, 0.0}, {100.0, 100.0}};
    verlet.update(q, kRange, got);
    EXPECT_TRUE(got.index.empty());
    q[0].x() += step;
    q[1].x() -= step;  // 25.002 m apart: still out of range
    verlet.update(q, kRange, got);
    EXPECT_EQ(verlet.searches(), 1);
    EXPECT_TRUE(got.index.empty());
  }
  VerletNeighbours verlet(kSkin);
  std::vector<Eigen::Vector2d> q = {{0.0, 0.0}, {kRange + kSkin - 0.01, 0.0}, {100.0, 100.0}};
  verlet.update(q, kRange, got);
  EXPECT_TRUE(got.index.empty());
  q[0].x() += step;
  q[1].x() -= step;  // 24.992 m apart
  verlet.update(q, kRange, got);
  EXPECT_EQ(verlet.searches(), 1);
  find_neighbours_brute_force(q, kRange, want);
  expect_same(got, want, "within range after a reuse");
  ASSERT_EQ(got.index.size(), 2U);
  q[0].x() += 2e-3;  // agent 0 has now moved 2.001 m since the search: searched again
  verlet.update(q, kRange, got);
  EXPECT_EQ(verlet.searches(), 2);
  find_neighbours_brute_force(q, kRange, want);
  expect_same(got, want, "after the search");
}

// Agents joining, leaving (ids shift), a jump far away and a new range: each searches again,
// and the lists stay the brute-force search's.
TEST(VerletNeighbours, AgentsAddedRemovedOrJumpingAreSearchedAgain) {
  auto q = scatter(200, 100.0, 5);
  VerletNeighbours verlet(5.0);
  NeighbourLists got;
  NeighbourLists want;
  auto check = [&](const std::string& where, double range = 25.0) {
    verlet.update(q, range, got);
    find_neighbours_brute_force(q, range, want);
    expect_same(got, want, where);
  };
  check("start");
  check("unchanged");
  EXPECT_EQ(verlet.searches(), 1);
  q.push_back(q[7] + Eigen::Vector2d(1.0, 0.5));  // one joins next to agent 7
  check("added");
  EXPECT_EQ(verlet.searches(), 2);
  q.erase(q.begin() + 3);  // one leaves: every later index moves down by one
  check("removed");
  EXPECT_EQ(verlet.searches(), 3);
  // Same count, other agents: agent 10 replaced by one far from it.
  q[10] = q[50] + Eigen::Vector2d(0.3, -0.2);
  check("replaced");
  EXPECT_EQ(verlet.searches(), 4);
  check("another range", 30.0);
  EXPECT_EQ(verlet.searches(), 5);
  q.clear();
  check("none");
  q.push_back({1.0, 2.0});
  check("one");
}

TEST(VerletNeighbours, NoSkinSearchesEveryCall) {
  auto q = scatter(100, 60.0, 6);
  VerletNeighbours verlet(0.0);
  NeighbourLists got;
  NeighbourLists want;
  for (int step = 0; step < 3; ++step) {
    verlet.update(q, 25.0, got);
    find_neighbours_brute_force(q, 25.0, want);
    expect_same(got, want, "step " + std::to_string(step));
  }
  EXPECT_EQ(verlet.searches(), 3);
}

}  // namespace
}  // namespace polyform
