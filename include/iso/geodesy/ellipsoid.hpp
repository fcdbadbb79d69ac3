#pragma once
/// \file
/// `Ellipsoid`: a rotational (oblate) reference ellipsoid given by its semi-major axis a [m] and
/// flattening f = (a - b) / a, with the derived constants every geodetic formula needs.

#include <cmath>
#include <string>

#include "iso/core/status.hpp"
#include "iso/geodesy/detail/format.hpp"

namespace iso::geodesy {

/// Reference ellipsoid (a, f). Derived: b = a (1 - f), e^2 = f (2 - f), e'^2 = e^2 / (1 - e^2),
/// third flattening n = f / (2 - f). Immutable; the named constants kWgs84, kGrs80 and
/// kBessel1841 are constexpr. User-defined ellipsoids come from `create` (validated).
class Ellipsoid {
 public:
  /// Validated user ellipsoid: a finite and > 0 [m], f finite in [0, 1) (f = 0 is a sphere).
  static core::Result<Ellipsoid> create(double a, double f) {
    if (!std::isfinite(a) || !(a > 0.0))
      return core::Status::invalid_argument("ellipsoid semi-major axis a = " + detail::num(a) +
                                            " m: must be finite and > 0");
    if (!std::isfinite(f) || f < 0.0 || f >= 1.0)
      return core::Status::invalid_argument("ellipsoid flattening f = " + detail::num(f) +
                                            ": must be in [0, 1)");
    return Ellipsoid(a, f);
  }
  /// Validated user ellipsoid from a and the inverse flattening 1/f (> 1; 0 or inf means a sphere).
  static core::Result<Ellipsoid> from_inverse_flattening(double a, double inverse_f) {
    if (inverse_f == 0.0 || std::isinf(inverse_f)) return create(a, 0.0);
    if (!std::isfinite(inverse_f) || !(inverse_f > 1.0))
      return core::Status::invalid_argument("ellipsoid inverse flattening 1/f = " +
                                            detail::num(inverse_f) + ": must be > 1 (or 0 for a sphere)");
    return create(a, 1.0 / inverse_f);
  }

  /// WGS 84 (EPSG:7030): a = 6378137 m, 1/f = 298.257223563.
  static constexpr Ellipsoid wgs84() { return Ellipsoid(6378137.0, 1.0 / 298.257223563); }
  /// GRS 80 (EPSG:7019), used by ETRS89 and RGF93: a = 6378137 m, 1/f = 298.257222101.
  static constexpr Ellipsoid grs80() { return Ellipsoid(6378137.0, 1.0 / 298.257222101); }
  /// Bessel 1841 (EPSG:7004), used by CH1903/CH1903+: a = 6377397.155 m, 1/f = 299.1528128.
  static constexpr Ellipsoid bessel1841() { return Ellipsoid(6377397.155, 1.0 / 299.1528128); }

  constexpr double a() const noexcept { return a_; }      ///< semi-major axis [m]
  constexpr double f() const noexcept { return f_; }      ///< flattening
  constexpr double b() const noexcept { return b_; }      ///< semi-minor axis [m]
  constexpr double e2() const noexcept { return e2_; }    ///< first eccentricity squared
  constexpr double ep2() const noexcept { return ep2_; }  ///< second eccentricity squared
  constexpr double n() const noexcept { return n_; }      ///< third flattening (a - b) / (a + b)
  double e() const noexcept { return std::sqrt(e2_); }    ///< first eccentricity

  /// Prime-vertical radius of curvature N(lat) = a / sqrt(1 - e^2 sin^2 lat) [m]; T any scalar.
  template <class T>
  T prime_vertical_radius(const T& lat) const {
    using std::sin;
    using std::sqrt;
    const T s = sin(lat);
    return a_ / sqrt(1.0 - e2_ * s * s);
  }
  /// Meridian radius of curvature M(lat) = a (1 - e^2) / (1 - e^2 sin^2 lat)^(3/2) [m].
  template <class T>
  T meridian_radius(const T& lat) const {
    using std::sin;
    using std::sqrt;
    const T s = sin(lat);
    const T w2 = 1.0 - e2_ * s * s;
    return a_ * (1.0 - e2_) / (w2 * sqrt(w2));
  }

  friend constexpr bool operator==(const Ellipsoid& x, const Ellipsoid& y) noexcept {
    return x.a_ == y.a_ && x.f_ == y.f_;
  }
  friend constexpr bool operator!=(const Ellipsoid& x, const Ellipsoid& y) noexcept { return !(x == y); }

 private:
  constexpr Ellipsoid(double a, double f) noexcept
      : a_(a), f_(f), b_(a * (1.0 - f)), e2_(f * (2.0 - f)), ep2_(f * (2.0 - f) / ((1.0 - f) * (1.0 - f))),
        n_(f / (2.0 - f)) {}

  double a_, f_, b_, e2_, ep2_, n_;
};

inline constexpr Ellipsoid kWgs84 = Ellipsoid::wgs84();            ///< WGS 84
inline constexpr Ellipsoid kGrs80 = Ellipsoid::grs80();            ///< GRS 80
inline constexpr Ellipsoid kBessel1841 = Ellipsoid::bessel1841();  ///< Bessel 1841

}  // namespace iso::geodesy
