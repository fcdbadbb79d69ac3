#pragma once
/// \file
/// senseFly geoinfo: the per-image GNSS position and attitude that a senseFly eBee autopilot writes
/// beside the images (docs/formats.md, "Drone metadata").
///
///     #Rev: sensefly/geoinfo/2
///     fileName	latitude	longitude	altitude_amsl	altitude_wgs84	heading	pitch	roll
///     IMG_2166.JPG	37.5448893000	139.0398406000	216.5906524658	255.8478698730	149.4499511719	5.2157397270	3.9811384678
///
/// - Line 1: `#Rev: sensefly/geoinfo/<revision>`. Line 2: the column names. Then one image per
///   line. Fields are separated by tabs (a trailing tab is allowed), or by blanks when the header
///   has no tab. Blank lines are ignored.
/// - Columns by name, in any order: `fileName`, `latitude`, `longitude` (deg, WGS 84),
///   `altitude_wgs84` (m, ellipsoidal: the height iso uses), `heading`, `pitch`, `roll` (deg) are
///   required; `altitude_amsl` (m above the geoid) is read and checked but not used; other columns
///   are errors (typo protection).
/// - Attitude: the aircraft body (x nose, y right wing, z down) w.r.t. local NED, R_b^NED =
///   Rz(heading) Ry(pitch) Rx(roll): heading clockwise from true (geodetic) north, pitch nose up
///   positive, roll right wing down positive (`ImageGeotag::body_ypr_rad`). Checked on the eBee
///   flight of ISO_DATA_DIR/sensefly_ebee_snowpeak (tests/io/drone_metadata_test.cpp): the headings
///   follow the course from consecutive positions with a crab angle of +12.4 deg on the south-east
///   strips and -10.5 deg on the north-west strips (mean +0.9 deg: true, not magnetic north, whose
///   declination there is about -8 deg; a counter-clockwise heading would differ from the course by
///   up to 180 deg); the mean pitch is +3.2 deg (nose up in level flight); and the relative
///   rotations between the images of two COLMAP reconstructions agree best (mean 9.0 deg, against
///   12.0 deg with the pitch sign flipped and 19.8 deg with the roll sign flipped) with this
///   convention and the camera mounted looking down with the image top toward the nose (the image
///   x axis along the right wing: `system.mounting` [[0,1,0],[1,0,0],[0,0,-1]]).
/// - Errors name the file, the line, the field and the value: a wrong revision line, a missing or
///   unknown column, a wrong number of fields, a non-numeric or non-finite number, latitude outside
///   [-90, 90] or longitude outside [-180, 180], a duplicate image.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/io/image_geotags.hpp"

namespace iso::io {

namespace detail {
/// Fields of a geoinfo line: at tabs (one trailing empty field dropped) or at blanks.
inline std::vector<core::Field> sensefly_fields(std::string_view line, bool tabs) {
  if (!tabs) return core::split_fields(line);
  std::vector<core::Field> out;
  std::size_t b = 0;
  while (true) {
    const std::size_t e = std::min(line.find('\t', b), line.size());
    std::size_t fb = b;
    while (fb < e && core::is_space(line[fb])) ++fb;
    out.push_back({core::trim(line.substr(b, e - b)), static_cast<int>(fb) + 1, static_cast<int>(out.size()) + 1});
    if (e >= line.size()) break;
    b = e + 1;
  }
  if (out.size() > 1 && out.back().text.empty()) out.pop_back();
  return out;
}
}  // namespace detail

/// Parses a senseFly geoinfo text; `source` names it in messages.
template <class Lazy = void>
core::Result<ImageGeotags> parse_sensefly_geoinfo(std::string_view text, const std::string& source) {
  ImageGeotags out;
  out.source = source;
  out.crs = "EPSG:4326";
  auto err = [&](int line, int col, std::string field, std::string value, std::string msg,
                 core::StatusCode code = core::StatusCode::kParseError) {
    return core::input_error(source, line, col, std::move(field), std::move(value), std::move(msg), code).to_status();
  };
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);
  core::Lines lines(text);
  std::string_view l;
  if (!lines.next(&l) || !core::istarts_with(core::trim(l), "#Rev: sensefly/geoinfo/"))
    return err(1, 0, "", std::string(core::trim(l)),
               "not a senseFly geoinfo file: line 1 must be '#Rev: sensefly/geoinfo/<revision>'");
  // Header.
  int header_line = 0;
  while (lines.next(&l)) {
    if (core::trim(l).empty()) continue;
    header_line = lines.number();
    break;
  }
  if (header_line == 0) return err(2, 0, "", "", "no header line (fileName latitude longitude ...)");
  const bool tabs = l.find('\t') != std::string_view::npos;
  static const char* const kNames[] = {"fileName", "latitude", "longitude", "altitude_amsl", "altitude_wgs84",
                                       "heading", "pitch", "roll"};
  const std::string valid = "fileName, latitude, longitude, altitude_amsl (optional), altitude_wgs84, heading, pitch, roll";
  int slot[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
  const auto head = detail::sensefly_fields(l, tabs);
  for (const auto& f : head) {
    int k = -1;
    for (int n = 0; n < 8; ++n)
      if (core::iequals(f.text, kNames[n])) k = n;
    if (k < 0)
      return err(header_line, f.column, "", std::string(f.text), "unknown column in the geoinfo header (valid: " + valid + ")");
    if (slot[k] >= 0) return err(header_line, f.column, "", std::string(f.text), "column appears twice");
    slot[k] = f.index - 1;
  }
  for (int n = 0; n < 8; ++n)
    if (n != 3 && slot[n] < 0)
      return err(header_line, 0, "", "", std::string("missing required column '") + kNames[n] +
                                             "' in the geoinfo header (valid: " + valid + ")");
  std::map<std::string, int> seen;
  while (lines.next(&l)) {
    if (core::trim(l).empty()) continue;
    const int n = lines.number();
    const auto f = detail::sensefly_fields(l, tabs);
    if (f.size() != head.size())
      return err(n, 0, "", "", core::to_text(f.size()) + " fields, expected " + core::to_text(head.size()) + " (" +
                                   (tabs ? "tab" : "blank") + "-separated, as the header on line " +
                                   core::to_text(header_line) + ")");
    ImageGeotag g;
    g.line = n;
    const auto& name = f[static_cast<std::size_t>(slot[0])];
    if (name.text.empty()) return err(n, name.column, "fileName", "", "empty image name");
    g.image = std::string(name.text);
    double v[8] = {};
    for (int k = 1; k < 8; ++k) {
      if (slot[k] < 0) continue;
      const auto& x = f[static_cast<std::size_t>(slot[k])];
      const double lo = k == 1 ? -90.0 : k == 2 ? -180.0 : -std::numeric_limits<double>::max();
      const double hi = k == 1 ? 90.0 : k == 2 ? 180.0 : std::numeric_limits<double>::max();
      if (auto s = detail::geotag_number(source, n, x.column, kNames[k], x.text, &v[k], lo, hi,
                                         k == 1 ? "[-90, 90] deg" : "[-180, 180] deg");
          !s.ok())
        return s;
    }
    g.position = Eigen::Vector3d(v[1], v[2], v[4]);
    g.has_body = true;
    g.body_ypr_rad = Eigen::Vector3d(v[5], v[6], v[7]) * core::deg_to_rad(1.0);
    auto [it, inserted] = seen.emplace(g.image, n);
    if (!inserted)
      return err(n, name.column, "fileName", g.image, "duplicate image (first on line " + core::to_text(it->second) + ")",
                 core::StatusCode::kInvalidArgument);
    out.images.push_back(std::move(g));
  }
  return out;
}

/// Reads a senseFly geoinfo file (the source in messages is the path as given).
template <class Lazy = void>
core::Result<ImageGeotags> read_sensefly_geoinfo(const std::filesystem::path& file) {
  auto text = core::read_file(file);
  if (!text.ok()) return text.status();
  return parse_sensefly_geoinfo(*text, file.string());
}

}  // namespace iso::io
