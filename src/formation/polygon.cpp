#include "polyform/formation/polygon.hpp"

#include <cmath>
#include <numbers>

namespace polyform {

double polygon_radius(int n, double side) { return side / (2.0 * std::sin(std::numbers::pi / n)); }

double polygon_side(int n, double radius) { return 2.0 * radius * std::sin(std::numbers::pi / n); }

std::vector<Agent> regular_polygon(int n, double radius, const Eigen::Vector2d& centre) {
  std::vector<Agent> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / n;
    out[k].q = centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return out;
}

}  // namespace polyform
