#pragma once
// The differential-drive commander: the decisions a robot that cannot move sideways makes about
// the acceleration it is given, before the feedback linearization tracks it. Slow, with a
// command far off its axis, it turns on the spot; tracking a unicycle agent that turns on the
// spot, it turns with it; turning on the spot is a proportional yaw-rate command. Pure math on
// the robot's and the command's state; the flag of a turn under way is the caller's.
#include <Eigen/Core>

#include <optional>

#include "polyform/control/feedback_linearization.hpp"

namespace polyform {

struct CommanderParams {
  double turn_speed = 0.1;        ///< m/s
  double turn_command = 0.1;      ///< m/s^2
  double turn_start = 0.5;        ///< rad
  double turn_done = 0.1;         ///< rad
  double spot_speed = 0.3;        ///< m/s
  double robot_speed = 0.5;       ///< m/s
  double spot_angle = 0.15;       ///< rad
  double place_tolerance = 0.05;  ///< m
  double align_gain = 3.0;        ///< 1/s
  double align_max_rate = 1.0;    ///< rad/s

  bool operator==(const CommanderParams&) const = default;
};

/// A robot at velocity `p` and heading `theta` asked for acceleration `a`: the direction to turn
/// on the spot toward (either way round), or none to drive. A differential-drive robot at rest
/// cannot move sideways: the linearization pushes it along its axis and curves it round, and
/// where the command points far off that axis it rocks to and fro without getting there. So
/// below `below_speed`, with a command of at least turn_command that is more than turn_start off
/// its axis, it turns until within turn_done. `turning` is that turn's state, kept per robot.
[[nodiscard]] std::optional<Eigen::Vector2d> turn_toward(const CommanderParams& k, const Eigen::Vector2d& p,
                                                         double theta, const Eigen::Vector2d& a, double below_speed,
                                                         bool& turning);

/// The unicycle agent a robot tracks, as the commander sees it.
struct UnicycleAgentView {
  double speed = 0.0;                                      ///< m/s, signed, along its heading
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();      ///< unit
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  ///< m/s^2, the feed-forward
  Eigen::Vector2d q = Eigen::Vector2d::Zero();             ///< m, its place
  Eigen::Vector2d p = Eigen::Vector2d::Zero();             ///< m/s
};

/// A robot (q, p, theta) tracking `agent` with the DFL tracking gains k_p, k_d: the direction to
/// turn on the spot toward, or none to track. Where the agent turns on the spot (slower than
/// spot_speed), a robot slower than robot_speed that is on its place (within place_tolerance)
/// turns with it, either way round, when more than spot_angle apart; one off its place drives
/// there first (turn_toward its tracking acceleration, below robot_speed).
[[nodiscard]] std::optional<Eigen::Vector2d> follow_unicycle(const CommanderParams& k, const UnicycleAgentView& agent,
                                                             const Eigen::Vector2d& q, const Eigen::Vector2d& p,
                                                             double theta, double k_p, double k_d, bool& turning);

/// Turning on the spot toward the direction of `to` or its opposite, whichever is nearer: a
/// yaw-rate command align_gain x the heading error, bounded by align_max_rate.
[[nodiscard]] UnicycleCommand align_command(const CommanderParams& k, const Eigen::Vector2d& to, double theta);

}  // namespace polyform
