#include "polyform/experiment/load.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "polyform/experiment/json_reader.hpp"
#include "polyform/experiment/placement.hpp"
#include "polyform/formation/potentials.hpp"

namespace polyform {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Enum <-> string tables: the strings are the file format.
template <class E>
struct Names {
  std::vector<std::pair<E, std::string_view>> items;
  [[nodiscard]] std::string_view name(E e) const {
    for (const auto& [v, s] : items) {
      if (v == e) return s;
    }
    return "?";
  }
};

const Names<LawParams::DistanceUnits> kUnits{
    {{LawParams::DistanceUnits::Metric, "metric"}, {LawParams::DistanceUnits::Sigma, "sigma"}}};
const Names<LawParams::PairDirection> kPair{
    {{LawParams::PairDirection::SigmaGradient, "sigma_gradient"}, {LawParams::PairDirection::Unit, "unit"}}};
const Names<LawParams::Adjacency> kAdj{{{LawParams::Adjacency::Binary, "binary"},
                                        {LawParams::Adjacency::Bump, "bump"},
                                        {LawParams::Adjacency::Complete, "complete"}}};
const Names<LawParams::ObstacleInterior> kInterior{
    {{LawParams::ObstacleInterior::PushOut, "push_out"}, {LawParams::ObstacleInterior::Literal, "literal"}}};
const Names<LawParams::Gamma> kGamma{{{LawParams::Gamma::Centre, "centre"}, {LawParams::Gamma::Ring, "ring"}}};
const Names<LawParams::FailedRobots> kFailed{
    {{LawParams::FailedRobots::Obstacle, "obstacle"}, {LawParams::FailedRobots::Ignore, "ignore"}}};
const Names<ModelKind> kModel{{{ModelKind::PointMass, "point-mass"}, {ModelKind::Bullet, "bullet"}}};
const Names<PhysicsSpec::Feed> kFeed{
    {{PhysicsSpec::Feed::Virtual, "virtual"}, {PhysicsSpec::Feed::Measured, "measured"}}};
const Names<RenderSpec::Camera> kCamera{{{RenderSpec::Camera::Follow, "follow"},
                                         {RenderSpec::Camera::Fixed, "fixed"},
                                         {RenderSpec::Camera::TopDown, "top_down"}}};
const Names<CentreSpec::Init> kCentre{{{CentreSpec::Init::Centroid, "centroid"},
                                       {CentreSpec::Init::Goal, "goal"},
                                       {CentreSpec::Init::Explicit, "explicit"}}};
const Names<Placement::Kind> kPlacement{{{Placement::Kind::Random, "random"}, {Placement::Kind::Explicit, "explicit"}}};

template <class E>
E read_choice(JsonObject& o, std::string_view key, E fallback, const Names<E>& names) {
  // The message lists every accepted string, from the same table that writes them.
  const auto* v = o.raw(key);
  if (v == nullptr) return fallback;
  std::string list;
  for (const auto& [e, s] : names.items) list += (list.empty() ? "\"" : ", \"") + std::string(s) + "\"";
  if (!v->is_string()) throw o.error(key, "expected one of " + list + ", got " + json_type_name(*v));
  const auto s = v->get<std::string>();
  for (const auto& [e, n] : names.items) {
    if (n == s) return e;
  }
  throw o.error(key, "expected one of " + list + ", got \"" + s + "\"");
}

Pose2 read_pose(const nlohmann::json& j, const std::string& path, const std::string& file) {
  const bool ok = j.is_array() && (j.size() == 2 || j.size() == 3) &&
                  std::all_of(j.begin(), j.end(), [](const nlohmann::json& x) { return x.is_number(); });
  if (!ok) throw ConfigError(path, "expected [x, y] (m) or [x, y, theta] (m, m, rad), got " + j.dump(), file);
  Pose2 pose{{j[0].get<double>(), j[1].get<double>()}, j.size() == 3 ? j[2].get<double>() : kInf};
  return pose;
}

LawParams read_law(JsonObject o) {
  LawParams p;
  const Range pos = Range::positive();
  const Range nonneg = Range::non_negative();
  p.epsilon = o.number("epsilon", p.epsilon, pos);
  p.d = o.number("d", p.d, pos, "m or sigma value");
  p.r = o.number("r", p.r, pos, "m or sigma value");
  p.h_alpha = o.number("h_alpha", p.h_alpha, Range::open_unit());
  p.h_beta = o.number("h_beta", p.h_beta, Range::open_unit());
  p.k_f1 = o.number("k_f1", p.k_f1, nonneg);
  p.k_f2 = o.number("k_f2", p.k_f2, nonneg);
  p.k_c1 = o.number("k_c1", p.k_c1, nonneg);
  p.k_c2 = o.number("k_c2", p.k_c2, nonneg);
  p.k_g1 = o.number("k_g1", p.k_g1, nonneg);
  p.k_g2 = o.number("k_g2", p.k_g2, nonneg);
  p.k_o1 = o.number("k_o1", p.k_o1, nonneg);
  p.k_o2 = o.number("k_o2", p.k_o2, nonneg);
  p.d_beta = o.number("d_beta", p.d_beta, pos, "m or sigma value");
  p.distance_units = read_choice(o, "distance_units", p.distance_units, kUnits);
  p.n_ij = read_choice(o, "n_ij", p.n_ij, kPair);
  p.adjacency = read_choice(o, "adjacency", p.adjacency, kAdj);
  p.obstacle_interior = read_choice(o, "obstacle_interior", p.obstacle_interior, kInterior);
  p.failed_robots = read_choice(o, "failed_robots", p.failed_robots, kFailed);
  p.gamma = read_choice(o, "gamma", p.gamma, kGamma);
  p.side = o.number("side", p.side, pos, "m");
  p.barrier_range = o.number("barrier_range", p.barrier_range, Range::non_negative(), "m (0: no barrier)");
  p.k_barrier = o.number("k_barrier", p.k_barrier, Range::non_negative(), "m/s^2");
  p.obstacle_margin = o.number("obstacle_margin", p.obstacle_margin, Range::non_negative(), "m");
  if (p.barrier_range > 0.0 && p.barrier_range > law_distances(p).r_m) {
    throw o.error("barrier_range", "expected at most the sensing range r (" + std::to_string(law_distances(p).r_m) +
                                       " m): the barrier acts on sensed neighbours only");
  }
  if (p.gamma == LawParams::Gamma::Ring) {
    // The ring's radius and its balance R_ref = R - F_out/k_c1 need a side and k_c1 > 0, and
    // only in-range ring neighbours space the robots along the ring.
    if (!o.has("side")) throw o.error("side", "missing: gamma \"ring\" needs the polygon side (m)");
    if (p.k_c1 <= 0.0) throw o.error("k_c1", "expected a number > 0 with gamma \"ring\", got 0");
    const double r_m = law_distances(p).r_m;
    if (r_m <= p.side) {
      throw o.error("r", "with gamma \"ring\" the sensing range (" + std::to_string(r_m) +
                             " m) must exceed the side (" + std::to_string(p.side) +
                             " m): otherwise no robot senses its ring neighbours and nothing spaces them");
    }
  }
  o.finish();
  return p;
}

void read_robots(JsonObject o, RobotsSpec& r) {
  const bool has_count = o.has("count");
  r.count = o.integer("count", r.count, 1, 100000);
  r.model = o.string("model", r.model);
  if (r.model.empty() || r.model.find('/') != std::string::npos) {
    throw o.error("model", "expected a robot model name (a file assets/robots/<name>.json), got \"" + r.model + "\"");
  }
  r.min_spacing = o.number("min_spacing", r.min_spacing, Range::non_negative(), "m");
  JsonObject pl = o.object("placement");
  Placement& p = r.placement;
  p.kind = read_choice(pl, "kind", p.kind, kPlacement);
  if (p.kind == Placement::Kind::Random) {
    p.centre = pl.vec2("centre", p.centre);
    p.half_extent = pl.vec2("half_extent", p.half_extent);
    if (p.half_extent.x() < 0.0 || p.half_extent.y() < 0.0) {
      throw pl.error("half_extent", "expected two numbers >= 0 (m)");
    }
    p.seed = static_cast<unsigned>(pl.integer("seed", static_cast<int>(p.seed), 0, std::numeric_limits<int>::max()));
  } else {
    const auto* poses = pl.array("poses");
    if (poses == nullptr || poses->empty())
      throw pl.error("poses", "expected a non-empty array of [x, y] or [x, y, theta]");
    for (std::size_t i = 0; i < poses->size(); ++i) {
      p.poses.push_back(read_pose((*poses)[i], index_path(pl.child_path("poses"), i), pl.file()));
    }
    if (has_count && r.count != static_cast<int>(p.poses.size())) {
      throw o.error("count", "is " + std::to_string(r.count) + " but placement.poses lists " +
                                 std::to_string(p.poses.size()) + " robots");
    }
    r.count = static_cast<int>(p.poses.size());
  }
  const auto* heading = pl.raw("heading");
  if (heading != nullptr) {
    if (heading->is_number()) {
      p.heading = Placement::Heading::Fixed;
      p.heading_value = heading->get<double>();
    } else if (heading->is_string() && heading->get<std::string>() == "toward_goal") {
      p.heading = Placement::Heading::TowardGoal;
    } else if (heading->is_string() && heading->get<std::string>() == "random") {
      p.heading = Placement::Heading::Random;
    } else {
      throw pl.error("heading", "expected \"toward_goal\", \"random\" or a number (rad), got " + heading->dump());
    }
  }
  pl.finish();
  o.finish();
}

Obstacle read_obstacle(JsonObject o) {
  Obstacle ob;
  ob.centre = o.vec2("centre", ob.centre);
  ob.radius = o.number("radius", ob.radius, Range::positive(), "m");
  ob.height = o.number("height", ob.height, Range::positive(), "m");
  o.finish();
  return ob;
}

Event read_event(JsonObject o) {
  Event e;
  e.time = o.number("time", 0.0, Range::non_negative(), "s");
  const auto type = o.choice("type", "", {"fail", "join"});
  if (type.empty()) throw o.error("type", "missing: expected \"fail\" or \"join\"");
  if (type == "fail") {
    e.kind = Event::Kind::Fail;
    if (!o.has("robot")) throw o.error("robot", "missing: expected the id of the robot that fails");
    e.robot = o.integer("robot", 0, 0, std::numeric_limits<int>::max());
  } else {
    e.kind = Event::Kind::Join;  // its id is given once all events are in time order
    if (!o.has("position")) throw o.error("position", "missing: expected [x, y] (m) where the robot enters");
    e.pose.position = o.vec2("position", {});
    e.pose.theta = o.number("theta", kInf, {}, "rad");
  }
  o.finish();
  return e;
}

void read_sim(JsonObject o, SimSpec& s) {
  s.model = read_choice(o, "model", s.model, kModel);
  s.dt = o.number("dt", s.dt, {0.0, 1.0, true, false}, "s");
  s.duration = o.number("duration", s.duration, {0.0, 1e7, true, false}, "s");
  s.sample_period = o.number("sample_period", s.sample_period, Range::positive(), "s");
  if (s.sample_period < s.dt * (1.0 - 1e-9)) {
    throw o.error("sample_period", "expected a number >= sim.dt (" + std::to_string(s.dt) + " s)");
  }
  o.finish();
}

void read_physics(JsonObject o, PhysicsSpec& p, double dt) {
  p.rate_hz = o.number("rate_hz", p.rate_hz, {1.0, 100000.0}, "Hz");
  p.gravity = o.number("gravity", p.gravity, Range::positive(), "m/s^2");
  p.ground_friction = o.number("ground_friction", p.ground_friction, Range::positive());
  p.solver_iterations = o.integer("solver_iterations", p.solver_iterations, 1, 1000);
  p.feed = read_choice(o, "feed", p.feed, kFeed);
  p.k_p = o.number("k_p", p.k_p, Range::non_negative(), "1/s^2");
  p.k_d = o.number("k_d", p.k_d, Range::non_negative(), "1/s");
  if (!p.substeps(dt)) {
    std::ostringstream n;
    n << dt * p.rate_hz;
    throw o.error("rate_hz",
                  "expected a rate that divides the control step sim.dt into a whole number of physics "
                  "steps (sim.dt * rate_hz = " +
                      n.str() + ")");
  }
  o.finish();
}

void read_plan(JsonObject o, PlanSpec& p) {
  if (const auto* v = o.raw("max_acceleration")) {
    if (v->is_string() && v->get<std::string>() == "robot") {
      p.agent_limit = PlanSpec::AgentLimit::Robot;
    } else if (v->is_number() && v->get<double>() > 0.0 && std::isfinite(v->get<double>())) {
      p.agent_limit = PlanSpec::AgentLimit::Value;
      p.max_acceleration = v->get<double>();
    } else if (!v->is_null()) {
      throw o.error("max_acceleration",
                    "expected a number > 0 (m/s^2), \"robot\" (a fraction of the robot model's cap) or null "
                    "(unlimited), got " +
                        v->dump());
    }
  }
  p.robot_fraction = o.number("robot_fraction", p.robot_fraction, {0.0, 1.0, true, false});
  p.ramp_time = o.number("ramp_time", p.ramp_time, Range::non_negative(), "s");
  p.max_speed = o.number("max_speed", p.max_speed, Range::non_negative(), "m/s (0: unlimited)");
  p.align_time = o.number("align_time", p.align_time, Range::non_negative(), "s");
  p.centre_max_acceleration =
      o.number("centre_max_acceleration", p.centre_max_acceleration, Range::non_negative(), "m/s^2 (0: unlimited)");
  p.centre_max_speed = o.number("centre_max_speed", p.centre_max_speed, Range::non_negative(), "m/s (0: unlimited)");
  o.finish();
}

void read_render(JsonObject o, RenderSpec& r) {
  r.enabled = o.boolean("enabled", r.enabled);
  r.width = o.integer("width", r.width, 16, 7680);
  r.height = o.integer("height", r.height, 16, 4320);
  r.fps = o.number("fps", r.fps, {0.0, 1000.0, true, false}, "frames per simulated second");
  r.camera = read_choice(o, "camera", r.camera, kCamera);
  r.png_frames = o.boolean("png_frames", r.png_frames);
  r.video = o.boolean("video", r.video);
  r.png_compression = o.integer("png_compression", r.png_compression, 0, 9);
  r.figures = o.boolean("figures", r.figures);
  r.trail_seconds = o.number("trail_seconds", r.trail_seconds, Range::non_negative(), "s");
  o.finish();
}

std::string two(double a, double b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

// The first pair of poses closer than `min_distance` (or coincident), if any.
// The first obstacle that a disc of radius `radius` at `x` overlaps, if any.
std::optional<std::size_t> first_obstacle_hit(const Eigen::Vector2d& x, double radius,
                                              const std::vector<Obstacle>& obstacles) {
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    if ((x - obstacles[k].centre).norm() < obstacles[k].radius + radius) return k;
  }
  return std::nullopt;
}

double distance(const std::vector<Pose2>& poses, std::pair<std::size_t, std::size_t> ij) {
  return (poses[ij.first].position - poses[ij.second].position).norm();
}

void check_placement(const Experiment& e, const std::string& file) {
  const auto& poses = e.robots.initial_poses;
  const std::string where =
      e.robots.placement.kind == Placement::Kind::Explicit ? "/robots/placement/poses" : "/robots/placement";
  if (const auto ij = first_close_pair(poses, e.robots.min_spacing)) {
    const auto [i, j] = *ij;
    throw ConfigError(index_path(where, j),
                      "robots " + std::to_string(i) + " and " + std::to_string(j) +
                          " overlap: " + std::to_string(distance(poses, *ij)) +
                          " m apart, closer than robots.min_spacing = " + std::to_string(e.robots.min_spacing) + " m",
                      file);
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (const auto k = first_obstacle_hit(poses[i].position, 0.0, e.obstacles)) {
      throw ConfigError(index_path(where, i),
                        "robot " + std::to_string(i) + " at " + two(poses[i].position.x(), poses[i].position.y()) +
                            " is inside obstacle " + std::to_string(*k),
                        file);
    }
  }
}

}  // namespace

const char* to_string(ModelKind model) { return model == ModelKind::PointMass ? "point-mass" : "bullet"; }

Experiment load_experiment(const nlohmann::json& doc, const std::string& file) {
  Experiment e;
  if (!doc.is_object()) {  // a bare null would otherwise read as the default experiment
    throw ConfigError("", "expected an experiment object { ... } at the top level, got " + json_type_name(doc), file);
  }
  JsonObject root(doc, "", file);
  e.name = root.string("name", e.name);
  if (e.name.empty() || e.name == "." || e.name == ".." || e.name.find_first_of("/\\") != std::string::npos) {
    throw root.error(
        "name", "expected a folder name (not empty, \".\" or \"..\", no slashes): it names the output folder, got \"" +
                    e.name + "\"");
  }
  e.description = root.string("description", e.description);
  // Goal and obstacles first: placement depends on them.
  {
    JsonObject g = root.object("goal");
    e.goal.position = g.vec2("position", e.goal.position);
    e.goal.velocity = g.vec2("velocity", e.goal.velocity);
    g.finish();
  }
  if (const auto* obstacles = root.array("obstacles")) {
    for (std::size_t i = 0; i < obstacles->size(); ++i) {
      e.obstacles.push_back(read_obstacle(JsonObject((*obstacles)[i], index_path("/obstacles", i), file)));
    }
  }
  read_robots(root.object("robots"), e.robots);
  e.law = read_law(root.object("law"));
  {
    JsonObject c = root.object("centre");
    e.centre.init = read_choice(c, "init", e.centre.init, kCentre);
    if (e.centre.init == CentreSpec::Init::Explicit) {
      if (!c.has("position")) throw c.error("position", "missing: expected [x, y] (m) for init \"explicit\"");
      e.centre.position = c.vec2("position", {});
      e.centre.velocity = c.vec2("velocity", e.centre.velocity);
    }
    c.finish();
  }
  read_sim(root.object("sim"), e.sim);
  read_physics(root.object("physics"), e.physics, e.sim.dt);
  read_plan(root.object("plan"), e.plan);
  read_render(root.object("render"), e.render);

  // Events run in time order (ties in the order listed), and joining robots get the ids
  // count, count + 1, ... in that order: a file may list its events in any order.
  std::vector<std::string> event_paths;  // each event's JSON path, kept through the sort
  if (const auto* events = root.array("events")) {
    for (std::size_t i = 0; i < events->size(); ++i) {
      const std::string path = index_path("/events", i);
      Event ev = read_event(JsonObject((*events)[i], path, file));
      if (ev.kind == Event::Kind::Join) {
        if (const auto k = first_obstacle_hit(ev.pose.position, 0.0, e.obstacles)) {
          throw ConfigError(path + "/position", "the joining robot is inside obstacle " + std::to_string(*k), file);
        }
      }
      e.events.push_back(ev);
      event_paths.push_back(path);
    }
  }
  root.finish();
  {
    std::vector<std::size_t> order(e.events.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return e.events[a].time < e.events[b].time; });
    std::vector<Event> sorted;
    std::vector<std::string> sorted_paths;
    int next_join_id = e.robots.count;
    for (const std::size_t i : order) {
      sorted.push_back(e.events[i]);
      sorted_paths.push_back(event_paths[i]);
      if (sorted.back().kind == Event::Kind::Join) sorted.back().robot = next_join_id++;
    }
    e.events = std::move(sorted);
    event_paths = std::move(sorted_paths);
  }

  // Fail events must name a robot that exists at that time.
  const int total = e.total_robots();
  for (std::size_t i = 0; i < e.events.size(); ++i) {
    const Event& ev = e.events[i];
    if (ev.kind != Event::Kind::Fail) continue;
    const std::string path = event_paths[i] + "/robot";
    if (ev.robot >= total) {
      throw ConfigError(path,
                        "robot " + std::to_string(ev.robot) + " does not exist (robots are 0.." +
                            std::to_string(total - 1) + ", joining robots included)",
                        file);
    }
    for (const Event& join : e.events) {
      if (join.kind == Event::Kind::Join && join.robot == ev.robot && join.time > ev.time) {
        throw ConfigError(path,
                          "robot " + std::to_string(ev.robot) + " fails at t = " + format_number(ev.time) +
                              " s, before it joins at t = " + format_number(join.time) + " s",
                          file);
      }
    }
  }

  e.robots.initial_poses = place_robots(e.robots, e.goal, e.obstacles, file);
  for (auto& ev : e.events) {
    if (ev.kind == Event::Kind::Join && !std::isfinite(ev.pose.theta)) {
      const Eigen::Vector2d to_goal = e.goal.position - ev.pose.position;
      ev.pose.theta = std::atan2(to_goal.y(), to_goal.x());
    }
  }
  check_placement(e, file);
  return e;
}

Experiment load_experiment_file(const std::string& path) { return load_experiment(read_json_file(path), path); }

void check_footprint(const Experiment& e, double radius) {
  const auto& poses = e.robots.initial_poses;
  if (const auto ij = first_close_pair(poses, 2.0 * radius)) {
    throw ConfigError("/robots/placement",
                      "robots " + std::to_string(ij->first) + " and " + std::to_string(ij->second) + " are " +
                          std::to_string(distance(poses, *ij)) + " m apart: their bodies (footprint radius " +
                          std::to_string(radius) + " m) overlap");
  }
  auto check_obstacles = [&](const Eigen::Vector2d& x, const std::string& path, const std::string& who) {
    if (const auto k = first_obstacle_hit(x, radius, e.obstacles)) {
      throw ConfigError(path, who + "'s body (footprint radius " + std::to_string(radius) + " m) overlaps obstacle " +
                                  std::to_string(*k));
    }
  };
  for (std::size_t i = 0; i < poses.size(); ++i) {
    check_obstacles(poses[i].position, "/robots/placement", "robot " + std::to_string(i));
  }
  for (const auto& ev : e.events) {
    if (ev.kind == Event::Kind::Join) {
      check_obstacles(ev.pose.position, "/events", "joining robot " + std::to_string(ev.robot));
    }
  }
}

nlohmann::json to_json(const Experiment& e) {
  using nlohmann::json;
  auto vec = [](const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); };
  json j;
  j["name"] = e.name;
  j["description"] = e.description;
  const Placement& pl = e.robots.placement;
  json placement;
  placement["kind"] = kPlacement.name(pl.kind);
  if (pl.kind == Placement::Kind::Random) {
    placement["centre"] = vec(pl.centre);
    placement["half_extent"] = vec(pl.half_extent);
    placement["seed"] = pl.seed;
  } else {
    placement["poses"] = json::array();
    for (const auto& p : e.robots.initial_poses)
      placement["poses"].push_back({p.position.x(), p.position.y(), p.theta});
  }
  switch (pl.heading) {
    case Placement::Heading::TowardGoal: placement["heading"] = "toward_goal"; break;
    case Placement::Heading::Random: placement["heading"] = "random"; break;
    case Placement::Heading::Fixed: placement["heading"] = pl.heading_value; break;
  }
  j["robots"] = {{"count", e.robots.count},
                 {"model", e.robots.model},
                 {"min_spacing", e.robots.min_spacing},
                 {"placement", placement}};
  const LawParams& l = e.law;
  j["law"] = {{"epsilon", l.epsilon},
              {"d", l.d},
              {"r", l.r},
              {"h_alpha", l.h_alpha},
              {"h_beta", l.h_beta},
              {"k_f1", l.k_f1},
              {"k_f2", l.k_f2},
              {"k_c1", l.k_c1},
              {"k_c2", l.k_c2},
              {"k_g1", l.k_g1},
              {"k_g2", l.k_g2},
              {"k_o1", l.k_o1},
              {"k_o2", l.k_o2},
              {"d_beta", l.d_beta},
              {"distance_units", kUnits.name(l.distance_units)},
              {"n_ij", kPair.name(l.n_ij)},
              {"adjacency", kAdj.name(l.adjacency)},
              {"obstacle_interior", kInterior.name(l.obstacle_interior)},
              {"failed_robots", kFailed.name(l.failed_robots)},
              {"gamma", kGamma.name(l.gamma)}};
  if (l.side > 0.0) j["law"]["side"] = l.side;
  j["law"]["barrier_range"] = l.barrier_range;
  j["law"]["k_barrier"] = l.k_barrier;
  j["law"]["obstacle_margin"] = l.obstacle_margin;
  j["goal"] = {{"position", vec(e.goal.position)}, {"velocity", vec(e.goal.velocity)}};
  j["centre"] = {{"init", kCentre.name(e.centre.init)}};
  if (e.centre.init == CentreSpec::Init::Explicit) {
    j["centre"]["position"] = vec(e.centre.position);
    j["centre"]["velocity"] = vec(e.centre.velocity);
  }
  j["obstacles"] = json::array();
  for (const auto& o : e.obstacles)
    j["obstacles"].push_back({{"centre", vec(o.centre)}, {"radius", o.radius}, {"height", o.height}});
  j["events"] = json::array();
  for (const auto& ev : e.events) {
    if (ev.kind == Event::Kind::Fail) {
      j["events"].push_back({{"time", ev.time}, {"type", "fail"}, {"robot", ev.robot}});
    } else {
      j["events"].push_back(
          {{"time", ev.time}, {"type", "join"}, {"position", vec(ev.pose.position)}, {"theta", ev.pose.theta}});
    }
  }
  j["sim"] = {{"model", kModel.name(e.sim.model)},
              {"dt", e.sim.dt},
              {"duration", e.sim.duration},
              {"sample_period", e.sim.sample_period}};
  const PhysicsSpec& p = e.physics;
  j["physics"] = {{"rate_hz", p.rate_hz},
                  {"gravity", p.gravity},
                  {"ground_friction", p.ground_friction},
                  {"solver_iterations", p.solver_iterations},
                  {"feed", kFeed.name(p.feed)},
                  {"k_p", p.k_p},
                  {"k_d", p.k_d}};
  const PlanSpec& plan = e.plan;
  json max_acceleration = nullptr;
  if (plan.agent_limit == PlanSpec::AgentLimit::Robot) max_acceleration = "robot";
  if (plan.agent_limit == PlanSpec::AgentLimit::Value) max_acceleration = plan.max_acceleration;
  j["plan"] = {{"max_acceleration", max_acceleration},
               {"robot_fraction", plan.robot_fraction},
               {"ramp_time", plan.ramp_time},
               {"max_speed", plan.max_speed},
               {"align_time", plan.align_time},
               {"centre_max_acceleration", plan.centre_max_acceleration},
               {"centre_max_speed", plan.centre_max_speed}};
  const RenderSpec& r = e.render;
  j["render"] = {{"enabled", r.enabled},
                 {"width", r.width},
                 {"height", r.height},
                 {"fps", r.fps},
                 {"camera", kCamera.name(r.camera)},
                 {"png_frames", r.png_frames},
                 {"video", r.video},
                 {"png_compression", r.png_compression},
                 {"figures", r.figures},
                 {"trail_seconds", r.trail_seconds}};
  return j;
}

}  // namespace polyform
