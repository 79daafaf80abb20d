#pragma once
// The regular N-gon around the centre point: the formation the law is built to hold.
#include <vector>

#include "polyform/formation/agents.hpp"

namespace polyform {

/// Circumradius of the regular N-gon of side S: R = S / (2 sin(pi/N)) (m). N >= 2.
double polygon_radius(int n, double side);
/// Side of the regular N-gon of circumradius R: S = 2 R sin(pi/N) (m). N >= 2.
double polygon_side(int n, double radius);

/// The regular N-gon of circumradius R around `centre`, at rest: vertex k at angle 2 pi k / N.
std::vector<Agent> regular_polygon(int n, double radius, const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());

}  // namespace polyform
