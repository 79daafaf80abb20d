#include "polyform/experiment/spacing_grid.hpp"

#include <algorithm>
#include <cmath>

namespace polyform {
namespace {

// Cell indices are clamped so that far-out or huge coordinates cannot overflow; clamped points
// share border cells, which only adds candidates (callers test the exact distance).
constexpr double kMaxCell = 1e9;

}  // namespace

SpacingGrid::SpacingGrid(double spacing) : inv_cell_(1.0 / spacing) {}

std::pair<std::int64_t, std::int64_t> SpacingGrid::cell(const Eigen::Vector2d& x) const {
  auto index = [&](double v) {
    return static_cast<std::int64_t>(std::clamp(std::floor(v * inv_cell_), -kMaxCell, kMaxCell));
  };
  return {index(x.x()), index(x.y())};
}

std::uint64_t SpacingGrid::key(std::int64_t cx, std::int64_t cy) {
  return (static_cast<std::uint64_t>(cx) << 32U) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffULL);
}

void SpacingGrid::insert(std::size_t id, const Eigen::Vector2d& x) {
  const auto [cx, cy] = cell(x);
  cells_[key(cx, cy)].push_back(id);
}

}  // namespace polyform
