#include "gains_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>

#include "arguments.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/formation/gain_rule.hpp"
#include "polyform/formation/polygon.hpp"
#include "polyform/metrics/polygon.hpp"
#include "polyform/models/robot_model.hpp"
#include "polyform/sim/plan_limits.hpp"

namespace polyform::cli {

const char* const kGainsHelp = R"(Usage of gains (docs/formation.md, "The ring option and the gain rule"):
  polyform gains --robots N (--side S | --radius R) [--law ring|centre] [--check-sim]
                 [--model NAME] [--min-spacing M]
                    the `law` and `plan` sections (one JSON object on stdout; paste both
                    into an experiment, or write a whole one with `polyform new`) for
                    which the regular N-gon (N = 3 ... 40) of side S or circumradius R (m)
                    around the centre point is an equilibrium, with the plan limited to
                    what the robot model can follow; on stderr: the equilibrium residual,
                    the linearisation's verdict (one zero eigenvalue, the rotation; the
                    slowest decay rate) and, with --check-sim, 60 s of ideal agents from
                    the N-gon perturbed by up to 0.5 m
  --law ring        (default) attraction to a circle around the centre point (law.gamma
                    "ring") with gains from the ring rule; the pull goes around the
                    obstacles (law.gamma_route "around_obstacles") and the collision
                    barrier looks ahead by the braking distance at the plan's cap
                    (law.barrier_braking); a failed robot is kept off by the barrier
                    as a live neighbour is (law.failed_robots "neighbour")
  --law centre      the paper's printed law (gamma "centre"): k_c1 = F_out(R)/R, the
                    sensing range widened until the N-gon is stable, if it ever is
  --model NAME      robot model assets/robots/NAME.json (default diff_drive): the side
                    must be at least two footprint radii plus --min-spacing
  --min-spacing M   centre-to-centre spacing kept between robots (m, default 3, as
                    robots.min_spacing); diff_drive's smallest side is then 5.79 m
  Exit codes: 0 a stable N-gon (and --check-sim confirmed it); 3 none of that size for
  that law (the reason on stderr, nothing on stdout); 2 bad arguments, a side below
  the robot model's smallest or above 10 km.
)";

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNoStablePolygon = 3;
constexpr double kResidualLimit = 1e-9;  // relative, equilibrium_residual
// m: the largest side asked of the gain rule. 10 km still gives a stable hexagon; far beyond,
// the sigma-norms and gains overflow (1e154 m used to end with an internal error).
constexpr double kLargestSide = 1e4;
constexpr double kSimDuration = 60.0;     // s
constexpr double kSimDt = 0.01;           // s
constexpr double kSimPerturbation = 0.5;  // m
constexpr double kFormedError = 0.02;     // polygon error of "a regular polygon" (issue 8)
constexpr double kSideTolerance = 0.02;   // relative side error allowed

double positive_number(const std::string& flag, const std::string& text) {
  if (const auto v = whole_double(text); v && *v > 0.0 && std::isfinite(*v)) return *v;
  throw UsageError(flag + " expects a number > 0 (m), got \"" + text + "\"");
}

struct SimCheck {
  double polygon_error = 0.0;
  double side = 0.0;          // m, of the fitted polygon
  double min_distance = 0.0;  // m, over the run
};

// Ideal double integrators (semi-implicit Euler) from the N-gon perturbed by up to 0.5 m,
// centre point at rest at the origin, no obstacles.
SimCheck simulate(const LawParams& params, int n, double radius) {
  FormationLaw law(params);
  std::vector<Agent> agents = regular_polygon(n, radius);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (auto& a : agents) {
    Eigen::Vector2d d;
    do {
      d = {unit(rng), unit(rng)};
    } while (d.squaredNorm() > 1.0);
    a.q += kSimPerturbation * d;
  }
  std::vector<Eigen::Vector2d> u;
  std::vector<Eigen::Vector2d> q(agents.size());
  SimCheck out;
  out.min_distance = std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(std::lround(kSimDuration / kSimDt));
  for (int k = 0; k <= steps; ++k) {
    for (std::size_t i = 0; i < agents.size(); ++i) q[i] = agents[i].q;
    out.min_distance = std::min(out.min_distance, min_pair_distance(q));
    if (k == steps) break;
    law.compute(agents, CentreState{}, {}, u);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      agents[i].p += u[i] * kSimDt;
      agents[i].q += agents[i].p * kSimDt;
    }
  }
  const PolygonFit fit = fit_polygon(q);
  out.polygon_error = fit.error;
  out.side = polygon_side(n, fit.radius);
  return out;
}

// printf-style formatting of numbers into a string; exactly the arguments the format names.
template <class... Numbers>
std::string fmt(const char* f, Numbers... numbers) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, static_cast<double>(numbers)...);
  return buf;
}

std::string verdict_line(const StabilityVerdict& v) {
  std::string s = v.stable ? "stable" : "NOT stable";
  s += ": " + std::to_string(v.zero_modes) + " zero eigenvalue" + (v.zero_modes == 1 ? "" : "s");
  s += fmt(" (rotation residual %.1e of |du/dq|); slowest decay rate %.4g 1/s", v.rotation_residual, v.slowest_rate);
  s += fmt(" (eigenvalue %.4g%+.4gi, ", v.slowest_eigenvalue.real(), v.slowest_eigenvalue.imag()) +
       v.slowest_mode.describe() + ")";
  return s;
}

}  // namespace

bool parse_polygon_option(const std::vector<std::string>& argv, std::size_t& i, PolygonArgs& a) {
  const std::string& s = argv[i];
  auto value = [&]() -> const std::string& {
    if (i + 1 >= argv.size()) throw UsageError(s + " expects a value");
    return argv[++i];
  };
  if (s == "--robots") {
    const std::string& v = value();
    const auto n = whole_integer(v);
    if (!n || *n < kGainRuleMinRobots || *n > kGainRuleMaxRobots) {
      throw UsageError("--robots expects an integer " + std::to_string(kGainRuleMinRobots) + " ... " +
                       std::to_string(kGainRuleMaxRobots) + ", got \"" + v + "\"");
    }
    a.robots = static_cast<int>(*n);
  } else if (s == "--side") {
    a.side = positive_number(s, value());
  } else if (s == "--radius") {
    a.radius = positive_number(s, value());
  } else if (s == "--law") {
    const std::string& v = value();
    if (v == "ring") {
      a.family = LawParams::Gamma::Ring;
    } else if (v == "centre") {
      a.family = LawParams::Gamma::Centre;
    } else {
      throw UsageError("--law expects ring or centre, got \"" + v + "\"");
    }
  } else if (s == "--model") {
    a.model = value();
    if (a.model.empty() || a.model.find('/') != std::string::npos)
      throw UsageError("--model expects a robot model name (assets/robots/<name>.json), got \"" + a.model + "\"");
  } else if (s == "--min-spacing") {
    const std::string& v = value();
    const auto m = whole_double(v);
    if (!m || !(*m >= 0.0) || !std::isfinite(*m))
      throw UsageError("--min-spacing expects a number >= 0 (m), got \"" + v + "\"");
    a.min_spacing = *m;
  } else if (s == "--check-sim") {
    a.check_sim = true;
  } else {
    return false;
  }
  return true;
}

void require_polygon(const PolygonArgs& a, const std::string& command) {
  if (a.robots == 0) throw UsageError(command + " expects --robots N");
  if (a.side.has_value() == a.radius.has_value())
    throw UsageError(command + " expects exactly one of --side S, --radius R");
}

double minimum_side(const std::string& model, double min_spacing) {
  return 2.0 * footprint_radius(load_robot_model(robot_model_path(model)).body) + min_spacing;
}

std::optional<PolygonDesign> design_polygon(const PolygonArgs& a, std::ostream& report, int& exit_code) {
  const double side = a.side ? *a.side : polygon_side(a.robots, *a.radius);
  const double smallest = minimum_side(a.model, a.min_spacing);
  if (!(side <= kLargestSide)) {
    report << "polyform: side " << fmt("%.4g m", side)
           << fmt(" is above the largest the gain rule covers, %.4g m (its gains search reaches that far)\n",
                  kLargestSide);
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  if (side < smallest) {
    report << "polyform: side " << fmt("%.4g m", side) << " is below the smallest a " << a.model
           << fmt(" polygon allows, %.4g m: two footprint radii (%.4g m) plus the spacing kept between robots",
                  smallest, smallest - a.min_spacing)
           << fmt(" (%.4g m, --min-spacing)\n", a.min_spacing);
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  GainRequest rq;
  rq.robots = a.robots;
  rq.side = a.side.value_or(0.0);
  rq.radius = a.radius.value_or(0.0);
  rq.family = a.family;
  const GainResult g = derive_gains(rq);
  const bool ring = a.family == LawParams::Gamma::Ring;

  report << "polyform gains: regular " << g.robots << "-gon, side "
         << fmt("%.6g m, circumradius %.6g m", g.side, g.radius) << ", law "
         << (ring ? "ring" : "centre (the paper's printed law)") << '\n';
  for (const auto& note : g.notes) report << "  " << note << '\n';
  if (ring) {
    report << fmt("  ring: R = %.6g m, F_out = %.6g m/s^2, R_ref = R - F_out/k_c1 = %.6g m\n", g.ring.R, g.ring.F_out,
                  g.ring.R_ref);
  }
  const bool balanced = g.residual < kResidualLimit;
  report << fmt("  equilibrium: max |u| at the N-gon = %.2e of the terms that cancel there (limit %.0e): ", g.residual,
                kResidualLimit)
         << (balanced ? "ok" : "FAILED") << '\n';
  report << "  linearisation: " << verdict_line(g.verdict) << '\n';
  bool ok = g.ok && balanced;
  if (ok && ring) {
    // After a failure or a join the law re-derives R and R_ref for the new count.
    for (int m : {g.robots - 1, g.robots + 1}) {
      if (m < 2) continue;
      FormationLaw law(g.law);
      const double R = law.ring_reference(m).R;
      const std::vector<Agent> polygon = regular_polygon(m, R);
      report << "  with " << m << " robots (same gains; R = " << fmt("%.6g m", R)
             << "): " << verdict_line(classify(linearise(law, polygon), polygon)) << '\n';
    }
  }
  if (ok && a.check_sim) {
    const SimCheck s = simulate(g.law, g.robots, g.radius);
    const double side_error = s.side / g.side - 1.0;
    const bool formed = s.polygon_error <= kFormedError && std::abs(side_error) <= kSideTolerance;
    report << fmt("  simulation: %.0f s of ideal agents from the N-gon perturbed by up to %.2g m: polygon error %.2e,",
                  kSimDuration, kSimPerturbation, s.polygon_error)
           << fmt(" side %.6g m (%+.3f %%), closest pair %.4g m: ", s.side, 100.0 * side_error, s.min_distance)
           << (formed ? "ok" : "FAILED (not back to the regular N-gon)") << '\n';
    ok = formed;
  }
  if (!ok) {
    report << "polyform gains: no stable regular " << g.robots << "-gon of this size for this law"
           << (g.reason.empty() ? std::string() : ": " + g.reason) << '\n';
    exit_code = kExitNoStablePolygon;
    return std::nullopt;
  }
  const PlanSpec plan = followable_plan();
  // The barrier looks ahead by the braking distance at the plan's agent cap: the agents can
  // brake no harder, so a gap closing faster is pushed open in time.
  Experiment with_plan;
  with_plan.robots.model = a.model;
  with_plan.plan = plan;
  LawParams law = g.law;
  // Rounded down to 0.01 m/s^2: a longer look-ahead, and a number a reader can paste.
  const RobotModel robot = load_robot_model(robot_model_path(a.model));
  law.barrier_braking = std::floor(100.0 * resolve_plan_limits(with_plan, &robot).agent_max_acceleration) / 100.0;
  // Two agents at the plan's speed head on close at 2 v and, each braking at b, stop in
  // (2 v)^2 / (2 x 2 b) = v^2 / b: the barrier must see them that far beyond the spacing kept
  // (more than a small polygon's sensing range r). Rounded up to 0.1 m.
  law.barrier_reach = std::ceil(10.0 * (a.min_spacing + plan.max_speed * plan.max_speed / law.barrier_braking)) / 10.0;
  report << "  plan: agents at " << fmt("%.2g", plan.robot_fraction) << " of the " << a.model
         << " robot's acceleration cap and "
         << fmt("%.3g m/s, the centre point at %.3g m/s^2 and %.3g m/s", plan.max_speed, plan.centre_max_acceleration,
                plan.centre_max_speed)
         << fmt(", a %.3g s wait while the robots turn toward their first command\n", plan.align_time);
  report << fmt("  barrier: its gap less the braking distance v^2 / (2 x %.3g m/s^2) of the speed closing it,",
                law.barrier_braking)
         << fmt(" robots seen up to %.4g m away (two at %.3g m/s head on stop within it)\n", law.barrier_reach,
                plan.max_speed);
  exit_code = kExitOk;
  return PolygonDesign{law, plan, g.side, g.radius};
}

int gains_command(const std::vector<std::string>& argv) {
  PolygonArgs a;
  try {
    for (std::size_t i = 0; i < argv.size(); ++i) {
      if (argv[i] == "--help" || argv[i] == "-h") {
        std::cout << kGainsHelp;
        return kExitOk;
      }
      if (!parse_polygon_option(argv, i, a))
        throw UsageError("unknown argument " + argv[i] + " for gains; see polyform gains --help");
    }
    require_polygon(a, "gains");
  } catch (const UsageError& e) {
    std::cerr << "polyform: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {  // the robot model file
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  }
  int code = kExitOk;
  std::optional<PolygonDesign> d;
  try {
    d = design_polygon(a, std::cerr, code);
  } catch (const std::exception& e) {
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (!d) return code;
  Experiment e;
  e.law = d->law;
  e.plan = d->plan;
  const nlohmann::json doc = to_json(e);
  std::cout << nlohmann::json{{"law", doc["law"]}, {"plan", doc["plan"]}}.dump(2) << '\n';
  return kExitOk;
}

}  // namespace polyform::cli
