#pragma once
// The "slots" law (an option beyond the paper, the textbook baseline): displacement-based
// formation control on assigned slots. Each active robot is given a vertex c_i of the regular
// N-gon of side S around the centre point, by an assignment of least total distance made when
// the robots first come and again whenever one fails or joins; it is pulled to q_c + c_i, with
// consensus on the offsets and velocities among its sensed neighbours, and the same collision
// barrier and obstacle terms as the paper's law. Unlike the paper's law it needs every robot's
// position at once (a central assignment) and each robot's knowledge of its slot.
// Pure math on positions and velocities: no physics engine, no rendering, no files.
#include <Eigen/Core>

#include <span>
#include <vector>

#include "polyform/formation/agents.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/formation/law_params.hpp"
#include "polyform/formation/neighbours.hpp"
#include "polyform/formation/obstacle_route.hpp"
#include "polyform/formation/potentials.hpp"

namespace polyform {

/// Law "slots" (docs/formation.md, "The slots law").
class SlotsLaw final : public Law {
 public:
  /// Throws std::invalid_argument if the polygon side (law.side, else d in metres) is not > 0.
  explicit SlotsLaw(const LawParams& params);

  /// u_i = -k_p e_i - k_v (p_i - p_c) + k_e sum (e_j - e_i) + k_w sum (p_j - p_i) + barrier + u_beta
  void compute(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
               std::vector<Eigen::Vector2d>& u) override;
  /// V_gamma = 1/2 sum ||e_i||^2, V_alpha = 1/2 sum over neighbour pairs ||e_j - e_i||^2,
  /// H = k_p V_gamma + k_e V_alpha + k_o1 V_beta + V_barrier + kinetic.
  [[nodiscard]] Energy energy(std::span<const Agent> agents, const CentreState& centre,
                              std::span<const Circle> obstacles) override;
  /// A roster unlike the last assignment's (a failure or a join) assigns the slots again.
  void context(const LawContext& c) override;

  /// The polygon side S (m): law.side if set, else the desired distance d (m).
  [[nodiscard]] double side() const { return side_; }
  /// Slot c_k of N robots: vertex k of the regular N-gon of side S around the origin, at angle
  /// 2 pi k / N (the origin itself for N = 1).
  [[nodiscard]] Eigen::Vector2d slot(int k, int n) const;
  /// The slot of each agent of the last compute/energy call (in the agents' order).
  [[nodiscard]] const std::vector<int>& assignment() const { return slot_of_; }
  /// How many times the slots were assigned (the first call, then each failure or join).
  [[nodiscard]] long assignments() const { return assignments_; }

 private:
  /// Assigns the slots if the roster or the agent count changed since the last assignment.
  void assign_if_needed(std::span<const Agent> agents, const CentreState& centre);
  /// e_i = q_i - q_c - c_i for every agent, into offsets_.
  void update_offsets(std::span<const Agent> agents, const CentreState& centre);

  LawParams params_;
  Potentials potentials_;
  double side_ = 0.0;
  VerletNeighbours verlet_;
  NeighbourLists lists_;
  ObstacleRoutes routes_;             // law.gamma_route "around_obstacles"
  std::vector<int> roster_;           // ids given by context() (empty: none given)
  std::vector<int> assigned_roster_;  // the ids at the last assignment
  bool roster_changed_ = true;
  std::vector<int> slot_of_;
  std::vector<Eigen::Vector2d> slots_;  // c_k for the current N
  std::vector<Eigen::Vector2d> positions_;
  std::vector<Eigen::Vector2d> offsets_;  // e_i
  std::vector<double> cost_;
  long assignments_ = 0;
};

}  // namespace polyform
