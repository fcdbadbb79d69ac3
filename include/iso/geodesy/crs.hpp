#pragma once
/// \file
/// `Crs`: the coordinate reference systems iso reads and writes at its edges (iso_convert, project
/// files), with conversions through WGS 84 geodetic coordinates. Double-only.
///
/// | text                 | coordinates (in this order)                 | notes                               |
/// |----------------------|---------------------------------------------|-------------------------------------|
/// | `EPSG:4326`, `EPSG:4979` | lat, lon [deg], ellipsoidal h [m]       | WGS 84; EPSG axis order lat, lon    |
/// | `EPSG:4978`          | X, Y, Z [m]                                 | WGS 84 ECEF                         |
/// | `EPSG:2056`          | E, N [m], CH1903+ (Bessel) ellipsoidal h [m] | LV95, see `Lv95`                   |
/// | `EPSG:2154`          | E, N [m], ellipsoidal h [m]                 | Lambert-93, RGF93 taken = WGS 84    |
/// | `EPSG:326zz`/`327zz` | E, N [m], ellipsoidal h [m]                 | UTM zone zz (01..60) north / south  |
/// | `local:LAT,LON,H`    | e, n, u [m]                                 | `LocalCartesian` ENU at that origin (deg, deg, m) |
///
/// Heights are ellipsoidal (no geoid). Unknown codes give not_found listing the supported ones;
/// malformed text gives parse_error; coordinates outside a CRS's domain give out_of_domain.

#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/detail/format.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/lambert_conformal_conic.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/geodesy/lv95.hpp"
#include "iso/geodesy/utm.hpp"

namespace iso::geodesy {

enum class CrsKind { kGeographic, kGeocentric, kLv95, kLambert93, kUtm, kLocal };

class Crs {
 public:
  /// The list of accepted texts, for messages and help output.
  static constexpr const char* kSupported =
      "EPSG:4326 (lat lon h), EPSG:4979, EPSG:4978 (ECEF), EPSG:2056 (LV95), EPSG:2154 (Lambert-93), "
      "EPSG:326zz / EPSG:327zz (UTM zone zz north/south, 01..60), local:LAT,LON,H (ENU, origin in deg, deg, m)";

  /// Parse a CRS text (case-insensitive prefix). See the table in the file comment.
  static core::Result<Crs> parse(std::string_view text) {
    const std::string t(core::trim(text));
    if (core::istarts_with(t, "epsg:")) {
      const std::string code = t.substr(5);
      auto parsed = core::parse_int(code, 0);
      if (!parsed || code[0] == '+')
        return core::Status::parse_error("CRS '" + t + "': EPSG code '" + code + "' is not a number (supported: " +
                                         kSupported + ")");
      const int c = *parsed;
      if (c == 4326 || c == 4979) return Crs(CrsKind::kGeographic, "EPSG:" + code, Payload{});
      if (c == 4978) return Crs(CrsKind::kGeocentric, "EPSG:4978", Payload{});
      if (c == 2056) return Crs(CrsKind::kLv95, "EPSG:2056", Payload{Lv95{}});
      if (c == 2154) return Crs(CrsKind::kLambert93, "EPSG:2154", Payload{LambertConformalConic::lambert93()});
      if ((c > 32600 && c <= 32660) || (c > 32700 && c <= 32760)) {
        auto utm = Utm::create(static_cast<int>(c % 100), c < 32700, kWgs84);
        if (!utm.ok()) return utm.status();
        return Crs(CrsKind::kUtm, "EPSG:" + core::to_text(c), Payload{*utm});
      }
      return core::Status::not_found("unknown CRS '" + t + "' (supported: " + kSupported + ")");
    }
    if (core::istarts_with(t, "local:")) {
      double v[3];
      std::string rest = t.substr(6);
      for (int i = 0; i < 3; ++i) {
        const auto comma = rest.find(',');
        const std::string item(core::trim(std::string_view(rest).substr(0, comma)));
        auto parsed = core::parse_double(item);
        if (!parsed)
          return core::Status::parse_error("CRS '" + t + "': origin value " + core::to_text(i + 1) + " '" + item + "': " +
                                           parsed.status().message() + " (expected local:LAT,LON,H in deg, deg, m)");
        v[i] = *parsed;
        if ((comma == std::string::npos) != (i == 2))
          return core::Status::parse_error("CRS '" + t + "': expected exactly three values local:LAT,LON,H");
        rest = comma == std::string::npos ? std::string() : rest.substr(comma + 1);
      }
      auto lc = LocalCartesian::create(kWgs84, geodetic_from_deg(v[0], v[1], v[2]));
      if (!lc.ok()) return core::Status(lc.status()).with_context("CRS '" + t + "'");
      return Crs(CrsKind::kLocal, "local:" + detail::num(v[0]) + "," + detail::num(v[1]) + "," + detail::num(v[2]),
                 Payload{*lc});
    }
    return core::Status::not_found("unknown CRS '" + t + "' (supported: " + kSupported + ")");
  }

  CrsKind kind() const noexcept { return kind_; }
  /// Canonical text ("EPSG:32632", "local:47.3,8.5,400").
  const std::string& name() const noexcept { return name_; }
  /// Axis names and units in input/output order.
  std::string axes() const {
    switch (kind_) {
      case CrsKind::kGeographic: return "lat [deg], lon [deg], h [m]";
      case CrsKind::kGeocentric: return "X [m], Y [m], Z [m]";
      case CrsKind::kLv95: return "E [m], N [m], h CH1903+ ellipsoidal [m]";
      case CrsKind::kLambert93: case CrsKind::kUtm: return "E [m], N [m], h ellipsoidal [m]";
      case CrsKind::kLocal: return "e [m], n [m], u [m]";
    }
    return "";
  }
  /// True when the first two coordinates are angles in degrees.
  bool is_geographic() const noexcept { return kind_ == CrsKind::kGeographic; }

  /// Coordinates in this CRS -> WGS 84 geodetic (lat, lon [rad], h [m]).
  core::Result<Geodetic<double>> to_wgs84(const Eigen::Vector3d& c) const {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(c[i]))
        return core::Status::out_of_domain(name_ + ": coordinate " + core::to_text(i + 1) + " = " + detail::num(c[i]) +
                                           " is not finite");
    switch (kind_) {
      case CrsKind::kGeographic: {
        const Geodetic<double> g = geodetic_from_deg(c[0], c[1], c[2]);
        if (core::Status s = check_geodetic(g.lat, g.lon, g.h); !s.ok()) return s;
        return g;
      }
      case CrsKind::kGeocentric: return geodetic_from_ecef(kWgs84, c);
      case CrsKind::kLv95: return std::get<Lv95>(payload_).inverse(c[0], c[1], c[2]);
      case CrsKind::kLambert93: {
        auto g = std::get<LambertConformalConic>(payload_).inverse(c[0], c[1]);
        if (!g.ok()) return g.status();
        return Geodetic<double>{g->lat, g->lon, c[2]};
      }
      case CrsKind::kUtm: {
        auto g = std::get<Utm>(payload_).inverse(c[0], c[1]);
        if (!g.ok()) return g.status();
        return Geodetic<double>{g->lat, g->lon, c[2]};
      }
      case CrsKind::kLocal: return std::get<LocalCartesian>(payload_).geodetic_from_local(c);
    }
    return core::Status::unsupported(name_);
  }

  /// WGS 84 geodetic (lat, lon [rad], h [m]) -> coordinates in this CRS.
  core::Result<Eigen::Vector3d> from_wgs84(const Geodetic<double>& g) const {
    if (core::Status s = check_geodetic(g.lat, g.lon, g.h); !s.ok()) return s;
    switch (kind_) {
      case CrsKind::kGeographic:
        return Eigen::Vector3d(core::rad_to_deg(g.lat), core::rad_to_deg(std::remainder(g.lon, 2 * core::kPi<double>)), g.h);
      case CrsKind::kGeocentric: return ecef_from_geodetic(kWgs84, g);
      case CrsKind::kLv95: {
        auto p = std::get<Lv95>(payload_).forward(g);
        if (!p.ok()) return p.status();
        return Eigen::Vector3d(p->easting, p->northing, p->h_bessel);
      }
      case CrsKind::kLambert93: {
        auto p = std::get<LambertConformalConic>(payload_).forward(g.lat, g.lon);
        if (!p.ok()) return p.status();
        return Eigen::Vector3d(p->easting, p->northing, g.h);
      }
      case CrsKind::kUtm: {
        auto p = std::get<Utm>(payload_).forward(g.lat, g.lon);
        if (!p.ok()) return p.status();
        return Eigen::Vector3d(p->easting, p->northing, g.h);
      }
      case CrsKind::kLocal: return std::get<LocalCartesian>(payload_).local_from_geodetic(g);
    }
    return core::Status::unsupported(name_);
  }

 private:
  using Payload = std::variant<std::monostate, Lv95, LambertConformalConic, Utm, LocalCartesian>;
  Crs(CrsKind kind, std::string name, Payload payload)
      : kind_(kind), name_(std::move(name)), payload_(std::move(payload)) {}

  CrsKind kind_;
  std::string name_;
  Payload payload_;
};

/// Convert coordinates from one CRS to another through WGS 84 geodetic coordinates.
inline core::Result<Eigen::Vector3d> convert(const Crs& from, const Crs& to, const Eigen::Vector3d& c) {
  auto g = from.to_wgs84(c);
  if (!g.ok()) return g.status();
  return to.from_wgs84(*g);
}

}  // namespace iso::geodesy
