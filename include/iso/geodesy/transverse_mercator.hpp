#pragma once
/// \file
/// `TransverseMercator`: the ellipsoidal transverse Mercator projection (Gauss-Krueger) by Krueger's
/// series to sixth order in the third flattening n, in the form of Karney (J. Geodesy 85, 2011,
/// eqs 7-36), with meridian convergence and point scale. Double-only (boundary use).
///
/// Forward: conformal latitude tau' = tau sqrt(1 + sigma^2) - sigma sqrt(1 + tau^2) with
/// tau = tan(lat), sigma = sinh(e atanh(e tau / sqrt(1 + tau^2))); Gauss-Schreiber
/// xi' = atan2(tau', cos dlon), eta' = asinh(sin dlon / sqrt(tau'^2 + cos^2 dlon));
/// xi + i eta = xi' + i eta' + sum_j alpha_j sin(2 j (xi' + i eta'));
/// E = FE + k0 A eta, N = FN + k0 A (xi - xi0) with the rectifying radius
/// A = a / (1 + n) (1 + n^2/4 + n^4/64 + n^6/256) and xi0 the value at (lat0, dlon = 0).
/// Inverse: the beta_j series, then Newton iterations for tau (Karney eqs 19-21). Both series are
/// summed by Clenshaw recurrences in complex arithmetic.
///
/// Domain: |lat| <= 90 deg and |lon - lon0| <= `max_dlon` (default 50 deg). Within 4000 km of the
/// central meridian the series error is a few nanometres; it grows farther out, so points beyond
/// max_dlon return out_of_domain.

#include <array>
#include <cmath>
#include <complex>
#include <utility>
#include <string>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/detail/format.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/projected_point.hpp"

namespace iso::geodesy {

/// Parameters of a transverse Mercator projection. Angles in radians.
struct TransverseMercatorParams {
  double lon0 = 0;            ///< central meridian [rad]
  double lat0 = 0;            ///< latitude of origin [rad]
  double k0 = 1;              ///< scale on the central meridian
  double false_easting = 0;   ///< [m]
  double false_northing = 0;  ///< [m]
  double max_dlon = core::deg_to_rad(50.0);  ///< domain: |lon - lon0| <= max_dlon [rad]
};

class TransverseMercator {
 public:
  /// Validated projection: k0 finite > 0, |lat0| < 90 deg, 0 < max_dlon <= 80 deg.
  static core::Result<TransverseMercator> create(const Ellipsoid& ell, const TransverseMercatorParams& p) {
    if (!std::isfinite(p.k0) || !(p.k0 > 0))
      return core::Status::invalid_argument("transverse Mercator scale k0 = " + detail::num(p.k0) + ": must be > 0");
    if (!std::isfinite(p.lat0) || std::abs(p.lat0) >= core::kPi<double> / 2)
      return core::Status::invalid_argument("transverse Mercator lat0 = " + detail::deg(p.lat0) +
                                            ": must be in (-90, 90) deg");
    if (!std::isfinite(p.lon0) || !std::isfinite(p.false_easting) || !std::isfinite(p.false_northing))
      return core::Status::invalid_argument("transverse Mercator: lon0, false easting/northing must be finite");
    if (!(p.max_dlon > 0) || p.max_dlon > core::deg_to_rad(80.0))
      return core::Status::invalid_argument("transverse Mercator max_dlon = " + detail::deg(p.max_dlon) +
                                            ": must be in (0, 80] deg");
    return TransverseMercator(ell, p);
  }

  const Ellipsoid& ellipsoid() const noexcept { return ell_; }
  const TransverseMercatorParams& params() const noexcept { return p_; }

  /// Domain check of a geographic point (rad); the message names the value and the domain.
  core::Status check(double lat, double lon) const {
    if (!std::isfinite(lat) || std::abs(lat) > core::kPi<double> / 2)
      return core::Status::out_of_domain("latitude " + detail::deg(lat) + " outside [-90, 90] deg");
    if (!std::isfinite(lon))
      return core::Status::out_of_domain("longitude " + detail::deg(lon) + " is not finite");
    const double dlon = std::remainder(lon - p_.lon0, 2 * core::kPi<double>);
    if (std::abs(dlon) > p_.max_dlon + 1e-11)  // 0.06 mm slack for inverse round-off at the edge
      return core::Status::out_of_domain("longitude " + detail::deg(lon) + " is " + detail::deg(std::abs(dlon)) +
                                         " from the central meridian " + detail::deg(p_.lon0) +
                                         " (transverse Mercator domain: within " + detail::deg(p_.max_dlon) + ")");
    return {};
  }

  /// (lat, lon) [rad] -> easting, northing [m], convergence [rad], scale.
  core::Result<ProjectedPoint> forward(double lat, double lon) const {
    if (core::Status s = check(lat, lon); !s.ok()) return s;
    const double dlon = std::remainder(lon - p_.lon0, 2 * core::kPi<double>);
    double xi, eta, gamma, k;
    gauss_krueger(lat, dlon, xi, eta, gamma, k);
    ProjectedPoint out;
    out.easting = p_.false_easting + p_.k0 * a1_ * eta;
    out.northing = p_.false_northing + p_.k0 * a1_ * (xi - xi0_);
    out.convergence = gamma;
    out.scale = p_.k0 * k;
    return out;
  }

  /// easting, northing [m] -> (lat, lon) [rad] with convergence and scale at that point.
  core::Result<GeographicPoint> inverse(double easting, double northing) const {
    if (!std::isfinite(easting) || !std::isfinite(northing))
      return core::Status::out_of_domain("grid coordinates (" + detail::num(easting) + ", " + detail::num(northing) +
                                         ") m are not finite");
    const double xi = (northing - p_.false_northing) / (p_.k0 * a1_) + xi0_;
    const double eta = (easting - p_.false_easting) / (p_.k0 * a1_);
    const std::complex<double> zeta_p = std::complex<double>(xi, eta) - sin_series(beta_, std::complex<double>(xi, eta)).first;
    const double xip = zeta_p.real(), etap = zeta_p.imag();
    const double s = std::sinh(etap), c = std::cos(xip);
    const double r = std::hypot(s, c);
    double lat, dlon;
    if (r != 0) {
      dlon = std::atan2(s, c);
      lat = std::atan(tau_from_taup(std::sin(xip) / r));
    } else {  // pole
      dlon = 0;
      lat = std::copysign(core::kPi<double> / 2, xip);
    }
    const double lon = std::remainder(p_.lon0 + dlon, 2 * core::kPi<double>);
    if (core::Status st = check(lat, lon); !st.ok())
      return st.with_context("grid point (" + detail::num(easting) + ", " + detail::num(northing) + ") m");
    double xi2, eta2, gamma, k;
    gauss_krueger(lat, dlon, xi2, eta2, gamma, k);
    return GeographicPoint{lat, lon, gamma, p_.k0 * k};
  }

 private:
  TransverseMercator(const Ellipsoid& ell, const TransverseMercatorParams& p) : ell_(ell), p_(p) {
    const double n = ell.n(), n2 = n * n, n3 = n2 * n, n4 = n3 * n, n5 = n4 * n, n6 = n5 * n;
    a1_ = ell.a() / (1 + n) * (1 + n2 / 4 + n4 / 64 + n6 / 256);
    alpha_ = {n / 2 - 2 * n2 / 3 + 5 * n3 / 16 + 41 * n4 / 180 - 127 * n5 / 288 + 7891 * n6 / 37800,
              13 * n2 / 48 - 3 * n3 / 5 + 557 * n4 / 1440 + 281 * n5 / 630 - 1983433 * n6 / 1935360,
              61 * n3 / 240 - 103 * n4 / 140 + 15061 * n5 / 26880 + 167603 * n6 / 181440,
              49561 * n4 / 161280 - 179 * n5 / 168 + 6601661 * n6 / 7257600,
              34729 * n5 / 80640 - 3418889 * n6 / 1995840,
              212378941 * n6 / 319334400};
    beta_ = {n / 2 - 2 * n2 / 3 + 37 * n3 / 96 - n4 / 360 - 81 * n5 / 512 + 96199 * n6 / 604800,
             n2 / 48 + n3 / 15 - 437 * n4 / 1440 + 46 * n5 / 105 - 1118711 * n6 / 3870720,
             17 * n3 / 480 - 37 * n4 / 840 - 209 * n5 / 4480 + 5569 * n6 / 90720,
             4397 * n4 / 161280 - 11 * n5 / 504 - 830251 * n6 / 7257600,
             4583 * n5 / 161280 - 108847 * n6 / 3991680,
             20648693 * n6 / 638668800};
    e_ = ell.e();
    double eta0, g0, k0;
    xi0_ = 0;
    gauss_krueger(p.lat0, 0.0, xi0_, eta0, g0, k0);
  }

  /// Clenshaw summation of sum_j c_j sin(2 j z) and of its derivative sum_j 2 j c_j cos(2 j z) for
  /// complex z (one complex sin/cos instead of six of each).
  static std::pair<std::complex<double>, std::complex<double>> sin_series(const std::array<double, 6>& c,
                                                                         std::complex<double> z) {
    const std::complex<double> two_z = 2.0 * z;
    const std::complex<double> s2 = std::sin(two_z), c2 = std::cos(two_z);
    const std::complex<double> m = 2.0 * c2;
    std::complex<double> b1 = 0, b2 = 0, d1 = 0, d2 = 0;
    for (int j = 6; j >= 1; --j) {
      const std::complex<double> b0 = c[j - 1] + m * b1 - b2;
      const std::complex<double> d0 = 2.0 * j * c[j - 1] + m * d1 - d2;
      b2 = b1;
      b1 = b0;
      d2 = d1;
      d1 = d0;
    }
    return {s2 * b1, c2 * d1 - d2};
  }

  /// tau' (tangent of the conformal latitude) from tau = tan(lat).
  double taup(double tau) const {
    const double tau1 = std::hypot(1.0, tau);
    const double sig = std::sinh(e_ * std::atanh(e_ * tau / tau1));
    return std::hypot(1.0, sig) * tau - sig * tau1;
  }
  /// Inverse of taup by Newton's method (converges in 2-3 steps).
  double tau_from_taup(double tp) const {
    const double e2m = 1 - ell_.e2();
    double tau = tp / e2m;  // good start for all latitudes
    for (int i = 0; i < 10; ++i) {
      const double tpi = taup(tau);
      const double dtau = (tp - tpi) / std::hypot(1.0, tpi) * (1 + e2m * tau * tau) / (e2m * std::hypot(1.0, tau));
      tau += dtau;
      if (!(std::abs(dtau) >= 1e-15 * std::max(1.0, std::abs(tau)))) break;
    }
    return tau;
  }

  /// Normalised Gauss-Krueger coordinates (xi, eta) (divide-by-A units), convergence and the scale
  /// factor of the unit-k0 projection at (lat, dlon).
  void gauss_krueger(double lat, double dlon, double& xi, double& eta, double& gamma, double& k) const {
    const double cl = std::cos(dlon), sl = std::sin(dlon);
    const double sphi = std::sin(lat);
    // At |lat| = 90 deg, tan() of the double pi/2 is ~1.6e16: finite, and the formulas hold.
    const double tau = std::tan(lat);
    const double tp = taup(tau);
    const double tau1 = std::hypot(1.0, tau);
    const double xip = std::atan2(tp, cl);
    const double etap = std::asinh(sl / std::hypot(tp, cl));
    const std::complex<double> zeta_p(xip, etap);
    const auto [sum, dsum] = sin_series(alpha_, zeta_p);
    xi = xip + sum.real();
    eta = etap + sum.imag();
    // d zeta / d zeta' = 1 + sum 2 j alpha_j cos(2 j zeta') = p - i q.
    const double p = 1.0 + dsum.real(), q = -dsum.imag();
    const double tp1 = std::hypot(1.0, tp);
    const double gamma1 = std::atan2(tp * sl, cl * tp1);  // = atan(tau' tan(dlon) / sqrt(1 + tau'^2))
    const double gamma2 = std::atan2(q, p);
    gamma = gamma1 + gamma2;
    const double k1 = std::sqrt(1 - ell_.e2() * sphi * sphi) * tau1 / std::hypot(tp, cl);
    k = k1 * (a1_ / ell_.a()) * std::hypot(p, q);
  }

  Ellipsoid ell_;
  TransverseMercatorParams p_;
  double a1_ = 0, e_ = 0, xi0_ = 0;
  std::array<double, 6> alpha_{}, beta_{};
};

}  // namespace iso::geodesy
