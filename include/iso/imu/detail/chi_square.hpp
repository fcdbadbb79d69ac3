#pragma once
// Chi-square quantiles for the Allan-deviation confidence intervals: regularised lower incomplete
// gamma P(a, x) (series for x < a + 1, Lentz continued fraction otherwise) and its inverse by
// safeguarded Newton iteration. chi2_cdf(x; nu) = P(nu/2, x/2). nu may be non-integer (EDF).

#include <algorithm>
#include <cmath>
#include <limits>

namespace iso::imu::detail {

inline double regularized_gamma_p(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double gln = std::lgamma(a);
  if (x < a + 1.0) {
    double ap = a, sum = 1.0 / a, del = sum;
    for (int n = 0; n < 100000; ++n) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-16) break;
    }
    return sum * std::exp(-x + a * std::log(x) - gln);
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return 1.0 - std::exp(-x + a * std::log(x) - gln) * h;
}

inline double chi2_cdf(double x, double nu) { return regularized_gamma_p(0.5 * nu, 0.5 * x); }

/// x with chi2_cdf(x; nu) = p, 0 < p < 1, nu > 0.
inline double chi2_quantile(double p, double nu) {
  // Wilson-Hilferty start, then Newton on the cdf with bisection safeguard.
  const double z = [&] {
    // Acklam-free rational approximation of the normal quantile is not needed: use erfc inversion by
    // bisection (cheap, 60 steps).
    double lo = -40.0, hi = 40.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }();
  const double h = 2.0 / (9.0 * nu);
  double x = std::max(1e-300, nu * std::pow(std::max(1.0 - h + z * std::sqrt(h), 1e-3), 3));
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  const double a = 0.5 * nu, lg = std::lgamma(a);
  for (int it = 0; it < 200; ++it) {
    const double f = chi2_cdf(x, nu) - p;
    if (f < 0) lo = x; else hi = x;
    const double pdf = std::exp((a - 1.0) * std::log(0.5 * x) - 0.5 * x - lg) * 0.5;
    double xn = x - f / pdf;
    if (!(xn > lo && xn < hi) || !std::isfinite(xn)) xn = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * x;
    if (std::abs(xn - x) <= 1e-14 * x) return xn;
    x = xn;
  }
  return x;
}

}  // namespace iso::imu::detail
