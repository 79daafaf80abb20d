#include "polyform/sim/plan_limits.hpp"

#include <cmath>

#include "polyform/control/acceleration_cap.hpp"
#include "polyform/physics/robot_model.hpp"

namespace polyform {

PlanLimits resolve_plan_limits(const Experiment& experiment) {
  const PlanSpec& plan = experiment.plan;
  PlanLimits limits;
  if (plan.agent_limit == PlanSpec::AgentLimit::Value) limits.agent_max_acceleration = plan.max_acceleration;
  if (plan.agent_limit == PlanSpec::AgentLimit::Robot) {
    // The same cap the bullet plant applies to its robots, so point masses and robots share one plan.
    const RobotModel model = load_robot_model(robot_model_path(experiment.robots.model));
    const AccelerationLimits cap = acceleration_limits(
        drive_model(model), traction_model(model, experiment.physics.ground_friction, experiment.physics.gravity),
        model.controller.acceleration_margin);
    limits.agent_max_acceleration = plan.robot_fraction * cap.cap;
  }
  if (plan.centre_max_acceleration > 0.0) limits.centre_max_acceleration = plan.centre_max_acceleration;
  if (plan.centre_max_speed > 0.0) limits.centre_max_speed = plan.centre_max_speed;
  return limits;
}

void step_centre(CentreState& centre, const Eigen::Vector2d& a_c, double dt, const PlanLimits& limits) {
  centre.p_c += cap_acceleration(a_c, limits.centre_max_acceleration) * dt;
  const double speed = centre.p_c.norm();
  if (speed > limits.centre_max_speed) centre.p_c *= limits.centre_max_speed / speed;
  centre.q_c += centre.p_c * dt;
}

}  // namespace polyform
