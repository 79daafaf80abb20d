#pragma once
// Tick positions for plot axes: steps of 1, 2 or 5 times a power of ten.
#include <string>
#include <vector>

namespace polyform::render {

struct Ticks {
  double lo = 0.0;  ///< the axis range (expanded to whole steps if asked)
  double hi = 1.0;
  double step = 0.1;
  std::vector<double> values;  ///< ticks within [lo, hi], ascending
};

/// About `target` ticks over [lo, hi]. With `expand`, lo and hi move out to whole steps.
/// A zero or invalid range is widened around its value.
[[nodiscard]] Ticks nice_ticks(double lo, double hi, int target, bool expand);

/// The tick's label with as many decimals as the step needs ("0", "2.5", "-0.25", "1e+06").
[[nodiscard]] std::string format_tick(double value, double step);

}  // namespace polyform::render
