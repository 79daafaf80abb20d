#include "polyform/experiment/load.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "polyform/experiment/field_reader.hpp"
#include "polyform/experiment/placement.hpp"
#include "polyform/formation/potentials.hpp"
#include "polyform/json/json_reader.hpp"

namespace polyform {
namespace {

std::string two(double a, double b) {
  std::string s = "(";  // piece by piece: GCC 12 warns (-Wrestrict) on the one-line sum once inlined
  s += format_number(a);
  s += ", ";
  s += format_number(b);
  s += ")";
  return s;
}

// The first pair of poses closer than `min_distance` (or coincident), if any.
// The first obstacle that a disc of radius `radius` at `x` overlaps, if any.
std::optional<std::size_t> first_obstacle_hit(const Eigen::Vector2d& x, double radius,
                                              const std::vector<Cylinder>& obstacles) {
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    if ((x - obstacles[k].centre).norm() < obstacles[k].radius + radius) return k;
  }
  return std::nullopt;
}

double distance(const std::vector<Pose2>& poses, std::pair<std::size_t, std::size_t> ij) {
  return (poses[ij.first].position - poses[ij.second].position).norm();
}

// Joining robots against the robots where they are sure to be: two joins at one time, and a
// join during the plan's alignment wait (the robots stand at their starts until align_time).
void check_joins(const Experiment& e, const std::vector<std::string>& event_paths, const std::string& file) {
  const auto& poses = e.robots.initial_poses;
  const double spacing = e.robots.min_spacing;
  for (std::size_t a = 0; a < e.events.size(); ++a) {
    const Event& join = e.events[a];
    if (join.kind != Event::Kind::Join) continue;
    const Eigen::Vector2d& x = join.pose.position;
    const std::string who = "joining robot " + std::to_string(join.robot) + " at " + two(x.x(), x.y());
    if (join.time <= e.plan.align_time) {
      for (std::size_t i = 0; i < poses.size(); ++i) {
        const double d = (poses[i].position - x).norm();
        if (d < spacing) {
          throw ConfigError(event_paths[a] + "/position",
                            who + " is " + format_number(d) + " m from robot " + std::to_string(i) +
                                ", which stands at its start until t = " + format_number(e.plan.align_time) +
                                " s (plan.align_time): closer than robots.min_spacing = " + format_number(spacing) +
                                " m",
                            file);
        }
      }
    }
    for (std::size_t b = 0; b < a; ++b) {
      const Event& other = e.events[b];
      if (other.kind != Event::Kind::Join || other.time != join.time) continue;
      const double d = (other.pose.position - x).norm();
      if (d < spacing) {
        throw ConfigError(event_paths[a] + "/position",
                          who + " joins at t = " + format_number(join.time) + " s " + format_number(d) +
                              " m from joining robot " + std::to_string(other.robot) +
                              ", at the same time: closer than robots.min_spacing = " + format_number(spacing) + " m",
                          file);
      }
    }
  }
}

void check_placement(const Experiment& e, const std::string& file) {
  const auto& poses = e.robots.initial_poses;
  const std::string where =
      e.robots.placement.kind == Placement::Kind::Explicit ? "/robots/placement/poses" : "/robots/placement";
  if (const auto ij = first_close_pair(poses, e.robots.min_spacing)) {
    const auto [i, j] = *ij;
    const double d = distance(poses, *ij);
    std::string message = "robots " + std::to_string(i) + " and " + std::to_string(j);
    if (d == 0.0) {  // whatever min_spacing says (0 too): two bodies cannot share a place
      message += " are at the same point";
    } else {
      message += " overlap: ";
      message += format_number(d);
      message += " m apart, closer than robots.min_spacing = ";
      message += format_number(e.robots.min_spacing);
      message += " m";
    }
    throw ConfigError(index_path(where, j), message, file);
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

// The checks between fields, once every field has been read (paths are where a user fixes them).
void check_fields(const nlohmann::json& doc, Experiment& e, const std::string& file) {
  auto fail = [&](const std::string& path, const std::string& message) { throw ConfigError(path, message, file); };
  if (e.name.empty() || e.name == "." || e.name == ".." || e.name.find_first_of("/\\") != std::string::npos) {
    fail("/name",
         "expected a folder name (not empty, \".\" or \"..\", no slashes): it names the output folder, got \"" +
             e.name + "\"");
  }
  if (std::any_of(e.name.begin(), e.name.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
    fail("/name",
         "expected a folder name without control characters (a NUL, a newline, ...): it names the output folder");
  }
  RobotsSpec& r = e.robots;
  if (r.model.empty() || r.model.find('/') != std::string::npos) {
    fail("/robots/model", "expected a robot model name (a file assets/robots/<name>.json), got \"" + r.model + "\"");
  }
  Placement& p = r.placement;
  if (p.kind == Placement::Kind::Random && (p.half_extent.x() < 0.0 || p.half_extent.y() < 0.0)) {
    fail("/robots/placement/half_extent", "expected two numbers >= 0 (m)");
  }
  if (p.kind == Placement::Kind::Explicit) {
    const bool count_given = doc.contains("robots") && doc["robots"].is_object() && doc["robots"].contains("count");
    if (count_given && r.count != static_cast<int>(p.poses.size())) {
      fail("/robots/count", "is " + std::to_string(r.count) + " but placement.poses lists " +
                                std::to_string(p.poses.size()) + " robots");
    }
    r.count = static_cast<int>(p.poses.size());
  }
  const LawParams& law = e.law;
  const double r_m = law_distances(law).r_m;
  if (law.barrier_range > 0.0 && law.barrier_range > r_m) {
    fail("/law/barrier_range", "expected at most the sensing range r (" + format_number(r_m) +
                                   " m): the barrier acts on sensed neighbours only");
  }
  if (law.failed_robots == LawParams::FailedRobots::Neighbour && !(law.barrier_range > 0.0 && law.k_barrier > 0.0)) {
    fail("/law/failed_robots",
         "\"neighbour\" keeps the others off a failed robot by the collision barrier alone: it "
         "needs law.barrier_range and law.k_barrier > 0");
  }
  if (law.name == "slots" && !(law.slots.k_p > 0.0)) {
    // Nothing else holds a robot on its slot: without the pull the offsets only agree.
    fail("/law/slots/k_p", "expected a number > 0 with law.name \"slots\", got " + format_number(law.slots.k_p));
  }
  if (law.gamma == LawParams::Gamma::Ring) {
    // The ring's radius and its balance R_ref = R - F_out/k_c1 need a side and k_c1 > 0, and
    // only in-range ring neighbours space the robots along the ring.
    if (law.side <= 0.0) fail("/law/side", "missing: gamma \"ring\" needs the polygon side (m)");
    if (law.k_c1 <= 0.0) fail("/law/k_c1", "expected a number > 0 with gamma \"ring\", got 0");
    if (r_m <= law.side) {
      fail("/law/r", "with gamma \"ring\" the sensing range (" + format_number(r_m) + " m) must exceed the side (" +
                         format_number(law.side) +
                         " m): otherwise no robot senses its ring neighbours and nothing spaces them");
    }
  }
  if (!e.sensing.ideal()) {
    // Each robot runs the law on what it perceives; the slots law assigns slots over the whole
    // team, and the virtual feed's law runs on ideal agents, not on what a robot senses.
    if (law.name == "slots") {
      fail("/sensing/neighbours/model",
           "the slots law assigns slots over the whole team and runs with ideal sensing only (\"ideal\" here)");
    }
    if (e.sim.model == ModelKind::Bullet && e.tracking.feed == TrackingSpec::Feed::Virtual) {
      fail("/physics/feed",
           "with sensing other than ideal each robot runs the law on what it perceives: that is the "
           "measured feed (\"measured\"); the virtual feed's law runs on ideal agents");
    }
  }
  if (e.sim.duration < e.sim.dt * (1.0 - 1e-9)) {
    fail("/sim/duration", "expected at least one control step, sim.dt = " + format_number(e.sim.dt) +
                              " s (it would run no step), got " + format_number(e.sim.duration) + " s");
  }
  if (e.sim.sample_period < e.sim.dt * (1.0 - 1e-9)) {
    fail("/sim/sample_period", "expected a number >= sim.dt (" + format_number(e.sim.dt) + " s)");
  }
  if (!e.physics.substeps(e.sim.dt)) {
    std::ostringstream n;
    n << e.sim.dt * e.physics.rate_hz;
    fail("/physics/rate_hz",
         "expected a rate that divides the control step sim.dt into a whole number of physics steps (sim.dt * "
         "rate_hz = " +
             n.str() + ")");
  }
}

}  // namespace

Experiment load_experiment(const nlohmann::json& doc, const std::string& file) {
  Experiment e;
  if (!doc.is_object()) {  // a bare null would otherwise read as the default experiment
    throw ConfigError("", "expected an experiment object { ... } at the top level, got " + json_type_name(doc), file);
  }
  read_fields(doc, file, e);
  check_fields(doc, e, file);

  // Events run in time order (ties in the order listed), and joining robots get the ids
  // count, count + 1, ... in that order: a file may list its events in any order.
  std::vector<std::string> event_paths;  // each event's JSON path, kept through the sort
  for (std::size_t i = 0; i < e.events.size(); ++i) {
    const std::string path = index_path("/events", i);
    const Event& ev = e.events[i];
    if (ev.kind == Event::Kind::Join) {
      if (const auto k = first_obstacle_hit(ev.pose.position, 0.0, e.obstacles)) {
        throw ConfigError(path + "/position", "the joining robot is inside obstacle " + std::to_string(*k), file);
      }
    }
    event_paths.push_back(path);
  }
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
    for (std::size_t j = 0; j < i; ++j) {  // events are in time order
      if (e.events[j].kind == Event::Kind::Fail && e.events[j].robot == ev.robot) {
        throw ConfigError(path,
                          "robot " + std::to_string(ev.robot) + " already fails at t = " +
                              format_number(e.events[j].time) + " s (" + event_paths[j] + ")",
                          file);
      }
    }
    for (const Event& join : e.events) {
      // At the same time too: events at one time run in the order listed, and a robot that
      // fails as it joins never was part of the formation.
      if (join.kind == Event::Kind::Join && join.robot == ev.robot && join.time >= ev.time) {
        throw ConfigError(path,
                          "robot " + std::to_string(ev.robot) + " fails at t = " + format_number(ev.time) + " s, " +
                              (join.time > ev.time ? "before" : "as") + " it joins at t = " + format_number(join.time) +
                              " s (a joining robot can fail only after it joins)",
                          file);
      }
    }
  }

  e.robots.initial_poses = place_robots(e.robots, e.goal, e.obstacles, file);
  // Explicit poses keep their resolved headings, so that the written experiment is the same one.
  if (e.robots.placement.kind == Placement::Kind::Explicit) e.robots.placement.poses = e.robots.initial_poses;
  for (auto& ev : e.events) {
    if (ev.kind == Event::Kind::Join && !std::isfinite(ev.pose.theta)) {
      const Eigen::Vector2d to_goal = e.goal.position - ev.pose.position;
      ev.pose.theta = std::atan2(to_goal.y(), to_goal.x());
    }
  }
  check_placement(e, file);
  check_joins(e, event_paths, file);
  check_plan(e, file);  // last, so that a file's other mistakes are named first
  return e;
}

std::optional<Experiment> with_seed(const Experiment& e, unsigned seed, const std::string& file) {
  if (e.robots.placement.kind != Placement::Kind::Random) return std::nullopt;
  const auto early_join = [&](const Event& ev) { return ev.kind == Event::Kind::Join && ev.time <= e.plan.align_time; };
  if (std::any_of(e.events.begin(), e.events.end(), early_join)) return std::nullopt;  // check_joins
  // Everything else load_experiment checks is the same for every seed (to_json does not write
  // the poses), and the joins' checks against each other do not involve the placed robots.
  Experiment out = e;
  out.robots.placement.seed = seed;
  out.robots.initial_poses = place_robots(out.robots, out.goal, out.obstacles, file);
  check_placement(out, file);
  return out;
}

Experiment load_experiment_file(const std::string& path) { return load_experiment(read_json_file(path), path); }

void check_footprint(const Experiment& e, double radius) {
  const auto& poses = e.robots.initial_poses;
  if (const auto ij = first_close_pair(poses, 2.0 * radius)) {
    throw ConfigError("/robots/placement",
                      "robots " + std::to_string(ij->first) + " and " + std::to_string(ij->second) + " are " +
                          format_number(distance(poses, *ij)) + " m apart: their bodies (footprint radius " +
                          format_number(radius) + " m) overlap");
  }
  auto check_obstacles = [&](const Eigen::Vector2d& x, const std::string& path, const std::string& who) {
    if (const auto k = first_obstacle_hit(x, radius, e.obstacles)) {
      throw ConfigError(path, who + "'s body (footprint radius " + format_number(radius) + " m) overlaps obstacle " +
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

void check_plan(const Experiment& e, const std::string& file) {
  if (e.sim.model == ModelKind::Bullet && e.plan.agent_limit == PlanSpec::AgentLimit::None) {
    // Robots cannot follow an unlimited plan: the paper's laws ask for several g in the first
    // seconds, and the robots' tracking then loses the law's clearances (docs/formation.md).
    throw ConfigError(
        "/plan/max_acceleration",
        "the plan is unlimited but the bullet robots' accelerations are capped: give \"robot\" (`polyform gains` "
        "prints a whole plan section) or a number (m/s^2); \"unlimited\" runs the paper's unlimited agents anyway",
        file);
  }
}

}  // namespace polyform
