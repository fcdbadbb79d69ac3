#pragma once
/// \file
/// `LambertConformalConic`: the ellipsoidal Lambert conformal conic projection with one or two
/// standard parallels (EPSG methods 9801/9802; PROJ `lcc`), after Snyder, "Map Projections - A
/// Working Manual" (USGS PP 1395, 1987, eqs 14-1 .. 15-11), with convergence and point scale.
/// Double-only. `lambert93()` gives RGF93 v1 / Lambert-93 (EPSG:2154) on GRS 80.
///
///   m(lat) = cos lat / sqrt(1 - e^2 sin^2 lat),
///   t(lat) = tan(pi/4 - lat/2) / ((1 - e sin lat) / (1 + e sin lat))^(e/2),
///   n = (ln m1 - ln m2) / (ln t1 - ln t2)  (n = sin lat1 when lat1 = lat2),
///   F = m1 / (n t1^n),  rho(lat) = a k0 F t^n,  theta = n (lon - lon0),
///   E = FE + rho sin theta,  N = FN + rho0 - rho cos theta.
/// Convergence gamma = theta (grid north from true north, clockwise), point scale
/// k = rho n / (a m(lat)). Inverse: rho' = sign(n) sqrt(dE^2 + (rho0 - dN)^2),
/// t' = (rho' / (a k0 F))^(1/n), theta' = atan2(sign(n) dE, sign(n) (rho0 - dN)), lon = theta'/n + lon0,
/// lat by fixed-point iteration of lat = pi/2 - 2 atan(t' ((1 - e sin lat) / (1 + e sin lat))^(e/2)).
///
/// Domain: a box in latitude/longitude given at construction (Lambert-93: the EPSG:2154 area of use
/// 41.15..51.56 N, -9.86..10.38 E extended by 3 deg); by default |lat| < 89 deg on the cone's side and
/// |lon - lon0| <= 90 deg.

#include <cmath>
#include <string>

#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/detail/format.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/projected_point.hpp"

namespace iso::geodesy {

struct LambertConformalConicParams {
  double lat0 = 0;            ///< latitude of the false origin [rad]
  double lon0 = 0;            ///< central meridian [rad]
  double lat1 = 0;            ///< first standard parallel [rad]
  double lat2 = 0;            ///< second standard parallel [rad] (= lat1 for the 1SP case)
  double k0 = 1;              ///< scale factor (1 for the 2SP case)
  double false_easting = 0;   ///< [m]
  double false_northing = 0;  ///< [m]
  // Domain box [rad].
  double min_lat = core::deg_to_rad(-89.0);
  double max_lat = core::deg_to_rad(89.0);
  double min_lon = core::deg_to_rad(-180.0);
  double max_lon = core::deg_to_rad(180.0);
  const char* name = "Lambert conformal conic";
};

class LambertConformalConic {
 public:
  static core::Result<LambertConformalConic> create(const Ellipsoid& ell, const LambertConformalConicParams& p) {
    const double lim = core::kPi<double> / 2;
    for (double v : {p.lat0, p.lat1, p.lat2})
      if (!std::isfinite(v) || std::abs(v) >= lim)
        return core::Status::invalid_argument(std::string(p.name) + ": latitude parameter " + detail::deg(v) +
                                              " must be in (-90, 90) deg");
    if (std::abs(p.lat1 + p.lat2) < 1e-10)
      return core::Status::invalid_argument(std::string(p.name) + ": standard parallels " + detail::deg(p.lat1) +
                                            " and " + detail::deg(p.lat2) + " are symmetric about the equator (no cone)");
    if (!std::isfinite(p.k0) || !(p.k0 > 0))
      return core::Status::invalid_argument(std::string(p.name) + ": k0 = " + detail::num(p.k0) + " must be > 0");
    return LambertConformalConic(ell, p);
  }

  /// RGF93 v1 / Lambert-93 (EPSG:2154): GRS 80, standard parallels 44 and 49 deg N, origin 46.5 N 3 E,
  /// FE = 700'000 m, FN = 6'600'000 m. RGF93 is treated as identical to WGS 84 (differences < 1 m,
  /// as PROJ's null transformation).
  static LambertConformalConic lambert93() {
    LambertConformalConicParams p;
    p.lat0 = core::deg_to_rad(46.5);
    p.lon0 = core::deg_to_rad(3.0);
    p.lat1 = core::deg_to_rad(49.0);
    p.lat2 = core::deg_to_rad(44.0);
    p.false_easting = 700000.0;
    p.false_northing = 6600000.0;
    p.min_lat = core::deg_to_rad(41.15 - 3.0);
    p.max_lat = core::deg_to_rad(51.56 + 3.0);
    p.min_lon = core::deg_to_rad(-9.86 - 3.0);
    p.max_lon = core::deg_to_rad(10.38 + 3.0);
    p.name = "Lambert-93";
    return LambertConformalConic(kGrs80, p);
  }

  const Ellipsoid& ellipsoid() const noexcept { return ell_; }
  const LambertConformalConicParams& params() const noexcept { return p_; }
  double cone_constant() const noexcept { return n_; }

  core::Status check(double lat, double lon) const {
    const double slack = 1e-11;  // rad: inverse round-off at the edges
    if (!std::isfinite(lat) || lat < p_.min_lat - slack || lat > p_.max_lat + slack)
      return core::Status::out_of_domain("latitude " + detail::deg(lat) + " outside the " + p_.name + " domain [" +
                                         detail::num(core::rad_to_deg(p_.min_lat)) + ", " +
                                         detail::num(core::rad_to_deg(p_.max_lat)) + "] deg");
    if (!std::isfinite(lon) || lon < p_.min_lon - slack || lon > p_.max_lon + slack)
      return core::Status::out_of_domain("longitude " + detail::deg(lon) + " outside the " + p_.name + " domain [" +
                                         detail::num(core::rad_to_deg(p_.min_lon)) + ", " +
                                         detail::num(core::rad_to_deg(p_.max_lon)) + "] deg");
    return {};
  }

  core::Result<ProjectedPoint> forward(double lat, double lon) const {
    if (core::Status s = check(lat, lon); !s.ok()) return s;
    const double rho = rho_of(lat);
    const double theta = n_ * std::remainder(lon - p_.lon0, 2 * core::kPi<double>);
    ProjectedPoint out;
    out.easting = p_.false_easting + rho * std::sin(theta);
    out.northing = p_.false_northing + rho0_ - rho * std::cos(theta);
    out.convergence = theta;
    out.scale = rho * n_ / (ell_.a() * m_of(lat));
    return out;
  }

  core::Result<GeographicPoint> inverse(double easting, double northing) const {
    if (!std::isfinite(easting) || !std::isfinite(northing))
      return core::Status::out_of_domain("grid coordinates (" + detail::num(easting) + ", " + detail::num(northing) +
                                         ") m are not finite");
    const double de = easting - p_.false_easting, dn = rho0_ - (northing - p_.false_northing);
    const double sgn = n_ > 0 ? 1.0 : -1.0;
    const double rho = sgn * std::hypot(de, dn);
    const double theta = std::atan2(sgn * de, sgn * dn);
    const double lon = std::remainder(p_.lon0 + theta / n_, 2 * core::kPi<double>);
    double lat;
    if (rho == 0) {
      lat = std::copysign(core::kPi<double> / 2, n_);
    } else {
      const double t = std::pow(rho / (ell_.a() * p_.k0 * f_), 1 / n_);
      lat = core::kPi<double> / 2 - 2 * std::atan(t);
      for (int i = 0; i < 30; ++i) {
        const double es = e_ * std::sin(lat);
        const double next = core::kPi<double> / 2 - 2 * std::atan(t * std::pow((1 - es) / (1 + es), e_ / 2));
        const double d = next - lat;
        lat = next;
        if (std::abs(d) < 1e-16) break;
      }
    }
    if (core::Status s = check(lat, lon); !s.ok())
      return s.with_context(std::string(p_.name) + " point (" + detail::num(easting) + ", " + detail::num(northing) + ") m");
    GeographicPoint g{lat, lon, n_ * std::remainder(lon - p_.lon0, 2 * core::kPi<double>), 1};
    g.scale = rho_of(lat) * n_ / (ell_.a() * m_of(lat));
    return g;
  }

 private:
  LambertConformalConic(const Ellipsoid& ell, const LambertConformalConicParams& p) : ell_(ell), p_(p) {
    e_ = ell.e();
    const double m1 = m_of(p.lat1), m2 = m_of(p.lat2);
    const double t1 = t_of(p.lat1), t2 = t_of(p.lat2);
    n_ = std::abs(p.lat1 - p.lat2) < 1e-12 ? std::sin(p.lat1) : (std::log(m1) - std::log(m2)) / (std::log(t1) - std::log(t2));
    f_ = m1 / (n_ * std::pow(t1, n_));
    rho0_ = rho_of(p.lat0);
  }

  double m_of(double lat) const {
    const double s = std::sin(lat);
    return std::cos(lat) / std::sqrt(1 - ell_.e2() * s * s);
  }
  double t_of(double lat) const {
    const double es = e_ * std::sin(lat);
    return std::tan(core::kPi<double> / 4 - lat / 2) / std::pow((1 - es) / (1 + es), e_ / 2);
  }
  double rho_of(double lat) const { return ell_.a() * p_.k0 * f_ * std::pow(t_of(lat), n_); }

  Ellipsoid ell_;
  LambertConformalConicParams p_;
  double e_ = 0, n_ = 0, f_ = 0, rho0_ = 0;
};

}  // namespace iso::geodesy
