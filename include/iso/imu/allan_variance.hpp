#pragma once
/// \file
/// Allan variance family for IMU noise analysis (IEEE Std 952, NIST SP 1065), with Stable32's
/// conventions so that results match it digit for digit.
///
/// Let x_0..x_{N-1} be the integrated series (phase; gyro angle in rad) with sample interval tau0;
/// a rate series y_i (gyro rate in rad/s) is integrated first, x_0 = 0, x_{i+1} = x_i + y_i tau0
/// (N = n_rate + 1). For the averaging factor m, tau = m tau0 and the second difference
/// D_i = x_{i+2m} - 2 x_{i+m} + x_i:
/// - non-overlapping (ADEV): AVAR = sum_{k=0}^{K-3} D_{km}^2 / (2 tau^2 (K - 2)) over the
///   K = floor((N-1)/m) + 1 decimated points x_0, x_m, x_2m, ..., i.e. K - 2 = floor((N-1)/m) - 1 terms;
/// - overlapping (OADEV): AVAR = sum_{i=0}^{N-2m-1} D_i^2 / (2 tau^2 (N - 2m)), N - 2m terms;
/// - modified (MDEV): MVAR = sum_{j=0}^{N-3m} (sum_{i=j}^{j+m-1} D_i)^2 / (2 m^2 tau^2 (N - 3m + 1)),
///   N - 3m + 1 terms.
/// Deviations are the square roots, in the unit of the rate (rad/s for gyros). Confidence
/// intervals use the Greenhall-Riley EDF (`equivalent_degrees_of_freedom.hpp`) with the noise
/// exponent identified at each tau by the lag-1 autocorrelation (`power_law_noise.hpp`); where fewer
/// than 30 reduced samples remain (the lag-1 ACF is then unreliable) the exponent of the previous,
/// shorter tau is kept. (Stable32 switches to the B1/R(n) ratio tests there; at these few samples
/// the two choices differ in some cases, changing the bounds, never the deviation.)

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/imu/equivalent_degrees_of_freedom.hpp"
#include "iso/imu/power_law_noise.hpp"

namespace iso::imu {

/// Which estimator.
enum class AllanKind { kNonOverlapping, kOverlapping, kModified };

/// One row of an Allan curve (Stable32 columns AF, Tau, #, Alpha, Min Sigma, Sigma, Max Sigma).
struct AllanPoint {
  int m = 0;                 ///< averaging factor (AF)
  double tau_s = 0.0;        ///< m tau0 [s]
  long num_terms = 0;        ///< number of squared differences (Stable32 "#")
  double deviation = 0.0;    ///< sqrt of the variance [unit of the rate]
  int alpha = 0;             ///< identified noise exponent used for the EDF
  double edf = 0.0;          ///< equivalent degrees of freedom (0 when not computed)
  double min_deviation = 0.0;///< lower confidence bound (0 when not computed)
  double max_deviation = 0.0;///< upper confidence bound (0 when not computed)
};

struct AllanOptions {
  bool confidence_intervals = true;
  double confidence = kOneSigmaConfidence;  ///< 0.683 as in Stable32
};

/// Averaging factors 1, 2, 4, ... up to the Stable32 limit: floor((N-1)/5) for the non-overlapping
/// and floor((N-1)/4) for the overlapping and modified estimators (N phase samples).
inline std::vector<int> octave_averaging_factors(std::size_t num_samples, DataKind kind, AllanKind est) {
  const long n_phase = static_cast<long>(num_samples) + (kind == DataKind::kRate ? 1 : 0);
  const long max_m = (n_phase - 1) / (est == AllanKind::kNonOverlapping ? 5 : 4);
  std::vector<int> out;
  for (long m = 1; m <= max_m; m *= 2) out.push_back(static_cast<int>(m));
  return out;
}

/// Integrate a rate series: x_0 = 0, x_{i+1} = x_i + y_i tau0.
inline std::vector<double> rate_to_integrated(const std::vector<double>& rate, double tau0_s) {
  std::vector<double> x(rate.size() + 1, 0.0);
  for (std::size_t i = 0; i < rate.size(); ++i) x[i + 1] = x[i] + rate[i] * tau0_s;
  return x;
}

namespace detail {
// Variance and number of terms for phase data x at factor m; precondition checked by the caller.
inline double allan_variance_phase(const std::vector<double>& x, int m, double tau0, AllanKind est, long& terms) {
  const long N = static_cast<long>(x.size());
  const double tau = m * tau0;
  double sum = 0.0;
  if (est == AllanKind::kNonOverlapping) {
    const long K = (N - 1) / m + 1;
    terms = K - 2;
    for (long k = 0; k + 2 < K; ++k) {
      const double d = x[(k + 2) * m] - 2.0 * x[(k + 1) * m] + x[k * m];
      sum += d * d;
    }
    return sum / (2.0 * tau * tau * static_cast<double>(terms));
  }
  if (est == AllanKind::kOverlapping) {
    terms = N - 2 * m;
    for (long i = 0; i < terms; ++i) {
      const double d = x[i + 2 * m] - 2.0 * x[i + m] + x[i];
      sum += d * d;
    }
    return sum / (2.0 * tau * tau * static_cast<double>(terms));
  }
  terms = N - 3 * m + 1;
  // Running inner sum S_j = sum_{i=j}^{j+m-1} D_i, restarted every 4096 steps to bound round-off.
  auto D = [&](long i) { return x[i + 2 * m] - 2.0 * x[i + m] + x[i]; };
  double s = 0.0;
  for (long j = 0; j < terms; ++j) {
    if (j % 4096 == 0) {
      s = 0.0;
      for (long i = j; i < j + m; ++i) s += D(i);
    } else {
      s += D(j + m - 1) - D(j - 1);
    }
    sum += s * s;
  }
  return sum / (2.0 * static_cast<double>(m) * m * tau * tau * static_cast<double>(terms));
}
inline long allan_terms(long n_phase, int m, AllanKind est) {
  if (est == AllanKind::kNonOverlapping) return (n_phase - 1) / m - 1;
  if (est == AllanKind::kOverlapping) return n_phase - 2L * m;
  return n_phase - 3L * m + 1;
}
}  // namespace detail

/// Allan deviation curve. `samples` are rates or integrated values (`kind`), `tau0_s` > 0 the
/// sample interval, `factors` the averaging factors (empty = `octave_averaging_factors`).
/// Errors name the value: fewer than 3 samples, non-finite sample (index), tau0 <= 0, m < 1 or an
/// m leaving no term.
inline core::Result<std::vector<AllanPoint>> allan_deviation(const std::vector<double>& samples, double tau0_s,
                                                             DataKind kind, AllanKind est,
                                                             std::vector<int> factors = {},
                                                             const AllanOptions& opt = {}) {
  if (samples.size() < 3)
    return core::Status::invalid_argument("allan_deviation: series too short: " + core::to_text(samples.size()) +
                                          " samples (need at least 3)");
  if (!(tau0_s > 0.0) || !std::isfinite(tau0_s)) {
    std::ostringstream os;
    os << "allan_deviation: sample interval tau0_s must be positive and finite (value " << tau0_s << ")";
    return core::Status::invalid_argument(os.str());
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!std::isfinite(samples[i])) {
      std::ostringstream os;
      os << "allan_deviation: sample " << i << " is not finite (value " << samples[i] << ")";
      return core::Status::invalid_argument(os.str());
    }
  }
  const std::vector<double> x = kind == DataKind::kRate ? rate_to_integrated(samples, tau0_s) : samples;
  const long n_phase = static_cast<long>(x.size());
  if (factors.empty()) factors = octave_averaging_factors(samples.size(), kind, est);
  if (factors.empty())
    return core::Status::invalid_argument("allan_deviation: series too short for any averaging factor (" +
                                          core::to_text(samples.size()) + " samples)");
  std::vector<AllanPoint> out;
  out.reserve(factors.size());
  int last_alpha = 0;
  bool have_alpha = false;
  for (int m : factors) {
    if (m < 1 || detail::allan_terms(n_phase, m, est) < 1) {
      return core::Status::invalid_argument("allan_deviation: averaging factor m = " + core::to_text(m) +
                                            " leaves no term for " + core::to_text(n_phase) +
                                            " integrated samples (valid: 1 <= m and at least one term)");
    }
    AllanPoint p;
    p.m = m;
    p.tau_s = m * tau0_s;
    const double var = detail::allan_variance_phase(x, m, tau0_s, est, p.num_terms);
    p.deviation = std::sqrt(var);
    if (opt.confidence_intervals) {
      auto id = identify_power_law_noise(samples, kind, m, 2);
      if (id.ok()) {
        last_alpha = id->alpha_int;
        have_alpha = true;
      }
      if (have_alpha) {
        p.alpha = std::max(-2, std::min(2, last_alpha));  // Allan-type variances: alpha in [-2, 2]
        auto edf = edf_greenhall(p.alpha, 2, m, n_phase, est != AllanKind::kNonOverlapping, est == AllanKind::kModified);
        if (edf.ok()) {
          p.edf = *edf;
          auto ci = confidence_interval(p.deviation, p.edf, opt.confidence);
          if (ci.ok()) {
            p.min_deviation = ci->min;
            p.max_deviation = ci->max;
          }
        }
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace iso::imu
