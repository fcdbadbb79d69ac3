#pragma once
/// \file
/// Noise identification on an Allan deviation curve (IEEE Std 952-1997 Annex C; El-Sheimy, Hou and
/// Niu 2008) for a gyro (rate in rad/s) or accelerometer (m/s^2):
///
/// - angle (velocity) random walk N: on the slope -1/2, sigma(tau) = N / sqrt(tau), read at tau = 1 s:
///   N = exp(mean(ln sigma_i + ln(tau_i)/2)) over the first contiguous run of points whose local
///   log-log slope is within `slope_tolerance` of -1/2 [rad/sqrt(s) = (rad/s)/sqrt(Hz)];
/// - bias instability B: at the minimum of the curve, sigma_min = sqrt(2 ln 2 / pi) B = 0.664 B [rad/s];
/// - rate random walk K: on the slope +1/2, sigma(tau) = K sqrt(tau / 3), read at tau = 3 s:
///   K = exp(mean(ln sigma_i - ln(tau_i / 3)/2)) over the points after the minimum within the
///   tolerance of +1/2 [rad/s/sqrt(s)];
/// - first-order Gauss-Markov fit: sigma^2(tau) = N^2/tau + (2 s^2 T_c / tau) [1 - T_c/(2 tau)
///   (3 - 4 e^{-tau/T_c} + e^{-2 tau/T_c})] + K^2 tau / 3 with the steady-state sigma s and
///   correlation time T_c, fitted by relative least squares on the variances (linear and
///   non-negative in N^2, s^2, K^2 for each T_c; grid + golden-section search on ln T_c). For
///   tau << T_c the GM term is a rate random walk with K^2 = 2 s^2 / T_c.
///
/// The local slope at point i is the central log-log difference of its neighbours.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/imu/allan_variance.hpp"

namespace iso::imu {

struct NoiseIdentificationOptions {
  double slope_tolerance = 0.1;  ///< |local slope - (-1/2 or +1/2)| accepted
};

/// Identified coefficients (units of the analysed rate: rad/s for gyros, m/s^2 for accelerometers).
struct NoiseCoefficients {
  double angle_random_walk = 0.0;      ///< N [unit sqrt(s)], i.e. rad/sqrt(s) for a gyro
  double arw_tau_min_s = 0.0, arw_tau_max_s = 0.0;  ///< taus used for N
  int arw_points = 0;
  double bias_instability = 0.0;       ///< B = sigma_min / 0.664 [unit]
  double bias_instability_tau_s = 0.0; ///< tau of the minimum
  bool bias_instability_is_bound = false;  ///< minimum at the last tau: B is an upper bound
  double rate_random_walk = 0.0;       ///< K [unit / sqrt(s)]; 0 when no +1/2 slope is present
  int rrw_points = 0;
  double gm_white_noise = 0.0;         ///< N of the Gauss-Markov fit [unit sqrt(s)]
  double gm_sigma = 0.0;               ///< steady-state sigma of the GM process [unit]
  double gm_correlation_time_s = 0.0;  ///< T_c [s]
  double gm_rate_random_walk = 0.0;    ///< K of the fit [unit / sqrt(s)]
  double gm_fit_rms = 0.0;             ///< RMS of the relative variance residuals of the GM fit
};

/// sqrt(2 ln 2 / pi): ratio of the Allan deviation minimum to the bias instability B.
inline constexpr double kBiasInstabilityFactor = 0.6642824702679601;

/// Allan variance of white noise (N) plus a first-order Gauss-Markov process (sigma s, T_c) at tau.
template <class Lazy = void>
double gauss_markov_allan_variance(double tau, double white_n, double sigma, double tc) {
  const double x = tau / tc;
  double gm;
  if (x < 1e-3) {
    gm = 2.0 * sigma * sigma * (x / 3.0 - x * x / 4.0);  // series: rate random walk with K^2 = 2 s^2 / T_c
  } else {
    gm = (2.0 * sigma * sigma / x) * (1.0 - (3.0 - 4.0 * std::exp(-x) + std::exp(-2.0 * x)) / (2.0 * x));
  }
  return white_n * white_n / tau + gm;
}

namespace detail {
// Relative LS of var_i ~ a / tau_i + b g_i(T_c) + k tau_i / 3 with a, b, k >= 0 for a fixed T_c
// (active set by enumeration of the 7 non-empty subsets); returns the cost.
template <class Lazy = void>
double gm_fit_fixed_tc(const std::vector<AllanPoint>& c, double tc, double& a, double& b, double& k) {
  const int n = static_cast<int>(c.size());
  Eigen::MatrixXd F(n, 3);
  for (int i = 0; i < n; ++i) {
    const double v = c[i].deviation * c[i].deviation;
    F(i, 0) = 1.0 / c[i].tau_s / v;
    F(i, 1) = gauss_markov_allan_variance(c[i].tau_s, 0.0, 1.0, tc) / v;
    F(i, 2) = c[i].tau_s / 3.0 / v;
  }
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_x = Eigen::Vector3d::Zero();
  for (int mask = 1; mask < 8; ++mask) {
    std::vector<int> cols;
    for (int j = 0; j < 3; ++j) if (mask & (1 << j)) cols.push_back(j);
    Eigen::MatrixXd A(n, static_cast<int>(cols.size()));
    for (std::size_t j = 0; j < cols.size(); ++j) A.col(static_cast<int>(j)) = F.col(cols[j]);
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(ones);
    if (!x.allFinite() || (x.array() < 0.0).any()) continue;
    const double cost = (A * x - ones).squaredNorm();
    if (cost < best) {
      best = cost;
      best_x.setZero();
      for (std::size_t j = 0; j < cols.size(); ++j) best_x(cols[j]) = x(static_cast<int>(j));
    }
  }
  a = best_x(0);
  b = best_x(1);
  k = best_x(2);
  return best;
}
}  // namespace detail

/// Identify N, B, K and the Gauss-Markov parameters from an Allan deviation curve (increasing tau,
/// at least 5 points). Errors: too few points, non-positive/non-finite deviation or tau (index
/// named), tau not increasing, or no point on the -1/2 slope (no angle random walk visible: the
/// record starts above the white-noise region).
template <class Lazy = void>
core::Result<NoiseCoefficients> identify_noise(const std::vector<AllanPoint>& c,
                                                      const NoiseIdentificationOptions& opt = {}) {
  if (c.size() < 5)
    return core::Status::invalid_argument("identify_noise: " + core::to_text(c.size()) +
                                          " Allan points (need at least 5)");
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!(c[i].deviation > 0.0) || !std::isfinite(c[i].deviation) || !(c[i].tau_s > 0.0) || !std::isfinite(c[i].tau_s))
      return core::Status::invalid_argument("identify_noise: point " + core::to_text(i) + " has tau " +
                                            core::to_text(c[i].tau_s) + " s, deviation " +
                                            core::to_text(c[i].deviation) + " (both must be positive)");
    if (i > 0 && !(c[i].tau_s > c[i - 1].tau_s))
      return core::Status::invalid_argument("identify_noise: tau not increasing at point " + core::to_text(i));
  }
  const std::size_t n = c.size();
  std::vector<double> lt(n), ls(n), slope(n);
  for (std::size_t i = 0; i < n; ++i) {
    lt[i] = std::log(c[i].tau_s);
    ls[i] = std::log(c[i].deviation);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    slope[i] = (ls[b] - ls[a]) / (lt[b] - lt[a]);
  }
  NoiseCoefficients out;
  // Bias instability: global minimum.
  const std::size_t imin = static_cast<std::size_t>(
      std::min_element(c.begin(), c.end(), [](const AllanPoint& x, const AllanPoint& y) { return x.deviation < y.deviation; }) -
      c.begin());
  out.bias_instability = c[imin].deviation / kBiasInstabilityFactor;
  out.bias_instability_tau_s = c[imin].tau_s;
  out.bias_instability_is_bound = imin + 1 == n;
  // ARW: the first contiguous run of points on the -1/2 slope before the minimum (a later run, e.g.
  // a Gauss-Markov process beyond its correlation time, is not white rate noise of the sensor).
  double sum = 0.0;
  for (std::size_t i = 0; i <= imin; ++i) {
    if (std::abs(slope[i] + 0.5) <= opt.slope_tolerance) {
      sum += ls[i] + 0.5 * lt[i];
      if (out.arw_points == 0) out.arw_tau_min_s = c[i].tau_s;
      out.arw_tau_max_s = c[i].tau_s;
      ++out.arw_points;
    } else if (out.arw_points > 0) {
      break;
    }
  }
  if (out.arw_points == 0)
    return core::Status::not_found("identify_noise: no point on the -1/2 slope (angle random walk) before the minimum at tau " +
                                   core::to_text(c[imin].tau_s) + " s; slopes start at " + core::to_text(slope[0]));
  out.angle_random_walk = std::exp(sum / out.arw_points);
  // RRW: +1/2 slope after the minimum.
  sum = 0.0;
  for (std::size_t i = imin; i < n; ++i) {
    if (std::abs(slope[i] - 0.5) <= opt.slope_tolerance) {
      sum += ls[i] - 0.5 * (lt[i] - std::log(3.0));
      ++out.rrw_points;
    }
  }
  if (out.rrw_points > 0) out.rate_random_walk = std::exp(sum / out.rrw_points);
  // Gauss-Markov fit: golden-section search on ln T_c over [tau_1 / 10, 10 tau_n].
  double lo = std::log(c.front().tau_s / 10.0), hi = std::log(c.back().tau_s * 10.0);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = 0, b = 0, k = 0;
  // coarse grid first (the cost may have several local minima)
  double best = 1e300, best_l = lo;
  for (int step = 0; step <= 60; ++step) {
    const double l = lo + (hi - lo) * step / 60.0;
    const double cost = detail::gm_fit_fixed_tc(c, std::exp(l), a, b, k);
    if (cost < best) { best = cost; best_l = l; }
  }
  double x0 = best_l - (hi - lo) / 60.0, x1 = best_l + (hi - lo) / 60.0;
  double m1 = x1 - g * (x1 - x0), m2 = x0 + g * (x1 - x0);
  double f1 = detail::gm_fit_fixed_tc(c, std::exp(m1), a, b, k), f2 = detail::gm_fit_fixed_tc(c, std::exp(m2), a, b, k);
  for (int it = 0; it < 80; ++it) {
    if (f1 < f2) { x1 = m2; m2 = m1; f2 = f1; m1 = x1 - g * (x1 - x0); f1 = detail::gm_fit_fixed_tc(c, std::exp(m1), a, b, k); }
    else { x0 = m1; m1 = m2; f1 = f2; m2 = x0 + g * (x1 - x0); f2 = detail::gm_fit_fixed_tc(c, std::exp(m2), a, b, k); }
  }
  const double tc = std::exp(0.5 * (x0 + x1));
  const double cost = detail::gm_fit_fixed_tc(c, tc, a, b, k);
  out.gm_white_noise = std::sqrt(a);
  out.gm_sigma = std::sqrt(b);
  out.gm_correlation_time_s = tc;
  out.gm_rate_random_walk = std::sqrt(k);
  out.gm_fit_rms = std::sqrt(cost / static_cast<double>(n));
  return out;
}

}  // namespace iso::imu
