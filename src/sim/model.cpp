#include "polyform/sim/model.hpp"

#include <algorithm>
#include <cmath>

#include "polyform/experiment/load.hpp"
#include "polyform/formation/potentials.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/models/bullet_plant.hpp"
#include "polyform/models/point_mass_plant.hpp"

namespace polyform {

Model compile_model(const Experiment& experiment) {
  Model m;
  m.experiment = experiment;
  const bool bullet = experiment.sim.model == ModelKind::Bullet;
  if (bullet || experiment.plan.agent_limit == PlanSpec::AgentLimit::Robot) {
    m.robot = load_robot_model(robot_model_path(experiment.robots.model));
    m.commander = m.robot->controller.commander;
  }
  if (bullet) check_footprint(experiment, footprint_radius(m.robot->body));
  m.plan = resolve_plan_limits(experiment, m.robot ? &*m.robot : nullptr);
  for (const auto& o : experiment.obstacles) m.obstacles.push_back({o.centre, o.radius});
  m.total_steps = std::lround(experiment.sim.duration / experiment.sim.dt);
  m.law_reach = law_reach(experiment.law);
  return m;
}

double law_reach(const LawParams& params) {
  const double r_m = Potentials(params).distances().r_m;
  const bool barrier = params.barrier_range > 0.0 && params.k_barrier > 0.0;
  return barrier ? std::max(r_m, params.barrier_reach) : r_m;
}

std::unique_ptr<Plant> make_plant(const Model& model, const WorldOptions& options) {
  switch (model.experiment.sim.model) {
    case ModelKind::PointMass: return std::make_unique<PointMassPlant>();
    case ModelKind::Bullet: return std::make_unique<BulletPlant>(model.experiment, *model.robot, options);
  }
  throw ConfigError("/sim/model", "unknown model");
}

}  // namespace polyform
