#pragma once
// The obstacle term u_beta of one agent (paper (26)) with the collision barrier on each obstacle,
// and its potentials: shared by the laws that keep robots off obstacles (the paper's, "slots").
#include <Eigen/Core>

#include <span>

#include "polyform/formation/agents.hpp"
#include "polyform/formation/barrier.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/formation/law_params.hpp"
#include "polyform/formation/potentials.hpp"

namespace polyform {

/// u_beta of agent `a`: k_o1 sum phi_beta n_ik + k_o2 sum b_ik (p_hat - p_i) over the obstacles
/// within d_beta   (26), plus the barrier on each obstacle's circle grown by obstacle_margin
/// (on a barrier_only circle, a stopped robot, the barrier on the distance to its centre alone).
Eigen::Vector2d obstacle_term(const Agent& a, std::span<const Circle> obstacles, const LawParams& params,
                              const Potentials& potentials, const Barrier& barrier);

/// Adds agent `a`'s obstacle potentials to e.V_beta (psi_beta, before k_o1) and e.V_barrier.
void add_obstacle_energy(const Agent& a, std::span<const Circle> obstacles, const LawParams& params,
                         const Potentials& potentials, const Barrier& barrier, Energy& e);

}  // namespace polyform
