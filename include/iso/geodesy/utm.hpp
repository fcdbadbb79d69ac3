#pragma once
/// \file
/// `Utm`: Universal Transverse Mercator zone on WGS 84 (EPSG:326zz north, EPSG:327zz south):
/// transverse Mercator with lon0 = -183 deg + 6 deg * zone, k0 = 0.9996, false easting 500 km,
/// false northing 0 (north) or 10'000 km (south).
///
/// Domain (checked, out_of_domain otherwise):
/// - latitude within [-80, 84] deg (beyond: UPS, not provided); a north zone accepts down to
///   -10 deg, a south zone up to +10 deg (negative / > 10'000 km northings near the equator);
/// - |lon - lon0| <= 6 deg: the zone (+-3 deg) plus the adjacent half zones (covers the Norway and
///   Svalbard exceptions). Points farther away belong to another zone.

#include <string>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/detail/format.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/projected_point.hpp"
#include "iso/geodesy/transverse_mercator.hpp"

namespace iso::geodesy {

class Utm {
 public:
  /// Zone 1..60, north or south hemisphere, on `ell` (WGS 84 for EPSG:326zz/327zz).
  static core::Result<Utm> create(int zone, bool north, const Ellipsoid& ell = kWgs84) {
    if (zone < 1 || zone > 60)
      return core::Status::invalid_argument("UTM zone " + core::to_text(zone) + " outside [1, 60]");
    TransverseMercatorParams p;
    p.lon0 = core::deg_to_rad(-183.0 + 6.0 * zone);
    p.k0 = 0.9996;
    p.false_easting = 500000.0;
    p.false_northing = north ? 0.0 : 10000000.0;
    p.max_dlon = core::deg_to_rad(kMaxDlonDeg);
    auto tm = TransverseMercator::create(ell, p);
    if (!tm.ok()) return tm.status();
    return Utm(zone, north, *tm);
  }

  static constexpr double kMaxDlonDeg = 6.0;  ///< domain half-width around the central meridian

  int zone() const noexcept { return zone_; }
  bool north() const noexcept { return north_; }
  const TransverseMercator& projection() const noexcept { return tm_; }
  std::string name() const { return "UTM zone " + core::to_text(zone_) + (north_ ? "N" : "S"); }

  /// Domain of this zone (see the file comment).
  core::Status check(double lat, double lon) const {
    const double lo = north_ ? -10.0 : -80.0, hi = north_ ? 84.0 : 10.0;
    const double slack = 1e-11;  // rad (0.06 mm): inverse round-off at the edge
    if (!std::isfinite(lat) || lat < core::deg_to_rad(lo) - slack || lat > core::deg_to_rad(hi) + slack)
      return core::Status::out_of_domain("latitude " + detail::deg(lat) + " outside [" + detail::num(lo) + ", " +
                                         detail::num(hi) + "] deg of " + name());
    if (core::Status s = tm_.check(lat, lon); !s.ok()) return s.with_context(name());
    return {};
  }

  core::Result<ProjectedPoint> forward(double lat, double lon) const {
    if (core::Status s = check(lat, lon); !s.ok()) return s;
    return tm_.forward(lat, lon);
  }

  core::Result<GeographicPoint> inverse(double easting, double northing) const {
    auto g = tm_.inverse(easting, northing);
    if (!g.ok()) return core::Status(g.status()).with_context(name());
    if (core::Status s = check(g->lat, g->lon); !s.ok())
      return s.with_context("grid point (" + detail::num(easting) + ", " + detail::num(northing) + ") m");
    return g;
  }

 private:
  Utm(int zone, bool north, const TransverseMercator& tm) : zone_(zone), north_(north), tm_(tm) {}
  int zone_;
  bool north_;
  TransverseMercator tm_;
};

}  // namespace iso::geodesy
