#include "polyform/control/diff_drive_commander.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "polyform/control/tracking_law.hpp"

namespace polyform {

std::optional<Eigen::Vector2d> turn_toward(const CommanderParams& k, const Eigen::Vector2d& p, double theta,
                                           const Eigen::Vector2d& a, double below_speed, bool& turning) {
  if (p.norm() >= below_speed || a.norm() < k.turn_command) {
    turning = false;
    return std::nullopt;
  }
  const double off = std::abs(std::remainder(std::atan2(a.y(), a.x()) - theta, std::numbers::pi));
  turning = off > (turning ? k.turn_done : k.turn_start);
  if (turning) return a;
  return std::nullopt;
}

std::optional<Eigen::Vector2d> follow_unicycle(const CommanderParams& k, const UnicycleAgentView& agent,
                                               const Eigen::Vector2d& q, const Eigen::Vector2d& p, double theta,
                                               double k_p, double k_d, bool& turning) {
  // Tracking a point that does not move would leave the robot facing elsewhere, and then ask it
  // to move sideways. A slow robot off its place drives there first: turning with an agent at
  // rest, whose heading follows the law's small residual command, would hold it off its place.
  // It may turn at up to robot_speed: the linearization's turning radius bound and its forward
  // push in the singular zone would otherwise keep it circling a place beside it.
  if (std::abs(agent.speed) >= k.spot_speed || p.norm() >= k.robot_speed) {
    turning = false;
    return std::nullopt;
  }
  if ((agent.q - q).norm() > k.place_tolerance) {
    return turn_toward(k, p, theta, tracking_acceleration(agent.acceleration, agent.q, agent.p, q, p, k_p, k_d),
                       k.robot_speed, turning);
  }
  turning = false;
  const double theta_agent = std::atan2(agent.heading.y(), agent.heading.x());
  const double gap = std::remainder(theta_agent - theta, std::numbers::pi);  // either driving direction
  if (std::abs(gap) > k.spot_angle) return agent.heading;
  return std::nullopt;
}

UnicycleCommand align_command(const CommanderParams& k, const Eigen::Vector2d& to, double theta) {
  UnicycleCommand c;
  if (to.squaredNorm() == 0.0) return c;
  double error = std::remainder(std::atan2(to.y(), to.x()) - theta, 2.0 * std::numbers::pi);
  if (std::abs(error) > 0.5 * std::numbers::pi)
    error = std::remainder(error + std::numbers::pi, 2.0 * std::numbers::pi);
  c.omega = std::clamp(k.align_gain * error, -k.align_max_rate, k.align_max_rate);
  return c;
}

}  // namespace polyform
