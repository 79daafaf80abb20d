#pragma once
// How close a set of robots is to a regular polygon, and what shape it has.
#include <Eigen/Core>

#include <span>
#include <string>

namespace polyform {

struct PolygonFit {
  double error = 0.0;                                  ///< RMS distance to the fitted polygon / R; NaN if K < 3
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< c (m)
  double radius = 0.0;                                 ///< mean distance to c, R (m)
  double phase = 0.0;                                  ///< best phase phi (rad)
};

/// Fits the regular K-gon: robots sorted by angle about c, vertex k at
/// c + R (cos(phi + 2 pi k/K), sin(phi + 2 pi k/K)) with the best phase
/// phi = atan2(sum sin(theta_k - 2 pi k/K), sum cos(theta_k - 2 pi k/K)).
PolygonFit fit_polygon(std::span<const Eigen::Vector2d> points);

/// "outer+inner": robots closer to the centroid than half the largest distance are inner.
std::string formation_shape(std::span<const Eigen::Vector2d> points);

/// Smallest centre-to-centre distance between any two points (inf for fewer than two).
/// A sweep over x-sorted points with a y-ordered window: exact (the brute-force minimum, bit for
/// bit), O(N log N) for any set.
double min_pair_distance(std::span<const Eigen::Vector2d> points);

}  // namespace polyform
