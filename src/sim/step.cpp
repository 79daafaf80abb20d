#include "polyform/sim/step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "polyform/control/acceleration_cap.hpp"
#include "polyform/control/diff_drive_commander.hpp"
#include "polyform/metrics/polygon.hpp"
#include "polyform/models/point_mass_plant.hpp"
#include "polyform/models/unicycle_plant.hpp"
#include "polyform/sim/lap_clock.hpp"

namespace polyform {
namespace {

// No robot within robots.min_spacing of `x`, now or (at its velocity) over the next 2 s.
bool place_clear(const Model& model, const State& state, const Eigen::Vector2d& x) {
  // A robot entering where another is, or is about to be, would appear inside it or in front of
  // it faster than either can brake: the place is clear when no robot (failed ones included,
  // they stand where they stopped) comes within min_spacing of it over the next kJoinLookahead
  // seconds at its present velocity.
  constexpr double kJoinLookahead = 2.0;  // s
  const double spacing = model.experiment.robots.min_spacing;
  for (const RobotState& r : state.robots) {
    const Eigen::Vector2d d = r.q - x;
    const double v2 = r.active ? r.p.squaredNorm() : 0.0;  // a failed robot is braked to rest
    const double tau = v2 > 0.0 ? std::clamp(-d.dot(r.p) / v2, 0.0, kJoinLookahead) : 0.0;
    if ((d + tau * r.p).norm() < spacing) return false;
  }
  return true;
}

void apply_events(const Model& model, State& state) {
  const auto& events = model.experiment.events;
  // Half a step of slack: an event at t fires at the first step at or after t.
  while (state.next_event < events.size() && events[state.next_event].time <= state.t + 0.5 * model.experiment.sim.dt) {
    const Event& e = events[state.next_event];
    // A join waits until its place is clear, and the events after it wait with it (they keep
    // their order: a later event may name the robot that joins).
    if (e.kind == Event::Kind::Join && !place_clear(model, state, e.pose.position)) break;
    ++state.next_event;
    state.fired.push_back({state.t, e.time, e.robot, e.kind});
    if (e.kind == Event::Kind::Fail) {
      state.plant->fail_robot(e.robot);
      if (state.reference) state.reference->fail_robot(e.robot);
    } else {
      state.plant->add_robot(e.robot, e.pose);
      if (state.reference) state.reference->add_robot(e.robot, e.pose);
    }
  }
}

// Sense: the robots' states from the plant, and what the law reads (the robots, or the agents).
void sense(State& state) {
  state.plant->sense(state.robots);
  if (state.perception) state.perception->record(state.step, state.robots);
  if (state.reference) {
    state.reference->sense(state.agents);
  } else {
    state.agents = state.robots;
  }
}

// The law's inputs: the active agents, the obstacles and the failed robots as circles.
void collect_law_inputs(const Model& model, State& state) {
  State::Scratch& s = state.scratch;
  s.law_agents.clear();
  s.law_ids.clear();
  s.circles.assign(model.obstacles.begin(), model.obstacles.end());
  const LawParams::FailedRobots failed = model.experiment.law.failed_robots;
  for (std::size_t id = 0; id < state.agents.size(); ++id) {
    const RobotState& a = state.agents[id];
    if (a.active) {
      s.law_agents.push_back({a.q, a.p});
      s.law_ids.push_back(static_cast<int>(id));
    } else if (failed != LawParams::FailedRobots::Ignore) {
      // A failed robot is a circle of the footprint radius where it stands.
      s.circles.push_back(
          {state.robots[id].q, state.plant->footprint_radius(), failed == LawParams::FailedRobots::Neighbour});
    }
  }
  // A law that keeps per-robot state sees failures and joins.
  state.law->context({s.law_ids, state.step, state.t, state.agents.size()});
}

// Robot id's command from its unicycle agent: the agent's acceleration as the feed-forward, or
// a turn on the spot (the commander's).
void follow_unicycle(const Model& model, State& state, std::size_t id) {
  const UnicycleMotion m = state.unicycles->motion(static_cast<int>(id), state.u[id]);
  Command& c = state.commands[id];
  c.u = m.acceleration;
  const RobotState& robot = state.robots[id];
  const UnicycleAgentView agent{state.unicycles->speed(static_cast<int>(id)), m.heading, m.acceleration, c.q_d, c.p_d};
  bool turning = state.turning[id] != 0;
  const auto turn = polyform::follow_unicycle(model.commander, agent, robot.q, robot.p, robot.theta,
                                              model.experiment.tracking.k_p, model.experiment.tracking.k_d, turning);
  state.turning[id] = turning ? 1 : 0;
  if (turn) {
    c.align = true;
    c.align_to = *turn;
  }
}

// A slow physical robot on the measured feed whose command points well off its axis turns on
// the spot toward it first (the commander's).
void turn_toward(const Model& model, State& state, std::size_t id) {
  const RobotState& robot = state.robots[id];
  Command& c = state.commands[id];
  bool turning = state.turning[id] != 0;
  const auto turn =
      polyform::turn_toward(model.commander, robot.p, robot.theta, c.u, model.commander.turn_speed, turning);
  state.turning[id] = turning ? 1 : 0;
  if (turn) {
    c.align = true;
    c.align_to = *turn;
  }
}

// Each robot's command from its own view: itself, the neighbours it perceives, the centre point
// (each robot's copy: its dynamics depend on the goal alone, so all copies are the same) and the
// obstacles (a map it has, and the failed robots where they stopped); its own law instance.
void compute_perceived(const Model& model, State& state) {
  State::Scratch& s = state.scratch;
  const LawParams& params = model.experiment.law;
  s.u_law.resize(s.law_ids.size());
  if (state.robot_laws.size() < state.robots.size()) state.robot_laws.resize(state.robots.size());
  for (std::size_t k = 0; k < s.law_ids.size(); ++k) {
    const int id = s.law_ids[k];
    state.perception->view(id, s.view);
    std::unique_ptr<Law>& law = state.robot_laws[static_cast<std::size_t>(id)];
    if (!law) {
      // A copy of a fresh law (its tables built once), or a law built anew if it has no copy.
      if (!state.law_prototype) state.law_prototype = make_law(params.name, params);
      law = state.law_prototype->clone();
      if (!law) law = make_law(params.name, params);
    }
    law->context({s.view.ids, state.step, state.t, state.agents.size(), s.law_ids.size()});
    law->compute(s.view.agents, state.centre, s.circles, s.u_view);
    s.u_law[k] = s.u_view.front();
  }
}

void check_finite(const State& state) {
  for (std::size_t id = 0; id < state.robots.size(); ++id) {
    const RobotState& r = state.robots[id];
    if (!r.q.allFinite() || !r.p.allFinite() || !std::isfinite(r.theta)) {
      std::ostringstream msg;
      msg << "robot " << id << " has a non-finite state at t = " << state.t << " s (step " << state.step << ")";
      throw RunError(msg.str());
    }
  }
  if (!state.centre.q_c.allFinite() || !state.centre.p_c.allFinite()) {
    throw RunError("the centre point has a non-finite state at t = " + std::to_string(state.t) + " s");
  }
}

}  // namespace

State make_state(const Model& model, std::unique_ptr<Plant> plant, std::unique_ptr<Law> law) {
  const Experiment& e = model.experiment;
  State state;
  state.plant = std::move(plant);
  if (!e.sensing.ideal()) {
    if (law) throw std::invalid_argument("a law given from outside runs with ideal sensing only (sensing: \"ideal\")");
    state.perception = std::make_unique<Perception>(e.sensing, model.law_reach, e.sim.dt);
  }
  state.law = law ? std::move(law) : make_law(e.law.name, e.law);
  if (e.tracking.feed == TrackingSpec::Feed::Virtual && !state.plant->ideal()) {
    if (e.plan.agents == PlanSpec::Agents::Unicycle) {
      auto unicycles = std::make_unique<UnicyclePlant>();
      state.unicycles = unicycles.get();
      state.reference = std::move(unicycles);
    } else {
      state.reference = std::make_unique<PointMassPlant>();
    }
  }
  const auto& poses = e.robots.initial_poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    state.plant->add_robot(static_cast<int>(i), poses[i]);
    if (state.reference) state.reference->add_robot(static_cast<int>(i), poses[i]);
  }
  switch (e.centre.init) {
    case CentreSpec::Init::Centroid: {
      // The paper does not give q_c(0): the robots' centroid, at rest.
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& p : poses) c += p.position;
      state.centre.q_c = c / static_cast<double>(poses.size());
      break;
    }
    case CentreSpec::Init::Goal:
      state.centre.q_c = e.goal.position;
      state.centre.p_c = e.goal.velocity;
      break;
    case CentreSpec::Init::Explicit:
      state.centre.q_c = e.centre.position;
      state.centre.p_c = e.centre.velocity;
      break;
  }
  state.goal_origin = e.goal.position;
  state.goal = state.goal_origin;
  apply_events(model, state);
  sense(state);
  return state;
}

void set_goal(const Model& model, State& state, const Eigen::Vector2d& q) {
  state.goal_origin = q - model.experiment.goal.velocity * state.t;
  state.goal = q;
}

void fail(const Model& /*model*/, State& state, int id) {
  if (id < 0 || static_cast<std::size_t>(id) >= state.robots.size()) {
    throw std::out_of_range("no robot " + std::to_string(id) + " (" + std::to_string(state.robots.size()) +
                            " robots have joined)");
  }
  if (!state.robots[static_cast<std::size_t>(id)].active) {
    throw std::invalid_argument("robot " + std::to_string(id) + " has already failed");
  }
  state.plant->fail_robot(id);
  if (state.reference) state.reference->fail_robot(id);
  state.fired.push_back({state.t, state.t, id, Event::Kind::Fail});
  sense(state);  // as after a fail event: the state shows it inactive at once
}

void step(const Model& model, State& state) {
  const Experiment& e = model.experiment;
  State::Scratch& s = state.scratch;
  PartTimes& times = state.times;
  LapClock clock(state.timing);
  const double dt = e.sim.dt;
  // Law: the formation law's accelerations, then the plan's limits on them.
  collect_law_inputs(model, state);
  if (state.perception) {
    compute_perceived(model, state);
  } else {
    state.law->compute(s.law_agents, state.centre, s.circles, s.u_law);
  }
  const std::size_t n = state.robots.size();
  state.u.assign(n, Eigen::Vector2d::Zero());
  for (std::size_t k = 0; k < s.law_ids.size(); ++k)
    state.u[s.law_ids[k]] = limit_agent(s.u_law[k], s.law_agents[k].p, state.t, dt, model.plan);
  clock.lap(times.law);

  // Commands: what each robot is asked, and the commander's turns on the spot.
  state.commands.assign(n, Command{});
  state.turning.resize(n, 0);
  const bool aligning = model.plan.aligning(state.t);
  for (std::size_t k = 0; aligning && k < s.law_ids.size(); ++k) {
    state.commands[s.law_ids[k]].align = true;  // turn toward the law's first command while the plan waits
    state.commands[s.law_ids[k]].align_to = s.u_law[k];
  }
  for (std::size_t id = 0; id < n; ++id) {
    Command& c = state.commands[id];
    c.u = state.u[id];
    if (state.reference) {
      c.has_reference = true;
      c.q_d = state.agents[id].q;
      c.p_d = state.agents[id].p;
      if (state.unicycles != nullptr && state.agents[id].active && !c.align) follow_unicycle(model, state, id);
    } else if (!state.plant->ideal() && state.robots[id].active && !c.align) {
      turn_toward(model, state, id);
    }
  }
  clock.lap(times.rest);

  // Actuate and step the plant, and the ideal agents beside it.
  state.plant->advance(state.commands, dt);
  clock.lap(times.plant);
  if (state.reference) {
    s.reference_commands.assign(n, Command{});
    for (std::size_t id = 0; id < n; ++id) s.reference_commands[id].u = state.u[id];
    state.reference->advance(s.reference_commands, dt);
    clock.lap(times.reference);
  }

  // Centre point, paper (10), with the same semi-implicit Euler step and the plan's limits;
  // the goal may move.
  const Eigen::Vector2d a_c = centre_acceleration(state.centre, state.goal, e.goal.velocity, e.law.k_g1, e.law.k_g2);
  if (!aligning) step_centre(state.centre, a_c, dt, model.plan);

  ++state.step;
  state.t = static_cast<double>(state.step) * dt;
  state.goal = state.goal_origin + e.goal.velocity * state.t;
  apply_events(model, state);
  sense(state);
  check_finite(state);
  clock.lap(times.rest);
  if (state.timing) ++times.steps;
}

Sample sample(const Model& model, State& state) {
  State::Scratch& scratch = state.scratch;
  Sample s;
  s.t = state.t;
  s.centre = state.centre.q_c;
  s.goal = state.goal;

  std::vector<Eigen::Vector2d>& points = scratch.points;
  points.clear();
  for (const auto& r : state.robots) {
    if (r.active) points.push_back(r.q);
  }
  s.active = static_cast<int>(points.size());
  const PolygonFit fit = fit_polygon(points);
  s.polygon_error = fit.error;
  s.polygon_radius = fit.radius;
  s.centroid = fit.centroid;
  s.shape = formation_shape(points);

  points.clear();
  for (const auto& r : state.robots) points.push_back(r.q);
  s.min_robot_distance = min_pair_distance(points);

  const double footprint = state.plant->footprint_radius();
  s.min_obstacle_clearance = std::numeric_limits<double>::infinity();
  for (const auto& r : state.robots) {
    for (const auto& o : model.experiment.obstacles) {
      s.min_obstacle_clearance = std::min(s.min_obstacle_clearance, (r.q - o.centre).norm() - o.radius - footprint);
    }
  }

  collect_law_inputs(model, state);
  s.energy = state.law->energy(scratch.law_agents, state.centre, scratch.circles).H;

  if (state.reference) {
    for (std::size_t id = 0; id < state.robots.size(); ++id) {
      // A failed robot tracks nothing: it brakes to rest past the point where its agent stopped.
      if (!state.robots[id].active) continue;
      s.tracking_error_max = std::max(s.tracking_error_max, (state.robots[id].q - state.agents[id].q).norm());
    }
  }
  return s;
}

}  // namespace polyform
