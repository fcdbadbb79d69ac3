#pragma once
// Test support: central-difference Jacobians, the oracle for analytic Jacobians.
#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace iso::test {

/// Row-major kOut x n Jacobian of f: R^n -> R^kOut at x by central differences with step h*(1+|x|).
template <class F>
std::vector<double> central_diff(F&& f, std::vector<double> x, int n_out, double h = 1e-6) {
  const int n = static_cast<int>(x.size());
  std::vector<double> jac(static_cast<std::size_t>(n_out * n));
  std::vector<double> fp(n_out), fm(n_out);
  for (int j = 0; j < n; ++j) {
    const double x0 = x[j];
    const double step = h * (1.0 + std::abs(x0));
    x[j] = x0 + step;
    f(x.data(), fp.data());
    x[j] = x0 - step;
    f(x.data(), fm.data());
    x[j] = x0;
    for (int i = 0; i < n_out; ++i) jac[i * n + j] = (fp[i] - fm[i]) / (2 * step);
  }
  return jac;
}

/// Max |a - b| / (1 + |b|) over two equally long arrays.
inline double max_rel_diff(const double* a, const double* b, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(a[i] - b[i]) / (1.0 + std::abs(b[i])));
  return m;
}

}  // namespace iso::test
