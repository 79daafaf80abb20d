#pragma once
// The simulation loop: events, sense, control (the formation law), actuate and step the
// plant, advance the centre point. The only place where the law and the plant meet.
#include <memory>
#include <stdexcept>
#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/models/plant.hpp"
#include "polyform/sim/plan_limits.hpp"
#include "polyform/sim/sample.hpp"
#include "polyform/sim/sim_state.hpp"

namespace polyform {

class UnicyclePlant;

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

class Simulation {
 public:
  /// `plant` moves the robots. With the virtual feed, an ideal point-mass swarm runs beside it
  /// and the robots track it.
  Simulation(const Experiment& experiment, std::unique_ptr<Plant> plant);
  /// The same with `law` instead of the one law.name names (a law defined outside, e.g. in
  /// Python); law.name's own law if it is null.
  Simulation(const Experiment& experiment, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law);

  /// One control step of sim.dt seconds. Throws RunError on a non-finite state, LawError (and
  /// then nothing has changed) if the law fails.
  void step();
  [[nodiscard]] bool done() const;
  [[nodiscard]] long total_steps() const { return total_steps_; }

  /// Between steps (interactive use): the goal q_g is `q` from now on; a moving goal keeps its
  /// velocity from there. The centre point's dynamics (paper (10)) take it from the next step.
  void set_goal(const Eigen::Vector2d& q);
  /// Between steps: robot `id` fails now, as a fail event at this time would make it.
  /// Throws std::out_of_range for an id that has not joined, std::invalid_argument if it has
  /// already failed.
  void fail(int id);

  /// The output figures of the current state.
  [[nodiscard]] Sample sample();

  [[nodiscard]] const SimState& state() const { return state_; }
  [[nodiscard]] const Experiment& experiment() const { return experiment_; }
  [[nodiscard]] Plant& plant() { return *plant_; }
  [[nodiscard]] const Plant& plant() const { return *plant_; }
  [[nodiscard]] bool virtual_feed() const { return reference_ != nullptr; }
  [[nodiscard]] const PlanLimits& plan_limits() const { return plan_limits_; }
  [[nodiscard]] Law& law() { return *law_; }

  /// Wall time of the steps' parts since time_parts(true), in seconds (all zero unless on).
  struct PartTimes {
    double law = 0.0;        ///< the formation law, its inputs gathered and its u limited
    double plant = 0.0;      ///< the robots: their control and physics (Plant::advance)
    double reference = 0.0;  ///< the ideal agents the robots track (virtual feed)
    double rest = 0.0;       ///< commands, the centre point, events, sensing, checks
    long steps = 0;
  };
  void time_parts(bool on) { timing_ = on; }
  [[nodiscard]] const PartTimes& part_times() const { return part_times_; }

 private:
  void apply_events();
  /// No robot within robots.min_spacing of `x`, now or (at its velocity) over the next 2 s.
  [[nodiscard]] bool place_clear(const Eigen::Vector2d& x) const;
  void sense();
  void collect_law_inputs();
  void check_finite() const;

  const Experiment& experiment_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Plant> reference_;    // virtual agents (virtual feed only)
  UnicyclePlant* unicycles_ = nullptr;  // reference_ when plan.agents is "unicycle"
  /// Robot id's command from its unicycle agent.
  void follow_unicycle(int id);
  /// A slow physical robot whose acceleration `a` points well off its axis turns on the spot
  /// toward it first (commands_[id].align): on the measured feed its command, on the virtual
  /// feed its tracking acceleration when it is off its agent's place. Slow: below `below_speed`.
  static constexpr double kTurnSpeed = 0.1;  ///< m/s: the measured feed's robot below it may turn on the spot
  void turn_toward(int id, const Eigen::Vector2d& a, double below_speed = kTurnSpeed);
  std::unique_ptr<Law> law_;  // the law named by law.name
  PlanLimits plan_limits_;
  SimState state_;
  long total_steps_ = 0;
  bool timing_ = false;
  PartTimes part_times_;

  // Scratch reused every step (no allocation in the loop once warm).
  std::vector<Agent> law_agents_;
  std::vector<int> law_ids_;
  std::vector<Circle> circles_;
  std::vector<Eigen::Vector2d> u_law_;
  std::vector<Command> commands_;
  std::vector<char> turning_;  // per robot: turning on the spot (turn_toward)
  std::vector<Command> reference_commands_;
  std::vector<Eigen::Vector2d> points_;
};

}  // namespace polyform
