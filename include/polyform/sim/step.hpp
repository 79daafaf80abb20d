#pragma once
// The simulation step on a compiled Model and its State: sense, law, plan, commander, actuate
// and step the plant, advance the centre point, fire events. The only place where the law and
// the plant meet; it knows nothing of files or pictures (the run layer, src/run/, records).
#include <Eigen/Core>

#include <memory>
#include <stdexcept>

#include "polyform/formation/law.hpp"
#include "polyform/models/plant.hpp"
#include "polyform/sim/model.hpp"
#include "polyform/sim/sample.hpp"
#include "polyform/sim/state.hpp"

namespace polyform {

/// A failure while running (e.g. a non-finite state), naming the robot and the time.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A law that failed to give its accelerations for a step (a Python law that raised, or gave a
/// wrong shape or a non-finite number). The step did not happen: the state is as before it.
class LawError : public RunError {
 public:
  using RunError::RunError;
};

/// The state at t = 0: `plant` holds the initial robots, the centre point starts as
/// centre.init says, the events due at 0 have fired. With the virtual feed (and a plant that is
/// not ideal) an ideal swarm runs beside the plant and the robots track it. `law` runs instead of
/// the one law.name names (a law defined outside, e.g. in Python) unless it is null.
[[nodiscard]] State make_state(const Model& model, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law = nullptr);

/// One control step of sim.dt seconds. Throws RunError on a non-finite state, LawError (and
/// then nothing has changed) if the law fails.
void step(const Model& model, State& state);
[[nodiscard]] inline bool done(const Model& model, const State& state) { return state.step >= model.total_steps; }

/// The output figures of the current state.
[[nodiscard]] Sample sample(const Model& model, State& state);

/// Between steps (interactive use): the goal q_g is `q` from now on; a moving goal keeps its
/// velocity from there. The centre point's dynamics (paper (10)) take it from the next step.
void set_goal(const Model& model, State& state, const Eigen::Vector2d& q);
/// Between steps: robot `id` fails now, as a fail event at this time would make it.
/// Throws std::out_of_range for an id that has not joined, std::invalid_argument if it has
/// already failed.
void fail(const Model& model, State& state, int id);

}  // namespace polyform
