#include "polyform/experiment/fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polyform/experiment/field_docs.hpp"
#include "polyform/experiment/field_reader.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/formation/law.hpp"

namespace polyform {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxInt = std::numeric_limits<int>::max();

const Range kPositive = Range::positive();
const Range kNonNegative = Range::non_negative();

const Choices<LawParams::DistanceUnits> kUnits{
    {{LawParams::DistanceUnits::Metric, "metric"}, {LawParams::DistanceUnits::Sigma, "sigma"}}};
const Choices<LawParams::PairDirection> kPair{
    {{LawParams::PairDirection::SigmaGradient, "sigma_gradient"}, {LawParams::PairDirection::Unit, "unit"}}};
const Choices<LawParams::Adjacency> kAdjacency{{{LawParams::Adjacency::Binary, "binary"},
                                                {LawParams::Adjacency::Bump, "bump"},
                                                {LawParams::Adjacency::Complete, "complete"}}};
const Choices<LawParams::ObstacleInterior> kInterior{
    {{LawParams::ObstacleInterior::PushOut, "push_out"}, {LawParams::ObstacleInterior::Literal, "literal"}}};
const Choices<PlanSpec::Agents> kAgents{{{PlanSpec::Agents::Point, "point"}, {PlanSpec::Agents::Unicycle, "unicycle"}}};
const Choices<LawParams::Gamma> kGamma{{{LawParams::Gamma::Centre, "centre"}, {LawParams::Gamma::Ring, "ring"}}};
const Choices<SensingSpec::Neighbours> kNeighbours{
    {{SensingSpec::Neighbours::Ideal, "ideal"}, {SensingSpec::Neighbours::RangeBearing, "range_bearing"}}};
const Choices<SensingSpec::Velocities> kVelocities{{{SensingSpec::Velocities::Ideal, "ideal"},
                                                    {SensingSpec::Velocities::Communicated, "communicated"},
                                                    {SensingSpec::Velocities::Differenced, "differenced"}}};
const Choices<LawParams::GammaRoute> kRoute{
    {{LawParams::GammaRoute::Straight, "straight"}, {LawParams::GammaRoute::AroundObstacles, "around_obstacles"}}};
const Choices<LawParams::FailedRobots> kFailed{{{LawParams::FailedRobots::Obstacle, "obstacle"},
                                                {LawParams::FailedRobots::Ignore, "ignore"},
                                                {LawParams::FailedRobots::Neighbour, "neighbour"}}};
const Choices<ModelKind> kModel{{{ModelKind::PointMass, "point-mass"}, {ModelKind::Bullet, "bullet"}}};
const Choices<TrackingSpec::Feed> kFeed{
    {{TrackingSpec::Feed::Virtual, "virtual"}, {TrackingSpec::Feed::Measured, "measured"}}};
const Choices<WorldSpec::Caster> kCaster{
    {{WorldSpec::Caster::Contact, "contact"}, {WorldSpec::Caster::Support, "support"}}};
const Choices<WorldSpec::GroundContact> kGroundContact{
    {{WorldSpec::GroundContact::Bullet, "bullet"}, {WorldSpec::GroundContact::Single, "single"}}};
const Choices<WorldSpec::VelocitySensing> kVelocitySensing{
    {{WorldSpec::VelocitySensing::Instant, "instant"}, {WorldSpec::VelocitySensing::Step, "step"}}};
const Choices<WorldSpec::WheelGyroscopic> kWheelGyroscopic{
    {{WorldSpec::WheelGyroscopic::Bullet, "bullet"}, {WorldSpec::WheelGyroscopic::None, "none"}}};
const Choices<RenderSpec::Camera> kCamera{{{RenderSpec::Camera::Follow, "follow"},
                                           {RenderSpec::Camera::Fixed, "fixed"},
                                           {RenderSpec::Camera::TopDown, "top_down"}}};
const Choices<CentreSpec::Init> kCentre{{{CentreSpec::Init::Centroid, "centroid"},
                                         {CentreSpec::Init::Goal, "goal"},
                                         {CentreSpec::Init::Explicit, "explicit"}}};
const Choices<Placement::Kind> kPlacement{
    {{Placement::Kind::Random, "random"}, {Placement::Kind::Explicit, "explicit"}}};
const Choices<Event::Kind> kEvent{{{Event::Kind::Fail, "fail"}, {Event::Kind::Join, "join"}}};

Pose2 read_pose(const nlohmann::json& j, const std::string& path, const std::string& file) {
  const bool ok = j.is_array() && (j.size() == 2 || j.size() == 3) &&
                  std::all_of(j.begin(), j.end(), [](const nlohmann::json& x) { return x.is_number(); });
  if (!ok) throw ConfigError(path, "expected [x, y] (m) or [x, y, theta] (m, m, rad), got " + j.dump(), file);
  return {{j[0].get<double>(), j[1].get<double>()}, j.size() == 3 ? j[2].get<double>() : kInf};
}

void visit_placement(FieldVisitor& v, Placement& p) {
  v.choice({"kind", "", "\"random\" (uniform in a box) or \"explicit\" (one pose per robot)"}, p.kind, kPlacement);
  if (v.every_branch() || p.kind == Placement::Kind::Random) {
    v.vec2({"centre", "m", "random: centre of the placement box"}, p.centre);
    v.vec2({"half_extent", "m", "random: the box is centre +- half_extent (both >= 0)"}, p.half_extent);
    v.integer({"seed", "",
               "random: seed of positions and random headings (`--seed` overrides); the same on any "
               "machine"},
              p.seed, 0, kMaxInt);
  }
  if (v.every_branch() || p.kind == Placement::Kind::Explicit) {
    v.variant({"poses", "m, m, rad", "explicit: one pose per robot, `[[x, y], ...]` or `[[x, y, theta], ...]`", true},
              {"array of [x, y] or [x, y, theta]", "",
               [&p](const nlohmann::json& j, const std::string& path, const std::string& file) {
                 if (!j.is_array() || j.empty()) {
                   throw ConfigError(path, "expected a non-empty array of [x, y] or [x, y, theta]", file);
                 }
                 p.poses.clear();
                 for (std::size_t i = 0; i < j.size(); ++i)
                   p.poses.push_back(read_pose(j[i], index_path(path, i), file));
               },
               [&p]() -> std::optional<nlohmann::json> {
                 // Loaded poses carry their resolved headings (load_experiment), so the file reproduces them.
                 auto out = nlohmann::json::array();
                 for (const auto& q : p.poses) {
                   if (std::isfinite(q.theta)) {
                     out.push_back({q.position.x(), q.position.y(), q.theta});
                   } else {
                     out.push_back({q.position.x(), q.position.y()});
                   }
                 }
                 return out;
               }});
  }
  v.variant({"heading", "rad", "initial heading where a pose gives none"},
            {"\"toward_goal\", \"random\" or a number", "",
             [&p](const nlohmann::json& j, const std::string& path, const std::string& file) {
               if (j.is_number()) {
                 p.heading = Placement::Heading::Fixed;
                 p.heading_value = j.get<double>();
               } else if (j.is_string() && j.get<std::string>() == "toward_goal") {
                 p.heading = Placement::Heading::TowardGoal;
               } else if (j.is_string() && j.get<std::string>() == "random") {
                 p.heading = Placement::Heading::Random;
               } else {
                 throw ConfigError(path, "expected \"toward_goal\", \"random\" or a number (rad), got " + j.dump(),
                                   file);
               }
             },
             [&p]() -> std::optional<nlohmann::json> {
               switch (p.heading) {
                 case Placement::Heading::Random: return "random";
                 case Placement::Heading::Fixed: return p.heading_value;
                 case Placement::Heading::TowardGoal: break;
               }
               return "toward_goal";
             }});
}

void visit_robots(FieldVisitor& v, RobotsSpec& r) {
  v.integer({"count", "", "initial robots (with explicit poses: their number)"}, r.count, 1, 100000);
  v.text({"model", "", "robot model file `assets/robots/<model>.json` (bullet model; docs/physics.md)"}, r.model);
  v.number({"min_spacing", "m",
            "centre to centre: random placement keeps robots this far apart; closer explicit starts, or joins "
            "(at one time, or next to a robot still at its start) are refused as overlapping"},
           r.min_spacing, kNonNegative);
  v.section({"placement", "", "where the initial robots stand"}, [&] { visit_placement(v, r.placement); });
}

void visit_law(FieldVisitor& v, LawParams& p) {
  constexpr std::string_view kDistance = "m or sigma value";
  {
    const std::vector<std::string_view> names = law_names();  // the registry (law.hpp)
    std::size_t index = std::find(names.begin(), names.end(), p.name) - names.begin();
    if (index >= names.size()) index = 0;
    v.choice({"name", "",
              "which formation law runs: \"paper\", the law of section 3 with the options below; \"slots\", "
              "displacement-based formation on assigned vertices of the regular N-gon of side `side` (else `d`), with "
              "the gains of `slots` and the same barrier, obstacle and route options (docs/formation.md)"},
             index, names);
    p.name = names[index];
  }
  v.number({"epsilon", "", "sigma-norm parameter"}, p.epsilon, kPositive);
  v.number({"d", kDistance, "desired inter-robot distance (units: `distance_units`)"}, p.d, kPositive);
  v.number({"r", kDistance, "sensing range: neighbours are robots closer than this"}, p.r, kPositive);
  v.number({"h_alpha", "", "bump parameter of `phi_alpha` (and of `a_ij` with `adjacency` \"bump\")"}, p.h_alpha,
           Range::open_unit());
  v.number({"h_beta", "", "bump parameter of `phi_beta` and `b_ik`"}, p.h_beta, Range::open_unit());
  v.number({"k_f1", "1/s^2", "gradient gain of `u_alpha`"}, p.k_f1, kNonNegative);
  v.number({"k_f2", "1/s", "velocity-consensus gain of `u_alpha`"}, p.k_f2, kNonNegative);
  v.number({"k_c1", "1/s^2", "attraction to the centre point (`u_gamma`)"}, p.k_c1, kNonNegative);
  v.number({"k_c2", "1/s", "velocity matching with the centre point (`u_gamma`)"}, p.k_c2, kNonNegative);
  v.number({"k_g1", "1/s^2", "centre point toward the goal, eq. (10)"}, p.k_g1, kNonNegative);
  v.number({"k_g2", "1/s", "centre point's velocity toward the goal's, eq. (10)"}, p.k_g2, kNonNegative);
  v.number({"k_o1", "1/s^2", "obstacle repulsion (`u_beta`)"}, p.k_o1, kNonNegative);
  v.number({"k_o2", "1/s", "velocity matching with obstacles (`u_beta`)"}, p.k_o2, kNonNegative);
  v.number({"d_beta", kDistance, "obstacle influence distance (the paper's undefined `r_beta` is taken as `d_beta`)"},
           p.d_beta, kPositive);
  v.choice({"distance_units", "",
            "\"metric\": `d, r, d_beta` in metres, converted with `d_alpha = ||d||_sigma` (Olfati-Saber); "
            "\"sigma\": sigma-norm values"},
           p.distance_units, kUnits);
  v.choice({"n_ij", "",
            "\"sigma_gradient\": `n_ij = q_ij / sqrt(1 + eps ||q_ij||^2)`, so `u_alpha = -k_f1 grad V_alpha`; "
            "\"unit\": the paper's words, a unit vector"},
           p.n_ij, kPair);
  v.choice({"adjacency", "",
            "`a_ij` of the velocity consensus: \"binary\" (1 within `r`, eq. (1)), \"bump\" (Olfati-Saber's "
            "`rho_h`), \"complete\" (every pair)"},
           p.adjacency, kAdjacency);
  v.choice({"obstacle_interior", "",
            "inside an obstacle the literal beta-agent law pulls inward: \"push_out\" mirrors it so an entered robot "
            "is pushed out; \"literal\" keeps the formula"},
           p.obstacle_interior, kInterior);
  v.choice({"failed_robots", "",
            "\"obstacle\": a failed robot becomes a circular obstacle (its footprint; 0 for point masses) for "
            "`u_beta`; \"ignore\": left out of the law; \"neighbour\": kept off by the collision barrier alone, as a "
            "live neighbour is (needs `barrier_range` and `k_barrier` > 0)"},
           p.failed_robots, kFailed);
  v.choice({"gamma", "",
            "`u_gamma`, eq. (14): \"centre\", the printed pull to `q_c`; \"ring\", a pull to the circle `R_ref(N)` "
            "on which the regular N-gon of side `side` is an equilibrium (docs/formation.md)"},
           p.gamma, kGamma);
  v.variant({"side", "m", "the polygon side `S` of `gamma` \"ring\" (required there; needs `k_c1` > 0 and `r` > S)"},
            {"number > 0", "none (written only when set)",
             [&p](const nlohmann::json& j, const std::string& path, const std::string& file) {
               if (!j.is_number() || !kPositive.contains(j.get<double>())) {
                 throw ConfigError(path,
                                   "expected a number > 0 (m), got " +
                                       (j.is_number() ? format_number(j.get<double>()) : json_type_name(j)),
                                   file);
               }
               p.side = j.get<double>();
             },
             [&p]() -> std::optional<nlohmann::json> {
               if (p.side > 0.0) return p.side;
               return std::nullopt;
             }});
  v.number({"barrier_range", "m",
            "collision barrier beyond the paper (0: off): below this gap to an agent, or to an obstacle grown by "
            "`obstacle_margin`, a repulsion `k_barrier (barrier_range / s - 1)`; at most `r`"},
           p.barrier_range, kNonNegative);
  v.number({"k_barrier", "m/s^2", "gain of the collision barrier"}, p.k_barrier, kNonNegative);
  v.number({"obstacle_margin", "m",
            "added to every obstacle's radius by the barrier: a body's footprint radius and a little (1.39 m for "
            "`diff_drive`)"},
           p.obstacle_margin, kNonNegative);
  v.number({"barrier_braking", "m/s^2",
            "the barrier's gap less the braking distance `v^2 / (2 barrier_braking)` of the speed closing it, so that "
            "robots that can brake only so hard are pushed apart in time (0: the gap itself)"},
           p.barrier_braking, kNonNegative);
  v.number({"barrier_reach", "m",
            "how far the barrier looks for other robots, beyond the sensing range `r` (0, or below `r`: `r`); "
            "between `r` and it the barrier acts alone, without the paper's pair terms, so that a pair closing "
            "faster than it can stop within `r` is braked in time"},
           p.barrier_reach, kNonNegative);
  v.choice({"gamma_route", "",
            "beyond the paper: the way of `u_gamma`'s pull. \"straight\": toward its target, the printed law (a robot "
            "whose target is behind an obstacle can be held there); \"around_obstacles\": the same magnitude along "
            "the first leg of the shortest way around the obstacles grown by `obstacle_margin + route_clearance` "
            "(docs/formation.md)"},
           p.gamma_route, kRoute);
  v.number({"route_clearance", "m",
            "\"around_obstacles\": added to `obstacle_margin` when growing the obstacles for the route; obstacles "
            "that overlap once grown are passed as one"},
           p.route_clearance, kNonNegative);
  v.section({"slots", "",
             "the gains of law `name` \"slots\": `u_i = -k_p e_i - k_v (p_i - p_c) + k_e sum_j (e_j - e_i) + k_w "
             "sum_j (p_j - p_i)`, `e_i = q_i - q_c - c_i` the offset from robot i's slot, the sums over the "
             "neighbours within `r`"},
            [&] {
              LawParams::Slots& k = p.slots;
              v.number({"k_p", "1/s^2", "pull to the slot"}, k.k_p, kNonNegative);
              v.number({"k_v", "1/s", "velocity matching with the centre point"}, k.k_v, kNonNegative);
              v.number({"k_e", "1/s^2", "offset consensus, per neighbour"}, k.k_e, kNonNegative);
              v.number({"k_w", "1/s", "velocity consensus, per neighbour"}, k.k_w, kNonNegative);
            });
}

void visit_event(FieldVisitor& v, Event& ev) {
  v.number({"time", "s", "when it happens"}, ev.time, kNonNegative);
  v.choice({"type", "", "\"fail\": a robot's motors stop for good; \"join\": a new robot enters at rest", true},
           ev.kind, kEvent);
  if (v.every_branch() || ev.kind == Event::Kind::Fail) {
    v.integer({"robot", "", "fail: the robot that stops (joined robots included)", true}, ev.robot, 0, kMaxInt);
  }
  if (v.every_branch() || ev.kind == Event::Kind::Join) {
    v.vec2(
        {"position", "m", "join: where it enters (its id is robots.count + k for the k-th join in time order)", true},
        ev.pose.position);
    v.variant({"theta", "rad", "join: its heading"},
              {"number", "facing the goal",
               [&ev](const nlohmann::json& j, const std::string& path, const std::string& file) {
                 if (!j.is_number() || !std::isfinite(j.get<double>())) {
                   throw ConfigError(path, "expected a number (rad), got " + j.dump(), file);
                 }
                 ev.pose.theta = j.get<double>();
               },
               [&ev]() -> std::optional<nlohmann::json> {
                 if (std::isfinite(ev.pose.theta)) return ev.pose.theta;
                 return std::nullopt;
               }});
  }
}

void visit_plan(FieldVisitor& v, PlanSpec& p) {
  v.variant({"max_acceleration", "m/s^2",
             "limit on each agent's `|u_i|` (direction kept): a number, \"robot\" (`robot_fraction` of the robot "
             "model's cap; applies to point masses too), null (unlimited; refused on the bullet model) or "
             "\"unlimited\" (asked for by name: the paper's unlimited agents, also on robots that cannot follow them)"},
            {"number > 0, \"robot\", \"unlimited\" or null", "",
             [&p](const nlohmann::json& j, const std::string& path, const std::string& file) {
               if (j.is_string() && j.get<std::string>() == "robot") {
                 p.agent_limit = PlanSpec::AgentLimit::Robot;
               } else if (j.is_string() && j.get<std::string>() == "unlimited") {
                 p.agent_limit = PlanSpec::AgentLimit::Unlimited;
               } else if (j.is_number() && kPositive.contains(j.get<double>())) {
                 p.agent_limit = PlanSpec::AgentLimit::Value;
                 p.max_acceleration = j.get<double>();
               } else if (!j.is_null()) {
                 throw ConfigError(path,
                                   "expected a number > 0 (m/s^2), \"robot\" (a fraction of the robot model's cap), "
                                   "\"unlimited\" or null, got " +
                                       j.dump(),
                                   file);
               }
             },
             [&p]() -> std::optional<nlohmann::json> {
               if (p.agent_limit == PlanSpec::AgentLimit::Robot) return "robot";
               if (p.agent_limit == PlanSpec::AgentLimit::Unlimited) return "unlimited";
               if (p.agent_limit == PlanSpec::AgentLimit::Value) return p.max_acceleration;
               return nlohmann::json(nullptr);
             }});
  v.number({"robot_fraction", "", "for \"robot\": the share of the cap the plan may use (the rest is the tracking's)"},
           p.robot_fraction, {0.0, 1.0, true, false});
  v.number({"ramp_time", "s", "after `align_time`, the agents' limit grows linearly from 0 over this time"},
           p.ramp_time, kNonNegative);
  v.number({"max_speed", "m/s", "limit on each agent's speed `|p_i|` (0: unlimited)"}, p.max_speed, kNonNegative);
  v.number({"align_time", "s", "the plan waits at rest this long while the robots turn toward their first command"},
           p.align_time, kNonNegative);
  v.number({"centre_max_acceleration", "m/s^2", "limit on the centre point's `|p_c'|` in eq. (10) (0: unlimited)"},
           p.centre_max_acceleration, kNonNegative);
  v.number({"centre_max_speed", "m/s", "limit on the centre point's `|p_c|` (0: unlimited)"}, p.centre_max_speed,
           kNonNegative);
  v.choice({"agents", "",
            "the virtual feed's agents: \"point\" (the paper's double integrators) or \"unicycle\" (they move as "
            "a differential-drive robot can: along their heading, turning at most 1 rad/s, on the spot when slow)"},
           p.agents, kAgents);
}

void visit_sensing(FieldVisitor& v, SensingSpec& s) {
  v.integer({"seed", "", "seed of every sensing draw (noise, misses, lost messages)"}, s.seed, 0, kMaxInt);
  v.section({"neighbours", "", "how a robot perceives the others (docs/sensing.md)"}, [&] {
    v.choice({"model", "",
              "\"ideal\": every robot's exact state at once; \"range_bearing\": the robots in range and in view, "
              "as a range-and-bearing sensor reads them (noise, misses, rate, latency)"},
             s.neighbours, kNeighbours);
    SensingSpec::RangeBearing& rb = s.range_bearing;
    v.number({"max_range", "m", "range_bearing: how far it sees (0: the law's reach, `r` or `barrier_reach`)"},
             rb.max_range, kNonNegative);
    v.number({"range_noise", "m", "range_bearing: range noise, 1 sigma"}, rb.range_noise, kNonNegative);
    v.number({"range_noise_fraction", "", "range_bearing: range noise in proportion to the range, 1 sigma"},
             rb.range_noise_fraction, {0.0, 1.0});
    v.number({"bearing_noise", "rad", "range_bearing: bearing noise, 1 sigma"}, rb.bearing_noise, {0.0, 3.14159});
    v.number({"detection_probability", "", "range_bearing: chance that a neighbour in range and in view is read"},
             rb.detection_probability, {0.0, 1.0, true, false});
    v.number({"field_of_view", "rad", "range_bearing: the angle it sees, centred on the heading"}, rb.field_of_view,
             {0.0, 6.283185307179586, true, false});
    v.number({"rate_hz", "Hz", "range_bearing: readings per second (0: every control step)"}, rb.rate_hz,
             {0.0, 10000.0});
    v.number({"latency", "s", "range_bearing: from a reading to its use"}, rb.latency, {0.0, 10.0});
    v.boolean({"predict", "",
               "range_bearing: move each reading on by its age (latency and hold) times the neighbour's velocity "
               "as known: latency compensated by prediction"},
              rb.predict);
  });
  v.section({"velocities", "", "how a robot knows the velocities of those it perceives"}, [&] {
    v.choice({"model", "",
              "\"ideal\": exact at the reading's time; \"communicated\": each robot broadcasts its own, received "
              "with latency and loss; \"differenced\": from the readings' positions"},
             s.velocities, kVelocities);
    SensingSpec::Communication& c = s.communication;
    v.number({"rate_hz", "Hz", "communicated: broadcasts per second (0: every control step)"}, c.rate_hz,
             {0.0, 10000.0});
    v.number({"latency", "s", "communicated: from a broadcast to its receipt"}, c.latency, {0.0, 10.0});
    v.number({"loss_probability", "", "communicated: chance that a receiver misses a broadcast"}, c.loss_probability,
             {0.0, 1.0, false, true});
    v.number({"range", "m", "communicated: how far a broadcast is received (0: unlimited)"}, c.range, kNonNegative);
    v.integer({"difference_readings", "", "differenced: how many readings back the difference reaches"},
              s.difference_readings, 1, 100);
  });
}

void visit_render(FieldVisitor& v, RenderSpec& r) {
  v.boolean({"enabled", "", "render frames, video and figures (`--no-render` sets false)"}, r.enabled);
  v.integer({"width", "px", "frame width (`--width`)"}, r.width, 16, 7680);
  v.integer({"height", "px", "frame height (`--height`)"}, r.height, 16, 4320);
  v.number({"fps", "1/s", "frames per simulated second (`--fps`)"}, r.fps, {0.0, 1000.0, true, false});
  v.choice({"camera", "", "\"follow\" (the group), \"fixed\" (everything), \"top_down\""}, r.camera, kCamera);
  v.boolean({"png_frames", "", "write `frames/frame_NNNNNN.png`"}, r.png_frames);
  v.number({"png_every", "s",
            "a PNG of the first frame at or after every multiple of this simulated time, named by its video frame "
            "(`--png-every`); 0: every frame. The video has every frame"},
           r.png_every, kNonNegative);
  v.boolean({"video", "", "write `video.mp4`"}, r.video);
  v.integer({"png_compression", "", "zlib level of the PNG frames"}, r.png_compression, 0, 9);
  v.boolean({"figures", "", "write `trajectories.png` and `plots.png`"}, r.figures);
  v.number({"trail_seconds", "s", "trail drawn behind each robot"}, r.trail_seconds, kNonNegative);
}

}  // namespace

const Choices<ModelKind>& model_choices() { return kModel; }
const Choices<TrackingSpec::Feed>& feed_choices() { return kFeed; }
const Choices<Event::Kind>& event_choices() { return kEvent; }

void visit_experiment(FieldVisitor& v, Experiment& e) {
  v.text({"name", "", "names the default output folder `renders/<name>/` (no slashes, not \".\" or \"..\")"}, e.name);
  v.text({"description", "", "free text"}, e.description);
  v.section({"robots", "", "the initial robots"}, [&] { visit_robots(v, e.robots); });
  v.section({"law", "", "the formation law, paper section 3"}, [&] { visit_law(v, e.law); });
  v.section({"goal", "", "the goal point `q_g`, `p_g`"}, [&] {
    v.vec2({"position", "m", "`q_g` at t = 0"}, e.goal.position);
    v.vec2({"velocity", "m/s", "`p_g`: a moving goal follows `q_g(t) = position + velocity t`"}, e.goal.velocity);
  });
  v.section({"centre", "", "the centre point's initial state (the paper gives none)"}, [&] {
    v.choice({"init", "",
              "\"centroid\" of the initial robots at rest, \"goal\" (at the goal, with its velocity) or \"explicit\""},
             e.centre.init, kCentre);
    if (v.every_branch() || e.centre.init == CentreSpec::Init::Explicit) {
      v.vec2({"position", "m", "explicit: `q_c` at t = 0", true}, e.centre.position);
      v.vec2({"velocity", "m/s", "explicit: `p_c` at t = 0"}, e.centre.velocity);
    }
  });
  v.list<Cylinder>({"obstacles", "", "static vertical cylinders"}, e.obstacles, [&](Cylinder& o) {
    v.vec2({"centre", "m", "centre on the ground"}, o.centre);
    v.number({"radius", "m", "radius"}, o.radius, kPositive);
    v.number({"height", "m", "drawn and, on the bullet model, collided with"}, o.height, kPositive);
  });
  v.list<Event>({"events", "", "run in time order (ties: as listed), whatever the order in the file"}, e.events,
                [&](Event& ev) { visit_event(v, ev); });
  v.section({"sim", "", "the simulation"}, [&] {
    v.choice({"model", "", "\"point-mass\" (the paper's double integrator) or \"bullet\" (physical robots; `--model`)"},
             e.sim.model, kModel);
    v.number({"dt", "s", "control step; the point-mass model integrates at it (semi-implicit Euler)"}, e.sim.dt,
             {0.0, 1.0, true, false});
    v.number({"duration", "s", "simulated time (`--duration`)"}, e.sim.duration, {0.0, 1e7, true, false});
    v.number({"sample_period", "s", "time between output rows; >= `dt`"}, e.sim.sample_period, kPositive);
  });
  v.section({"physics", "", "the bullet model only (docs/physics.md; defaults: its fastest faithful setting)"}, [&] {
    WorldSpec& p = e.physics;
    TrackingSpec& t = e.tracking;
    v.number({"rate_hz", "Hz", "physics steps per second; `dt * rate_hz` must be a whole number (to 1e-6)"}, p.rate_hz,
             {1.0, 100000.0});
    v.number({"gravity", "m/s^2", "gravity"}, p.gravity, kPositive);
    v.number({"ground_friction", "", "Coulomb coefficient of the ground"}, p.ground_friction, kPositive);
    v.integer({"solver_iterations", "", "Bullet's constraint solver iterations"}, p.solver_iterations, 1, 1000);
    v.integer({"friction_directions", "",
               "Coulomb friction directions per contact: 2 (isotropic) or 1 (Bullet's default: along each step's "
               "slip only, wheels creep sideways in turns)"},
              p.friction_directions, 1, 2);
    v.number({"joint_erp", "", "fraction of a hinge's position error corrected per physics step (Bullet's ERP)"},
             p.joint_erp, {0.0, 1.0, true, false});
    v.number({"aabb_prediction", "",
              "half-extents by which a moving body's broadphase box reaches ahead of it (Bullet's m_prediction; 0 "
              "is Bullet's default): fewer broadphase updates per step"},
             p.aabb_prediction, {0.0, 100.0});
    v.choice({"caster", "",
              "the caster ball: \"contact\" (a frictionless sphere of the chassis, a collision contact) or "
              "\"support\" (the same frictionless point support as one constraint row on the flat ground; faster)"},
             p.caster, kCaster);
    v.choice({"ground_contact", "",
              "how a wheel (and the caster ball as a contact) touches the ground: \"bullet\" (Bullet's persistent "
              "manifold: up to four points, those a rolling wheel has turned away from linger) or \"single\" (one "
              "point, each step's replacing the last with its impulses; fewer solver rows)"},
             p.ground_contact, kGroundContact);
    v.choice({"velocity_sensing", "",
              "the robots' sensed velocity and yaw rate: \"instant\" (at the sampling instant, as the pose: the last "
              "two physics steps' extrapolated by half a step) or \"step\" (Bullet's as stored, half a step before "
              "the pose: tracking biases that grow with the physics step)"},
             p.velocity_sensing, kVelocitySensing);
    v.choice({"wheel_gyroscopic", "",
              "the wheels' gyroscopic term: \"bullet\" (Bullet's implicit one; its error at the wheels' spin rate "
              "drags their yaw in turns, in proportion to the physics step) or \"none\" (left out: the roll moment "
              "it models is under 0.2 % of a wheel's load for diff_drive)"},
             p.wheel_gyroscopic, kWheelGyroscopic);
    v.choice({"feed", "",
              "\"virtual\": the law runs on ideal agents that the robots track (DFL tracking); \"measured\": on the "
              "robots' measured states"},
             t.feed, kFeed);
    // Speed-only switches (Bullet's island scan and solver rows, the same results more slowly)
    // and the unused merged islands are the benchmarks' and tests', set on the WorldOptions.
    v.removed({"islands", "",
               "every run finds the islands' joints through the index (\"indexed\"); Bullet's own scan "
               "(\"bullet\") gave the same results more slowly. Delete the key"},
              "indexed");
    v.removed({"solver_rows", "",
               "every run visits the solver rows interleaved (\"interleaved\"); Bullet's order (\"bullet\") gave "
               "the same results bit for bit, more slowly. Delete the key"},
              "interleaved");
    v.removed({"threads", "",
               "the world's threads change no result, so they are an option of the run, not of the experiment: "
               "polyform run --threads N, or threads= in Python. Delete the key"},
              2);
    v.number({"k_p", "1/s^2", "DFL tracking position gain (virtual feed)"}, t.k_p, kNonNegative);
    v.number({"k_d", "1/s", "DFL tracking velocity gain (virtual feed)"}, t.k_d, kNonNegative);
  });
  v.section({"plan", "", "what the plan (agents, centre point) may ask of the robots; docs/formation.md"},
            [&] { visit_plan(v, e.plan); });
  v.section({"sensing", "", "what each robot knows of the others; docs/sensing.md"},
            [&] { visit_sensing(v, e.sensing); });
  v.section({"render", "", "pictures of the run; docs/rendering.md"}, [&] { visit_render(v, e.render); });
}

void read_fields(const nlohmann::json& doc, const std::string& file, Experiment& e) {
  read_fields(doc, file, "experiment", e, visit_experiment);
}
nlohmann::json to_json(const Experiment& e) { return write_fields(e, visit_experiment); }
std::string field_table_markdown() { return field_table_markdown(visit_experiment); }

}  // namespace polyform
