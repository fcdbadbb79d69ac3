#pragma once
// Helpers shared by the lie tests: Jet Jacobians and rotation grids.
#include <array>
#include <cmath>
#include <random>
#include <vector>

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace iso::test {

/// Unit axes used in round-trip grids: the coordinate axes, diagonals and pseudo-random directions.
inline std::vector<std::array<double, 3>> test_axes(int n_random = 12) {
  std::vector<std::array<double, 3>> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, 0, -1}};
  const double s = 1.0 / std::sqrt(3.0);
  axes.push_back({s, s, s});
  axes.push_back({-s, s, -s});
  std::mt19937 rng(12345);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < n_random; ++i) {
    double v[3] = {g(rng), g(rng), g(rng)};
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    axes.push_back({v[0] / n, v[1] / n, v[2] / n});
  }
  return axes;
}

/// Angles in a round-trip grid, including near 0 and near pi.
inline std::vector<double> test_angles() {
  const double pi = 3.141592653589793;
  return {0.0,      1e-14,    1e-10,       1e-7,        1e-5,        9.99e-4,    1.001e-3,
          0.01,     0.3,      1.0,         1.5707963,   2.0,         2.9,        3.1,
          pi - 1e-3, pi - 1e-5, pi - 1e-7, pi - 1e-9,   pi - 1e-12};
}

inline double max_abs_diff(const double* a, const double* b, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

#ifdef ISO_TEST_HAVE_CERES
/// Row-major n_out x kIn Jacobian of f(const Jet* in, Jet* out) at x, via ceres::Jet.
template <int kIn, class F>
std::vector<double> jet_jacobian(F&& f, const double* x, int n_out) {
  using J = ceres::Jet<double, kIn>;
  J in[kIn];
  for (int i = 0; i < kIn; ++i) in[i] = J(x[i], i);
  std::vector<J> out(static_cast<std::size_t>(n_out));
  f(in, out.data());
  std::vector<double> jac(static_cast<std::size_t>(n_out * kIn));
  for (int r = 0; r < n_out; ++r)
    for (int c = 0; c < kIn; ++c) jac[r * kIn + c] = out[r].v[c];
  return jac;
}
#endif

}  // namespace iso::test
