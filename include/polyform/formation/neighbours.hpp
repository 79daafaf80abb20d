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

/// find_neighbours' result, kept up to date across calls with a Verlet list: candidates within
/// range + skin are searched on the grid only when some agent has moved more than half the skin
/// since the last search (or the agent count or range changed), and every call keeps those
/// candidates that pass find_neighbours' own test, ||q_j - q_i||^2 < range^2. Two agents that
/// each moved at most skin / 2 were within range + skin before if they are within range now, so
/// the lists are exactly find_neighbours', in the same ascending order.
class VerletNeighbours {
 public:
  /// skin >= 0 (m); 0 searches the grid on every call.
  explicit VerletNeighbours(double skin) : skin_(skin) {}

  /// The lists within `range` at q, as find_neighbours(q, range, out) would give them.
  void update(std::span<const Eigen::Vector2d> q, double range, NeighbourLists& out) { update(q, range, out, range); }
  /// The same, with the candidates searched within search_range (>= range) + skin, as
  /// refresh(q, search_range) keeps them.
  void update(std::span<const Eigen::Vector2d> q, double range, NeighbourLists& out, double search_range);
  /// update's first half: searches the grid again if the candidates may miss a pair within
  /// `range` at q; true if it did. Every pair within range is then among the candidates.
  bool refresh(std::span<const Eigen::Vector2d> q, double range);
  /// The lists within range + skin at the last search (a superset of the lists within range,
  /// ascending, symmetric: j is in i's list iff i is in j's).
  [[nodiscard]] const NeighbourLists& candidates() const { return candidates_; }

  /// Calls of update so far, and how many of them searched the grid.
  [[nodiscard]] long calls() const { return calls_; }
  [[nodiscard]] long searches() const { return searches_; }

 private:
  [[nodiscard]] bool stale(std::span<const Eigen::Vector2d> q, double range) const;

  double skin_;
  double range_ = -1.0;                    ///< range of the last search (-1: none yet)
  std::vector<Eigen::Vector2d> searched_;  ///< positions at the last search
  NeighbourLists candidates_;              ///< lists within range_ + skin_ at searched_
  long calls_ = 0;
  long searches_ = 0;
};

}  // namespace polyform
