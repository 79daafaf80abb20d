#include "polyform/formation/potentials.hpp"

#include <gtest/gtest.h>

#include "polyform/formation/sigma.hpp"

namespace polyform {
namespace {

LawParams paper() { return LawParams{}; }

TEST(LawDistances, MetricReadingConvertsWithTheSigmaNorm) {
  const LawDistances d = law_distances(paper());
  EXPECT_NEAR(d.d_alpha, sigma_norm(20.0, 2.0), 1e-12);
  EXPECT_NEAR(d.r_alpha, sigma_norm(25.0, 2.0), 1e-12);
  EXPECT_DOUBLE_EQ(d.r_m, 25.0);
  LawParams s = paper();
  s.distance_units = LawParams::DistanceUnits::Sigma;
  const LawDistances ds = law_distances(s);
  EXPECT_DOUBLE_EQ(ds.d_alpha, 20.0);
  EXPECT_NEAR(sigma_norm(ds.r_m, 2.0), 25.0, 1e-9);
}

TEST(PhiAlpha, ZeroAtDesiredDistanceRepulsiveBelowAttractiveAbove) {
  for (auto units : {LawParams::DistanceUnits::Metric, LawParams::DistanceUnits::Sigma}) {
    LawParams p = paper();
    p.distance_units = units;
    const Potentials pot(p);
    const double d = pot.distances().d_alpha;
    EXPECT_NEAR(pot.phi_alpha(d), 0.0, 1e-15);
    EXPECT_LT(pot.phi_alpha(0.5 * d), 0.0);
    EXPECT_LT(pot.phi_alpha(d - 0.01), 0.0);
    EXPECT_GT(pot.phi_alpha(d + 0.01), 0.0);
    EXPECT_EQ(pot.phi_alpha(pot.distances().r_alpha * 1.01), 0.0);  // beyond the sensing range
  }
}

TEST(PsiAlpha, DerivativeIsPhiAlphaAndZeroBeyondRange) {
  for (double h : {0.2, 0.5, 0.9}) {
    LawParams p = paper();
    p.h_alpha = h;
    const Potentials pot(p);
    const double r = pot.distances().r_alpha;
    const double step = 1e-5;
    for (double z = 0.05; z < r; z += r / 97.0) {
      const double fd = (pot.psi_alpha(z + step) - pot.psi_alpha(z - step)) / (2 * step);
      EXPECT_NEAR(fd, pot.phi_alpha(z), 1e-6) << "h " << h << " z " << z;
    }
    EXPECT_NEAR(pot.psi_alpha(r), 0.0, 1e-12);
    EXPECT_EQ(pot.psi_alpha(2 * r), pot.psi_alpha(r));
    // Minimum at d_alpha.
    const double d = pot.distances().d_alpha;
    EXPECT_LT(pot.psi_alpha(d), pot.psi_alpha(d - 0.1));
    EXPECT_LT(pot.psi_alpha(d), pot.psi_alpha(d + 0.1));
  }
}

TEST(PsiBeta, DerivativeIsPhiBetaRepulsiveAndZeroBeyondDBeta) {
  const Potentials pot(paper());
  const double db = pot.distances().d_beta;
  const double step = 1e-5;
  for (double z = 0.05; z < db; z += db / 89.0) {
    EXPECT_LE(pot.phi_beta(z), 0.0);
    const double fd = (pot.psi_beta(z + step) - pot.psi_beta(z - step)) / (2 * step);
    EXPECT_NEAR(fd, pot.phi_beta(z), 1e-6) << z;
    EXPECT_GT(pot.psi_beta(z), 0.0);
  }
  EXPECT_EQ(pot.phi_beta(db * 1.01), 0.0);
  EXPECT_NEAR(pot.psi_beta(db), 0.0, 1e-12);
}

}  // namespace
}  // namespace polyform
