#pragma once
// The gain rule: law parameters for which the regular N-gon of a requested size around the
// centre point is an equilibrium of the formation law, checked for stability with the
// linearisation (docs/formation.md, "The ring option and the gain rule").
#include <span>
#include <string>
#include <vector>

#include "polyform/formation/formation_law.hpp"
#include "polyform/formation/law_params.hpp"
#include "polyform/formation/linearisation.hpp"

namespace polyform {

/// The polygon sizes the gain rule covers.
inline constexpr int kGainRuleMinRobots = 3;
inline constexpr int kGainRuleMaxRobots = 40;

/// The ring rule's design constants (docs/formation.md derives each).
struct RingRuleConstants {
  double range_factor = 1.05;   ///< r = d = c_r S: only the ring neighbours in range, in the bump's tail
  double hierarchy = 2.0;       ///< eta: pair repulsion at d_close >= eta x the ring pull at D_off
  double close_distance = 5.0;  ///< d_close (m), taken as min(this, S/4)
  double target_rate = 0.2;     ///< slowest decay rate asked for at the N-gon (1/s)
  double k_c2 = 2.0;            ///< velocity damping toward the centre point (1/s)
  /// The centre point's double pole lambda (1/s): k_g1 = lambda^2, k_g2 = 2 lambda in eq. (10).
  /// It reaches the goal without overshoot at the rate the formation settles, braking from a
  /// cruise speed v at most v lambda / e (0.29 m/s^2 from 4 m/s), under the plan's cap.
  double centre_rate = 0.2;
  // Safety terms, scaled with k_f1 so the hierarchy holds for every N (docs/formation.md,
  // "The collision barrier"): they act only well inside the side, so the N-gon is unchanged.
  double obstacle_factor = 1.5;  ///< k_o1 = obstacle_factor k_f1: the obstacle outweighs a neighbour
  double d_beta = 10.0;          ///< obstacle influence distance (m)
  double barrier_range = 6.0;    ///< m, taken as min(this, 0.45 S)
  double barrier_factor = 1.5;   ///< k_barrier = barrier_factor k_f1: as strong as the obstacle term
  double obstacle_margin = 1.5;  ///< m: the diff_drive footprint radius (1.39 m) and a little
};

struct GainRequest {
  int robots = 6;                                    ///< N, 3 ... 40
  double side = 0.0;                                 ///< S (m); or
  double radius = 0.0;                               ///< R (m); exactly one of the two > 0
  LawParams::Gamma family = LawParams::Gamma::Ring;  ///< ring, or centre (the paper's printed law)
  /// Gains the rule does not set (epsilon, h_alpha, k_f2, k_o2, h_beta; for the
  /// centre family also d, k_c2, k_g1, k_g2 and the safety terms): the paper's printed values by default.
  LawParams base;
  RingRuleConstants ring;
};

struct GainResult {
  bool ok = false;  ///< the N-gon is an equilibrium of `law` and linearly stable
  LawParams law;
  int robots = 0;
  double side = 0.0;      ///< m
  double radius = 0.0;    ///< m
  RingReference ring;     ///< ring family: R, F_out, R_ref for N
  double residual = 0.0;  ///< equilibrium_residual at the N-gon
  StabilityVerdict verdict;
  std::string reason;              ///< when !ok: why no stable N-gon of that size was found
  std::vector<std::string> notes;  ///< what the rule tried, one line each
};

/// Throws std::invalid_argument for N outside 3 ... 40 or a size that is not exactly one of
/// side, radius > 0.
GainResult derive_gains(const GainRequest& request);

/// max_i |u_i| / max_i (|u_alpha_i| + |u_gamma_i|) at `agents` (centre at the origin at rest,
/// no obstacles): 0 at an exact equilibrium, relative to the terms that cancel there.
double equilibrium_residual(FormationLaw& law, std::span<const Agent> agents);

/// Radius R of the regular N-gon that is an equilibrium of the paper's printed law (gamma
/// centre): the largest root of F_out(R) = k_c1 R, or 0 if there is none.
double natural_polygon_radius(const LawParams& params, int n);

/// Pair repulsion magnitude -phi_alpha(||s||_sigma) |n_ij| per unit k_f1 at metric distance s (m).
double pair_repulsion(const FormationLaw& law, double s);

}  // namespace polyform
