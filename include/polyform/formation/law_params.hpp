#pragma once
// Parameters of the formation law, named after the paper's symbols (section 3 and its
// simulation settings), with every reading of an ambiguous passage as an explicit option.
// Defaults are the paper's printed values.

#include <string>

namespace polyform {

struct LawParams {
  /// Which law these parameters drive (law.hpp, make_law): "paper", the law of section 3;
  /// "slots", displacement-based formation on assigned vertices (slots_law.hpp).
  std::string name = "paper";
  double epsilon = 2.0;  ///< sigma-norm parameter (dimensionless, > 0)
  double d = 20.0;       ///< desired inter-robot distance (m, or sigma-norm value; see distance_units)
  double r = 25.0;       ///< sensing range (m, or sigma-norm value; see distance_units)
  double h_alpha = 0.2;  ///< bump parameter of phi_alpha and a_ij, in (0,1) (Olfati-Saber's 0.2)
  double h_beta = 0.9;   ///< bump parameter of phi_beta and b_ik, in (0,1) (Olfati-Saber's 0.9)
  double k_f1 = 6.1317;  ///< gradient gain of u_alpha (1/s^2 per unit of phi)
  double k_f2 = 0.5269;  ///< velocity-consensus gain of u_alpha (1/s)
  double k_c1 = 0.2302;  ///< attraction to the centre point (1/s^2)
  double k_c2 = 4.0155;  ///< velocity matching with the centre point (1/s)
  double k_g1 = 0.229;   ///< centre point toward the goal (1/s^2)
  double k_g2 = 3.966;   ///< centre point velocity damping toward the goal velocity (1/s)
  double k_o1 = 5.0;     ///< obstacle repulsion gain (1/s^2 per unit of phi)
  double k_o2 = 1.5;     ///< obstacle velocity-matching gain (1/s)
  double d_beta = 20.0;  ///< obstacle influence distance (m, or sigma-norm value; see distance_units)

  /// How d, r and d_beta are read. Metric: metres, converted with d_alpha = ||d||_sigma
  /// (Olfati-Saber). Sigma: the numbers are already sigma-norm values.
  enum class DistanceUnits { Metric, Sigma };
  DistanceUnits distance_units = DistanceUnits::Metric;

  /// n_ij in u_alpha. SigmaGradient: (q_j-q_i)/sqrt(1+eps||q_j-q_i||^2), which makes u_alpha
  /// the negative gradient of V_alpha. Unit: (q_j-q_i)/||q_j-q_i||, the paper's words.
  enum class PairDirection { SigmaGradient, Unit };
  PairDirection n_ij = PairDirection::SigmaGradient;

  /// a_ij in the velocity consensus. Binary: 1 within sensing range (the paper's (1)).
  /// Bump: rho_h(||q_j-q_i||_sigma / r_alpha) (Olfati-Saber). Complete: 1 for every pair.
  enum class Adjacency { Binary, Bump, Complete };
  Adjacency adjacency = Adjacency::Binary;

  /// Inside an obstacle the literal beta-agent law (26) pushes toward the circle's centre.
  /// PushOut: mirror n_ik there, so a robot that has entered is pushed back out (continuous at
  /// the boundary, where both are zero). Literal: the formula as written.
  enum class ObstacleInterior { PushOut, Literal };
  ObstacleInterior obstacle_interior = ObstacleInterior::PushOut;

  /// The attraction term u_gamma (paper (14)). Centre: the paper's printed law
  /// u_gamma = -k_c1 (q_i - q_c) - k_c2 (p_i - p_c), potential 1/2 sum ||q_i - q_c||^2.
  /// Ring: attraction to the circle of radius R_ref(N) around q_c,
  /// u_gamma = -k_c1 (rho_i - R_ref) e_i - k_c2 (p_i - p_c), rho_i = ||q_i - q_c||,
  /// e_i = (q_i - q_c)/rho_i, potential 1/2 sum (rho_i - R_ref)^2; R_ref(N) is derived from
  /// the active count N so that the regular N-gon of side `side` is an equilibrium
  /// (docs/formation.md, "The ring option and the gain rule").
  enum class Gamma { Centre, Ring };
  Gamma gamma = Gamma::Centre;
  /// Requested polygon side S (m) of the ring option; 0 = unset (required with Gamma::Ring).
  /// The circumradius for N active robots is R(N) = S / (2 sin(pi/N)).
  double side = 0.0;

  /// Collision barrier (an option beyond the paper; 0 = off, the printed law). The paper's pair
  /// and obstacle terms are bounded (|phi_alpha| < 1, |phi_beta| < 2), so a robot pressed by a
  /// neighbour against an obstacle, or by an obstacle against a neighbour, is not kept off
  /// either. Below `barrier_range` (m) of another agent, or of an obstacle's circle grown by
  /// `obstacle_margin`, a repulsion k_barrier (barrier_range / s - 1) grows without bound as the
  /// gap s closes (docs/formation.md, "The collision barrier").
  double barrier_range = 0.0;    ///< m
  double k_barrier = 0.0;        ///< m/s^2
  double obstacle_margin = 0.0;  ///< m, added to each obstacle's radius by the barrier (a body's size)
  /// The barrier's gap less the braking distance v^2 / (2 barrier_braking) of the speed v at
  /// which it closes, so that a robot whose plan can brake only so hard is pushed off in time
  /// (m/s^2; 0 = the gap itself, at rest it is the gap either way).
  double barrier_braking = 0.0;
  /// How far the barrier looks for other agents (m; 0 or less than r: the sensing range r, as the
  /// paper's terms). Beyond r it acts alone, without the paper's pair terms: a pair closing at
  /// speed v needs v^2 / (2 barrier_braking) of look-ahead, more than a small polygon's r.
  double barrier_reach = 0.0;

  /// The way of u_gamma's pull (an option beyond the paper). Straight: toward its target (q_c,
  /// or the closest point of the ring), the printed law; a robot whose target lies behind an
  /// obstacle stops where the obstacle's repulsion balances the pull, the local minimum of
  /// potential fields. AroundObstacles: the same magnitude, along the first leg of the shortest
  /// way to the target around the obstacles grown by obstacle_margin + route_clearance
  /// (ObstacleRoutes; docs/formation.md, "The way around the obstacles"); where the straight
  /// way is free it is the printed term.
  enum class GammaRoute { Straight, AroundObstacles };
  GammaRoute gamma_route = GammaRoute::Straight;
  double route_clearance = 0.0;  ///< m, added to obstacle_margin when growing the obstacles for the route

  /// What the others do about a failed robot. Obstacle: it becomes a circular obstacle
  /// (beta-agent) of the robot's footprint radius, whose reach d_beta on or near the ring keeps
  /// the survivors off their places. Ignore: it is left out of the law. Neighbour (an option
  /// beyond the paper; needs the barrier): the collision barrier keeps the others off it as off
  /// a live neighbour (barrier_range of its centre), and nothing else does, so the (N-1)-gon
  /// turns until no vertex is within that range and is then exact.
  enum class FailedRobots { Obstacle, Ignore, Neighbour };
  FailedRobots failed_robots = FailedRobots::Obstacle;

  /// The gains of the "slots" law (an option beyond the paper, slots_law.hpp; docs/formation.md,
  /// "The slots law"). With e_i = q_i - q_c - c_i the offset from robot i's slot c_i:
  /// u_i = -k_p e_i - k_v (p_i - p_c) + k_e sum_j (e_j - e_i) + k_w sum_j (p_j - p_i), the sums
  /// over the neighbours within r. The defaults are damped (k_v^2 > 4 k_p) and slow enough for
  /// the plan limits of configs/hexagon.json.
  struct Slots {
    double k_p = 0.2;   ///< pull to the slot (1/s^2)
    double k_v = 1.0;   ///< velocity matching with the centre point (1/s)
    double k_e = 0.05;  ///< offset consensus with each neighbour (1/s^2)
    double k_w = 0.2;   ///< velocity consensus with each neighbour (1/s)
    bool operator==(const Slots&) const = default;
  };
  Slots slots;

  bool operator==(const LawParams&) const = default;
};

}  // namespace polyform
