#include "polyform/formation/gain_rule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "polyform/formation/polygon.hpp"
#include "polyform/formation/potentials.hpp"

namespace polyform {
namespace {

// Lowest and highest k_f1 the ring rule searches (1/s^2 per unit of phi).
constexpr double kMinGain = 1e-3;
constexpr double kMaxGain = 1e5;
constexpr int kBisections = 60;

// printf-style formatting of numbers into a string; exactly the arguments the format names.
template <class... Numbers>
std::string format(const char* fmt, Numbers... numbers) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, static_cast<double>(numbers)...);
  return buf;
}

std::string describe(const StabilityVerdict& v) {
  std::string s = v.stable ? "stable" : "not stable";
  s += format(": slowest mode %.4g%+.4gi 1/s", v.slowest_eigenvalue.real(), v.slowest_eigenvalue.imag()) + " (" +
       v.slowest_mode.describe() + ")";
  if (v.zero_modes != 1) s += ", " + std::to_string(v.zero_modes) + " zero eigenvalues (only the rotation may be)";
  return s;
}

// Rounds up (down) to three significant digits, so printed gains are short.
double round_up3(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
  return std::ceil(x / scale - 1e-9) * scale;
}
double round_down3(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
  return std::floor(x / scale + 1e-9) * scale;
}

// Decay rate of eq. (10)'s slower pole, s^2 + k_g2 s + k_g1 = 0 (1/s).
double centre_slow_pole(double k_g1, double k_g2) {
  const double disc = k_g2 * k_g2 - 4.0 * k_g1;
  return disc > 0.0 ? 0.5 * (k_g2 - std::sqrt(disc)) : 0.5 * k_g2;
}

struct Trial {
  LawParams law;
  RingReference ring;
  double residual = 0.0;
  StabilityVerdict verdict;
};

Trial check(const LawParams& law, int n, double radius) {
  Trial t;
  t.law = law;
  FormationLaw fl(law);
  if (law.gamma == LawParams::Gamma::Ring) t.ring = fl.ring_reference(n);
  const std::vector<Agent> polygon = regular_polygon(n, radius);
  t.residual = equilibrium_residual(fl, polygon);
  t.verdict = classify(linearise(fl, polygon), polygon);
  return t;
}

// Law parameters in metres, whatever units the base was given in.
LawParams metric(const LawParams& base) {
  LawParams law = base;
  const LawDistances d = law_distances(base);
  law.distance_units = LawParams::DistanceUnits::Metric;
  law.d = d.d_m;
  law.r = d.r_m;
  law.d_beta = d.d_beta_m;
  return law;
}

// The ring rule: r = d = c_r S; k_c1 = k_f1 f(d_close) / (eta D_off); k_f1 the smallest gain
// whose N-gon decays at the target rate; R_ref follows at run time from the balance.
void ring_rule(const GainRequest& rq, GainResult& out) {
  const RingRuleConstants& c = rq.ring;
  const int n = out.robots;
  LawParams law = metric(rq.base);
  law.gamma = LawParams::Gamma::Ring;
  law.side = out.side;
  law.r = law.d = c.range_factor * out.side;
  law.k_c2 = c.k_c2;
  law.k_g1 = c.centre_rate * c.centre_rate;  // (10): s^2 + k_g2 s + k_g1 = (s + lambda)^2
  law.k_g2 = 2.0 * c.centre_rate;
  law.k_f1 = 1.0;
  law.k_c1 = 1.0;
  const double d_close = std::min(c.close_distance, out.side / 4.0);
  const double d_off = std::max(out.radius, out.side);
  const double f_close = pair_repulsion(FormationLaw(law), d_close);
  auto with_gain = [&](double k_f1, bool rounded) {
    LawParams l = law;
    l.k_f1 = rounded ? round_up3(k_f1) : k_f1;
    const double k_c1 = l.k_f1 * f_close / (c.hierarchy * d_off);
    l.k_c1 = rounded ? round_down3(k_c1) : k_c1;
    return l;
  };
  auto good = [&](const Trial& t) { return t.verdict.stable && t.verdict.slowest_rate >= c.target_rate; };
  out.notes.push_back(format("ring rule: r = d = %.4g x S = %.4g m; d_close = %.3g m", c.range_factor, law.r, d_close) +
                      format(", D_off = max(R, S) = %.4g m, eta = %.3g", d_off, c.hierarchy));
  if (!good(check(with_gain(kMaxGain, false), n, out.radius))) {
    const Trial t = check(with_gain(kMaxGain, false), n, out.radius);
    out.law = t.law;
    out.verdict = t.verdict;
    out.residual = t.residual;
    out.ring = t.ring;
    out.reason = format("no k_f1 up to %.3g reaches the target decay rate %.3g 1/s: ", kMaxGain, c.target_rate) +
                 describe(t.verdict);
    return;
  }
  double lo = kMinGain;
  double hi = kMaxGain;
  for (int k = 0; k < kBisections && hi / lo > 1.0 + 1e-4; ++k) {
    const double mid = std::sqrt(lo * hi);
    (good(check(with_gain(mid, false), n, out.radius)) ? hi : lo) = mid;
  }
  LawParams ruled = with_gain(hi, true);
  ruled.k_o1 = round_up3(c.obstacle_factor * ruled.k_f1);
  ruled.d_beta = c.d_beta;
  // Below S / 2: a failed robot on the new ring midway between two survivors is S / 2 from
  // each, and the barrier must be zero there for the (N-1)-gon to be exact (0.9 of it, a margin).
  ruled.barrier_range = std::min(c.barrier_range, 0.45 * out.side);
  ruled.k_barrier = round_up3(c.barrier_factor * ruled.k_f1);
  ruled.obstacle_margin = c.obstacle_margin;
  // Around the obstacles, grown to where their term reaches (d_beta): a gap narrower than two
  // d_beta is pushed shut by the repulsion from both sides, so the route treats it as closed.
  ruled.gamma_route = LawParams::GammaRoute::AroundObstacles;
  ruled.route_clearance = std::max(0.0, c.d_beta - c.obstacle_margin);
  // A failed robot stops where it was, often on or next to the new ring: as a beta obstacle its
  // reach d_beta would hold the survivors off their places, so only the barrier keeps them off.
  ruled.failed_robots = LawParams::FailedRobots::Neighbour;
  Trial t = check(ruled, n, out.radius);
  out.law = t.law;
  out.ring = t.ring;
  out.residual = t.residual;
  out.verdict = t.verdict;
  out.ok = t.verdict.stable;
  out.notes.push_back(format("k_f1 = %.4g (smallest reaching %.3g 1/s, rounded up), k_c1 = %.4g", t.law.k_f1,
                             c.target_rate, t.law.k_c1) +
                      format(" (pair repulsion at d_close %.4g m/s^2 >= eta x ring pull at D_off %.4g m/s^2)",
                             t.law.k_f1 * f_close, c.hierarchy * t.law.k_c1 * d_off));
  out.notes.push_back(format("safety: k_o1 = %.4g, d_beta = %.3g m, ", t.law.k_o1, t.law.d_beta) +
                      format("barrier below %.3g m with k_barrier = %.4g, obstacles grown by %.3g m",
                             t.law.barrier_range, t.law.k_barrier, t.law.obstacle_margin) +
                      format("; the pull to the ring goes around the obstacles grown by %.3g m",
                             t.law.obstacle_margin + t.law.route_clearance));
  out.notes.push_back(format("centre point: k_g2 = %.4g, its slow pole at %.3g 1/s (k_g1 = %.4g)", t.law.k_g2,
                             centre_slow_pole(t.law.k_g1, t.law.k_g2), t.law.k_g1));
  if (!out.ok) out.reason = "the rounded gains leave the N-gon " + describe(t.verdict);
}

// The paper's printed law: k_c1 = F_out(R) / R balances the N-gon; the sensing range is widened
// neighbour by neighbour until the N-gon is stable, if it ever is.
void centre_rule(const GainRequest& rq, GainResult& out) {
  const int n = out.robots;
  LawParams law = metric(rq.base);
  law.gamma = LawParams::Gamma::Centre;
  law.side = 0.0;
  if (law.d <= out.side) {
    out.notes.push_back(
        format("d = %.4g m <= S: neighbours would not repel; d set to 1.25 S = %.4g m", law.d, 1.25 * out.side));
    law.d = std::round(125.0 * out.side) / 100.0;
  }
  // Ranges to try: the base range, then just past the m-th neighbour distance for m = 1 ... N/2.
  std::vector<double> ranges;
  if (law.r > out.side) ranges.push_back(law.r);
  for (int m = 1; m <= n / 2; ++m) {
    const double s_m = 2.0 * out.radius * std::sin(std::numbers::pi * m / n);
    const double s_next = m < n / 2 ? 2.0 * out.radius * std::sin(std::numbers::pi * (m + 1) / n) : 1.1 * s_m;
    const double r = std::round(50.0 * (s_m + s_next)) / 100.0;  // midway, to 1 cm
    if (r > law.r * (1.0 + 1e-9) || ranges.empty()) ranges.push_back(r);
  }
  // Each range with the base d, then with d = r (every pair in range repels, as in the
  // paper_result configs, where the ring is compressed inside d).
  std::vector<std::pair<double, double>> trials;
  for (double r : ranges) {
    trials.emplace_back(r, law.d);
    if (r > law.d) trials.emplace_back(r, r);
  }
  std::string first_failure;
  for (const auto& [r, d] : trials) {
    LawParams l = law;
    l.r = r;
    l.d = d;
    const double f_out = FormationLaw(l).outward_force(n, out.radius);
    if (!(f_out > 0.0)) {
      const std::string why =
          format("r = %.4g m, d = %.4g m: F_out = %.3g m/s^2 <= 0, no k_c1 > 0 balances the N-gon", r, d, f_out);
      out.notes.push_back(why);
      if (first_failure.empty()) first_failure = why;
      continue;
    }
    l.k_c1 = f_out / out.radius;
    const Trial t = check(l, n, out.radius);
    out.notes.push_back(format("r = %.4g m, d = %.4g m, k_c1 = F_out/R = %.5g: ", r, d, l.k_c1) + describe(t.verdict));
    if (first_failure.empty() || t.verdict.stable) {
      out.law = t.law;
      out.residual = t.residual;
      out.verdict = t.verdict;
    }
    if (t.verdict.stable) {
      out.ok = true;
      return;
    }
    if (first_failure.empty())
      first_failure = format("with r = %.4g m, d = %.4g m the N-gon is ", r, d) + describe(t.verdict);
  }
  out.reason =
      "no sensing range makes the regular N-gon of this size a stable equilibrium of the printed law; " + first_failure;
}

}  // namespace

double pair_repulsion(const FormationLaw& law, double s) { return -law.pair_gradient(Eigen::Vector2d(s, 0.0)).x(); }

double equilibrium_residual(FormationLaw& law, std::span<const Agent> agents) {
  FormationTerms terms;
  law.compute_terms(agents, CentreState{}, {}, terms);
  double residual = 0.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    residual = std::max(residual, (terms.u_alpha[i] + terms.u_beta[i] + terms.u_gamma[i]).norm());
    scale = std::max(scale, terms.u_alpha[i].norm() + terms.u_gamma[i].norm());
  }
  return scale > 0.0 ? residual / scale : residual;
}

double natural_polygon_radius(const LawParams& params, int n) {
  LawParams law = params;
  law.gamma = LawParams::Gamma::Centre;
  const FormationLaw fl(law);
  auto g = [&](double radius) { return fl.outward_force(n, radius) - law.k_c1 * radius; };
  // Beyond r_max every pair is out of range and g = -k_c1 R < 0; scan inward for the last sign change.
  const double r_max = 1.01 * fl.potentials().distances().r_m / (2.0 * std::sin(std::numbers::pi / n));
  constexpr int kSteps = 4000;
  for (int k = kSteps; k > 0; --k) {
    double hi = r_max * k / kSteps;
    double lo = r_max * (k - 1) / kSteps;
    if (lo <= 0.0 || !(g(lo) > 0.0 && g(hi) <= 0.0)) continue;
    for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (g(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  return 0.0;
}

GainResult derive_gains(const GainRequest& rq) {
  if (rq.robots < kGainRuleMinRobots || rq.robots > kGainRuleMaxRobots)
    throw std::invalid_argument("the gain rule covers N = " + std::to_string(kGainRuleMinRobots) + " ... " +
                                std::to_string(kGainRuleMaxRobots) + " robots");
  if ((rq.side > 0.0) == (rq.radius > 0.0)) throw std::invalid_argument("give exactly one of side > 0 and radius > 0");
  GainResult out;
  out.robots = rq.robots;
  out.side = rq.side > 0.0 ? rq.side : polygon_side(rq.robots, rq.radius);
  out.radius = rq.radius > 0.0 ? rq.radius : polygon_radius(rq.robots, rq.side);
  if (rq.family == LawParams::Gamma::Ring) {
    ring_rule(rq, out);
  } else {
    centre_rule(rq, out);
  }
  return out;
}

}  // namespace polyform
