#pragma once
// A compiled Model and its State together, stepped by the free functions of step.hpp: the
// handle the run layer, the Python module and the tests hold.
#include <memory>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/models/plant.hpp"
#include "polyform/sim/model.hpp"
#include "polyform/sim/plan_limits.hpp"
#include "polyform/sim/sample.hpp"
#include "polyform/sim/state.hpp"
#include "polyform/sim/step.hpp"

namespace polyform {

class Simulation {
 public:
  /// Compiles `experiment` (compile_model) and starts it on `plant`; `law` runs instead of the
  /// one law.name names unless it is null.
  Simulation(const Experiment& experiment, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law = nullptr);
  /// Compiles `experiment` and starts it on the plant it asks for (make_plant).
  explicit Simulation(const Experiment& experiment);
  /// Starts a model compiled already (shared: many runs may read one model).
  Simulation(std::shared_ptr<const Model> model, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law = nullptr);

  void step() { polyform::step(*model_, state_); }
  [[nodiscard]] bool done() const { return polyform::done(*model_, state_); }
  [[nodiscard]] long total_steps() const { return model_->total_steps; }
  void set_goal(const Eigen::Vector2d& q) { polyform::set_goal(*model_, state_, q); }
  void fail(int id) { polyform::fail(*model_, state_, id); }
  [[nodiscard]] Sample sample() { return polyform::sample(*model_, state_); }

  [[nodiscard]] const Model& model() const { return *model_; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Experiment& experiment() const { return model_->experiment; }
  [[nodiscard]] Plant& plant() { return *state_.plant; }
  [[nodiscard]] const Plant& plant() const { return *state_.plant; }
  [[nodiscard]] bool virtual_feed() const { return state_.reference != nullptr; }
  [[nodiscard]] const PlanLimits& plan_limits() const { return model_->plan; }
  [[nodiscard]] Law& law() { return *state_.law; }

  /// Times the steps' parts into part_times() from now on (or stops).
  void time_parts(bool on) { state_.timing = on; }
  [[nodiscard]] const PartTimes& part_times() const { return state_.times; }

 private:
  std::shared_ptr<const Model> model_;
  State state_;
};

}  // namespace polyform
