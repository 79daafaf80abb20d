#include "polyform/formation/tabulated_integral.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace polyform {
namespace {

// 5-point Gauss-Legendre on [-1, 1]: exact for polynomials up to degree 9.
constexpr std::array<double, 5> kNodes = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                          0.9061798459386640};
constexpr std::array<double, 5> kWeights = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                            0.4786286704993665, 0.2369268850561891};

double gauss(const std::function<double(double)>& f, double a, double b) {
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t k = 0; k < kNodes.size(); ++k) sum += kWeights[k] * f(mid + half * kNodes[k]);
  return half * sum;
}

}  // namespace

TabulatedIntegral::TabulatedIntegral(std::function<double(double)> f, double z_max, int intervals)
    : f_(std::move(f)), z_max_(z_max), step_(z_max / intervals) {
  value_.resize(static_cast<std::size_t>(intervals) + 1);
  slope_.resize(value_.size());
  value_[0] = 0.0;
  for (std::size_t k = 0; k < value_.size(); ++k) {
    const double z = step_ * static_cast<double>(k);
    slope_[k] = f_(z);
    if (k > 0) value_[k] = value_[k - 1] + gauss(f_, z - step_, z);
  }
}

double TabulatedIntegral::operator()(double z) const {
  if (z <= 0.0) return 0.0;
  if (z >= z_max_) return value_.back();
  const double x = z / step_;
  auto k = static_cast<std::size_t>(x);
  if (k + 1 >= value_.size()) k = value_.size() - 2;
  const double t = x - static_cast<double>(k);
  // Cubic Hermite on [z_k, z_k+1] with F and F' = f at both ends.
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1;
  const double h10 = t3 - 2 * t2 + t;
  const double h01 = -2 * t3 + 3 * t2;
  const double h11 = t3 - t2;
  return h00 * value_[k] + h10 * step_ * slope_[k] + h01 * value_[k + 1] + h11 * step_ * slope_[k + 1];
}

}  // namespace polyform
