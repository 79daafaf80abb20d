#include "polyform/render/axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace polyform::render {

Ticks nice_ticks(double lo, double hi, int target, bool expand) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi < lo) {
    std::swap(lo, hi);
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::fabs(lo))) {
    const double pad = std::max(std::fabs(lo) * 0.1, 1e-3);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / static_cast<double>(std::max(target, 1));
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * power;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw * 0.999) {
      step = m * power;
      break;
    }
  }
  Ticks t;
  t.step = step;
  t.lo = expand ? std::floor(lo / step + 1e-9) * step : lo;
  t.hi = expand ? std::ceil(hi / step - 1e-9) * step : hi;
  const double first = std::ceil(t.lo / step - 1e-9) * step;
  for (int i = 0;; ++i) {
    double v = first + step * static_cast<double>(i);
    if (v > t.hi + step * 1e-9) {
      break;
    }
    if (std::fabs(v) < step * 1e-9) {
      v = 0.0;  // no "-0"
    }
    t.values.push_back(v);
  }
  return t;
}

std::string format_tick(double value, double step) {
  char buf[32];
  const double mag = std::max(std::fabs(value), step);
  if (mag >= 1e6 || step < 1e-4) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
    return buf;
  }
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace polyform::render
