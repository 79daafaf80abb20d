#include "polyform/sim/simulation.hpp"

namespace polyform {

Simulation::Simulation(const Experiment& experiment, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law)
    : Simulation(std::make_shared<const Model>(compile_model(experiment)), std::move(plant), std::move(law)) {}

Simulation::Simulation(const Experiment& experiment)
    : model_(std::make_shared<const Model>(compile_model(experiment))),
      state_(make_state(*model_, make_plant(*model_))) {}

Simulation::Simulation(std::shared_ptr<const Model> model, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law)
    : model_(std::move(model)), state_(make_state(*model_, std::move(plant), std::move(law))) {}

}  // namespace polyform
