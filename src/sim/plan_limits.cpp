#include "polyform/sim/plan_limits.hpp"

#include <cmath>
#include <stdexcept>

#include "polyform/control/acceleration_cap.hpp"

namespace polyform {

PlanLimits resolve_plan_limits(const Experiment& experiment, const RobotModel* robot) {
  const PlanSpec& plan = experiment.plan;
  PlanLimits limits;
  if (plan.agent_limit == PlanSpec::AgentLimit::Value) limits.agent_max_acceleration = plan.max_acceleration;
  if (plan.agent_limit == PlanSpec::AgentLimit::Robot) {
    // The same cap the bullet plant applies to its robots, so point masses and robots share one plan.
    if (robot == nullptr) throw std::invalid_argument("a plan limited by the robot's cap needs its robot model");
    const RobotModel& model = *robot;
    const AccelerationLimits cap = acceleration_limits(
        drive_model(model), traction_model(model, experiment.physics.ground_friction, experiment.physics.gravity),
        model.controller.acceleration_margin);
    limits.agent_max_acceleration = plan.robot_fraction * cap.cap;
  }
  if (std::isfinite(limits.agent_max_acceleration)) limits.ramp_time = plan.ramp_time;
  if (plan.max_speed > 0.0) limits.agent_max_speed = plan.max_speed;
  limits.align_time = plan.align_time;
  if (plan.centre_max_acceleration > 0.0) limits.centre_max_acceleration = plan.centre_max_acceleration;
  if (plan.centre_max_speed > 0.0) limits.centre_max_speed = plan.centre_max_speed;
  return limits;
}

Eigen::Vector2d limit_agent(const Eigen::Vector2d& u, const Eigen::Vector2d& p, double t, double dt,
                            const PlanLimits& limits) {
  Eigen::Vector2d capped = cap_acceleration(u, limits.agent_limit_at(t));
  const Eigen::Vector2d p_next = p + capped * dt;
  const double speed = p_next.norm();
  if (speed <= limits.agent_max_speed) return capped;
  // The velocity it would reach, scaled back onto the speed limit, and the command that gets there
  // (never more than the acceleration limit: braking from above the limit takes several steps).
  return cap_acceleration((p_next * (limits.agent_max_speed / speed) - p) / dt, limits.agent_limit_at(t));
}

void step_centre(CentreState& centre, const Eigen::Vector2d& a_c, double dt, const PlanLimits& limits) {
  centre.p_c += cap_acceleration(a_c, limits.centre_max_acceleration) * dt;
  const double speed = centre.p_c.norm();
  if (speed > limits.centre_max_speed) centre.p_c *= limits.centre_max_speed / speed;
  centre.q_c += centre.p_c * dt;
}

}  // namespace polyform
