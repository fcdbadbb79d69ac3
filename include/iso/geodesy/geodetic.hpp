#pragma once
/// \file
/// Geodetic coordinates (latitude, longitude, ellipsoidal height) and their conversion to and from
/// Earth-centred, Earth-fixed (ECEF) Cartesian coordinates on an `Ellipsoid`. Templated on the scalar
/// T (double, float, ceres::Jet): usable inside cost functions.
///
/// Forward (closed form, thesis §2.6.1, frame e of Tab. 2.2), with N = a / sqrt(1 - e^2 sin^2 lat):
///   X = (N + h) cos lat cos lon,  Y = (N + h) cos lat sin lon,  Z = (N (1 - e^2) + h) sin lat.
/// Inverse: Vermeille's closed form (J. Geodesy 76, 2002) refined by one Newton step in extended
/// precision: its result is exact up to the rounding of the double output (< 1e-9 m on x86) for every point
/// farther than 100 km from the Earth's centre, poles and equator included. A full round trip
/// geodetic -> ECEF -> geodetic in double stays below 2e-9 m (2 ulp of a geocentric radius: one
/// double step of an ECEF coordinate or of a latitude in radians is ~1e-9 m on the ground). For autodiff
/// scalars the value is computed in double and the derivatives are propagated through the inverse
/// of the forward Jacobian (exact where the forward Jacobian is regular, i.e. off the poles).
///
/// Heights are ellipsoidal heights. iso never applies a geoid: orthometric heights need a geoid
/// model supplied by the user (h = H + N_geoid).

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>

#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/detail/format.hpp"
#include "iso/geodesy/ellipsoid.hpp"

namespace iso::geodesy {

/// Geodetic coordinates: latitude and longitude in radians, ellipsoidal height in metres.
template <class T>
struct Geodetic {
  T lat{};  ///< geodetic latitude [rad], domain [-pi/2, pi/2]
  T lon{};  ///< longitude [rad], positive east, domain [-2 pi, 2 pi]
  T h{};    ///< ellipsoidal height [m], domain (-1e6, inf)
};

/// Geodetic coordinates from degrees (at the edge): lat_deg, lon_deg [deg], h [m].
inline Geodetic<double> geodetic_from_deg(double lat_deg, double lon_deg, double h) {
  return {core::deg_to_rad(lat_deg), core::deg_to_rad(lon_deg), h};
}

/// Lowest ellipsoidal height accepted [m]: deeper points approach the region around the centre
/// where geodetic coordinates are not unique.
inline constexpr double kMinHeight = -1.0e6;
/// Points closer than this to the Earth's centre [m] have no unique geodetic coordinates
/// (they lie near the evolute of the meridian ellipse); `geodetic_from_ecef` rejects them.
inline constexpr double kMinGeocentricRadius = 1.0e5;

/// Domain check of geodetic coordinates: finite, |lat| <= 90 deg, |lon| <= 360 deg,
/// h > kMinHeight. The message names the offending value and the domain.
template <class T>
core::Status check_geodetic(const T& lat, const T& lon, const T& h) {
  const double la = static_cast<double>(core::value_of(lat));
  const double lo = static_cast<double>(core::value_of(lon));
  const double hh = static_cast<double>(core::value_of(h));
  const double half_pi = core::kPi<double> / 2;
  if (!std::isfinite(la) || la < -half_pi || la > half_pi)
    return core::Status::out_of_domain("latitude " + detail::deg(la) + " outside [-90, 90] deg");
  if (!std::isfinite(lo) || std::abs(lo) > 4 * half_pi)
    return core::Status::out_of_domain("longitude " + detail::deg(lo) + " outside [-360, 360] deg");
  if (!std::isfinite(hh) || !(hh > kMinHeight))
    return core::Status::out_of_domain("ellipsoidal height " + detail::num(hh) + " m outside (" +
                                       detail::num(kMinHeight) + ", inf) m");
  return {};
}

/// ECEF from geodetic: `lat_lon_h` = [lat rad, lon rad, h m] -> `x_in_ecef` = [X, Y, Z] m.
/// Optional `d_x_d_llh`: 3x3 row-major, rows X, Y, Z, columns lat, lon, h:
///   [-(M+h) sin lat cos lon, -(N+h) cos lat sin lon, cos lat cos lon]
///   [-(M+h) sin lat sin lon,  (N+h) cos lat cos lon, cos lat sin lon]
///   [ (M+h) cos lat,          0,                     sin lat        ]   (M meridian radius).
/// Returns out_of_domain (outputs untouched) when `check_geodetic` fails.
template <class T, class J = core::NoJac>
core::Status ecef_from_geodetic(const Ellipsoid& ell, const T* lat_lon_h, T* x_in_ecef, J d_x_d_llh = {}) {
  if (core::Status s = check_geodetic(lat_lon_h[0], lat_lon_h[1], lat_lon_h[2]); !s.ok()) return s;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T sphi = sin(lat_lon_h[0]), cphi = cos(lat_lon_h[0]);
  const T slam = sin(lat_lon_h[1]), clam = cos(lat_lon_h[1]);
  const T& h = lat_lon_h[2];
  const T w2 = 1.0 - ell.e2() * sphi * sphi;
  const T nu = ell.a() / sqrt(w2);  // N
  const T r = (nu + h) * cphi;
  x_in_ecef[0] = r * clam;
  x_in_ecef[1] = r * slam;
  x_in_ecef[2] = (nu * (1.0 - ell.e2()) + h) * sphi;
  if constexpr (core::kWantsJacobian<J>) {
    if (d_x_d_llh == nullptr) return {};
    const T m_plus_h = nu * (1.0 - ell.e2()) / w2 + h;  // M + h
    d_x_d_llh[0] = -m_plus_h * sphi * clam;
    d_x_d_llh[1] = -r * slam;
    d_x_d_llh[2] = cphi * clam;
    d_x_d_llh[3] = -m_plus_h * sphi * slam;
    d_x_d_llh[4] = r * clam;
    d_x_d_llh[5] = cphi * slam;
    d_x_d_llh[6] = m_plus_h * cphi;
    d_x_d_llh[7] = T(0.0);
    d_x_d_llh[8] = sphi;
  }
  return {};
}

namespace detail {
/// Vermeille's closed-form inverse in double, then one Newton step on the latitude and the height
/// evaluated in long double (64-bit mantissa on x86), so that the result is accurate to the rounding
/// of its double output (< 1e-9 m). The Newton step solves the foot-point condition
///   g(lat) = rho sin(lat) - Z cos(lat) - e^2 N(lat) sin(lat) cos(lat) = 0,  g' ~ M + h;
/// then h = rho cos(lat) + Z sin(lat) - a sqrt(1 - e^2 sin^2 lat) (no cancellation in k + e^2 - 1).
/// With a 53-bit long double the accuracy is ~3e-9 m. Precondition: finite, |x| >= kMinGeocentricRadius.
inline void geodetic_from_ecef_vermeille(const Ellipsoid& ell, const double* x, double* llh) {
  const double a = ell.a(), a2 = a * a, e2 = ell.e2(), e4 = e2 * e2;
  const double rho2 = x[0] * x[0] + x[1] * x[1];
  const double rho = std::sqrt(rho2);
  double d, k;
  if (e2 == 0.0) {  // sphere
    k = 1.0;
    d = rho;
  } else {
    const double p = rho2 / a2;
    const double q = (1.0 - e2) / a2 * x[2] * x[2];
    const double r = (p + q - e4) / 6.0;
    const double s = e4 * p * q / (4.0 * r * r * r);
    const double t = std::cbrt(1.0 + s + std::sqrt(s * (2.0 + s)));
    const double u = r * (1.0 + t + 1.0 / t);
    const double v = std::sqrt(u * u + e4 * q);
    const double w = e2 * (u + v - q) / (2.0 * v);
    k = std::sqrt(u + v + w * w) - w;
    d = k * rho / (k + e2);
  }
  const double lat0 = 2.0 * std::atan2(x[2], d + std::sqrt(d * d + x[2] * x[2]));
  llh[1] = (rho == 0.0) ? 0.0 : std::atan2(x[1], x[0]);
  using R = long double;
  const R sp = std::sin(static_cast<R>(lat0)), cp = std::cos(static_cast<R>(lat0));
  const R rl = std::sqrt(static_cast<R>(x[0]) * x[0] + static_cast<R>(x[1]) * x[1]);
  const R z = x[2], al = a, e2l = e2;
  const R w = std::sqrt(1.0L - e2l * sp * sp);
  const R g = rl * sp - z * cp - e2l * (al / w) * sp * cp;
  const R h0 = rl * cp + z * sp - al * w;
  const R dlat = -g / (al * (1.0L - e2l) / (w * w * w) + h0);
  llh[0] = static_cast<double>(static_cast<R>(lat0) + dlat);
  const R sp1 = sp + cp * dlat, cp1 = cp - sp * dlat;  // dlat ~ 1e-15: first order is exact
  llh[2] = static_cast<double>(rl * cp1 + z * sp1 - al * std::sqrt(1.0L - e2l * sp1 * sp1));
}
}  // namespace detail

/// Geodetic from ECEF: `x_in_ecef` [m] -> `lat_lon_h` = [lat rad, lon rad in (-pi, pi], h m].
/// On the polar axis the longitude is 0 (it is undefined there; derivatives w.r.t. it are not
/// finite). Returns out_of_domain for non-finite input and for points closer than
/// kMinGeocentricRadius to the centre.
template <class T>
core::Status geodetic_from_ecef(const Ellipsoid& ell, const T* x_in_ecef, T* lat_lon_h) {
  double x[3];
  for (int i = 0; i < 3; ++i) x[i] = static_cast<double>(core::value_of(x_in_ecef[i]));
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    return core::Status::out_of_domain("ECEF point (" + detail::num(x[0]) + ", " + detail::num(x[1]) + ", " +
                                       detail::num(x[2]) + ") m is not finite");
  const double radius = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  if (radius < kMinGeocentricRadius)
    return core::Status::out_of_domain("ECEF point at " + detail::num(radius) +
                                       " m from the Earth's centre: geodetic coordinates need >= " +
                                       detail::num(kMinGeocentricRadius) + " m");
  double llh[3];
  detail::geodetic_from_ecef_vermeille(ell, x, llh);
  if constexpr (core::kIsJet<T>) {
    // One Newton step in T about the double solution: value unchanged to rounding, derivatives
    // d llh / d x = (d x / d llh)^-1.
    double f[3], jac[9];
    (void)ecef_from_geodetic(ell, llh, f, jac);
    const Eigen::Matrix3d inv = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(jac).inverse();
    for (int i = 0; i < 3; ++i) {
      T acc = T(llh[i]);
      for (int j = 0; j < 3; ++j) acc += inv(i, j) * (x_in_ecef[j] - f[j]);
      lat_lon_h[i] = acc;
    }
  } else {
    for (int i = 0; i < 3; ++i) lat_lon_h[i] = static_cast<T>(llh[i]);
  }
  return {};
}

/// ECEF from geodetic, Eigen form. Result: [X, Y, Z] m or the domain status.
template <class T>
core::Result<Eigen::Matrix<T, 3, 1>> ecef_from_geodetic(const Ellipsoid& ell, const Geodetic<T>& g) {
  const T llh[3] = {g.lat, g.lon, g.h};
  Eigen::Matrix<T, 3, 1> x = Eigen::Matrix<T, 3, 1>::Zero();
  if (core::Status s = ecef_from_geodetic(ell, llh, x.data()); !s.ok()) return s;
  return x;
}

/// Geodetic from ECEF, Eigen form.
template <class T>
core::Result<Geodetic<T>> geodetic_from_ecef(const Ellipsoid& ell, const Eigen::Matrix<T, 3, 1>& x_in_ecef) {
  T llh[3];
  if (core::Status s = geodetic_from_ecef(ell, x_in_ecef.data(), llh); !s.ok()) return s;
  return Geodetic<T>{llh[0], llh[1], llh[2]};
}

}  // namespace iso::geodesy
