#pragma once
// The sigma-norm, its gradient and the bump function (the paper's section 2.2, with the
// square restored as in Olfati-Saber 2006: the extracted text drops it).
#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace polyform {

/// ||z||_sigma = (sqrt(1 + eps ||z||^2) - 1) / eps   (paper (5), square restored)
inline double sigma_norm(double norm_z, double epsilon) {
  return (std::sqrt(1.0 + epsilon * norm_z * norm_z) - 1.0) / epsilon;
}
inline double sigma_norm(const Eigen::Vector2d& z, double epsilon) { return sigma_norm(z.norm(), epsilon); }

/// Metric length whose sigma-norm is `s` (inverse of sigma_norm on [0, inf)).
inline double sigma_norm_inverse(double s, double epsilon) {
  const double root = 1.0 + epsilon * s;
  return std::sqrt((root * root - 1.0) / epsilon);
}

/// sigma_eps(z) = grad ||z||_sigma = z / sqrt(1 + eps ||z||^2)   (paper (6), square restored)
inline Eigen::Vector2d sigma_grad(const Eigen::Vector2d& z, double epsilon) {
  return z / std::sqrt(1.0 + epsilon * z.squaredNorm());
}

/// sigma_1(z) = z / sqrt(1 + z^2), the sigmoid inside phi_alpha and phi_beta.
inline double sigma1(double z) { return z / std::sqrt(1.0 + z * z); }

/// rho_h(z): 1 on [0,h), a cosine fall to 0 on [h,1], 0 elsewhere   (paper (7))
inline double rho_h(double z, double h) {
  if (z < 0.0) return 0.0;
  if (z < h) return 1.0;
  if (z <= 1.0) return 0.5 * (1.0 + std::cos(std::numbers::pi * (z - h) / (1.0 - h)));
  return 0.0;
}

}  // namespace polyform
