#include "polyform/experiment/placement.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "polyform/experiment/config_error.hpp"

namespace polyform {
namespace {

// mt19937_64 is specified bit-exactly by the standard; std::uniform_real_distribution is not.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

bool clear_of_obstacles(const Eigen::Vector2d& x, const std::vector<Obstacle>& obstacles) {
  for (const auto& o : obstacles) {
    if ((x - o.centre).norm() < o.radius) return false;
  }
  return true;
}

}  // namespace

std::vector<Pose2> place_robots(const RobotsSpec& robots, const GoalSpec& goal, const std::vector<Obstacle>& obstacles,
                                const std::string& file) {
  const Placement& pl = robots.placement;
  std::vector<Pose2> poses;
  std::mt19937_64 rng(pl.seed);
  if (pl.kind == Placement::Kind::Explicit) poses = pl.poses;
  const int max_attempts = 2000 * robots.count + 1000;
  int attempts = 0;
  while (pl.kind == Placement::Kind::Random && static_cast<int>(poses.size()) < robots.count) {
    if (++attempts > max_attempts) {
      throw ConfigError("/robots/placement",
                        "cannot place " + std::to_string(robots.count) + " robots at least " +
                            std::to_string(robots.min_spacing) + " m apart in the box centre +- half_extent (and " +
                            "outside the obstacles); enlarge half_extent or reduce robots.min_spacing",
                        file);
    }
    const Eigen::Vector2d x(pl.centre.x() + (2.0 * uniform01(rng) - 1.0) * pl.half_extent.x(),
                            pl.centre.y() + (2.0 * uniform01(rng) - 1.0) * pl.half_extent.y());
    bool ok = clear_of_obstacles(x, obstacles);
    for (const auto& other : poses) ok = ok && (other.position - x).norm() >= robots.min_spacing;
    if (!ok) continue;
    poses.push_back({x, std::numeric_limits<double>::infinity()});
  }
  for (auto& pose : poses) {
    if (std::isfinite(pose.theta)) continue;  // given explicitly
    switch (pl.heading) {
      case Placement::Heading::TowardGoal: {
        const Eigen::Vector2d to_goal = goal.position - pose.position;
        pose.theta = std::atan2(to_goal.y(), to_goal.x());
        break;
      }
      case Placement::Heading::Random: pose.theta = (2.0 * uniform01(rng) - 1.0) * std::numbers::pi; break;
      case Placement::Heading::Fixed: pose.theta = pl.heading_value; break;
    }
  }
  return poses;
}

}  // namespace polyform
