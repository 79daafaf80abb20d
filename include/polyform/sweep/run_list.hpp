#pragma once
// The runs of a sweep: the product of its axes, in the fixed run order (first axis outermost,
// seeds innermost). A run is computed from its index when asked for, so the list costs nothing
// per run: a 1,000,000-run sweep holds no per-run state (its documents and experiments are built
// by Sweep::document and Sweep::experiment when needed, and dropped).
#include <cstddef>
#include <string>
#include <vector>

namespace polyform::sweep {

/// One run: a point of the product of the axes.
struct Run {
  std::size_t index = 0;            ///< position in the fixed run order, 0-based
  std::string id;                   ///< the zero-padded index ("0007"): its folder runs/<id>/
  std::vector<std::size_t> values;  ///< index into each axis's values, in axis order
  std::size_t group = 0;            ///< index of its combination of the non-seed axes
};

class RunList {
 public:
  RunList() = default;
  /// The product of axes of these sizes; `seeds`: the last axis is the seeds axis.
  RunList(std::vector<std::size_t> axis_sizes, bool seeds);

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  /// Run `index` (< size()).
  [[nodiscard]] Run operator[](std::size_t index) const;
  /// Run `index`; throws std::out_of_range past the end.
  [[nodiscard]] Run at(std::size_t index) const;
  /// The zero-padded id of run `index`: 4 digits, more past 10,000 runs.
  [[nodiscard]] std::string id(std::size_t index) const;
  /// Runs per combination of the non-seed axes (the number of seeds, 1 without a seeds axis).
  [[nodiscard]] std::size_t per_group() const { return per_group_; }
  /// Number of combinations of the non-seed axes.
  [[nodiscard]] std::size_t groups() const { return size_ / per_group_; }

 private:
  std::vector<std::size_t> axis_sizes_;
  std::size_t size_ = 1;
  std::size_t per_group_ = 1;
  std::size_t width_ = 4;
};

}  // namespace polyform::sweep
