#pragma once
// The paper's formation law u_i = u_alpha + u_beta + u_gamma (section 3) and its energy H.
// Pure math on positions and velocities: no physics engine, no rendering, no files.
#include <Eigen/Core>

#include <span>
#include <unordered_map>
#include <vector>

#include "polyform/formation/agents.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/formation/law_params.hpp"
#include "polyform/formation/neighbours.hpp"
#include "polyform/formation/obstacle_route.hpp"
#include "polyform/formation/potentials.hpp"

namespace polyform {

/// The three terms of u_i, one entry per agent.
struct FormationTerms {
  std::vector<Eigen::Vector2d> u_alpha;  ///< inter-agent gradient + velocity consensus (12)
  std::vector<Eigen::Vector2d> u_beta;   ///< obstacle repulsion (26)
  std::vector<Eigen::Vector2d> u_gamma;  ///< attraction to the centre point (14), or to the ring
};

/// The ring option's circle for N active robots (LawParams::Gamma::Ring).
struct RingReference {
  int n = 0;
  double R = 0.0;      ///< circumradius of the regular N-gon of side S: S / (2 sin(pi/N)) (m)
  double F_out = 0.0;  ///< outward radial component of u_alpha on its vertex, at rest (m/s^2)
  double R_ref = 0.0;  ///< radius the ring term pulls to: R - F_out / k_c1 (m)
};

/// The paper's law (Law "paper").
class FormationLaw final : public Law {
 public:
  /// Throws std::invalid_argument if the ring option lacks side > 0 or k_c1 > 0.
  explicit FormationLaw(const LawParams& params);

  /// u_i for every agent   (paper (9)).
  void compute(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
               std::vector<Eigen::Vector2d>& u) override;
  /// The same, term by term.
  void compute_terms(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
                     FormationTerms& terms);
  [[nodiscard]] Energy energy(std::span<const Agent> agents, const CentreState& centre,
                              std::span<const Circle> obstacles) override;
  [[nodiscard]] std::unique_ptr<Law> clone() const override { return std::make_unique<FormationLaw>(*this); }
  /// Keeps the team's size for the ring option's N (LawContext::team).
  void context(const LawContext& c) override { team_ = c.team; }

  /// Outward radial component of the gradient part of u_alpha, k_f1 sum phi_alpha n_ij over the
  /// neighbours within sensing range, on a vertex of the regular N-gon of circumradius `radius`
  /// (m) at rest (by symmetry the same for every vertex, and radial). m/s^2; > 0 outward.
  [[nodiscard]] double outward_force(int n, double radius) const;
  /// The ring option's circle for N robots, derived once per N and cached. N = 1: R = R_ref = 0
  /// (the ring term is then the paper's centre attraction).
  const RingReference& ring_reference(int n);

  /// phi_alpha(||q_ij||_sigma) n_ij, the pair term of u_alpha before k_f1, q_ij = q_j - q_i   (12)
  [[nodiscard]] Eigen::Vector2d pair_gradient(const Eigen::Vector2d& q_ij) const;

  [[nodiscard]] const LawParams& params() const { return params_; }
  [[nodiscard]] const Potentials& potentials() const { return potentials_; }
  /// The neighbour lists of the last compute/energy call.
  [[nodiscard]] const NeighbourLists& neighbours() const { return lists_; }
  /// What keeps them: how often the grid was searched (the rest reused a Verlet list).
  [[nodiscard]] const VerletNeighbours& verlet() const { return verlet_; }

 private:
  void copy_positions(std::span<const Agent> agents);
  void update_neighbours(std::span<const Agent> agents);
  /// Numbers the candidate pairs after each grid search (candidate_pair_, first_above_).
  void pair_candidates();
  /// pair_gradient with the sigma-norm z = ||q_ij||_sigma already known (the per-pair loop).
  [[nodiscard]] Eigen::Vector2d pair_gradient(const Eigen::Vector2d& q_ij, double z) const;
  [[nodiscard]] Eigen::Vector2d n_ij(const Eigen::Vector2d& q_ij) const;
  /// n_ij with ||q_ij||^2 and ||q_ij|| already known (the per-pair loop).
  [[nodiscard]] Eigen::Vector2d n_ij(const Eigen::Vector2d& q_ij, double norm2, double norm) const;
  // compute_terms' passes over the candidate pairs and the neighbour lists, in their order.
  void pair_distances(std::span<const Agent> agents);
  void pair_bumps();
  void pair_terms(std::span<const Agent> agents);
  void list_neighbours();
  void add_barrier(std::vector<Eigen::Vector2d>& u_alpha) const;
  void add_u_alpha(std::span<const Agent> agents, std::vector<Eigen::Vector2d>& u_alpha) const;
  void set_u_beta(std::span<const Agent> agents, std::span<const Circle> obstacles,
                  std::vector<Eigen::Vector2d>& u_beta) const;
  void set_u_gamma(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
                   std::vector<Eigen::Vector2d>& u_gamma);
  [[nodiscard]] Eigen::Vector2d gamma_term(const Agent& a, const CentreState& centre, double R_ref, bool route) const;

  LawParams params_;
  Potentials potentials_;
  VerletNeighbours verlet_;
  double search_range_;  // m: r, or law.barrier_reach beyond it (the barrier alone acts there)
  NeighbourLists lists_;
  std::vector<Eigen::Vector2d> positions_;
  FormationTerms terms_;
  // Per candidate pair (numbered by pair_candidates): its terms at this step, computed once.
  std::vector<Eigen::Vector2d> pair_q_;         // q_ij = q_j - q_i, i < j
  std::vector<double> pair_norm2_;              // ||q_ij||^2
  std::vector<double> pair_norm_;               // ||q_ij||
  std::vector<double> pair_z_;                  // ||q_ij||_sigma
  std::vector<double> pair_bump_;               // rho_h(z / r_alpha)
  std::vector<Eigen::Vector2d> pair_gradient_;  // phi_alpha(z) n_ij
  std::vector<char> pair_flags_;                // kNeighbour (within range now) or kReach
  std::vector<double> pair_a_;                  // a_ij(z)
  // The pairs (i < j) whose barrier acts at this step, in pair order, and its f q_ij / ||q_ij||.
  struct PairBarrier {
    int i;
    int j;
    Eigen::Vector2d force;
  };
  std::vector<PairBarrier> barriers_;
  // Per candidate-list entry: its pair's number; per agent i: its first candidate above i.
  std::vector<int> candidate_pair_;
  std::vector<int> first_above_;
  std::vector<int> cursor_;
  // Per entry (i, j) of lists_: its pair's number, and whether j < i (the pair's terms are j's).
  struct NeighbourPair {
    int k;
    bool below;
  };
  std::vector<NeighbourPair> neighbour_pair_;
  std::size_t pair_count_ = 0;
  long paired_search_ = 0;  // verlet_.searches() when the pairs were numbered
  std::unordered_map<int, RingReference> rings_;
  std::size_t team_ = 0;   // the team's active robots (0: the agents given)
  ObstacleRoutes routes_;  // law.gamma_route "around_obstacles": the grown obstacles of this step
};

}  // namespace polyform
