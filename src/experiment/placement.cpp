#include "polyform/experiment/placement.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "polyform/experiment/spacing_grid.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"

namespace polyform {
namespace {

// mt19937_64 is specified bit-exactly by the standard; std::uniform_real_distribution is not.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

bool clear_of_obstacles(const Eigen::Vector2d& x, const std::vector<Cylinder>& obstacles) {
  for (const auto& o : obstacles) {
    if ((x - o.centre).norm() < o.radius) return false;
  }
  return true;
}

}  // namespace

std::vector<Pose2> place_robots(const RobotsSpec& robots, const GoalSpec& goal, const std::vector<Cylinder>& obstacles,
                                const std::string& file) {
  const Placement& pl = robots.placement;
  std::vector<Pose2> poses;
  std::mt19937_64 rng(pl.seed);
  if (pl.kind == Placement::Kind::Explicit) poses = pl.poses;
  if (pl.kind == Placement::Kind::Random) {
    const double s = robots.min_spacing;
    auto refuse = [&](const std::string& why) {
      return ConfigError("/robots/placement",
                         "cannot place " + std::to_string(robots.count) + " robots at least " + format_number(s) +
                             " m apart in the box centre +- half_extent (and outside the obstacles)" + why +
                             "; enlarge half_extent or reduce robots.min_spacing",
                         file);
    };
    // Discs of diameter s centred in the box lie in the box grown by s/2, and no packing of
    // discs covers more than pi / (2 sqrt 3) of the plane: beyond that no seed can succeed.
    const double grown = (2.0 * pl.half_extent.x() + s) * (2.0 * pl.half_extent.y() + s);
    const double disc = std::numbers::pi * s * s / 4.0;
    if (s > 0.0 && robots.count > 1 && robots.count * disc > grown * std::numbers::pi / (2.0 * std::sqrt(3.0))) {
      throw refuse(": they would not fit even packed as tightly as discs can be");
    }
    // Random placement is random sequential adsorption: it jams at a coverage of 0.547 (Feder
    // 1980) and slows sharply well before (100,000 robots: 1 s at 40 %, 6 s at 50 %, over a
    // minute at 53 %). With many robots, refuse at once what would take minutes or fail.
    constexpr double kMaxCoverage = 0.5;
    if (s > 0.0 && robots.count >= 1000 && robots.count * disc > grown * kMaxCoverage) {
      throw refuse(": with 1000 robots or more their discs (diameter min_spacing) may cover at most half of the box");
    }
    SpacingGrid grid(s > 0.0 ? s : 1.0);
    const long max_attempts = 2000L * robots.count + 1000;
    constexpr long kMaxMissesInARow = 200'000;  // the box is as good as full
    long attempts = 0;
    long misses = 0;
    while (static_cast<int>(poses.size()) < robots.count) {
      if (++attempts > max_attempts) throw refuse("");
      if (misses > kMaxMissesInARow)
        throw refuse(": " + std::to_string(kMaxMissesInARow) + " draws in a row found no room");
      const Eigen::Vector2d x(pl.centre.x() + (2.0 * uniform01(rng) - 1.0) * pl.half_extent.x(),
                              pl.centre.y() + (2.0 * uniform01(rng) - 1.0) * pl.half_extent.y());
      bool ok = clear_of_obstacles(x, obstacles);
      if (ok && s > 0.0) {
        grid.for_each_near(x, [&](std::size_t j) { ok = ok && (poses[j].position - x).norm() >= s; });
      }
      if (!ok) {
        ++misses;
        continue;
      }
      misses = 0;
      grid.insert(poses.size(), x);
      poses.push_back({x, std::numeric_limits<double>::infinity()});
    }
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

std::optional<std::pair<std::size_t, std::size_t>> first_close_pair(const std::vector<Pose2>& poses,
                                                                    double min_distance) {
  SpacingGrid grid(min_distance > 0.0 ? min_distance : 1.0);  // coincident points share a cell
  for (std::size_t i = 0; i < poses.size(); ++i) grid.insert(i, poses[i].position);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::optional<std::size_t> first;
    grid.for_each_near(poses[i].position, [&](std::size_t j) {
      if (j <= i || (first && j >= *first)) return;
      const double dist = (poses[i].position - poses[j].position).norm();
      if (dist < min_distance || dist == 0.0) first = j;
    });
    if (first) return std::pair{i, *first};
  }
  return std::nullopt;
}

}  // namespace polyform
