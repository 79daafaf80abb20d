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

  // Counting sort of agents into cells (stable: ascending ids within a cell).
  NeighbourLists::Grid& g = out.grid;
  g.cell_start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  g.agent_cell.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    g.agent_cell[i] = cell_of(q[i]);
    ++g.cell_start[g.agent_cell[i] + 1];
  }
  for (std::size_t c = 1; c < g.cell_start.size(); ++c) g.cell_start[c] += g.cell_start[c - 1];
  g.sorted.resize(static_cast<std::size_t>(n));
  g.sorted_q.resize(static_cast<std::size_t>(n));
  {
    // Fill positions: cell_start shifted by one, restored by the fill itself.
    for (int i = 0; i < n; ++i) {
      const int slot = g.cell_start[g.agent_cell[i]]++;
      g.sorted[slot] = i;
      g.sorted_q[slot] = q[i];
    }
    for (std::size_t c = g.cell_start.size() - 1; c > 0; --c) g.cell_start[c] = g.cell_start[c - 1];
    g.cell_start[0] = 0;
  }

  // Agents are visited cell by cell, so that the cells searched stay in cache (in id order the
  // search was 2.7 times slower per agent at 4000 agents than at 1000), into lists by slot;
  // then the lists are copied into id order.
  const double range2 = range * range;
  g.slot_offset.assign(static_cast<std::size_t>(n) + 1, 0);
  std::size_t used = 0;
  for (int c = 0; c < nx * ny; ++c) {
    const int cx = c % nx;
    const int cy = c / nx;
    const int gx0 = std::max(0, cx - 1);
    const int gx1 = std::min(nx - 1, cx + 1);
    const int gy0 = std::max(0, cy - 1);
    const int gy1 = std::min(ny - 1, cy + 1);
    std::size_t candidates = 0;  // the same for every agent of the cell
    for (int gy = gy0; gy <= gy1; ++gy) candidates += g.cell_start[gy * nx + gx1 + 1] - g.cell_start[gy * nx + gx0];
    for (int slot = g.cell_start[c]; slot < g.cell_start[c + 1]; ++slot) {
      if (g.slot_index.size() < used + candidates) g.slot_index.resize(2 * (used + candidates));
      const std::size_t first = used;
      const int i = g.sorted[slot];
      const Eigen::Vector2d qi = g.sorted_q[slot];
      // The three cells of a row are consecutive in cell order: one run of agents per row.
      // Every candidate is written and kept only if it is a neighbour: no branch to mispredict
      // (at 10,000 agents the branchy test cost more than half the search).
      int* out_index = g.slot_index.data();
      for (int gy = gy0; gy <= gy1; ++gy) {
        const int end = g.cell_start[gy * nx + gx1 + 1];
        for (int s = g.cell_start[gy * nx + gx0]; s < end; ++s) {
          const int j = g.sorted[s];
          out_index[used] = j;
          used += static_cast<std::size_t>(((g.sorted_q[s] - qi).squaredNorm() < range2) & (j != i));
        }
      }
      // Ascending order makes sums identical to the brute-force search's, bit for bit.
      // Insertion sort: the lists are short (about six).
      for (std::size_t a = first + 1; a < used; ++a) {
        const int v = out_index[a];
        std::size_t b = a;
        for (; b > first && out_index[b - 1] > v; --b) out_index[b] = out_index[b - 1];
        out_index[b] = v;
      }
      g.slot_offset[slot + 1] = static_cast<int>(used);
      out.offset[i + 1] = g.slot_offset[slot + 1] - g.slot_offset[slot];
    }
  }
  for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  out.index.resize(used);
  for (int slot = 0; slot < n; ++slot) {
    std::copy(g.slot_index.begin() + g.slot_offset[slot], g.slot_index.begin() + g.slot_offset[slot + 1],
              out.index.begin() + out.offset[g.sorted[slot]]);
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

bool VerletNeighbours::stale(std::span<const Eigen::Vector2d> q, double range) const {
  if (range != range_ || q.size() != searched_.size()) return true;
  // Half the skin, less a margin far above the rounding of the squared-distance tests (which
  // grows with the coordinates' magnitude as well as with the range).
  double magnitude = 0.0;
  double moved2 = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    magnitude = std::max(magnitude, q[i].cwiseAbs().maxCoeff());
    moved2 = std::max(moved2, (q[i] - searched_[i]).squaredNorm());
  }
  const double allowed = 0.5 * skin_ - 1e-9 * (range + skin_ + magnitude);
  return !(allowed > 0.0 && moved2 <= allowed * allowed);  // a NaN position searches again
}

bool VerletNeighbours::refresh(std::span<const Eigen::Vector2d> q, double range) {
  ++calls_;
  if (!stale(q, range)) return false;
  ++searches_;
  range_ = range;
  searched_.assign(q.begin(), q.end());
  find_neighbours(q, range + skin_, candidates_);
  return true;
}

void VerletNeighbours::update(std::span<const Eigen::Vector2d> q, double range, NeighbourLists& out,
                              double search_range) {
  refresh(q, search_range);
  const int n = static_cast<int>(q.size());
  const double range2 = range * range;
  out.offset.resize(static_cast<std::size_t>(n) + 1);
  out.index.resize(candidates_.index.size());
  out.offset[0] = 0;
  int used = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& qi = q[i];
    for (int e = candidates_.offset[i]; e < candidates_.offset[i + 1]; ++e) {
      const int j = candidates_.index[e];
      out.index[used] = j;
      used += static_cast<int>((q[j] - qi).squaredNorm() < range2);  // find_neighbours' test, branch-free
    }
    out.offset[i + 1] = used;
  }
  out.index.resize(static_cast<std::size_t>(used));
}

}  // namespace polyform
