#include "polyform/metrics/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

namespace polyform {
namespace {

Eigen::Vector2d centroid_of(std::span<const Eigen::Vector2d> points) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : points) c += p;
  return c / static_cast<double>(points.size());
}

}  // namespace

PolygonFit fit_polygon(std::span<const Eigen::Vector2d> points) {
  PolygonFit fit;
  const std::size_t K = points.size();
  if (K < 3) {
    fit.error = std::numeric_limits<double>::quiet_NaN();
    if (K > 0) fit.centroid = centroid_of(points);
    return fit;
  }
  fit.centroid = centroid_of(points);
  std::vector<double> angle(K);
  double radius = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    const Eigen::Vector2d d = points[k] - fit.centroid;
    angle[k] = std::atan2(d.y(), d.x());
    radius += d.norm();
  }
  fit.radius = radius / static_cast<double>(K);
  std::vector<std::size_t> order(K);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return angle[a] < angle[b]; });

  const double step = 2.0 * std::numbers::pi / static_cast<double>(K);
  double s = 0.0;
  double c = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    s += std::sin(angle[order[k]] - step * static_cast<double>(k));
    c += std::cos(angle[order[k]] - step * static_cast<double>(k));
  }
  fit.phase = std::atan2(s, c);
  if (fit.radius <= 0.0) {  // all robots on one point: no polygon at all
    fit.error = std::numeric_limits<double>::infinity();
    return fit;
  }
  double sum2 = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    const double a = fit.phase + step * static_cast<double>(k);
    const Eigen::Vector2d vertex = fit.centroid + fit.radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    sum2 += (points[order[k]] - vertex).squaredNorm();
  }
  fit.error = std::sqrt(sum2 / static_cast<double>(K)) / fit.radius;
  return fit;
}

std::string formation_shape(std::span<const Eigen::Vector2d> points) {
  if (points.empty()) return "0+0";
  const Eigen::Vector2d c = centroid_of(points);
  double largest = 0.0;
  for (const auto& p : points) largest = std::max(largest, (p - c).norm());
  int inner = 0;
  for (const auto& p : points) inner += (p - c).norm() < 0.5 * largest ? 1 : 0;
  return std::to_string(static_cast<int>(points.size()) - inner) + "+" + std::to_string(inner);
}

double min_pair_distance(std::span<const Eigen::Vector2d> points) {
  const std::size_t n = points.size();
  double best2 = std::numeric_limits<double>::infinity();
  if (n < 2) return best2;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a].x() < points[b].x(); });
  // Sweep in x with the points less than sqrt(best2) behind in x held ordered by y: a new point
  // is compared only with those less than sqrt(best2) away in y too. Every pair held is at least
  // sqrt(best2) apart, so a query meets a bounded number of them (packing): O(N log N) for any
  // set, however spread out or lined up (an x-only sweep is quadratic for points on a vertical
  // line). Skipped pairs have dx^2 or dy^2 >= best2, so their squared distance is too: the result
  // is the brute-force minimum, bit for bit.
  std::set<std::pair<double, std::size_t>> window;  // (y, index)
  std::size_t left = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const Eigen::Vector2d& pa = points[order[a]];
    for (; left < a; ++left) {
      const Eigen::Vector2d& pl = points[order[left]];
      const double dx = pa.x() - pl.x();
      if (dx * dx < best2) break;
      window.erase({pl.y(), order[left]});
    }
    const auto at = window.lower_bound({pa.y(), 0});
    for (auto it = at; it != window.end(); ++it) {
      const double dy = it->first - pa.y();
      if (dy * dy >= best2) break;
      best2 = std::min(best2, (points[it->second] - pa).squaredNorm());
    }
    for (auto it = at; it != window.begin();) {
      --it;
      const double dy = pa.y() - it->first;
      if (dy * dy >= best2) break;
      best2 = std::min(best2, (points[it->second] - pa).squaredNorm());
    }
    if (best2 == 0.0) return 0.0;  // coincident points: nothing can be closer
    window.emplace(pa.y(), order[a]);
  }
  return std::sqrt(best2);
}

}  // namespace polyform
