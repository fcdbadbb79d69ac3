#pragma once
/// \file
/// Equivalent degrees of freedom (EDF) of Allan-type variances and their chi-square confidence
/// intervals.
///
/// EDF: the general algorithm of C. A. Greenhall and W. J. Riley, "Uncertainty of stability
/// variances based on finite differences", Proc. 35th PTTI (2003), which Stable32 uses. For a
/// power-law noise S_y(f) ~ f^alpha (alpha = 2 white PM, 1 flicker PM, 0 white FM, -1 flicker FM,
/// -2 random-walk FM, -3, -4), differencing order d (2 for Allan and modified Allan variances),
/// averaging factor m, N phase samples, filter factor F (m unmodified, 1 modified) and stride S
/// (1 non-overlapping, m overlapping):
///
///     L = m/F + m d,   M = 1 + floor(S (N - L) / m),   J = min(M, (d + 1) S),   r = M / S
///     1/edf = BasicSum(J, M, S, F) / (M sz(0, F)^2)            when J <= J_max = 100
///     BasicSum = sz(0)^2 + (1 - J/M) sz(J/S)^2 + 2 sum_{j=1}^{J-1} (1 - j/M) sz(j/S)^2
///     sz(t) = sum_k (-1)^k C(2d, d+k) sx(t + k), sx(t) = F^2 [2 sw(t) - sw(t-1/F) - sw(t+1/F)]
///     (sx(t) = sw_{alpha+2}(t) for F = inf), sw(t) = -|t|, t^2 ln|t|, |t|^3, t^4 ln|t|, |t|^5, ...
///     for alpha = 2, 1, 0, -1, -2, ...;
/// with the paper's asymptotic forms 1/edf = (a0 - a1/r)/r (Tables 1-3) when J > J_max.
///
/// Confidence interval (NIST SP 1065 eq 45): for a confidence level p (0.683 = 1 sigma),
///     sigma_min = sigma sqrt(edf / chi2_{(1+p)/2}(edf)),  sigma_max = sigma sqrt(edf / chi2_{(1-p)/2}(edf)).

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/imu/detail/chi_square.hpp"

namespace iso::imu {

/// One-sigma confidence level erf(1/sqrt 2) = 0.682689...
inline constexpr double kOneSigmaConfidence = 0.68268949213708585;

namespace detail {
inline double greenhall_sw(double t, int alpha) {
  const double at = std::abs(t);
  switch (alpha) {
    case 2: return -at;
    case 1: return t == 0.0 ? 0.0 : t * t * std::log(at);
    case 0: return at * at * at;
    case -1: return t == 0.0 ? 0.0 : t * t * t * t * std::log(at);
    case -2: return at * at * at * at * at;
    case -3: return t == 0.0 ? 0.0 : std::pow(t, 6) * std::log(at);
    case -4: return std::pow(at, 7);
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}
inline double greenhall_sx(double t, double F, int alpha) {
  if (std::isinf(F)) return greenhall_sw(t, alpha + 2);
  return F * F * (2.0 * greenhall_sw(t, alpha) - greenhall_sw(t - 1.0 / F, alpha) - greenhall_sw(t + 1.0 / F, alpha));
}
inline double greenhall_sz(double t, double F, int alpha, int d) {
  // Autocorrelation of the d-th difference: binomial coefficients C(2d, d+k) with alternating signs.
  static const double kC[4][4] = {{1, 0, 0, 0}, {2, 1, 0, 0}, {6, 4, 1, 0}, {20, 15, 6, 1}};
  double s = kC[d][0] * greenhall_sx(t, F, alpha);
  double sign = -1.0;
  for (int k = 1; k <= d; ++k, sign = -sign)
    s += sign * kC[d][k] * (greenhall_sx(t - k, F, alpha) + greenhall_sx(t + k, F, alpha));
  return s;
}
inline double greenhall_basic_sum(double J, double M, double S, double F, int alpha, int d) {
  const double s0 = greenhall_sz(0.0, F, alpha, d);
  const double sj = greenhall_sz(J / S, F, alpha, d);
  double sum = s0 * s0 + (1.0 - J / M) * sj * sj;
  for (int j = 1; j < static_cast<int>(J); ++j) {
    const double z = greenhall_sz(j / S, F, alpha, d);
    sum += 2.0 * (1.0 - j / M) * z * z;
  }
  return sum;
}
// Greenhall-Riley Table 1 (modified variances) and Table 2 (unmodified), rows alpha = 2..-4,
// columns d = 1..3: (a0, a1); NaN where alpha + 2d <= 1 (not defined).
inline bool greenhall_table(int table, int alpha, int d, double& a0, double& a1) {
  constexpr double n = std::numeric_limits<double>::quiet_NaN();
  static const double kT1[7][3][2] = {
      {{2.0 / 3, 1.0 / 3}, {7.0 / 9, 1.0 / 2}, {22.0 / 25, 2.0 / 3}}, {{0.840, 0.345}, {0.997, 0.616}, {1.141, 0.843}},
      {{1.079, 0.368}, {1.033, 0.607}, {1.184, 0.848}},             {{n, n}, {1.048, 0.534}, {1.180, 0.816}},
      {{n, n}, {1.302, 0.535}, {1.175, 0.777}},                     {{n, n}, {n, n}, {1.194, 0.703}},
      {{n, n}, {n, n}, {1.489, 0.702}}};
  static const double kT2[7][3][2] = {
      {{3.0 / 2, 1.0 / 2}, {35.0 / 18, 1.0}, {231.0 / 100, 3.0 / 2}}, {{78.6, 25.2}, {790.0, 410.0}, {9950.0, 6520.0}},
      {{2.0 / 3, 1.0 / 6}, {2.0 / 3, 1.0 / 3}, {7.0 / 9, 1.0 / 2}},     {{n, n}, {0.852, 0.375}, {0.997, 0.617}},
      {{n, n}, {1.079, 0.368}, {1.033, 0.607}},                       {{n, n}, {n, n}, {1.053, 0.553}},
      {{n, n}, {n, n}, {1.302, 0.535}}};
  const int row = 2 - alpha, col = d - 1;
  if (row < 0 || row > 6 || col < 0 || col > 2) return false;
  a0 = (table == 1 ? kT1 : kT2)[row][col][0];
  a1 = (table == 1 ? kT1 : kT2)[row][col][1];
  return !std::isnan(a0);
}
}  // namespace detail

/// Greenhall-Riley EDF (see file comment). alpha in [-4, 2] with alpha + 2 d > 1, d in 1..3, m >= 1,
/// n_phase = number of phase samples (frequency samples + 1). Errors name the offending value.
inline core::Result<double> edf_greenhall(int alpha, int d, int m, long n_phase, bool overlapping, bool modified) {
  if (d < 1 || d > 3) return core::Status::invalid_argument("edf_greenhall: d must be 1..3 (value " + core::to_text(d) + ")");
  if (alpha < -4 || alpha > 2 || alpha + 2 * d <= 1)
    return core::Status::out_of_domain("edf_greenhall: noise exponent alpha = " + core::to_text(alpha) +
                                       " outside [-4, 2] or alpha + 2d <= 1 for d = " + core::to_text(d));
  if (m < 1) return core::Status::invalid_argument("edf_greenhall: averaging factor m must be >= 1 (value " + core::to_text(m) + ")");
  const double F = modified ? 1.0 : static_cast<double>(m);
  const double S = overlapping ? static_cast<double>(m) : 1.0;
  const double N = static_cast<double>(n_phase);
  const double L = m / F + static_cast<double>(m) * d;
  if (N < L + 0.0)
    return core::Status::invalid_argument("edf_greenhall: " + core::to_text(n_phase) + " phase samples are fewer than the "
                                          "filter length " + core::to_text(static_cast<long>(L)) + " for m = " + core::to_text(m));
  const double M = 1.0 + std::floor(S * (N - L) / m);
  const double J = std::min(M, (d + 1) * S);
  const double kJmax = 100.0;
  const double r = M / S;
  double inv = 0.0, a0 = 0.0, a1 = 0.0;
  if (modified) {
    if (J <= kJmax) {
      const double z = detail::greenhall_sz(0.0, 1.0, alpha, d);
      inv = detail::greenhall_basic_sum(J, M, S, 1.0, alpha, d) / (z * z * M);
    } else if (r > d + 1 && detail::greenhall_table(1, alpha, d, a0, a1)) {
      inv = (a0 - a1 / r) / r;
    } else {
      const double mp = kJmax / r;
      const double z = detail::greenhall_sz(0.0, 1.0, alpha, d);
      inv = detail::greenhall_basic_sum(kJmax, kJmax, mp, 1.0, alpha, d) / (z * z * kJmax);
    }
  } else if (alpha <= 0) {
    if (J <= kJmax) {
      const double mp = (m * (d + 1) <= kJmax) ? static_cast<double>(m) : std::numeric_limits<double>::infinity();
      const double z = detail::greenhall_sz(0.0, mp, alpha, d);
      inv = detail::greenhall_basic_sum(J, M, S, mp, alpha, d) / (z * z * M);
    } else if (r > d + 1 && detail::greenhall_table(2, alpha, d, a0, a1)) {
      inv = (a0 - a1 / r) / r;
    } else {
      const double mp = kJmax / r, inf = std::numeric_limits<double>::infinity();
      const double z = detail::greenhall_sz(0.0, inf, alpha, d);
      inv = detail::greenhall_basic_sum(kJmax, kJmax, mp, inf, alpha, d) / (z * z * kJmax);
    }
  } else if (alpha == 1) {
    static const double kB[3][2] = {{6.0, 4.0}, {15.23, 12.0}, {47.8, 40.0}};  // Table 3
    const double b0 = kB[d - 1][0], b1 = kB[d - 1][1];
    if (J <= kJmax) {
      const double z = detail::greenhall_sz(0.0, m, 1, d);
      inv = detail::greenhall_basic_sum(J, M, S, m, 1, d) / (z * z * M);
    } else if (r > d + 1 && detail::greenhall_table(2, alpha, d, a0, a1)) {
      const double b = b0 + b1 * std::log(static_cast<double>(m));
      inv = (a0 - a1 / r) / (b * b * r);
    } else {
      const double mp = kJmax / r, b = b0 + b1 * std::log(static_cast<double>(m));
      inv = detail::greenhall_basic_sum(kJmax, kJmax, mp, mp, 1, d) / (b * b * kJmax);
    }
  } else {  // alpha == 2, unmodified
    const double K = std::ceil(r);
    if (K <= d)
      return core::Status::unsupported("edf_greenhall: white PM with an unmodified variance and r = M/S <= d (too few terms)");
    // a0 = C(4d, 2d) / C(2d, d)^2, a1 = d/2
    static const double kA0[4] = {0.0, 6.0 / 4.0, 70.0 / 36.0, 924.0 / 400.0};
    inv = (kA0[d] - 0.5 * d / r) / M;
  }
  if (!(inv > 0.0) || !std::isfinite(inv))
    return core::Status::numerical_failure("edf_greenhall: non-positive 1/edf for alpha " + core::to_text(alpha) +
                                           ", m " + core::to_text(m) + ", N " + core::to_text(n_phase));
  return 1.0 / inv;
}

/// Chi-square confidence interval of a deviation (NIST SP 1065 eq 45).
struct DeviationInterval {
  double min = 0.0;
  double max = 0.0;
};
inline core::Result<DeviationInterval> confidence_interval(double deviation, double edf,
                                                           double confidence = kOneSigmaConfidence) {
  if (!(edf > 0.0) || !std::isfinite(edf))
    return core::Status::invalid_argument("confidence_interval: edf must be positive (value " + core::to_text(edf) + ")");
  if (!(confidence > 0.0 && confidence < 1.0))
    return core::Status::invalid_argument("confidence_interval: confidence must be in (0, 1) (value " +
                                          core::to_text(confidence) + ")");
  const double pl = 0.5 * (1.0 - confidence), ph = 1.0 - pl;
  const double chi_l = detail::chi2_quantile(pl, edf), chi_h = detail::chi2_quantile(ph, edf);
  return DeviationInterval{deviation * std::sqrt(edf / chi_h), deviation * std::sqrt(edf / chi_l)};
}

}  // namespace iso::imu
