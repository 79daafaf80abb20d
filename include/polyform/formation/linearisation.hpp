#pragma once
// The closed loop q' = p, p' = u(q, p) linearised at a configuration (centre point fixed at
// rest at the origin, no obstacles), its eigenvalues, and whether the configuration is a stable
// equilibrium up to the rotation about the centre point (both forms of u_gamma are rotation
// invariant, so that one direction is always neutral).
#include <Eigen/Core>

#include <complex>
#include <span>
#include <string>

#include "polyform/formation/agents.hpp"
#include "polyform/formation/formation_law.hpp"

namespace polyform {

struct ClosedLoopLinearisation {
  /// 4N x 4N Jacobian; state order (q_0x, q_0y, ..., q_{N-1}y, p_0x, p_0y, ..., p_{N-1}y).
  Eigen::MatrixXd A;
  Eigen::VectorXcd eigenvalues;   ///< 1/s
  Eigen::MatrixXcd eigenvectors;  ///< column k belongs to eigenvalues[k]
};

/// A = d(q', p')/d(q, p) at `at` (velocities as given, usually 0), by fourth-order central
/// differences of FormationLaw::compute with position step `dq` (m) and velocity step `dp` (m/s).
ClosedLoopLinearisation linearise(FormationLaw& law, std::span<const Agent> at, double dq = 1e-4, double dp = 1e-4);

/// The shape of a mode's position part about the origin: how much of it is radial, and its
/// dominant wavenumber around the ring (agents taken in order of angle).
struct ModeShape {
  double radial_fraction = 0.0;                ///< share of the position amplitude along e_i (0: tangential)
  int wavenumber = 0;                          ///< 0 = every agent alike (breathing, rotation), 1, ..., N/2
  [[nodiscard]] std::string describe() const;  ///< e.g. "tangential, wavenumber 1"
};
ModeShape mode_shape(const Eigen::VectorXcd& eigenvector, std::span<const Agent> at);

struct StabilityVerdict {
  bool stable = false;  ///< exactly one zero eigenvalue, the rotation, and the rest Re < -tolerance x spectral_radius
  double spectral_radius = 0.0;    ///< max |lambda| (1/s): the scale of the tolerances
  int zero_modes = 0;              ///< eigenvalues with |lambda| < tolerance x spectral_radius
  int non_decaying = 0;            ///< other eigenvalues with Re >= -tolerance x spectral_radius
  double rotation_residual = 0.0;  ///< |K v_rot| / (|v_rot| |K|_inf), K = du/dq: ~0 when rotation is neutral
  double slowest_rate = 0.0;       ///< -max Re over the modes other than the rotation (1/s); <= 0: not decaying
  std::complex<double> slowest_eigenvalue;  ///< that mode's eigenvalue (largest Re but the rotation's)
  ModeShape slowest_mode;
};

/// Classifies the eigenvalues of `lin` at `at`. The rotation's eigenvalue is the one closest
/// to 0. `tolerance` is relative: to the spectral radius for eigenvalues, to |K| for the
/// rotation residual, so that scaling every gain leaves the verdict unchanged.
StabilityVerdict classify(const ClosedLoopLinearisation& lin, std::span<const Agent> at, double tolerance = 1e-6);

}  // namespace polyform
