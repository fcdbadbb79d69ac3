#pragma once
/// \file
/// `SwissObliqueMercator`: the conformal double projection of swisstopo (Rosenmund 1903; PROJ
/// `somerc`), implemented from the rigorous formulas of swisstopo's "Formulas and constants for
/// the calculation of the Swiss conformal cylindrical projection" on a given ellipsoid. Double-only.
///
/// Constants from the origin (lat0, lon0) and k0:
///   R = k0 a sqrt(1 - e^2) / (1 - e^2 sin^2 lat0),   alpha = sqrt(1 + e^2 cos^4 lat0 / (1 - e^2)),
///   b0 = asin(sin lat0 / alpha),
///   K = asinh(tan b0) - alpha asinh(tan lat0) + alpha e atanh(e sin lat0).
/// Forward: ellipsoid -> Gauss sphere  S = alpha asinh(tan lat) - alpha e atanh(e sin lat) + K,
///   b = atan(sinh S), l = alpha (lon - lon0); rotation to the oblique system
///   lbar = atan2(sin l cos b, sin b0 sin b + cos b0 cos b cos l),
///   bbar = asin(cos b0 sin b - sin b0 cos b cos l) (evaluated as sin(b - b0) + 2 sin b0 cos b sin^2(l/2)); Mercator on the sphere:
///   E = FE + R lbar, N = FN + R atanh(sin bbar).
/// Inverse: the same steps backwards; latitude from b by fixed-point iteration of
///   lat = 2 atan(exp((asinh(tan b) - K) / alpha + e atanh(e sin lat))) - pi/2.
/// Convergence (angle from true north to grid north, clockwise) is the azimuth of the oblique
/// pole on the Gauss sphere: gamma = atan2(sin b0 sin l, cos b0 cos b + sin b0 sin b cos l);
/// point scale k = alpha R cos b / (N(lat) cos lat cos bbar) (= k0 at the origin).
///
/// Domain: |lat| <= 90 deg and |bbar| <= 60 deg (point scale <= 2 k0); datum-specific users (Lv95)
/// restrict it further.

#include <cmath>
#include <string>

#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/detail/format.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/projected_point.hpp"

namespace iso::geodesy {

struct SwissObliqueMercatorParams {
  double lat0 = 0;            ///< latitude of the origin [rad]
  double lon0 = 0;            ///< longitude of the origin [rad]
  double k0 = 1;              ///< scale at the origin
  double false_easting = 0;   ///< [m]
  double false_northing = 0;  ///< [m]
};

class SwissObliqueMercator {
 public:
  static constexpr double kMaxObliqueLatDeg = 60.0;  ///< domain: |bbar| <= 60 deg

  static core::Result<SwissObliqueMercator> create(const Ellipsoid& ell, const SwissObliqueMercatorParams& p) {
    if (!std::isfinite(p.lat0) || std::abs(p.lat0) >= core::kPi<double> / 2)
      return core::Status::invalid_argument("oblique Mercator lat0 = " + detail::deg(p.lat0) + ": must be in (-90, 90) deg");
    if (!std::isfinite(p.k0) || !(p.k0 > 0))
      return core::Status::invalid_argument("oblique Mercator k0 = " + detail::num(p.k0) + ": must be > 0");
    if (!std::isfinite(p.lon0) || !std::isfinite(p.false_easting) || !std::isfinite(p.false_northing))
      return core::Status::invalid_argument("oblique Mercator: lon0, false easting/northing must be finite");
    return SwissObliqueMercator(ell, p);
  }

  const Ellipsoid& ellipsoid() const noexcept { return ell_; }
  const SwissObliqueMercatorParams& params() const noexcept { return p_; }

  /// (lat, lon) [rad] on this projection's ellipsoid -> E, N [m], convergence [rad], scale.
  core::Result<ProjectedPoint> forward(double lat, double lon) const {
    if (!std::isfinite(lat) || std::abs(lat) > core::kPi<double> / 2)
      return core::Status::out_of_domain("latitude " + detail::deg(lat) + " outside [-90, 90] deg");
    if (!std::isfinite(lon)) return core::Status::out_of_domain("longitude " + detail::deg(lon) + " is not finite");
    const double s = alpha_ * std::asinh(std::tan(lat)) - alpha_ * e_ * std::atanh(e_ * std::sin(lat)) + k_;
    const double b = std::atan(std::sinh(s));
    const double l = alpha_ * std::remainder(lon - p_.lon0, 2 * core::kPi<double>);
    const double sb = std::sin(b), cb = std::cos(b), sl = std::sin(l), cl = std::cos(l);
    const double lbar = std::atan2(sl * cb, sb0_ * sb + cb0_ * cb * cl);
    // cos b0 sin b - sin b0 cos b cos l, written without cancellation near the origin.
    const double sh = std::sin(l / 2);
    const double sbbar = std::sin(b - b0_) + 2 * sb0_ * cb * sh * sh;
    if (std::abs(sbbar) > std::sin(core::deg_to_rad(kMaxObliqueLatDeg)))
      return core::Status::out_of_domain("point (" + detail::deg(lat) + ", " + detail::deg(lon) + ") is " +
                                         detail::deg(std::asin(std::min(1.0, std::abs(sbbar)))) +
                                         " from the oblique equator (domain: within " + detail::num(kMaxObliqueLatDeg) + " deg)");
    ProjectedPoint out;
    out.easting = p_.false_easting + r_ * lbar;
    out.northing = p_.false_northing + r_ * std::atanh(sbbar);
    factors(lat, b, l, sbbar, out.convergence, out.scale);
    return out;
  }

  /// E, N [m] -> (lat, lon) [rad] on this projection's ellipsoid, with convergence and scale.
  core::Result<GeographicPoint> inverse(double easting, double northing) const {
    if (!std::isfinite(easting) || !std::isfinite(northing))
      return core::Status::out_of_domain("grid coordinates (" + detail::num(easting) + ", " + detail::num(northing) +
                                         ") m are not finite");
    const double lbar = (easting - p_.false_easting) / r_;
    const double bbar = std::atan(std::sinh((northing - p_.false_northing) / r_));
    if (std::abs(bbar) > core::deg_to_rad(kMaxObliqueLatDeg))
      return core::Status::out_of_domain("grid point (" + detail::num(easting) + ", " + detail::num(northing) + ") m is " +
                                         detail::deg(std::abs(bbar)) + " from the oblique equator (domain: within " +
                                         detail::num(kMaxObliqueLatDeg) + " deg)");
    const double sbb = std::sin(bbar), cbb = std::cos(bbar);
    const double shl = std::sin(lbar / 2);
    const double b = std::asin(std::sin(bbar + b0_) - 2 * sb0_ * cbb * shl * shl);
    const double l = std::atan2(std::sin(lbar) * cbb, cb0_ * cbb * std::cos(lbar) - sb0_ * sbb);
    const double lon = std::remainder(p_.lon0 + l / alpha_, 2 * core::kPi<double>);
    const double q = (std::asinh(std::tan(b)) - k_) / alpha_;
    double lat = b;
    for (int i = 0; i < 30; ++i) {
      const double next = 2 * std::atan(std::exp(q + e_ * std::atanh(e_ * std::sin(lat)))) - core::kPi<double> / 2;
      const double d = next - lat;
      lat = next;
      if (std::abs(d) < 1e-16) break;
    }
    GeographicPoint g{lat, lon, 0, 1};
    factors(lat, b, l, sbb, g.convergence, g.scale);
    return g;
  }

 private:
  SwissObliqueMercator(const Ellipsoid& ell, const SwissObliqueMercatorParams& p) : ell_(ell), p_(p) {
    const double e2 = ell.e2();
    e_ = ell.e();
    const double s0 = std::sin(p.lat0), c0 = std::cos(p.lat0);
    r_ = p.k0 * ell.a() * std::sqrt(1 - e2) / (1 - e2 * s0 * s0);
    alpha_ = std::sqrt(1 + e2 * c0 * c0 * c0 * c0 / (1 - e2));
    b0_ = std::asin(s0 / alpha_);
    sb0_ = std::sin(b0_);
    cb0_ = std::cos(b0_);
    k_ = std::asinh(std::tan(b0_)) - alpha_ * std::asinh(std::tan(p.lat0)) + alpha_ * e_ * std::atanh(e_ * s0);
  }

  void factors(double lat, double b, double l, double sbbar, double& gamma, double& k) const {
    const double sb = std::sin(b), cb = std::cos(b);
    gamma = std::atan2(sb0_ * std::sin(l), cb0_ * cb + sb0_ * sb * std::cos(l));
    const double cbbar = std::sqrt(std::max(0.0, 1 - sbbar * sbbar));
    const double n = ell_.prime_vertical_radius(lat);
    k = alpha_ * r_ * cb / (n * std::cos(lat) * cbbar);
  }

  Ellipsoid ell_;
  SwissObliqueMercatorParams p_;
  double e_ = 0, r_ = 0, alpha_ = 0, b0_ = 0, sb0_ = 0, cb0_ = 1, k_ = 0;
};

}  // namespace iso::geodesy
