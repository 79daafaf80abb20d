#pragma once
// Neighbour search within a fixed metric range: a uniform grid with cell size >= range, so
// building and querying stay O(N) for N robots at bounded density.
#include <Eigen/Core>

#include <span>
#include <vector>

namespace polyform {

/// Per-agent neighbour lists in compressed form: neighbours of i are
/// index[offset[i] .. offset[i+1]), ascending, each with ||q_i - q_j|| < range, j != i.
struct NeighbourLists {
  std::vector<int> offset;
  std::vector<int> index;

  /// find_neighbours' working memory, kept so that a search allocates nothing once warm.
  struct Grid {
    std::vector<int> cell_start;            ///< agents of cell c: sorted[cell_start[c] .. cell_start[c+1])
    std::vector<int> agent_cell;            ///< cell of agent i
    std::vector<int> sorted;                ///< agent ids in cell order, ascending within a cell
    std::vector<Eigen::Vector2d> sorted_q;  ///< their positions, in the same order
    std::vector<int> slot_offset;           ///< the lists by slot (position in `sorted`)
    std::vector<int> slot_index;
  } grid;

  [[nodiscard]] std::span<const int> of(int i) const {
    return {index.data() + offset[i], static_cast<std::size_t>(offset[i + 1] - offset[i])};
  }
};

/// Grid search (the one the law uses).
void find_neighbours(std::span<const Eigen::Vector2d> q, double range, NeighbourLists& out);
/// O(N^2) reference search with the same result, for tests.
void find_neighbours_brute_force(std::span<const Eigen::Vector2d> q, double range, NeighbourLists& out);

}  // namespace polyform
