#include "polyform/formation/potentials.hpp"

#include "polyform/formation/sigma.hpp"

namespace polyform {
namespace {
// Table resolution: psi agrees with the integral of phi to ~1e-10 (tests check 1e-8).
constexpr int kTableIntervals = 4096;

double phi_alpha_of(double z, const LawDistances& d, double h) {
  return rho_h(z / d.r_alpha, h) * sigma1(z - d.d_alpha);
}
double phi_beta_of(double z, const LawDistances& d, double h) {
  return rho_h(z / d.d_beta, h) * (sigma1(z - d.d_beta) - 1.0);
}
}  // namespace

LawDistances law_distances(const LawParams& p) {
  LawDistances out;
  if (p.distance_units == LawParams::DistanceUnits::Metric) {
    out.d_m = p.d;
    out.r_m = p.r;
    out.d_beta_m = p.d_beta;
    out.d_alpha = sigma_norm(p.d, p.epsilon);
    out.r_alpha = sigma_norm(p.r, p.epsilon);
    out.d_beta = sigma_norm(p.d_beta, p.epsilon);
  } else {
    out.d_alpha = p.d;
    out.r_alpha = p.r;
    out.d_beta = p.d_beta;
    out.d_m = sigma_norm_inverse(p.d, p.epsilon);
    out.r_m = sigma_norm_inverse(p.r, p.epsilon);
    out.d_beta_m = sigma_norm_inverse(p.d_beta, p.epsilon);
  }
  return out;
}

Potentials::Potentials(const LawParams& params) : params_(params), dist_(law_distances(params)) {
  // The tables capture copies, so a copied Potentials stays valid.
  int_phi_alpha_ = TabulatedIntegral([d = dist_, h = params.h_alpha](double z) { return phi_alpha_of(z, d, h); },
                                     dist_.r_alpha, kTableIntervals);
  int_phi_beta_ = TabulatedIntegral([d = dist_, h = params.h_beta](double z) { return phi_beta_of(z, d, h); },
                                    dist_.d_beta, kTableIntervals);
}

double Potentials::psi_alpha(double z) const { return int_phi_alpha_(z) - int_phi_alpha_(dist_.r_alpha); }

double Potentials::phi_beta(double z) const { return phi_beta_of(z, dist_, params_.h_beta); }

double Potentials::psi_beta(double z) const { return int_phi_beta_(z) - int_phi_beta_(dist_.d_beta); }

double Potentials::b_ik(double z) const { return rho_h(z / dist_.d_beta, params_.h_beta); }

}  // namespace polyform
