#pragma once
/// \file
/// OpenSfM ground control points, `gcp_list.txt` (opensfm.org, "Ground control points"):
///
///   WGS84                                   <- line 1: the projection of the coordinates
///   lon lat alt pixel_x pixel_y image [..]  <- one image observation of a GCP per line
///
/// Projection line: "WGS84" (x = longitude, y = latitude in degrees, z = altitude in metres),
/// "WGS84 UTM <zone><N|S>" (easting, northing, altitude) or a PROJ string (kept verbatim, the
/// coordinates are returned as read). Pixel coordinates: pixels, origin at the top-left corner of
/// the top-left pixel, x right (column), y down (row). Columns after the image name are ignored (as
/// OpenSfM does); blank lines and lines starting with '#' are skipped.
///
/// The format has no GCP identifier: observations with exactly the same three coordinates belong to
/// one GCP (OpenSfM's own grouping). `points` lists them in order of first appearance, named
/// "gcp<k>", with the indices of their observations.
///
/// Errors: parse_error `file:line:column: field 'f': what (value 'v')` for a missing header, a line
/// with fewer than 6 fields, non-numbers, latitudes/longitudes out of range with WGS84, negative or
/// non-finite pixel coordinates.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/detail/text.hpp"

namespace iso::io {

enum class GcpProjection { kWgs84, kUtm, kOther };

struct OpenSfmGcpObservation {
  double x = 0, y = 0, z = 0;  ///< lon_deg, lat_deg, alt_m for WGS84; easting, northing, alt for UTM
  double pixel_x = 0, pixel_y = 0;  ///< pixels, top-left origin, x right, y down
  std::string image;
  int point = -1;  ///< index into OpenSfmGcpList::points
  int line = 0;    ///< source line (for messages)
};

struct OpenSfmGcpPoint {
  std::string id;  ///< "gcp<k>" (the format has no names)
  double x = 0, y = 0, z = 0;
  std::vector<int> observations;  ///< indices into OpenSfmGcpList::observations
};

struct OpenSfmGcpList {
  std::string projection;  ///< header line as written (trimmed)
  GcpProjection kind = GcpProjection::kOther;
  int utm_zone = 0;        ///< 1..60 for kUtm
  bool utm_north = true;
  std::vector<OpenSfmGcpObservation> observations;
  std::vector<OpenSfmGcpPoint> points;
};

/// Parses gcp_list.txt text; `source` names it in messages.
template <class Lazy = void>
core::Result<OpenSfmGcpList> parse_opensfm_gcp_list(std::string_view text, const std::string& source) {
  using core::Field;
  OpenSfmGcpList out;
  bool have_header = false;
  auto err = [&](int line, int col, const std::string& field, std::string_view value, const std::string& what) {
    return core::input_error(source, line, col, field, std::string(value), what).to_status();
  };
  core::Status st = core::for_each_line(text, [&](int n, std::string_view line) -> core::Status {
    const std::vector<Field> f = core::split_fields(line);
    if (f.empty() || f[0].text[0] == '#') return {};
    if (!have_header) {
      have_header = true;
      std::string h;
      for (std::size_t k = 0; k < f.size(); ++k) h += (k ? " " : "") + std::string(f[k].text);
      out.projection = h;
      if (f.size() == 1 && f[0].text == "WGS84") {
        out.kind = GcpProjection::kWgs84;
      } else if (f.size() == 3 && f[0].text == "WGS84" && f[1].text == "UTM") {
        const std::string_view z = f[2].text;
        long long zone = 0;
        const char hemi = z.empty() ? '\0' : z.back();
        if (z.size() < 2 || (hemi != 'N' && hemi != 'S') ||
            !detail::integer(z.substr(0, z.size() - 1), 1, 60, &zone))
          return err(n, f[2].column, "utm_zone", z, "expected a zone 1..60 followed by N or S (e.g. 32N)");
        out.kind = GcpProjection::kUtm;
        out.utm_zone = static_cast<int>(zone);
        out.utm_north = hemi == 'N';
      } else {
        double dummy = 0;
        if (detail::number(f[0].text, &dummy))
          return err(n, f[0].column, "projection", f[0].text,
                     "the first line must name the projection (WGS84, 'WGS84 UTM 32N' or a PROJ string), found a number");
        out.kind = GcpProjection::kOther;
      }
      return {};
    }
    static constexpr const char* kNames[5] = {"x", "y", "z", "pixel_x", "pixel_y"};
    if (f.size() < 6)
      return err(n, f.back().column, "image", "",
                 "expected 6 fields 'x y z pixel_x pixel_y image', found " + core::to_text(f.size()));
    double v[5];
    for (int k = 0; k < 5; ++k)
      if (!detail::number(f[static_cast<std::size_t>(k)].text, &v[k]))
        return err(n, f[static_cast<std::size_t>(k)].column, kNames[k], f[static_cast<std::size_t>(k)].text,
                   "expected a finite number");
    if (out.kind == GcpProjection::kWgs84) {
      if (!(std::abs(v[0]) <= 180.0)) return err(n, f[0].column, "lon_deg", f[0].text, "longitude must be in [-180, 180]");
      if (!(std::abs(v[1]) <= 90.0)) return err(n, f[1].column, "lat_deg", f[1].text, "latitude must be in [-90, 90]");
    }
    if (v[3] < 0 || v[4] < 0)
      return err(n, f[v[3] < 0 ? 3 : 4].column, kNames[v[3] < 0 ? 3 : 4], f[v[3] < 0 ? 3 : 4].text,
                 "pixel coordinates must be >= 0 (origin at the top-left corner)");
    OpenSfmGcpObservation o;
    o.x = v[0];
    o.y = v[1];
    o.z = v[2];
    o.pixel_x = v[3];
    o.pixel_y = v[4];
    o.image = std::string(f[5].text);
    o.line = n;
    int p = -1;
    for (std::size_t k = 0; k < out.points.size(); ++k)
      if (out.points[k].x == o.x && out.points[k].y == o.y && out.points[k].z == o.z) p = static_cast<int>(k);
    if (p < 0) {
      p = static_cast<int>(out.points.size());
      OpenSfmGcpPoint g;
      g.id = "gcp" + core::to_text(p);
      g.x = o.x;
      g.y = o.y;
      g.z = o.z;
      out.points.push_back(g);
    }
    for (int q : out.points[static_cast<std::size_t>(p)].observations)
      if (out.observations[static_cast<std::size_t>(q)].image == o.image)
        return err(n, f[5].column, "image", f[5].text,
                   "this GCP is already measured in this image on line " +
                       core::to_text(out.observations[static_cast<std::size_t>(q)].line));
    o.point = p;
    out.points[static_cast<std::size_t>(p)].observations.push_back(static_cast<int>(out.observations.size()));
    out.observations.push_back(std::move(o));
    return {};
  });
  if (!st.ok()) return st;
  if (!have_header) return err(1, 0, "projection", "", "empty file: expected the projection line (e.g. WGS84)");
  return out;
}

/// Reads gcp_list.txt (see parse_opensfm_gcp_list).
template <class Lazy = void>
core::Result<OpenSfmGcpList> read_opensfm_gcp_list(const std::string& path) {
  auto text = core::read_file(path, "OpenSfM GCP list");
  if (!text.ok()) return text.status();
  return parse_opensfm_gcp_list(*text, path);
}

}  // namespace iso::io
