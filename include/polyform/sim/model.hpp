#pragma once
// An experiment compiled for running, as MuJoCo's mjModel is: everything the step reads and
// nothing it writes, built once by compile_model() from the experiment and the robot model file
// and never changed. What changes as it runs is the State (state.hpp).
#include <memory>
#include <optional>
#include <vector>

#include "polyform/control/diff_drive_commander.hpp"
#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/agents.hpp"
#include "polyform/models/plant.hpp"
#include "polyform/models/robot_model.hpp"
#include "polyform/physics/world_options.hpp"
#include "polyform/sim/plan_limits.hpp"

namespace polyform {

struct Model {
  Experiment experiment;  ///< as loaded and validated
  /// The robot model file robots.model names, read once: on the bullet model, and for a plan
  /// limited to a fraction of the robot's cap.
  std::optional<RobotModel> robot;
  PlanLimits plan;                ///< the plan's limits, resolved
  CommanderParams commander;      ///< the robots' turning decisions (the robot model's; defaults without one)
  std::vector<Circle> obstacles;  ///< the experiment's obstacles as the law sees them
  long total_steps = 0;           ///< sim.duration / sim.dt, rounded
  /// m: how far the law looks for neighbours (r, or barrier_reach beyond it): what a sensor whose
  /// max_range is 0 sees.
  double law_reach = 0.0;
};

/// Compiles `experiment` (already validated by load_experiment): reads the robot model file and
/// checks the robots' footprints against it (ConfigError on a bad model file or robots that
/// overlap given their footprint), and resolves the plan.
[[nodiscard]] Model compile_model(const Experiment& experiment);
/// How far the law `params` looks for neighbours (m): r in metres, or barrier_reach beyond it.
[[nodiscard]] double law_reach(const LawParams& params);

/// The plant the model asks for (sim.model): point masses, or Bullet robots of its robot model
/// in a world stepped as `options` say (threads: the same results on any count).
[[nodiscard]] std::unique_ptr<Plant> make_plant(const Model& model, const WorldOptions& options = {});

}  // namespace polyform
