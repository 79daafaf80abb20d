#include "polyform/formation/linearisation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <vector>

#include "polyform/formation/polygon.hpp"

namespace polyform {
namespace {

// Sorted so two eigenvalue lists can be compared entry by entry.
std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(),
            [](auto a, auto b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return v;
}

std::vector<std::complex<double>> roots_of(double k2, double k1) {  // s^2 + k2 s + k1 = 0
  const std::complex<double> disc = std::sqrt(std::complex<double>(k2 * k2 - 4.0 * k1));
  return {0.5 * (-k2 + disc), 0.5 * (-k2 - disc)};
}

void expect_same(const Eigen::VectorXcd& got, std::vector<std::complex<double>> want) {
  std::vector<std::complex<double>> g(got.data(), got.data() + got.size());
  const auto a = sorted(g);
  const auto b = sorted(want);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_LT(std::abs(a[k] - b[k]), 1e-6) << a[k] << " vs " << b[k];
}

TEST(Linearisation, OneAgentUnderThePrintedLawIsTwoDampedOscillators) {
  // u = -k_c1 q - k_c2 p: each axis has s^2 + k_c2 s + k_c1.
  LawParams p;
  FormationLaw law(p);
  std::vector<Agent> one(1);
  one[0].q = {7.0, -3.0};
  const auto lin = linearise(law, one);
  auto want = roots_of(p.k_c2, p.k_c1);
  want.insert(want.end(), want.begin(), want.end());
  expect_same(lin.eigenvalues, want);
}

TEST(Linearisation, RingTermOutOfRangePairIsRadialOscillatorsAndFreeTangents) {
  // Two agents on the ring, out of each other's sensing range: F_out = 0, R_ref = R. Radially
  // s^2 + k_c2 s + k_c1; tangentially the ring term has no stiffness at rho = R_ref: s (s + k_c2).
  LawParams p;
  p.gamma = LawParams::Gamma::Ring;
  p.side = 40.0;  // R = 20 m, the pair 40 m apart
  p.r = 25.0;
  p.k_c1 = 0.7;
  p.k_c2 = 1.3;
  FormationLaw law(p);
  ASSERT_EQ(law.ring_reference(2).F_out, 0.0);
  const auto pair = regular_polygon(2, law.ring_reference(2).R);
  const auto lin = linearise(law, pair);
  auto want = roots_of(p.k_c2, p.k_c1);
  want.insert(want.end(), want.begin(), want.end());
  for (int i = 0; i < 2; ++i) {
    want.emplace_back(0.0, 0.0);
    want.emplace_back(-p.k_c2, 0.0);
  }
  expect_same(lin.eigenvalues, want);
  // Two zero eigenvalues (rotation and the relative tangential slide): not a stable N-gon.
  const StabilityVerdict v = classify(lin, pair);
  EXPECT_EQ(v.zero_modes, 2);
  EXPECT_FALSE(v.stable);
  EXPECT_LT(v.rotation_residual, 1e-8);
}

TEST(Linearisation, JacobianMatchesAnalyticPairStiffnessOfTheCentreLaw) {
  // Two agents on the x axis at distance s with the centre law: along x the relative mode has
  // stiffness k_c1 - 2 k_f1 d/ds [phi_alpha(||s||_sigma) |n(s)|] and damping k_c2 + 2 k_f2.
  LawParams p;
  FormationLaw law(p);
  const double s = 15.0;
  std::vector<Agent> pair(2);
  pair[0].q = {-0.5 * s, 0.0};
  pair[1].q = {0.5 * s, 0.0};
  const auto lin = linearise(law, pair);
  auto f = [&](double x) { return law.pair_gradient(Eigen::Vector2d(x, 0.0)).x(); };  // attraction along +x
  const double h = 1e-4;
  const double df = (f(s + h) - f(s - h)) / (2 * h);
  // Row of p_0x' against q_0x: -k_c1 - k_f1 df (moving agent 0 by +dx shortens the gap by dx).
  EXPECT_NEAR(lin.A(4, 0), -p.k_c1 - p.k_f1 * df, 1e-6);
  EXPECT_NEAR(lin.A(4, 2), p.k_f1 * df, 1e-6);
  EXPECT_NEAR(lin.A(4, 4), -p.k_c2 - p.k_f2, 1e-6);
  EXPECT_NEAR(lin.A(4, 6), p.k_f2, 1e-6);
  const double k_rel = p.k_c1 + 2.0 * p.k_f1 * df;
  bool found = false;
  for (const auto& want : roots_of(p.k_c2 + 2.0 * p.k_f2, k_rel)) {
    for (Eigen::Index k = 0; k < lin.eigenvalues.size(); ++k) found |= std::abs(lin.eigenvalues[k] - want) < 1e-6;
  }
  EXPECT_TRUE(found);
}

TEST(Linearisation, ModeShapeNamesRadialAndTangentialWavenumbers) {
  const auto hexagon = regular_polygon(6, 20.0);
  Eigen::VectorXcd v = Eigen::VectorXcd::Zero(24);
  for (int i = 0; i < 6; ++i) {  // alternate in and out: radial, wavenumber 3
    v.segment<2>(2 * i) = (i % 2 ? 1.0 : -1.0) * hexagon[i].q.normalized().cast<std::complex<double>>();
  }
  ModeShape m = mode_shape(v, hexagon);
  EXPECT_GT(m.radial_fraction, 0.99);
  EXPECT_EQ(m.wavenumber, 3);
  for (int i = 0; i < 6; ++i) {  // slide along the ring as cos(angle): tangential, wavenumber 1
    const Eigen::Vector2d e = hexagon[i].q.normalized();
    v.segment<2>(2 * i) =
        (std::cos(2.0 * std::numbers::pi * i / 6) * Eigen::Vector2d(-e.y(), e.x())).cast<std::complex<double>>();
  }
  m = mode_shape(v, hexagon);
  EXPECT_LT(m.radial_fraction, 0.01);
  EXPECT_EQ(m.wavenumber, 1);
  EXPECT_EQ(m.describe(), "tangential, wavenumber 1");
}

}  // namespace
}  // namespace polyform
