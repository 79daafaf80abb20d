#pragma once
// The way around the obstacles (law.gamma_route "around_obstacles", an option beyond the
// paper): the direction in which a robot sets off toward a target point along the shortest
// path in the plane less a set of discs. Pulling along it instead of straight at the target
// removes the local minima of the attraction behind an obstacle (docs/formation.md, "The way
// around the obstacles"). Pure geometry.
#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

#include "polyform/formation/agents.hpp"

namespace polyform {

/// The obstacles grown by a clearance, and grouped: discs that overlap once grown leave no way
/// between them, so a route goes around the whole group.
class ObstacleRoutes {
 public:
  /// Grows each circle by `margin + clearance` (m, >= 0) and groups the overlapping ones;
  /// circles that are barrier_only (stopped robots) are not gone around.
  void reset(std::span<const Circle> obstacles, double margin, double clearance);
  /// Whether the last reset was for exactly these obstacles (centres and radii; a law resets
  /// with its own margin and clearance, which do not change).
  [[nodiscard]] bool built_for(std::span<const Circle> obstacles) const;

  /// The unit direction of the first leg of a route from q to t around the grown discs, or
  /// nothing when the straight segment is free (then the route is the straight line). A target
  /// inside grown discs is moved out to the nearest grown circle, so the robot goes round to the
  /// near side first; a grown disc that holds q is cut to q's distance from its centre.
  /// Each blocking group is passed on the side whose tangent leg plus the straight line on to t
  /// is shorter.
  [[nodiscard]] std::optional<Eigen::Vector2d> first_leg(const Eigen::Vector2d& q, const Eigen::Vector2d& t) const;

  [[nodiscard]] std::span<const Circle> discs() const { return discs_; }
  /// The group of disc k (the index of its first disc).
  [[nodiscard]] int group(std::size_t k) const { return group_[k]; }

 private:
  /// One route's view of the discs: radii cut to the robot's distance, groups (split where the
  /// robot is closed in), and the groups already passed or not to be avoided.
  struct Query {
    std::vector<double> radius;
    std::vector<int> group;
    std::vector<char> skip;
  };
  /// Whether group g's discs (of these radii) close q in all round.
  [[nodiscard]] bool encloses(int g, const Eigen::Vector2d& q, std::span<const double> radius) const;
  /// The group whose discs (of these radii) the segment a-b enters first (nothing if none
  /// does), among the groups not in `skip`.
  [[nodiscard]] std::optional<int> first_blocking(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                  const Query& query) const;
  /// A group seen from a point, facing another: its tangent points on the left and the right
  /// (counter-clockwise and clockwise of the facing direction) and how far each turns (rad).
  struct Shadow {
    Eigen::Vector2d left = Eigen::Vector2d::Zero();
    Eigen::Vector2d right = Eigen::Vector2d::Zero();
    double turn_left = 0.0;
    double turn_right = 0.0;
  };
  [[nodiscard]] Shadow shadow(int g, const Eigen::Vector2d& from, const Eigen::Vector2d& toward,
                              const Query& query) const;
  /// The unit direction from q to the tangent point past group g (discs of these radii), on
  /// the side with the shorter way on to t.
  [[nodiscard]] Eigen::Vector2d tangent_past(int g, const Eigen::Vector2d& q, const Eigen::Vector2d& t,
                                             const Query& query) const;

  std::vector<Circle> given_;  // the obstacles of the last reset, as given
  std::vector<Circle> discs_;
  std::vector<int> group_;
};

}  // namespace polyform
