#include "polyform/formation/neighbours.hpp"

#include <algorithm>
#include <cmath>

namespace polyform {

void find_neighbours(std::span<const Eigen::Vector2d> q, double range, NeighbourLists& out) {
  const int n = static_cast<int>(q.size());
  out.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  out.index.clear();
  if (n == 0) return;

  Eigen::Vector2d lo = q[0];
  Eigen::Vector2d hi = q[0];
  for (const auto& x : q) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  // Cells at least `range` wide; widened when robots are so spread out that a grid of that
  // cell size would hold far more cells than robots (keeps memory and time O(N)).
  double cell = range;
  const double max_cells = 4.0 * n + 16.0;
  const Eigen::Vector2d extent = hi - lo;
  while ((std::floor(extent.x() / cell) + 1) * (std::floor(extent.y() / cell) + 1) > max_cells) cell *= 2.0;
  const int nx = static_cast<int>(std::floor(extent.x() / cell)) + 1;
  const int ny = static_cast<int>(std::floor(extent.y() / cell)) + 1;

  auto cell_of = [&](const Eigen::Vector2d& x) {
    const int cx = std::min(nx - 1, static_cast<int>((x.x() - lo.x()) / cell));
    const int cy = std::min(ny - 1, static_cast<int>((x.y() - lo.y()) / cell));
    return cy * nx + cx;
  };

  // Counting sort of agents into cells.
  std::vector<int> cell_start(static_cast<std::size_t>(nx) * ny + 1, 0);
  std::vector<int> agent_cell(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    agent_cell[i] = cell_of(q[i]);
    ++cell_start[agent_cell[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
  std::vector<int> sorted(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) sorted[fill[agent_cell[i]]++] = i;

  const double range2 = range * range;
  for (int i = 0; i < n; ++i) {
    const std::size_t first = out.index.size();
    const int cx = agent_cell[i] % nx;
    const int cy = agent_cell[i] / nx;
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy) {
      for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx) {
        const int c = gy * nx + gx;
        for (int s = cell_start[c]; s < cell_start[c + 1]; ++s) {
          const int j = sorted[s];
          if (j != i && (q[j] - q[i]).squaredNorm() < range2) out.index.push_back(j);
        }
      }
    }
    // Ascending order makes sums identical to the brute-force search's, bit for bit.
    std::sort(out.index.begin() + static_cast<std::ptrdiff_t>(first), out.index.end());
    out.offset[i + 1] = static_cast<int>(out.index.size());
  }
}

void find_neighbours_brute_force(std::span<const Eigen::Vector2d> q, double range, NeighbourLists& out) {
  const int n = static_cast<int>(q.size());
  out.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  out.index.clear();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (j != i && (q[j] - q[i]).squaredNorm() < range * range) out.index.push_back(j);
    }
    out.offset[i + 1] = static_cast<int>(out.index.size());
  }
}

}  // namespace polyform
