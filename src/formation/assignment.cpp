#include "polyform/formation/assignment.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace polyform {
namespace {

void check_size(std::span<const double> cost, int n) {
  if (n < 0 || cost.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n)) {
    throw std::invalid_argument("assignment: a cost matrix of " + std::to_string(cost.size()) +
                                " entries is not n x n for n = " + std::to_string(n));
  }
}

}  // namespace

std::vector<int> min_cost_assignment(std::span<const double> cost, int n) {
  check_size(cost, n);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto N = static_cast<std::size_t>(n);
  // 1-based with a virtual column 0: row_of[j] is the row given column j (0: none yet); u, v
  // are the potentials, kept so that u[i] + v[j] <= cost(i, j), with equality on the matching.
  std::vector<double> u(N + 1, 0.0);
  std::vector<double> v(N + 1, 0.0);
  std::vector<std::size_t> row_of(N + 1, 0);
  std::vector<std::size_t> way(N + 1, 0);  // the column before j on the shortest augmenting path
  std::vector<double> slack(N + 1);
  std::vector<char> used(N + 1);
  for (std::size_t i = 1; i <= N; ++i) {
    // Add row i: grow a tree of tight edges (Dijkstra on the reduced costs) from column 0 until
    // it reaches a free column, then flip the path.
    row_of[0] = i;
    std::size_t j0 = 0;
    std::fill(slack.begin(), slack.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = row_of[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= N; ++j) {
        if (used[j] != 0) continue;
        const double reduced = cost[(i0 - 1) * N + (j - 1)] - u[i0] - v[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          way[j] = j0;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= N; ++j) {
        if (used[j] != 0) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {  // flip the augmenting path back to column 0
      const std::size_t j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column(N, -1);
  for (std::size_t j = 1; j <= N; ++j) column[row_of[j] - 1] = static_cast<int>(j - 1);
  return column;
}

std::vector<int> min_cost_assignment_brute_force(std::span<const double> cost, int n) {
  check_size(cost, n);
  std::vector<int> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<int> best = perm;
  double best_cost = assignment_cost(cost, perm);
  while (std::next_permutation(perm.begin(), perm.end())) {
    const double c = assignment_cost(cost, perm);
    if (c < best_cost) {
      best_cost = c;
      best = perm;
    }
  }
  return best;
}

double assignment_cost(std::span<const double> cost, std::span<const int> columns) {
  const std::size_t n = columns.size();
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += cost[i * n + static_cast<std::size_t>(columns[i])];
  return total;
}

}  // namespace polyform
