#include "polyform/formation/sigma.hpp"

#include <gtest/gtest.h>

namespace polyform {
namespace {

TEST(SigmaNorm, MatchesDefinitionAndInverse) {
  const double eps = 2.0;
  EXPECT_DOUBLE_EQ(sigma_norm(0.0, eps), 0.0);
  EXPECT_NEAR(sigma_norm(20.0, eps), (std::sqrt(1.0 + 2.0 * 400.0) - 1.0) / 2.0, 1e-12);
  for (double z : {0.1, 1.0, 7.5, 20.0, 25.0, 300.0})
    EXPECT_NEAR(sigma_norm_inverse(sigma_norm(z, eps), eps), z, 1e-9 * z);
}

TEST(SigmaNorm, GradientMatchesFiniteDifference) {
  const double eps = 2.0;
  const double h = 1e-6;
  for (const Eigen::Vector2d& z :
       {Eigen::Vector2d(3.0, -4.0), Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d(-15.0, 12.0)}) {
    Eigen::Vector2d fd;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d dz = Eigen::Vector2d::Zero();
      dz[k] = h;
      fd[k] = (sigma_norm(z + dz, eps) - sigma_norm(z - dz, eps)) / (2 * h);
    }
    EXPECT_LT((sigma_grad(z, eps) - fd).norm(), 1e-8) << z.transpose();
  }
}

TEST(Bump, ContinuousAtHAndOneAndZeroOutside) {
  for (double h : {0.2, 0.5, 0.9}) {
    EXPECT_DOUBLE_EQ(rho_h(0.0, h), 1.0);
    EXPECT_NEAR(rho_h(h - 1e-12, h), rho_h(h + 1e-12, h), 1e-9);
    EXPECT_NEAR(rho_h(h, h), 1.0, 1e-15);
    EXPECT_NEAR(rho_h(1.0, h), 0.0, 1e-15);
    EXPECT_NEAR(rho_h(1.0 + 1e-12, h), rho_h(1.0 - 1e-12, h), 1e-9);
    EXPECT_EQ(rho_h(1.5, h), 0.0);
    EXPECT_EQ(rho_h(-0.1, h), 0.0);
    // Monotone non-increasing on [0, 1].
    for (double z = 0.0; z < 1.0; z += 0.01) EXPECT_GE(rho_h(z, h) + 1e-15, rho_h(z + 0.01, h));
  }
}

}  // namespace
}  // namespace polyform
