#include "polyform/formation/linearisation.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

namespace polyform {
namespace {

// u for all agents, flattened (u_0x, u_0y, ...); centre at the origin at rest, no obstacles.
Eigen::VectorXd law_output(FormationLaw& law, std::span<const Agent> agents, std::vector<Eigen::Vector2d>& u) {
  law.compute(agents, CentreState{}, {}, u);
  Eigen::VectorXd out(2 * static_cast<Eigen::Index>(agents.size()));
  for (std::size_t i = 0; i < agents.size(); ++i) out.segment<2>(2 * static_cast<Eigen::Index>(i)) = u[i];
  return out;
}

}  // namespace

ClosedLoopLinearisation linearise(FormationLaw& law, std::span<const Agent> at, double dq, double dp) {
  const auto n = static_cast<Eigen::Index>(at.size());
  ClosedLoopLinearisation lin;
  lin.A = Eigen::MatrixXd::Zero(4 * n, 4 * n);
  lin.A.topRightCorner(2 * n, 2 * n).setIdentity();  // q' = p
  std::vector<Agent> probe(at.begin(), at.end());
  std::vector<Eigen::Vector2d> u;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < 2; ++k) {
      // p' = u: column of d u / d q_ik and d u / d p_ik, fourth-order central differences, so
      // that the rotation's zero stays near rounding even where the gains are large.
      for (int velocity = 0; velocity < 2; ++velocity) {
        const double h = velocity ? dp : dq;
        double& x = velocity ? probe[i].p[k] : probe[i].q[k];
        const double x0 = x;
        auto at_offset = [&](double offset) {
          x = x0 + offset;
          Eigen::VectorXd out = law_output(law, probe, u);
          x = x0;
          return out;
        };
        const Eigen::VectorXd d1 = at_offset(h) - at_offset(-h);
        const Eigen::VectorXd d2 = at_offset(2.0 * h) - at_offset(-2.0 * h);
        lin.A.block(2 * n, (velocity ? 2 * n : 0) + 2 * i + k, 2 * n, 1) = (8.0 * d1 - d2) / (12.0 * h);
      }
    }
  }
  Eigen::EigenSolver<Eigen::MatrixXd> solver(lin.A);
  lin.eigenvalues = solver.eigenvalues();
  lin.eigenvectors = solver.eigenvectors();
  return lin;
}

std::string ModeShape::describe() const {
  const char* kind = radial_fraction > 0.7 ? "radial" : radial_fraction < 0.3 ? "tangential" : "mixed";
  return std::string(kind) + ", wavenumber " + std::to_string(wavenumber);
}

ModeShape mode_shape(const Eigen::VectorXcd& v, std::span<const Agent> at) {
  const std::size_t n = at.size();
  // Agents in order of angle about the origin (the centre point).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::atan2(at[a].q.y(), at[a].q.x()) < std::atan2(at[b].q.y(), at[b].q.x());
  });
  std::vector<std::complex<double>> radial(n);
  std::vector<std::complex<double>> tangential(n);
  double radial_power = 0.0;
  double tangential_power = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t i = order[s];
    const double rho = at[i].q.norm();
    const Eigen::Vector2d e = rho > 0.0 ? Eigen::Vector2d(at[i].q / rho) : Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d t(-e.y(), e.x());
    const auto k = static_cast<Eigen::Index>(2 * i);
    radial[s] = v[k] * e.x() + v[k + 1] * e.y();
    tangential[s] = v[k] * t.x() + v[k + 1] * t.y();
    radial_power += std::norm(radial[s]);
    tangential_power += std::norm(tangential[s]);
  }
  ModeShape shape;
  const double total = radial_power + tangential_power;
  shape.radial_fraction = total > 0.0 ? radial_power / total : 0.0;
  // Dominant wavenumber m (folded to 0..N/2) of the larger component, by a direct DFT.
  const auto& c = radial_power >= tangential_power ? radial : tangential;
  double best = -1.0;
  for (std::size_t m = 0; m < n; ++m) {
    std::complex<double> sum = 0.0;
    for (std::size_t s = 0; s < n; ++s) {
      sum += c[s] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(m * s) / static_cast<double>(n));
    }
    if (std::abs(sum) > best * (1.0 + 1e-9)) {
      best = std::abs(sum);
      shape.wavenumber = static_cast<int>(std::min(m, n - m));
    }
  }
  return shape;
}

StabilityVerdict classify(const ClosedLoopLinearisation& lin, std::span<const Agent> at, double tolerance) {
  StabilityVerdict v;
  const Eigen::Index count = lin.eigenvalues.size();
  const auto n = static_cast<Eigen::Index>(at.size());
  // Tolerances scale with the spectrum, so that a verdict does not depend on the gains' scale.
  for (Eigen::Index k = 0; k < count; ++k)
    v.spectral_radius = std::max(v.spectral_radius, std::abs(lin.eigenvalues[k]));
  const double zero_tol = tolerance * v.spectral_radius;
  // The rotation: q_i -> J q_i (J = 90-degree turn), at rest; its image under the stiffness
  // block K = du/dq, relative to |K| (the infinity norm).
  Eigen::VectorXd rotation = Eigen::VectorXd::Zero(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) rotation.segment<2>(2 * i) = Eigen::Vector2d(-at[i].q.y(), at[i].q.x());
  const Eigen::MatrixXd K = lin.A.bottomLeftCorner(2 * n, 2 * n);
  const double k_norm = K.cwiseAbs().rowwise().sum().maxCoeff();
  const double rotation_norm = rotation.norm();
  v.rotation_residual = rotation_norm > 0.0 && k_norm > 0.0 ? (K * rotation).norm() / (rotation_norm * k_norm) : 0.0;

  Eigen::Index rotation_index = 0;
  for (Eigen::Index k = 0; k < count; ++k) {
    if (std::abs(lin.eigenvalues[k]) < std::abs(lin.eigenvalues[rotation_index])) rotation_index = k;
  }
  v.slowest_rate = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < count; ++k) {
    const std::complex<double> lambda = lin.eigenvalues[k];
    if (std::abs(lambda) < zero_tol) ++v.zero_modes;
    if (k == rotation_index) continue;
    if (lambda.real() >= -zero_tol) ++v.non_decaying;
    if (-lambda.real() < v.slowest_rate) {
      v.slowest_rate = -lambda.real();
      v.slowest_eigenvalue = lambda;
      v.slowest_mode = mode_shape(lin.eigenvectors.col(k).head(2 * n), at);
    }
  }
  v.stable = v.zero_modes == 1 && std::abs(lin.eigenvalues[rotation_index]) < zero_tol && v.non_decaying == 0 &&
             v.rotation_residual < tolerance;
  return v;
}

}  // namespace polyform
