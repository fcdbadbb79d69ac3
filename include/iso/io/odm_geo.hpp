#pragma once
/// \file
/// OpenDroneMap image geolocation file `geo.txt` (ODM 2.0 and later; docs.opendronemap.org/geo/;
/// docs/formats.md, "Drone metadata").
///
///     EPSG:4326
///     DJI_0028.JPG -91.9942096111111 46.84252125 198.609 0 -90 0 0.02 0.04
///
/// - Line 1: the coordinate system of the positions: `EPSG:<code>` (the codes of `geodesy::Crs`:
///   4326, 4979, 4978, 2056, 2154, 326zz, 327zz), `WGS84 UTM <zone>N|S` (= EPSG:326zz / 327zz), or a
///   PROJ string of WGS 84 geographic (`+proj=longlat +datum=WGS84 ...`) or UTM (`+proj=utm
///   +zone=<zone> [+south] +datum=WGS84 ...`; `+ellps=WGS84` is accepted for the datum). Other
///   systems are an error naming line 1 and the text.
/// - Then one image per line, fields separated by blanks:
///   `image_name geo_x geo_y [geo_z] [yaw pitch roll [horizontal_accuracy vertical_accuracy [extras...]]]`.
///   For EPSG:4326 / 4979, geo_x is the **longitude** and geo_y the **latitude** (deg; ODM's x, y
///   order, unlike the EPSG axis order of iso's tables); for projected systems easting, northing (m).
///   geo_z (m) is optional for ODM but required here (the GNSS observation is 3D). yaw, pitch,
///   roll (deg) are optional; ODM uses them only for radiometric calibration and writes 0 when
///   unknown, and its documentation does not define their convention: the caller says what they
///   are (`OdmGeoAngles`; the project key `attitude`: `none` by default, `body` or `gimbal`).
///   The accuracies (m, > 0) are taken as the standard deviations: sigma east = sigma north =
///   horizontal_accuracy, sigma up = vertical_accuracy. Fields after the ninth are ignored (ODM's
///   "extras", e.g. a label). So a line has 4, 7, 9 or more fields; 3 (no height), 5, 6 or 8 are errors.
/// - Blank lines and lines starting with `#` are ignored (iso's leniency; ODM has no comments).
/// - Errors name the file, the line, the field and the value: an unsupported coordinate system, a
///   wrong number of fields, a non-numeric or non-finite number, a latitude/longitude out of range,
///   an accuracy <= 0, a duplicate image.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/crs.hpp"
#include "iso/io/image_geotags.hpp"

namespace iso::io {

/// What the yaw, pitch, roll fields of a geo.txt are (ODM does not say): ignored (read and checked),
/// the vehicle body's yaw/pitch/roll w.r.t. NED, or DJI gimbal angles of the camera.
enum class OdmGeoAngles { kIgnore, kBody, kGimbal };

namespace detail {

/// The CRS text of line 1 of a geo.txt as a geodesy::Crs name; empty with `*why` on failure.
template <class Lazy = void>
std::string odm_geo_crs(std::string_view text, std::string* why) {
  const std::string t(core::trim(text));
  auto known = [&](const std::string& name) -> std::string {
    auto c = geodesy::Crs::parse(name);
    if (!c.ok()) {
      *why = c.status().message();
      return {};
    }
    return c->name();
  };
  if (core::istarts_with(t, "epsg:")) return known(t);
  const std::string supported =
      "supported: EPSG:<code> (" + std::string(geodesy::Crs::kSupported) +
      "), 'WGS84 UTM <zone>N|S', '+proj=longlat +datum=WGS84', '+proj=utm +zone=<zone> [+south] +datum=WGS84'";
  auto utm = [&](int zone, bool south) -> std::string {
    if (zone < 1 || zone > 60) {
      *why = "UTM zone " + core::to_text(zone) + " out of range [1, 60]";
      return {};
    }
    return known(std::string("EPSG:") + (south ? "327" : "326") + (zone < 10 ? "0" : "") + core::to_text(zone));
  };
  if (core::istarts_with(t, "wgs84 utm ")) {
    std::string z(core::trim(std::string_view(t).substr(10)));
    if (z.size() >= 2) {
      const char h = core::ascii_lower(z.back());
      auto zone = core::parse_int(std::string_view(z).substr(0, z.size() - 1));
      if ((h == 'n' || h == 's') && zone) return utm(*zone, h == 's');
    }
    *why = "expected 'WGS84 UTM <zone>N' or 'WGS84 UTM <zone>S' (" + supported + ")";
    return {};
  }
  if (core::istarts_with(t, "+proj=")) {
    std::map<std::string, std::string> kv;
    for (const auto& f : core::split_fields(t)) {
      std::string_view p = f.text;
      if (p.empty() || p[0] != '+') {
        *why = "PROJ parameter '" + std::string(p) + "' does not start with '+'";
        return {};
      }
      p.remove_prefix(1);
      const std::size_t eq = p.find('=');
      kv[core::to_lower(p.substr(0, eq))] = eq == std::string_view::npos ? "" : core::to_lower(p.substr(eq + 1));
    }
    const bool wgs84 = kv.count("datum") ? kv["datum"] == "wgs84" : kv.count("ellps") && kv["ellps"] == "wgs84";
    const std::string proj = kv["proj"];
    if (wgs84 && (proj == "longlat" || proj == "latlong" || proj == "lonlat" || proj == "latlon")) return known("EPSG:4326");
    if (wgs84 && proj == "utm" && kv.count("zone")) {
      auto zone = core::parse_int(kv["zone"]);
      if (zone) return utm(*zone, kv.count("south") > 0);
    }
    *why = "this PROJ string is not a WGS 84 geographic or UTM system (" + supported + ")";
    return {};
  }
  *why = "unknown coordinate system (" + supported + ")";
  return {};
}

}  // namespace detail

/// Parses a geo.txt text; `source` names it in messages; `angles` says what yaw, pitch, roll are.
template <class Lazy = void>
core::Result<ImageGeotags> parse_odm_geo(std::string_view text, const std::string& source,
                                         OdmGeoAngles angles = OdmGeoAngles::kIgnore) {
  ImageGeotags out;
  out.source = source;
  auto err = [&](int line, int col, std::string field, std::string value, std::string msg,
                 core::StatusCode code = core::StatusCode::kParseError) {
    return core::input_error(source, line, col, std::move(field), std::move(value), std::move(msg), code).to_status();
  };
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);
  core::Lines lines(text);
  std::string_view l;
  int crs_line = 0;
  while (lines.next(&l)) {
    const auto t = core::trim(l);
    if (t.empty() || t[0] == '#') continue;
    crs_line = lines.number();
    break;
  }
  if (crs_line == 0) return err(1, 0, "", "", "empty geo.txt: the first line must name the coordinate system (e.g. EPSG:4326)");
  {
    std::string why;
    out.crs = detail::odm_geo_crs(l, &why);
    if (out.crs.empty()) return err(crs_line, 1, "coordinate system", std::string(core::trim(l)), why, core::StatusCode::kNotFound);
  }
  const bool geographic = out.crs == "EPSG:4326" || out.crs == "EPSG:4979";
  static const char* const kNames[] = {"image_name", "geo_x",  "geo_y", "geo_z", "yaw", "pitch",
                                       "roll",       "horizontal_accuracy", "vertical_accuracy"};
  std::map<std::string, int> seen;
  std::vector<core::Field> f;
  while (lines.next(&l)) {
    const auto t = core::trim(l);
    if (t.empty() || t[0] == '#') continue;
    const int n = lines.number();
    core::split_fields(l, &f);
    const std::size_t k = f.size();
    if (k == 3)
      return err(n, 0, "", "", "3 fields: geo_z is missing (iso needs the height of every image; expected "
                               "image_name geo_x geo_y geo_z [yaw pitch roll [horizontal_accuracy vertical_accuracy]])");
    if (k < 4 || k == 5 || k == 6 || k == 8)
      return err(n, 0, "", "", core::to_text(k) + " fields, expected 4, 7, 9 or more (image_name geo_x geo_y geo_z "
                                                   "[yaw pitch roll [horizontal_accuracy vertical_accuracy [extras]]])");
    ImageGeotag g;
    g.line = n;
    g.image = std::string(f[0].text);
    double v[9] = {};
    for (std::size_t i = 1; i < std::min<std::size_t>(k, 9); ++i) {
      double lo = -std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::max();
      const char* range = nullptr;
      if (geographic && i == 1) lo = -180, hi = 180, range = "[-180, 180] deg (geo_x is the longitude)";
      if (geographic && i == 2) lo = -90, hi = 90, range = "[-90, 90] deg (geo_y is the latitude)";
      if (auto s = detail::geotag_number(source, n, f[i].column, kNames[i], f[i].text, &v[i], lo, hi, range); !s.ok())
        return s;
      if (i >= 7 && !(v[i] > 0))
        return err(n, f[i].column, kNames[i], std::string(f[i].text), "must be > 0 (a standard deviation)",
                   core::StatusCode::kInvalidArgument);
    }
    g.position = geographic ? Eigen::Vector3d(v[2], v[1], v[3]) : Eigen::Vector3d(v[1], v[2], v[3]);
    if (k >= 9) g.sigma_enu_m = Eigen::Vector3d(v[7], v[7], v[8]);
    if (k >= 7 && angles != OdmGeoAngles::kIgnore) {
      const Eigen::Vector3d ypr = Eigen::Vector3d(v[4], v[5], v[6]) * core::deg_to_rad(1.0);
      if (angles == OdmGeoAngles::kBody) g.has_body = true, g.body_ypr_rad = ypr;
      else g.has_gimbal = true, g.gimbal_ypr_rad = ypr;
    }
    auto [it, inserted] = seen.emplace(g.image, n);
    if (!inserted)
      return err(n, f[0].column, "image_name", g.image, "duplicate image (first on line " + core::to_text(it->second) + ")",
                 core::StatusCode::kInvalidArgument);
    out.images.push_back(std::move(g));
  }
  return out;
}

/// Reads a geo.txt file (the source in messages is the path as given).
template <class Lazy = void>
core::Result<ImageGeotags> read_odm_geo(const std::filesystem::path& file, OdmGeoAngles angles = OdmGeoAngles::kIgnore) {
  auto text = core::read_file(file);
  if (!text.ok()) return text.status();
  return parse_odm_geo(*text, file.string(), angles);
}

}  // namespace iso::io
