#pragma once
// F(z) = integral from 0 to z of f, tabulated once and read by cubic Hermite interpolation
// with F' = f exactly at the nodes. Used for psi_alpha and psi_beta, whose closed forms in the
// paper ignore the bump function inside phi.
#include <functional>
#include <vector>

namespace polyform {

class TabulatedIntegral {
 public:
  /// Tabulates on [0, z_max] with `intervals` Gauss-Legendre (5-point) panels.
  /// Beyond z_max, f is taken as 0 (F stays at F(z_max)); below 0, F(z) = 0.
  TabulatedIntegral(std::function<double(double)> f, double z_max, int intervals);
  TabulatedIntegral() = default;

  [[nodiscard]] double operator()(double z) const;

 private:
  std::function<double(double)> f_;
  double z_max_ = 0.0;
  double step_ = 1.0;
  std::vector<double> value_;  // F at the nodes
  std::vector<double> slope_;  // f at the nodes
};

}  // namespace polyform
