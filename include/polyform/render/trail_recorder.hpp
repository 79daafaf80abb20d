#pragma once
// Keeps each robot's recent positions for the frames' trails, so the simulation loop only
// reports positions as it goes.
#include <Eigen/Core>

#include <deque>
#include <map>
#include <vector>

#include "polyform/render/scene.hpp"

namespace polyform::render {

class TrailRecorder {
 public:
  /// seconds: how much history a trail shows (RenderSpec::trail_seconds); min_step: positions
  /// closer than this (m) to the last kept one are not kept (keeps trails cheap when slow).
  explicit TrailRecorder(double seconds = 20.0, double min_step = 0.05);

  /// Adds robot `id`'s position at simulated time t (s, non-decreasing per robot).
  void add(int id, double t, const Eigen::Vector2d& position);
  /// The trails as of time `now`: positions newer than now - seconds, oldest first, plus
  /// `now`'s position if it was added. Older positions are dropped for good.
  [[nodiscard]] std::vector<Trail> trails(double now);

 private:
  struct Point {
    double t;
    Eigen::Vector2d p;
  };
  double seconds_;
  double min_step_;
  std::map<int, std::deque<Point>> points_;
};

/// The most active robots a ring is drawn through: a formation of one polygon is meant up to
/// here (the gain rule, `polyform gains`, covers N = 3 ... 30); a larger group is a swarm, and a
/// line through all of it in angular order is a star of crossing lines, not a polygon.
inline constexpr std::size_t kMaxPolygonRobots = 30;

/// The active robots' positions in angular order about their centroid: the formation's ring
/// (SceneFrame::polygon). Fewer than 2 or more than kMaxPolygonRobots active robots give an
/// empty ring (none is drawn).
[[nodiscard]] std::vector<Eigen::Vector2d> polygon_ring(const std::vector<RobotView>& robots);

}  // namespace polyform::render
