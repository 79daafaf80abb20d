#pragma once
// The limits of the plan (ideal agents and centre point), resolved from the experiment's
// `plan` section: what the robots can follow (see docs/formation.md, "A plan the robots can follow").
#include <Eigen/Core>

#include <limits>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/agents.hpp"
#include "polyform/models/robot_model.hpp"

namespace polyform {

struct PlanLimits {
  double agent_max_acceleration = std::numeric_limits<double>::infinity();   ///< m/s^2
  double centre_max_acceleration = std::numeric_limits<double>::infinity();  ///< m/s^2
  double centre_max_speed = std::numeric_limits<double>::infinity();         ///< m/s
  double ramp_time = 0.0;                                                    ///< s
  double agent_max_speed = std::numeric_limits<double>::infinity();          ///< m/s
  double align_time = 0.0;                                                   ///< s, plan at rest before it

  /// True while the plan waits for the robots to turn toward their agents' first command.
  [[nodiscard]] bool aligning(double t) const { return t < align_time; }
  /// The agents' limit at time t: 0 while aligning, then agent_max_acceleration ramped up from 0
  /// over ramp_time.
  [[nodiscard]] double agent_limit_at(double t) const {
    const double s = t - align_time;
    if (s < 0.0) return 0.0;
    return ramp_time > 0.0 && s < ramp_time ? agent_max_acceleration * s / ramp_time : agent_max_acceleration;
  }
};

/// Resolves `experiment.plan`; "robot" takes plan.robot_fraction of the cap the bullet model
/// applies to `robot` (the robot model robots.model names; std::invalid_argument if null then).
[[nodiscard]] PlanLimits resolve_plan_limits(const Experiment& experiment, const RobotModel* robot);

/// The plan's command for an agent at velocity p asking for u at time t: u capped to the
/// acceleration limit, then reduced so that p + u dt stays within the speed limit.
[[nodiscard]] Eigen::Vector2d limit_agent(const Eigen::Vector2d& u, const Eigen::Vector2d& p, double t, double dt,
                                          const PlanLimits& limits);

/// One semi-implicit Euler step of the centre point with its acceleration and speed limited
/// (direction kept): the paper's (10) when both limits are infinite.
void step_centre(CentreState& centre, const Eigen::Vector2d& a_c, double dt, const PlanLimits& limits);

}  // namespace polyform
