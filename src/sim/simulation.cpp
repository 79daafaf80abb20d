#include "polyform/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "polyform/control/acceleration_cap.hpp"
#include "polyform/control/tracking_law.hpp"
#include "polyform/metrics/polygon.hpp"
#include "polyform/models/point_mass_plant.hpp"
#include "polyform/models/unicycle_plant.hpp"
#include "polyform/sim/lap_clock.hpp"

namespace polyform {

Simulation::Simulation(const Experiment& experiment, std::unique_ptr<Plant> plant)
    : Simulation(experiment, std::move(plant), nullptr) {}

Simulation::Simulation(const Experiment& experiment, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law)
    : experiment_(experiment),
      plant_(std::move(plant)),
      law_(law ? std::move(law) : make_law(experiment.law.name, experiment.law)),
      plan_limits_(resolve_plan_limits(experiment)) {
  if (experiment_.tracking.feed == TrackingSpec::Feed::Virtual && !plant_->ideal()) {
    if (experiment_.plan.agents == PlanSpec::Agents::Unicycle) {
      auto unicycles = std::make_unique<UnicyclePlant>();
      unicycles_ = unicycles.get();
      reference_ = std::move(unicycles);
    } else {
      reference_ = std::make_unique<PointMassPlant>();
    }
  }
  const auto& poses = experiment_.robots.initial_poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    plant_->add_robot(static_cast<int>(i), poses[i]);
    if (reference_) reference_->add_robot(static_cast<int>(i), poses[i]);
  }
  switch (experiment_.centre.init) {
    case CentreSpec::Init::Centroid: {
      // The paper does not give q_c(0): the robots' centroid, at rest.
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& p : poses) c += p.position;
      state_.centre.q_c = c / static_cast<double>(poses.size());
      break;
    }
    case CentreSpec::Init::Goal:
      state_.centre.q_c = experiment_.goal.position;
      state_.centre.p_c = experiment_.goal.velocity;
      break;
    case CentreSpec::Init::Explicit:
      state_.centre.q_c = experiment_.centre.position;
      state_.centre.p_c = experiment_.centre.velocity;
      break;
  }
  state_.goal_origin = experiment_.goal.position;
  state_.goal = state_.goal_origin;
  total_steps_ = std::lround(experiment_.sim.duration / experiment_.sim.dt);
  apply_events();
  sense();
}

bool Simulation::done() const { return state_.step >= total_steps_; }

bool Simulation::place_clear(const Eigen::Vector2d& x) const {
  // A robot entering where another is, or is about to be, would appear inside it or in front of
  // it faster than either can brake: the place is clear when no robot (failed ones included,
  // they stand where they stopped) comes within min_spacing of it over the next kJoinLookahead
  // seconds at its present velocity.
  constexpr double kJoinLookahead = 2.0;  // s
  const double spacing = experiment_.robots.min_spacing;
  for (const RobotState& r : state_.robots) {
    const Eigen::Vector2d d = r.q - x;
    const double v2 = r.active ? r.p.squaredNorm() : 0.0;  // a failed robot is braked to rest
    const double tau = v2 > 0.0 ? std::clamp(-d.dot(r.p) / v2, 0.0, kJoinLookahead) : 0.0;
    if ((d + tau * r.p).norm() < spacing) return false;
  }
  return true;
}

void Simulation::apply_events() {
  const auto& events = experiment_.events;
  // Half a step of slack: an event at t fires at the first step at or after t.
  while (state_.next_event < events.size() && events[state_.next_event].time <= state_.t + 0.5 * experiment_.sim.dt) {
    const Event& e = events[state_.next_event];
    // A join waits until its place is clear, and the events after it wait with it (they keep
    // their order: a later event may name the robot that joins).
    if (e.kind == Event::Kind::Join && !place_clear(e.pose.position)) break;
    ++state_.next_event;
    state_.fired.push_back({state_.t, e.time, e.robot, e.kind});
    if (e.kind == Event::Kind::Fail) {
      plant_->fail_robot(e.robot);
      if (reference_) reference_->fail_robot(e.robot);
    } else {
      plant_->add_robot(e.robot, e.pose);
      if (reference_) reference_->add_robot(e.robot, e.pose);
    }
  }
}

void Simulation::set_goal(const Eigen::Vector2d& q) {
  state_.goal_origin = q - experiment_.goal.velocity * state_.t;
  state_.goal = q;
}

void Simulation::fail(int id) {
  if (id < 0 || static_cast<std::size_t>(id) >= state_.robots.size()) {
    throw std::out_of_range("no robot " + std::to_string(id) + " (" + std::to_string(state_.robots.size()) +
                            " robots have joined)");
  }
  if (!state_.robots[static_cast<std::size_t>(id)].active) {
    throw std::invalid_argument("robot " + std::to_string(id) + " has already failed");
  }
  plant_->fail_robot(id);
  if (reference_) reference_->fail_robot(id);
  state_.fired.push_back({state_.t, state_.t, id, Event::Kind::Fail});
  sense();  // as after a fail event: the state shows it inactive at once
}

void Simulation::sense() {
  plant_->sense(state_.robots);
  if (reference_) {
    reference_->sense(state_.agents);
  } else {
    state_.agents = state_.robots;
  }
}

void Simulation::collect_law_inputs() {
  law_agents_.clear();
  law_ids_.clear();
  circles_.clear();
  for (const auto& o : experiment_.obstacles) circles_.push_back({o.centre, o.radius});
  const LawParams::FailedRobots failed = experiment_.law.failed_robots;
  for (std::size_t id = 0; id < state_.agents.size(); ++id) {
    const RobotState& a = state_.agents[id];
    if (a.active) {
      law_agents_.push_back({a.q, a.p});
      law_ids_.push_back(static_cast<int>(id));
    } else if (failed != LawParams::FailedRobots::Ignore) {
      // A failed robot is a circle of the footprint radius where it stands.
      circles_.push_back(
          {state_.robots[id].q, plant_->footprint_radius(), failed == LawParams::FailedRobots::Neighbour});
    }
  }
  law_->context({law_ids_, state_.step, state_.t,
                 state_.agents.size()});  // a law that keeps per-robot state sees failures and joins
}

void Simulation::follow_unicycle(int id) {
  // The agent's own acceleration is the feed-forward. Where the agent turns on the spot, a robot
  // that is slow too and on its place turns with it (either way round): tracking a point that
  // does not move would leave it facing elsewhere, and then ask it to move sideways, which it
  // cannot. A slow robot off its place drives there first: turning with an agent at rest, whose
  // heading follows the law's small residual command, would hold it off its place for good.
  // It may turn at up to kRobotSpeed: the linearization's turning radius bound and its forward
  // push in the singular zone would otherwise keep it circling a place beside it for good.
  constexpr double kSpotSpeed = 0.3;        // m/s: the agent below it turns on the spot
  constexpr double kRobotSpeed = 0.5;       // m/s: a robot below it turns with its agent
  constexpr double kSpotAngle = 0.15;       // rad: heading difference worth turning for
  constexpr double kPlaceTolerance = 0.05;  // m: a robot farther from its agent is off its place
  const auto i = static_cast<std::size_t>(id);
  const UnicycleMotion m = unicycles_->motion(id, state_.u[i]);
  Command& c = commands_[i];
  c.u = m.acceleration;
  const RobotState& robot = state_.robots[i];
  if (std::abs(unicycles_->speed(id)) >= kSpotSpeed || robot.p.norm() >= kRobotSpeed) {
    turning_[i] = 0;
    return;
  }
  if ((c.q_d - robot.q).norm() > kPlaceTolerance) {
    const TrackingSpec& k = experiment_.tracking;
    turn_toward(id, tracking_acceleration(c.u, c.q_d, c.p_d, robot.q, robot.p, k.k_p, k.k_d), kRobotSpeed);
    return;
  }
  turning_[i] = 0;
  const double theta_agent = std::atan2(m.heading.y(), m.heading.x());
  const double gap = std::remainder(theta_agent - robot.theta, std::numbers::pi);  // either driving direction
  if (std::abs(gap) > kSpotAngle) {
    c.align = true;
    c.align_to = m.heading;
  }
}

void Simulation::turn_toward(int id, const Eigen::Vector2d& a, double below_speed) {
  // A differential-drive robot at rest cannot move sideways: the linearization pushes it along
  // its axis and curves it round (at least min_turn_radius), and where the command points far
  // off that axis (a neighbour's barrier pressing from the side, a place beside it) it rocks to
  // and fro without getting there. Slow, with such a command, it turns on the spot instead,
  // until its axis (either way) is within kTurnDone of the command.
  constexpr double kTurnCommand = 0.1;  // m/s^2: a smaller command is a stop (the stop zone's)
  constexpr double kTurnStart = 0.5;    // rad off the axis: turn on the spot
  constexpr double kTurnDone = 0.1;     // rad off the axis: drive
  const auto i = static_cast<std::size_t>(id);
  const RobotState& robot = state_.robots[i];
  Command& c = commands_[i];
  if (robot.p.norm() >= below_speed || a.norm() < kTurnCommand) {
    turning_[i] = 0;
    return;
  }
  const double off = std::abs(std::remainder(std::atan2(a.y(), a.x()) - robot.theta, std::numbers::pi));
  turning_[i] = off > (turning_[i] != 0 ? kTurnDone : kTurnStart) ? 1 : 0;
  if (turning_[i] != 0) {
    c.align = true;
    c.align_to = a;
  }
}

void Simulation::step() {
  LapClock clock(timing_);
  const double dt = experiment_.sim.dt;
  collect_law_inputs();
  law_->compute(law_agents_, state_.centre, circles_, u_law_);

  const std::size_t n = state_.robots.size();
  state_.u.assign(n, Eigen::Vector2d::Zero());
  // The plan's acceleration and speed limits (none by default).
  for (std::size_t k = 0; k < law_ids_.size(); ++k)
    state_.u[law_ids_[k]] = limit_agent(u_law_[k], law_agents_[k].p, state_.t, dt, plan_limits_);
  clock.lap(part_times_.law);
  commands_.assign(n, Command{});
  turning_.resize(n, 0);
  const bool aligning = plan_limits_.aligning(state_.t);
  for (std::size_t k = 0; aligning && k < law_ids_.size(); ++k) {
    commands_[law_ids_[k]].align = true;  // turn toward the law's first command while the plan waits
    commands_[law_ids_[k]].align_to = u_law_[k];
  }
  for (std::size_t id = 0; id < n; ++id) {
    commands_[id].u = state_.u[id];
    if (reference_) {
      commands_[id].has_reference = true;
      commands_[id].q_d = state_.agents[id].q;
      commands_[id].p_d = state_.agents[id].p;
      if (unicycles_ != nullptr && state_.agents[id].active && !commands_[id].align)
        follow_unicycle(static_cast<int>(id));
    } else if (!plant_->ideal() && state_.robots[id].active && !commands_[id].align) {
      turn_toward(static_cast<int>(id), commands_[id].u);
    }
  }
  clock.lap(part_times_.rest);
  plant_->advance(commands_, dt);
  clock.lap(part_times_.plant);
  if (reference_) {
    reference_commands_.assign(n, Command{});
    for (std::size_t id = 0; id < n; ++id) reference_commands_[id].u = state_.u[id];
    reference_->advance(reference_commands_, dt);
    clock.lap(part_times_.reference);
  }

  // Centre point, paper (10), with the same semi-implicit Euler step and the plan's limits;
  // the goal may move.
  const Eigen::Vector2d a_c = centre_acceleration(state_.centre, state_.goal, experiment_.goal.velocity,
                                                  experiment_.law.k_g1, experiment_.law.k_g2);
  if (!aligning) step_centre(state_.centre, a_c, dt, plan_limits_);

  ++state_.step;
  state_.t = static_cast<double>(state_.step) * dt;
  state_.goal = state_.goal_origin + experiment_.goal.velocity * state_.t;
  apply_events();
  sense();
  check_finite();
  clock.lap(part_times_.rest);
  if (timing_) ++part_times_.steps;
}

void Simulation::check_finite() const {
  for (std::size_t id = 0; id < state_.robots.size(); ++id) {
    const RobotState& r = state_.robots[id];
    if (!r.q.allFinite() || !r.p.allFinite() || !std::isfinite(r.theta)) {
      std::ostringstream msg;
      msg << "robot " << id << " has a non-finite state at t = " << state_.t << " s (step " << state_.step << ")";
      throw RunError(msg.str());
    }
  }
  if (!state_.centre.q_c.allFinite() || !state_.centre.p_c.allFinite()) {
    throw RunError("the centre point has a non-finite state at t = " + std::to_string(state_.t) + " s");
  }
}

Sample Simulation::sample() {
  Sample s;
  s.t = state_.t;
  s.centre = state_.centre.q_c;
  s.goal = state_.goal;

  points_.clear();
  for (const auto& r : state_.robots) {
    if (r.active) points_.push_back(r.q);
  }
  s.active = static_cast<int>(points_.size());
  const PolygonFit fit = fit_polygon(points_);
  s.polygon_error = fit.error;
  s.polygon_radius = fit.radius;
  s.centroid = fit.centroid;
  s.shape = formation_shape(points_);

  points_.clear();
  for (const auto& r : state_.robots) points_.push_back(r.q);
  s.min_robot_distance = min_pair_distance(points_);

  const double footprint = plant_->footprint_radius();
  s.min_obstacle_clearance = std::numeric_limits<double>::infinity();
  for (const auto& r : state_.robots) {
    for (const auto& o : experiment_.obstacles) {
      s.min_obstacle_clearance = std::min(s.min_obstacle_clearance, (r.q - o.centre).norm() - o.radius - footprint);
    }
  }

  collect_law_inputs();
  s.energy = law_->energy(law_agents_, state_.centre, circles_).H;

  if (reference_) {
    for (std::size_t id = 0; id < state_.robots.size(); ++id) {
      // A failed robot tracks nothing: it brakes to rest past the point where its agent stopped.
      if (!state_.robots[id].active) continue;
      s.tracking_error_max = std::max(s.tracking_error_max, (state_.robots[id].q - state_.agents[id].q).norm());
    }
  }
  return s;
}

}  // namespace polyform
