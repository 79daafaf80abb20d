#pragma once
// A uniform hash grid over points in the plane, with cells as wide as the spacing asked about:
// every point closer than that to x lies in the 3 x 3 cells around x. Placement and the
// start-overlap checks use it, so that validating 100,000 robots is O(N), not O(N^2).
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace polyform {

class SpacingGrid {
 public:
  /// `spacing` > 0, m: the distance of the questions asked (near()).
  explicit SpacingGrid(double spacing);

  void insert(std::size_t id, const Eigen::Vector2d& x);
  /// The ids inserted in the 3 x 3 cells around x: every point closer than `spacing` to x is
  /// among them (and others, farther, may be).
  template <class F>
  void for_each_near(const Eigen::Vector2d& x, F&& f) const {
    const auto [cx, cy] = cell(x);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const std::size_t id : it->second) f(id);
      }
    }
  }

 private:
  [[nodiscard]] std::pair<std::int64_t, std::int64_t> cell(const Eigen::Vector2d& x) const;
  static std::uint64_t key(std::int64_t cx, std::int64_t cy);

  double inv_cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace polyform
