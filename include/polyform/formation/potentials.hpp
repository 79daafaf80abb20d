#pragma once
// The pairwise action functions phi_alpha, phi_beta and their potentials psi_alpha, psi_beta
// on the sigma-norm domain, with the paper's d, r, d_beta converted once to sigma-norm values.
#include "polyform/formation/law_params.hpp"
#include "polyform/formation/sigma.hpp"
#include "polyform/formation/tabulated_integral.hpp"

namespace polyform {

/// The law's distances in both units, derived once from LawParams.
struct LawDistances {
  double d_alpha = 0.0;   ///< desired distance, sigma-norm value
  double r_alpha = 0.0;   ///< sensing range, sigma-norm value
  double d_beta = 0.0;    ///< obstacle influence, sigma-norm value
  double d_m = 0.0;       ///< desired distance, m
  double r_m = 0.0;       ///< sensing range, m (neighbour search radius)
  double d_beta_m = 0.0;  ///< obstacle influence, m
};
LawDistances law_distances(const LawParams& params);

class Potentials {
 public:
  explicit Potentials(const LawParams& params);

  [[nodiscard]] const LawDistances& distances() const { return dist_; }

  /// phi_alpha(z) = rho_h(z / r_alpha) sigma_1(z - d_alpha)   (paper (13)); inline: the law
  /// calls it once per pair in range.
  [[nodiscard]] double phi_alpha(double z) const { return phi_alpha(z, bump_alpha(z)); }
  /// Its two factors: the bump rho_h(z / r_alpha) (a cosine), and phi_alpha given the bump, so
  /// that the law can take the cosines of many pairs in a row.
  [[nodiscard]] double bump_alpha(double z) const { return rho_h(z / dist_.r_alpha, params_.h_alpha); }
  [[nodiscard]] double phi_alpha(double z, double bump) const { return bump * sigma1(z - dist_.d_alpha); }
  /// psi_alpha(z) = -int_z^{r_alpha} phi_alpha(s) ds: the paper's (16) minus its constant value
  /// beyond the cutoff, so V_alpha does not jump when a pair enters or leaves sensing range.
  [[nodiscard]] double psi_alpha(double z) const;
  /// phi_beta(z) = rho_h(z / d_beta) (sigma_1(z - d_beta) - 1)   (paper (27), r_beta := d_beta)
  [[nodiscard]] double phi_beta(double z) const;
  /// psi_beta(z) = int_{d_beta}^z phi_beta(s) ds >= 0, zero beyond d_beta   (paper (25))
  [[nodiscard]] double psi_beta(double z) const;
  /// a_ij for the velocity consensus at sigma-norm distance z (see LawParams::Adjacency).
  [[nodiscard]] double a_ij(double z) const {
    switch (params_.adjacency) {
      case LawParams::Adjacency::Binary: return z < dist_.r_alpha ? 1.0 : 0.0;
      case LawParams::Adjacency::Bump: return rho_h(z / dist_.r_alpha, params_.h_alpha);
      case LawParams::Adjacency::Complete: return 1.0;
    }
    return 0.0;
  }
  /// a_ij(z) with the bump rho_h(z / r_alpha) already known (bump_alpha): the "bump" adjacency
  /// is that same number, so the per-pair loop takes no second cosine.
  [[nodiscard]] double a_ij(double z, double bump) const {
    return params_.adjacency == LawParams::Adjacency::Bump ? bump : a_ij(z);
  }
  /// b_ik = rho_h(z / d_beta) (Olfati-Saber's obstacle weight).
  [[nodiscard]] double b_ik(double z) const;

 private:
  LawParams params_;
  LawDistances dist_;
  TabulatedIntegral int_phi_alpha_;
  TabulatedIntegral int_phi_beta_;
};

}  // namespace polyform
