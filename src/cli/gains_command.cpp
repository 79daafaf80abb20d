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

namespace polyform::cli {

const char* const kGainsHelp = R"(Usage of gains (docs/formation.md, "The ring option and the gain rule"):
  polyform gains --robots N (--side S | --radius R) [--law ring|centre] [--check-sim]
                    a `law` section (JSON on stdout, ready to paste into an experiment)
                    for which the regular N-gon (N = 3 ... 30) of side S or circumradius
                    R (m) around the centre point is an equilibrium; on stderr: the
                    equilibrium residual, the linearisation's verdict (one zero eigenvalue,
                    the rotation; the slowest decay rate) and, with --check-sim, 60 s of
                    ideal agents from the N-gon perturbed by up to 0.5 m
  --law ring        (default) attraction to a circle around the centre point (law.gamma
                    "ring") with gains from the ring rule
  --law centre      the paper's printed law (gamma "centre"): k_c1 = F_out(R)/R, the
                    sensing range widened until the N-gon is stable, if it ever is
  Exit codes: 0 a stable N-gon (and --check-sim confirmed it); 3 none of that size for
  that law (the reason on stderr, nothing on stdout); 2 bad arguments.
)";

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNoStablePolygon = 3;
constexpr double kResidualLimit = 1e-9;   // relative, equilibrium_residual
constexpr double kSimDuration = 60.0;     // s
constexpr double kSimDt = 0.01;           // s
constexpr double kSimPerturbation = 0.5;  // m
constexpr double kFormedError = 0.02;     // polygon error of "a regular polygon" (issue 8)
constexpr double kSideTolerance = 0.02;   // relative side error allowed

struct Args {
  int robots = 0;
  std::optional<double> side;
  std::optional<double> radius;
  LawParams::Gamma family = LawParams::Gamma::Ring;
  bool check_sim = false;
  bool help = false;
};

double positive_number(const std::string& flag, const std::string& text) {
  if (const auto v = whole_double(text); v && *v > 0.0 && std::isfinite(*v)) return *v;
  throw UsageError(flag + " expects a number > 0 (m), got \"" + text + "\"");
}

Args parse(const std::vector<std::string>& argv) {
  Args a;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= argv.size()) throw UsageError(s + " expects a value");
      return argv[++i];
    };
    if (s == "--help" || s == "-h") {
      a.help = true;
    } else if (s == "--robots") {
      const std::string& v = value();
      std::size_t used = 0;
      int n = 0;
      try {
        n = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || n < 3 || n > 30)
        throw UsageError("--robots expects an integer 3 ... 30, got \"" + v + "\"");
      a.robots = n;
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
    } else if (s == "--check-sim") {
      a.check_sim = true;
    } else {
      throw UsageError("unknown argument " + s + " for gains; see polyform gains --help");
    }
  }
  if (a.help) return a;
  if (a.robots == 0) throw UsageError("gains expects --robots N");
  if (a.side.has_value() == a.radius.has_value()) throw UsageError("gains expects exactly one of --side S, --radius R");
  return a;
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
  s += fmt(" (rotation residual %.1e 1/s); slowest decay rate %.4g 1/s", v.rotation_residual, v.slowest_rate);
  s += fmt(" (eigenvalue %.4g%+.4gi, ", v.slowest_eigenvalue.real(), v.slowest_eigenvalue.imag()) +
       v.slowest_mode.describe() + ")";
  return s;
}

}  // namespace

int gains_command(const std::vector<std::string>& argv) {
  Args a;
  try {
    a = parse(argv);
  } catch (const UsageError& e) {
    std::cerr << "polyform: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (a.help) {
    std::cout << kGainsHelp;
    return kExitOk;
  }
  GainRequest rq;
  rq.robots = a.robots;
  rq.side = a.side.value_or(0.0);
  rq.radius = a.radius.value_or(0.0);
  rq.family = a.family;
  const GainResult g = derive_gains(rq);
  const bool ring = a.family == LawParams::Gamma::Ring;

  std::cerr << "polyform gains: regular " << g.robots << "-gon, side "
            << fmt("%.6g m, circumradius %.6g m", g.side, g.radius) << ", law "
            << (ring ? "ring" : "centre (the paper's printed law)") << '\n';
  for (const auto& note : g.notes) std::cerr << "  " << note << '\n';
  if (ring) {
    std::cerr << fmt("  ring: R = %.6g m, F_out = %.6g m/s^2, R_ref = R - F_out/k_c1 = %.6g m\n", g.ring.R,
                     g.ring.F_out, g.ring.R_ref);
  }
  const bool balanced = g.residual < kResidualLimit;
  std::cerr << fmt("  equilibrium: max |u| at the N-gon = %.2e of the terms that cancel there (limit %.0e): ",
                   g.residual, kResidualLimit)
            << (balanced ? "ok" : "FAILED") << '\n';
  std::cerr << "  linearisation: " << verdict_line(g.verdict) << '\n';
  bool ok = g.ok && balanced;
  if (ok && ring) {
    // After a failure or a join the law re-derives R and R_ref for the new count.
    for (int m : {g.robots - 1, g.robots + 1}) {
      if (m < 2) continue;
      FormationLaw law(g.law);
      const double R = law.ring_reference(m).R;
      const std::vector<Agent> polygon = regular_polygon(m, R);
      std::cerr << "  with " << m << " robots (same gains; R = " << fmt("%.6g m", R)
                << "): " << verdict_line(classify(linearise(law, polygon), polygon)) << '\n';
    }
  }
  if (ok && a.check_sim) {
    const SimCheck s = simulate(g.law, g.robots, g.radius);
    const double side_error = s.side / g.side - 1.0;
    const bool formed = s.polygon_error <= kFormedError && std::abs(side_error) <= kSideTolerance;
    std::cerr
        << fmt("  simulation: %.0f s of ideal agents from the N-gon perturbed by up to %.2g m: polygon error %.2e,",
               kSimDuration, kSimPerturbation, s.polygon_error)
        << fmt(" side %.6g m (%+.3f %%), closest pair %.4g m: ", s.side, 100.0 * side_error, s.min_distance)
        << (formed ? "ok" : "FAILED (not back to the regular N-gon)") << '\n';
    ok = formed;
  }
  if (!ok) {
    std::cerr << "polyform gains: no stable regular " << g.robots << "-gon of this size for this law"
              << (g.reason.empty() ? std::string() : ": " + g.reason) << '\n';
    return kExitNoStablePolygon;
  }
  Experiment e;
  e.law = g.law;
  std::cout << to_json(e)["law"].dump(2) << '\n';
  return kExitOk;
}

}  // namespace polyform::cli
