#include "polyform/experiment/experiment.hpp"

#include <algorithm>

namespace polyform {

int Experiment::total_robots() const {
  const auto joins =
      std::count_if(events.begin(), events.end(), [](const Event& e) { return e.kind == Event::Kind::Join; });
  return robots.count + static_cast<int>(joins);
}

PlanSpec followable_plan() {
  PlanSpec plan;
  plan.agent_limit = PlanSpec::AgentLimit::Robot;
  plan.robot_fraction = 0.6;
  plan.max_speed = 6.0;
  plan.align_time = 2.0;
  plan.centre_max_acceleration = 0.5;
  plan.centre_max_speed = 4.0;
  plan.agents = PlanSpec::Agents::Unicycle;
  return plan;
}

}  // namespace polyform
