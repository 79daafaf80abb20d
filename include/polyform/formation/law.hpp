#pragma once
// What the simulation loop asks of a formation law: the agents' positions and velocities, the
// centre point and the obstacles in; one acceleration per agent and the energy out. A law is
// chosen by name (`law.name` in an experiment); adding one is a new file implementing this
// interface and one line in src/formation/law_registry.cpp.
#include <Eigen/Core>

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "polyform/formation/agents.hpp"
#include "polyform/formation/law_params.hpp"
#include "polyform/formation/potentials.hpp"

namespace polyform {

/// The parts of H(q, p)   (paper (28); (15) without obstacles). A law fills the parts it has.
struct Energy {
  double V_alpha = 0.0;    ///< sum over pairs of psi_alpha(||q_j - q_i||_sigma)
  double V_beta = 0.0;     ///< sum over agents and obstacles of psi_beta(||q_hat - q_i||_sigma)
  double V_gamma = 0.0;    ///< 1/2 sum ||q_i - q_c||^2 (centre), 1/2 sum (rho_i - R_ref)^2 (ring)
  double V_barrier = 0.0;  ///< collision barrier potentials (gain included), pairs and obstacles
  double kinetic = 0.0;    ///< 1/2 sum ||p_i||^2
  double H = 0.0;          ///< the total: k_f1 V_alpha + k_o1 V_beta + k_c1 V_gamma + V_barrier + kinetic
};

/// What the loop tells a law about the next compute/energy call besides the agents' states.
struct LawContext {
  std::span<const int> ids;  ///< the robot id of each agent, in the agents' order
  long step = 0;             ///< the step about to be taken (steps taken so far)
  double t = 0.0;            ///< its time (s)
  std::size_t robots = 0;    ///< robots that have joined so far, failed or not (ids 0 .. robots - 1)
  /// Active robots of the team (0: as many as the agents given). A robot that computes its own
  /// command from its own view is given the team's size apart from the neighbours it sees.
  std::size_t team = 0;
};

class Law {
 public:
  Law() = default;
  Law(const Law&) = default;
  Law& operator=(const Law&) = default;
  Law(Law&&) = default;
  Law& operator=(Law&&) = default;
  virtual ~Law() = default;

  /// u_i for every agent, in the agents' order (`u` is resized).
  virtual void compute(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
                       std::vector<Eigen::Vector2d>& u) = 0;
  /// Which robots the agents of the next compute/energy call are and when, given by the loop
  /// before each call: a law that keeps per-robot state (the slots law's assignment) sees a
  /// failure or a join by it. The paper's law keeps none.
  virtual void context(const LawContext& c) { (void)c; }
  /// A copy of this law as it is now (state and caches included), or null if it cannot be
  /// copied: what gives each robot its own law without building it again.
  [[nodiscard]] virtual std::unique_ptr<Law> clone() const { return nullptr; }
  /// The energy of the same inputs.
  [[nodiscard]] virtual Energy energy(std::span<const Agent> agents, const CentreState& centre,
                                      std::span<const Circle> obstacles) = 0;
};

/// The law registered as `name`, built from `params`; std::invalid_argument if there is none.
std::unique_ptr<Law> make_law(std::string_view name, const LawParams& params);
/// Every registered name, the default ("paper") first.
std::vector<std::string_view> law_names();

}  // namespace polyform
