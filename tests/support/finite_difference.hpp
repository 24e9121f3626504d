// Central finite differences, shared by the kernel and the assembled-NLP tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace iceplan::testing {

// Relative step for first derivatives of double functions: balances truncation (h^2)
// against rounding (eps/h).
inline constexpr double kFirstDerivativeStep = 1e-6;

// d f / d z_i for every output of f: result[row][col].
inline std::vector<std::vector<double>> central_jacobian(
    const std::function<void(const double*, double*)>& f, std::vector<double> z, int num_rows,
    double relative_step = kFirstDerivativeStep) {
  std::vector<std::vector<double>> jac(num_rows, std::vector<double>(z.size(), 0.0));
  std::vector<double> plus(num_rows), minus(num_rows);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double h = relative_step * std::max(1.0, std::abs(z[i]));
    const double saved = z[i];
    z[i] = saved + h;
    f(z.data(), plus.data());
    z[i] = saved - h;
    f(z.data(), minus.data());
    z[i] = saved;
    for (int r = 0; r < num_rows; ++r) jac[r][i] = (plus[r] - minus[r]) / (2 * h);
  }
  return jac;
}

// |a - b| <= tol * max(1, |a|, |b|)
inline bool close(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace iceplan::testing
