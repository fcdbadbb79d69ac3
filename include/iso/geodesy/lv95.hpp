#pragma once
/// \file
/// `Lv95`: Swiss CH1903+ / LV95 (EPSG:2056) from and to WGS 84 geodetic coordinates:
/// WGS 84 (lat, lon, h) -> ECEF -> inverse of `kWgs84FromCh1903Plus` (EPSG:1676, 3-parameter
/// translation, accuracy ~1 m) -> CH1903+ geodetic on Bessel 1841 -> `SwissObliqueMercator` with
/// origin 46 deg 57' 08.66" N, 7 deg 26' 22.50" E (Bern), k0 = 1, E0 = 2'600'000 m, N0 = 1'200'000 m.
///
/// Heights: the datum shift is 3D, so the horizontal result depends (mm-level) on the ellipsoidal
/// height given. `forward` returns the CH1903+ ellipsoidal height (Bessel); `inverse` takes it and
/// returns the WGS 84 ellipsoidal height, so forward and inverse are exact inverses. (PROJ's cs2cs
/// reproduces the same E/N and lat/lon but passes the height through unchanged.) No geoid: LN02 or
/// LHN95 heights need swisstopo's geoid model, which iso does not ship.
///
/// Convergence is given relative to WGS 84 true north (the somerc convergence on Bessel plus the
/// azimuth rotation between the two datums' local frames, < 1e-5 rad); scale is the somerc scale.
///
/// Domain (checked on WGS 84 lat/lon, forward and inverse): the EPSG:2056 area of use
/// (45.82..47.81 N, 5.96..10.49 E) extended by 1 deg: lat in [44.8, 48.8] deg, lon in [4.9, 11.5] deg.
/// Farther away the 3-parameter datum shift is not valid: out_of_domain.

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/detail/format.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/helmert.hpp"
#include "iso/geodesy/local_level.hpp"
#include "iso/geodesy/projected_point.hpp"
#include "iso/geodesy/swiss_oblique_mercator.hpp"

namespace iso::geodesy {

/// LV95 point: E, N [m], CH1903+ ellipsoidal height [m], convergence [rad] and scale.
struct Lv95Point {
  double easting = 0;
  double northing = 0;
  double h_bessel = 0;
  double convergence = 0;
  double scale = 1;
};

class Lv95 {
 public:
  static constexpr double kMinLatDeg = 44.8, kMaxLatDeg = 48.8, kMinLonDeg = 4.9, kMaxLonDeg = 11.5;

  Lv95() : somerc_(*SwissObliqueMercator::create(kBessel1841, params())) {}

  /// The projection parameters of EPSG:2056 (on Bessel 1841).
  static SwissObliqueMercatorParams params() {
    SwissObliqueMercatorParams p;
    p.lat0 = core::deg_to_rad(46.0 + 57.0 / 60.0 + 8.66 / 3600.0);
    p.lon0 = core::deg_to_rad(7.0 + 26.0 / 60.0 + 22.50 / 3600.0);
    p.k0 = 1.0;
    p.false_easting = 2600000.0;
    p.false_northing = 1200000.0;
    return p;
  }
  const SwissObliqueMercator& projection() const noexcept { return somerc_; }

  /// Domain check on WGS 84 (lat, lon) [rad].
  static core::Status check(double lat, double lon) {
    const double la = core::rad_to_deg(lat), lo = core::rad_to_deg(lon);
    if (!std::isfinite(la) || la < kMinLatDeg || la > kMaxLatDeg)
      return core::Status::out_of_domain("latitude " + detail::num(la) + " deg outside the LV95 domain [" +
                                         detail::num(kMinLatDeg) + ", " + detail::num(kMaxLatDeg) + "] deg");
    if (!std::isfinite(lo) || lo < kMinLonDeg || lo > kMaxLonDeg)
      return core::Status::out_of_domain("longitude " + detail::num(lo) + " deg outside the LV95 domain [" +
                                         detail::num(kMinLonDeg) + ", " + detail::num(kMaxLonDeg) + "] deg");
    return {};
  }

  /// WGS 84 (lat, lon [rad], ellipsoidal h [m]) -> LV95.
  core::Result<Lv95Point> forward(const Geodetic<double>& wgs84) const {
    if (core::Status s = check(wgs84.lat, wgs84.lon); !s.ok()) return s;
    auto x = ecef_from_geodetic(kWgs84, wgs84);
    if (!x.ok()) return x.status();
    auto ch = geodetic_from_ecef(kBessel1841, kWgs84FromCh1903Plus.apply_inverse(*x));
    if (!ch.ok()) return ch.status();
    auto p = somerc_.forward(ch->lat, ch->lon);
    if (!p.ok()) return p.status();
    return Lv95Point{p->easting, p->northing, ch->h, p->convergence - datum_azimuth(wgs84, *ch), p->scale};
  }

  /// LV95 (E, N [m], CH1903+ ellipsoidal height [m]) -> WGS 84 (lat, lon [rad], h [m]).
  core::Result<Geodetic<double>> inverse(double easting, double northing, double h_bessel) const {
    if (!std::isfinite(h_bessel))
      return core::Status::out_of_domain("CH1903+ ellipsoidal height " + detail::num(h_bessel) + " m is not finite");
    auto g = somerc_.inverse(easting, northing);
    if (!g.ok()) return g.status();
    auto x = ecef_from_geodetic(kBessel1841, Geodetic<double>{g->lat, g->lon, h_bessel});
    if (!x.ok()) return x.status();
    auto w = geodetic_from_ecef(kWgs84, kWgs84FromCh1903Plus.apply(*x));
    if (!w.ok()) return w.status();
    if (core::Status s = check(w->lat, w->lon); !s.ok())
      return s.with_context("LV95 point (" + detail::num(easting) + ", " + detail::num(northing) + ") m");
    return *w;
  }

 private:
  /// Bessel-frame azimuth of WGS 84 true north (the z-rotation between the two local ENU frames).
  static double datum_azimuth(const Geodetic<double>& wgs84, const Geodetic<double>& ch) {
    const Eigen::Matrix3d r = enu_from_ecef(ch.lat, ch.lon) * enu_from_ecef(wgs84.lat, wgs84.lon).transpose();
    return std::atan2(r(0, 1), r(1, 1));
  }

  SwissObliqueMercator somerc_;
};

}  // namespace iso::geodesy
