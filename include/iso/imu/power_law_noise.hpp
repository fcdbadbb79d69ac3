#pragma once
/// \file
/// Power-law noise identification by the lag-1 autocorrelation (W. J. Riley and C. A. Greenhall,
/// "Power law noise identification using the lag 1 autocorrelation", Proc. 18th EFTF, 2004), the
/// method Stable32 uses to choose the noise exponent alpha for the EDF of each averaging factor.
///
/// The series is reduced to the averaging factor m (phase: every m-th sample, quadratic detrend;
/// rate/frequency: non-overlapping means of m samples, linear detrend), then differenced d times
/// (d = 0, 1, ... d_max) until delta = r1 / (1 + r1) < 0.25, r1 the lag-1 autocorrelation. The
/// estimate is p = -2 (delta + d) for the differenced series; alpha = p + 2 for phase data, p for
/// frequency data, and alpha_int = round(-2 delta) - 2 d (+2 for phase). Needs at least 30 reduced
/// samples (Riley and Greenhall's recommendation).


#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::imu {

/// Kind of the sample series: a rate (fractional frequency y; gyro rate in rad/s, accelerometer
/// in m/s^2) or its integral (phase x; gyro angle in rad, velocity in m/s).
enum class DataKind { kRate, kIntegrated };

/// Identified power-law noise S_y(f) ~ f^alpha: 2 white PM / quantisation, 1 flicker PM, 0 white FM
/// (angle random walk for a gyro), -1 flicker FM (bias instability), -2 random-walk FM (rate random
/// walk).
struct PowerLawNoise {
  int alpha_int = 0;
  double alpha = 0.0;
  int differences = 0;
  double delta = 0.0;  ///< r1 / (1 + r1) of the final differenced series
};

namespace detail {
template <class Lazy = void>
std::vector<double> detrend(const std::vector<double>& v, int degree) {
  // Least-squares polynomial on t scaled to [-1, 1] (well-conditioned normal equations, O(n)).
  const int n = static_cast<int>(v.size());
  const int k = degree + 1;
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(k);
  Eigen::VectorXd p(k);
  auto basis = [&](int i) {
    const double t = (2.0 * i - (n - 1)) / std::max(1, n - 1);
    double q = 1.0;
    for (int j = 0; j < k; ++j, q *= t) p(j) = q;
  };
  for (int i = 0; i < n; ++i) {
    basis(i);
    N.noalias() += p * p.transpose();
    r += p * v[i];
  }
  const Eigen::VectorXd c = N.ldlt().solve(r);
  std::vector<double> out(v.size());
  for (int i = 0; i < n; ++i) {
    basis(i);
    out[i] = v[i] - p.dot(c);
  }
  return out;
}
template <class Lazy = void>
double lag1_autocorrelation(const std::vector<double>& v) {
  double mu = 0.0;
  for (double x : v) mu += x;
  mu /= static_cast<double>(v.size());
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    den += (v[i] - mu) * (v[i] - mu);
    if (i + 1 < v.size()) num += (v[i] - mu) * (v[i + 1] - mu);
  }
  return den > 0.0 ? num / den : 0.0;
}
}  // namespace detail

/// Identify the dominant power-law noise at averaging factor m (see file comment). `max_differences`
/// is 2 for Allan-type variances (3 for Hadamard). Errors: m < 1, fewer than 30 reduced samples,
/// or a constant series.
template <class Lazy = void>
core::Result<PowerLawNoise> identify_power_law_noise(const std::vector<double>& samples, DataKind kind, int m,
                                                            int max_differences = 2) {
  if (m < 1) return core::Status::invalid_argument("identify_power_law_noise: m must be >= 1 (value " + core::to_text(m) + ")");
  std::vector<double> v;
  if (kind == DataKind::kIntegrated) {
    for (std::size_t i = 0; i < samples.size(); i += static_cast<std::size_t>(m)) v.push_back(samples[i]);
  } else {
    const std::size_t nb = samples.size() / static_cast<std::size_t>(m);
    for (std::size_t b = 0; b < nb; ++b) {
      double s = 0.0;
      for (int k = 0; k < m; ++k) s += samples[b * m + k];
      v.push_back(s / m);
    }
  }
  if (v.size() < 30)
    return core::Status::invalid_argument("identify_power_law_noise: " + core::to_text(v.size()) +
                                          " samples at averaging factor m = " + core::to_text(m) + " (need >= 30)");
  v = detail::detrend(v, kind == DataKind::kIntegrated ? 2 : 1);
  PowerLawNoise out;
  for (int d = 0;; ++d) {
    const double r1 = detail::lag1_autocorrelation(v);
    const double delta = r1 / (1.0 + r1);
    if (delta < 0.25 || d >= max_differences) {
      const double add = kind == DataKind::kIntegrated ? 2.0 : 0.0;
      out.differences = d;
      out.delta = delta;
      out.alpha = -2.0 * (delta + d) + add;
      out.alpha_int = static_cast<int>(-std::round(2.0 * delta) - 2.0 * d + add);
      return out;
    }
    std::vector<double> dv(v.size() - 1);
    for (std::size_t i = 0; i + 1 < v.size(); ++i) dv[i] = v[i + 1] - v[i];
    v.swap(dv);
  }
}

}  // namespace iso::imu
