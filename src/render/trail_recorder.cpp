#include "polyform/render/trail_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace polyform::render {

TrailRecorder::TrailRecorder(double seconds, double min_step) : seconds_(seconds), min_step_(min_step) {}

void TrailRecorder::add(int id, double t, const Eigen::Vector2d& position) {
  std::deque<Point>& q = points_[id];
  if (q.size() >= 2 && (position - q[q.size() - 2].p).norm() < min_step_) {
    q.back() = Point{t, position};  // moving slowly: slide the newest point
    return;
  }
  q.push_back(Point{t, position});
}

std::vector<Trail> TrailRecorder::trails(double now) {
  std::vector<Trail> out;
  for (auto& [id, q] : points_) {
    while (!q.empty() && q.front().t < now - seconds_) {
      q.pop_front();
    }
    Trail trail;
    trail.robot_id = id;
    for (const Point& p : q) {
      if (p.t <= now) {
        trail.points.push_back(p.p);
      }
    }
    if (trail.points.size() >= 2) {
      out.push_back(std::move(trail));
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> polygon_ring(const std::vector<RobotView>& robots) {
  std::vector<Eigen::Vector2d> pts;
  for (const RobotView& r : robots) {
    if (r.active) {
      pts.emplace_back(r.x, r.y);
    }
  }
  if (pts.size() < 2 || pts.size() > kMaxPolygonRobots) {
    return {};
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : pts) {
    c += p;
  }
  c /= static_cast<double>(pts.size());
  std::stable_sort(pts.begin(), pts.end(), [&c](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.y() - c.y(), a.x() - c.x()) < std::atan2(b.y() - c.y(), b.x() - c.x());
  });
  return pts;
}

}  // namespace polyform::render
