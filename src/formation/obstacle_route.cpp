#include "polyform/formation/obstacle_route.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace polyform {
namespace {
// Closer than this a target is where the robot is: there is no direction to set off in.
constexpr double kSameSpot = 1e-9;  // m
// A disc cut to a robot's distance is cut this much (relative) more, so the robot is outside it.
constexpr double kEdge = 1e-9;
// Passes that move a target out of overlapping grown discs.
constexpr int kAimPasses = 4;

int find_root(std::vector<int>& parent, int k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

// 2-D cross product a x b: > 0 when b is counter-clockwise of a.
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d rotated(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
}  // namespace

void ObstacleRoutes::reset(std::span<const Circle> obstacles, double margin, double clearance) {
  given_.assign(obstacles.begin(), obstacles.end());
  discs_.clear();
  for (const Circle& o : given_) {
    if (!o.barrier_only) discs_.push_back({o.centre, o.radius + margin + clearance});  // no way around a stopped robot
  }
  std::vector<int> parent(discs_.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < discs_.size(); ++a) {
    for (std::size_t b = a + 1; b < discs_.size(); ++b) {
      const double reach = discs_[a].radius + discs_[b].radius;
      if ((discs_[a].centre - discs_[b].centre).squaredNorm() < reach * reach) {
        const int ra = find_root(parent, static_cast<int>(a));
        const int rb = find_root(parent, static_cast<int>(b));
        parent[std::max(ra, rb)] = std::min(ra, rb);  // a group is named by its first disc
      }
    }
  }
  group_.resize(discs_.size());
  for (std::size_t k = 0; k < discs_.size(); ++k) group_[k] = find_root(parent, static_cast<int>(k));
}

bool ObstacleRoutes::built_for(std::span<const Circle> obstacles) const {
  return !given_.empty() && std::equal(obstacles.begin(), obstacles.end(), given_.begin(), given_.end(),
                                       [](const Circle& a, const Circle& b) {
                                         return a.centre == b.centre && a.radius == b.radius &&
                                                a.barrier_only == b.barrier_only;
                                       });
}

std::optional<int> ObstacleRoutes::first_blocking(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                  const Query& query) const {
  const std::vector<double>& radius = query.radius;
  const Eigen::Vector2d d = b - a;
  const double dd = d.squaredNorm();
  std::optional<int> first;
  double first_entry = 2.0;
  for (std::size_t k = 0; k < discs_.size(); ++k) {
    if (query.skip[static_cast<std::size_t>(query.group[k])] != 0 || radius[k] <= 0.0) continue;
    const Eigen::Vector2d f = a - discs_[k].centre;
    const double c = f.squaredNorm() - radius[k] * radius[k];
    // |a + s d - centre|^2 = r^2, s in [0, 1]: the segment enters at the smaller root (a is
    // never inside: the radii are cut to a's distance).
    const double half_b = f.dot(d);
    const double disc = half_b * half_b - dd * c;
    if (half_b >= 0.0 || disc <= 0.0) continue;  // moving away, or passing outside
    const double entry = std::max(0.0, (-half_b - std::sqrt(disc)) / dd);
    if (entry >= 1.0) continue;
    if (entry < first_entry) {
      first_entry = entry;
      first = query.group[k];
    }
  }
  return first;
}

bool ObstacleRoutes::encloses(int g, const Eigen::Vector2d& q, std::span<const double> radius) const {
  // The discs' shadows seen from q, as angle intervals [start, start + width) from the x axis:
  // q is closed in when their union is the whole circle.
  std::vector<std::pair<double, double>> spans;
  for (std::size_t k = 0; k < discs_.size(); ++k) {
    if (group_[k] != g || radius[k] <= 0.0) continue;
    const Eigen::Vector2d v = discs_[k].centre - q;
    const double dist = v.norm();
    const double alpha = std::asin(std::min(radius[k], dist * (1.0 - kEdge)) / dist);
    double start = std::atan2(v.y(), v.x()) - alpha;
    if (start < 0.0) start += 2.0 * std::numbers::pi;
    spans.emplace_back(start, 2.0 * alpha);
  }
  if (spans.size() < 3) return false;  // two discs cannot close a hole (each shadow is under pi)
  std::sort(spans.begin(), spans.end());
  // Covered from the first start on, going round twice so that spans past 2 pi wrap.
  const double from = spans.front().first;
  double reach = from;
  for (int round = 0; round < 2; ++round) {
    for (const auto& [start, width] : spans) {
      const double s0 = start + 2.0 * std::numbers::pi * round;
      if (s0 > reach) return reach >= from + 2.0 * std::numbers::pi;
      reach = std::max(reach, s0 + width);
      if (reach >= from + 2.0 * std::numbers::pi) return true;
    }
  }
  return reach >= from + 2.0 * std::numbers::pi;
}

ObstacleRoutes::Shadow ObstacleRoutes::shadow(int g, const Eigen::Vector2d& from, const Eigen::Vector2d& toward,
                                              const Query& query) const {
  const std::vector<double>& radius = query.radius;
  const Eigen::Vector2d w = (toward - from).normalized();
  // Angles from w: each disc spans theta +- alpha, and the shadows of overlapping discs overlap,
  // so the group's is one interval [right, left], whose edges are tangent to its convex hull.
  double left = -std::numbers::pi;
  double right = std::numbers::pi;
  Shadow s;
  for (std::size_t k = 0; k < discs_.size(); ++k) {
    if (query.group[k] != g || radius[k] <= 0.0) continue;
    const Eigen::Vector2d v = discs_[k].centre - from;
    const double dist = v.norm();
    if (!(dist > 0.0)) continue;  // an aim point on a centre (a leg's end): no shadow to take
    const double r = std::min(radius[k], dist * (1.0 - kEdge));  // `from` is never inside
    const double theta = std::atan2(cross(w, v), w.dot(v));
    const double alpha = std::asin(r / dist);
    const double leg = std::sqrt(std::max(0.0, dist * dist - r * r));
    if (theta + alpha > left) {
      left = theta + alpha;
      s.left = from + leg * rotated(w, left);
    }
    if (theta - alpha < right) {
      right = theta - alpha;
      s.right = from + leg * rotated(w, right);
    }
  }
  s.turn_left = std::abs(left);
  s.turn_right = std::abs(right);
  return s;
}

Eigen::Vector2d ObstacleRoutes::tangent_past(int g, const Eigen::Vector2d& q, const Eigen::Vector2d& t,
                                             const Query& query) const {
  // Each way: q's tangent leg, across the group's hull to t's tangent point on the same side of
  // the line q-t, and on to t (the chord stands for the walk along the hull). The left of q->t
  // is the right seen from t looking back at q.
  const Shadow from_q = shadow(g, q, t, query);
  const Shadow from_t = shadow(g, t, q, query);
  const double way_left = (from_q.left - q).norm() + (from_t.right - from_q.left).norm() + (t - from_t.right).norm();
  const double way_right = (from_q.right - q).norm() + (from_t.left - from_q.right).norm() + (t - from_t.left).norm();
  // A tie (on a disc's edge with the target straight through it) goes the way that turns least.
  const bool go_left = way_left < way_right || (way_left == way_right && from_q.turn_left <= from_q.turn_right);
  const Eigen::Vector2d leg = go_left ? from_q.left - q : from_q.right - q;
  return leg.norm() > 0.0 ? Eigen::Vector2d(leg.normalized()) : Eigen::Vector2d((t - q).normalized());
}

std::optional<Eigen::Vector2d> ObstacleRoutes::first_leg(const Eigen::Vector2d& q, const Eigen::Vector2d& t) const {
  if (discs_.empty() || (t - q).norm() < kSameSpot) return std::nullopt;
  // A target inside grown discs is aimed at from outside: moved out to the nearest grown circle
  // (a few passes, for overlapping discs). Then the robot goes round to the near side and, once
  // the way there is straight, takes the printed pull the rest of the way in.
  Eigen::Vector2d aim = t;
  for (int pass = 0; pass < kAimPasses; ++pass) {
    bool moved = false;
    for (const Circle& disc : discs_) {
      const Eigen::Vector2d out = aim - disc.centre;
      const double dist = out.norm();
      if (dist >= disc.radius) continue;
      const Eigen::Vector2d way =
          dist > 0.0 ? Eigen::Vector2d(out / dist) : Eigen::Vector2d((q - disc.centre).normalized());
      aim = disc.centre + disc.radius * (1.0 + kEdge) * way;
      moved = true;
    }
    if (!moved) break;
  }
  if ((aim - q).norm() < kSameSpot) return std::nullopt;
  // A robot inside a grown disc (nearer an obstacle than the clearance) sees that disc cut to
  // its own distance: it is on the edge, and its way is along the tangent there.
  Query query;
  query.radius.resize(discs_.size());
  query.group = group_;
  for (std::size_t k = 0; k < discs_.size(); ++k)
    query.radius[k] = std::min(discs_[k].radius, (q - discs_[k].centre).norm() * (1.0 - kEdge));
  // A robot in a hole that a group closes all round (it came in through a gap narrower than
  // the clearance) passes that group's discs one by one: its way out is through a gap.
  for (std::size_t k = 0; k < discs_.size(); ++k) {
    if (group_[k] == static_cast<int>(k) && encloses(static_cast<int>(k), q, query.radius)) {
      for (std::size_t m = k; m < discs_.size(); ++m) {
        if (group_[m] == static_cast<int>(k)) query.group[m] = static_cast<int>(m);
      }
    }
  }
  // Where no pass found a way out (the target deep in a closed group), that group is not
  // avoided: the obstacle term keeps the robot off.
  query.skip.assign(discs_.size(), 0);
  for (std::size_t k = 0; k < discs_.size(); ++k) {
    if ((aim - discs_[k].centre).norm() < discs_[k].radius) query.skip[static_cast<std::size_t>(query.group[k])] = 1;
  }
  std::optional<Eigen::Vector2d> leg;
  Eigen::Vector2d target = aim;
  // Each pass aims past the first group in the way, at the tangent; a group that lies across
  // that leg is passed in its turn (a pocket between groups), each at most once.
  for (std::size_t pass = 0; pass < discs_.size(); ++pass) {
    const std::optional<int> g = first_blocking(q, target, query);
    if (!g) break;
    const Eigen::Vector2d dir = tangent_past(*g, q, target, query);
    query.skip[static_cast<std::size_t>(*g)] = 1;
    leg = dir;
    // The aim point of the next pass: along the leg, as far as the target.
    target = q + (target - q).norm() * dir;
  }
  return leg;
}

}  // namespace polyform
