#pragma once
/// \file
/// DJI image metadata exported by `exiftool -n -csv` (docs/formats.md, "Drone metadata"):
///
///     exiftool -n -csv -GPSLatitude -GPSLongitude -AbsoluteAltitude -RtkStdLon -RtkStdLat -RtkStdHgt
///              -GimbalYawDegree -GimbalPitchDegree -GimbalRollDegree images/ > dji.csv   (one line)
///
///     SourceFile,GPSLatitude,GPSLongitude,AbsoluteAltitude,GimbalYawDegree,GimbalPitchDegree,GimbalRollDegree
///     images/DJI_0001.JPG,46.5190001,6.5660002,512.337,+90.00,-90.00,+0.00
///
/// - CSV (RFC 4180 as exiftool writes it): the first record names the columns; fields separated by
///   commas; a field in double quotes may hold commas, line breaks and doubled quotes (`""`).
///   Column names are exiftool's tag names, case-insensitive, with an optional group prefix
///   (`XMP:GimbalYawDegree`, from `-G`); columns in any order; other columns are ignored; a column
///   named twice (after the prefix) is an error. Empty fields are "tag not in this image".
/// - `-n` matters: the numbers must be plain (signed decimal degrees, metres), not exiftool's
///   formatted `46 deg 31' 8.40" N`, which is an error naming the field.
/// - `SourceFile` (required): the image path; the image id is its file name without folders
///   (`DJI_0001.JPG`), as in ODM's geo.txt and COLMAP's image names.
/// - Position (required): `GPSLatitude`, `GPSLongitude` (deg, WGS 84, signed: exiftool's composite
///   tags with -n) and a height: `AbsoluteAltitude` (DJI XMP), else `GPSAltitude` (EXIF, signed
///   with -n). iso takes it as the ellipsoidal height h of EPSG:4326; DJI writes orthometric
///   (EGM96) heights on most aircraft, so without a geoid correction the heights are off by the
///   geoid undulation (iso ships no geoid; correct the file or free a GNSS shift).
///   `RelativeAltitude` (above the take-off point) is read and checked but never used as a height.
/// - Sigmas: `RtkStdLon`, `RtkStdLat`, `RtkStdHgt` (m, > 0; DJI RTK aircraft) give sigma east,
///   north, up of that image; without them the project's `observations.gnss.sigma_m`.
/// - Attitude: `GimbalYawDegree`, `GimbalPitchDegree`, `GimbalRollDegree` (the camera, DJI gimbal
///   convention, `camera_ned_from_dji_gimbal`; `ImageGeotag::gimbal_ypr_rad`) and
///   `FlightYawDegree`, `FlightPitchDegree`, `FlightRollDegree` (the aircraft body w.r.t. NED,
///   `ImageGeotag::body_ypr_rad`). Each triple: all three columns or none; in a row, all three
///   values or none.
/// - Errors name the file, the record's first line, the field and the value: a missing required
///   column, an incomplete column group, a wrong number of fields, an unterminated quote, a
///   non-numeric or non-finite number, latitude/longitude out of range, a sigma <= 0, an empty
///   required field, a duplicate image.

#include <array>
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

/// One CSV record: its fields (unquoted), the 1-based line it starts on and each field's line and
/// column.
struct CsvRecord {
  int line = 0;
  std::vector<std::string> fields;
  std::vector<std::pair<int, int>> where;  ///< (line, column) of each field
};

/// Splits CSV text into records (RFC 4180 quoting, CR LF accepted). Blank lines are skipped.
template <class Lazy = void>
core::Result<std::vector<CsvRecord>> split_csv(std::string_view text, const std::string& source) {
  std::vector<CsvRecord> out;
  std::size_t i = 0;
  int line = 1, col = 1;
  while (i < text.size()) {
    // Skip blank lines.
    if (text[i] == '\n' || (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      i += text[i] == '\r' ? 2 : 1;
      ++line, col = 1;
      continue;
    }
    CsvRecord r;
    r.line = line;
    while (true) {  // fields
      std::string f;
      const int fl = line, fc = col;
      if (i < text.size() && text[i] == '"') {
        ++i, ++col;
        bool closed = false;
        while (i < text.size()) {
          const char c = text[i];
          if (c == '"') {
            if (i + 1 < text.size() && text[i + 1] == '"') {
              f += '"';
              i += 2, col += 2;
              continue;
            }
            ++i, ++col;
            closed = true;
            break;
          }
          if (c == '\n') ++line, col = 0;
          f += c;
          ++i, ++col;
        }
        if (!closed)
          return core::input_error(source, fl, fc, "", "", "unterminated quoted field (a '\"' opens it, none closes it)")
              .to_status();
        if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
          return core::input_error(source, line, col, "", std::string(1, text[i]),
                                   "unexpected character after a closing quote (expected ',' or the end of the line)")
              .to_status();
      } else {
        while (i < text.size() && text[i] != ',' && text[i] != '\n' &&
               !(text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
          f += text[i];
          ++i, ++col;
        }
      }
      r.fields.push_back(std::move(f));
      r.where.emplace_back(fl, fc);
      if (i < text.size() && text[i] == ',') {
        ++i, ++col;
        continue;
      }
      break;
    }
    if (i < text.size()) {  // end of line
      i += text[i] == '\r' ? 2 : 1;
      ++line, col = 1;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace detail

/// Parses an exiftool `-n -csv` export of DJI images; `source` names it in messages.
template <class Lazy = void>
core::Result<ImageGeotags> parse_exiftool_dji(std::string_view text, const std::string& source) {
  ImageGeotags out;
  out.source = source;
  out.crs = "EPSG:4326";
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);
  auto records = detail::split_csv(text, source);
  if (!records.ok()) return records.status();
  auto err = [&](int line, int col, std::string field, std::string value, std::string msg,
                 core::StatusCode code = core::StatusCode::kParseError) {
    return core::input_error(source, line, col, std::move(field), std::move(value), std::move(msg), code).to_status();
  };
  if (records->empty()) return err(1, 0, "", "", "empty file: expected a header record SourceFile,GPSLatitude,...");
  enum Col {
    kSource, kLat, kLon, kAbsAlt, kGpsAlt, kRelAlt, kStdLon, kStdLat, kStdHgt,
    kGimbalYaw, kGimbalPitch, kGimbalRoll, kFlightYaw, kFlightPitch, kFlightRoll, kNumCols
  };
  static const std::array<const char*, kNumCols> kNames{
      "SourceFile",      "GPSLatitude",       "GPSLongitude",     "AbsoluteAltitude", "GPSAltitude",
      "RelativeAltitude", "RtkStdLon",        "RtkStdLat",        "RtkStdHgt",        "GimbalYawDegree",
      "GimbalPitchDegree", "GimbalRollDegree", "FlightYawDegree", "FlightPitchDegree", "FlightRollDegree"};
  std::array<int, kNumCols> slot;
  slot.fill(-1);
  const detail::CsvRecord& head = records->front();
  for (std::size_t k = 0; k < head.fields.size(); ++k) {
    std::string_view name = core::trim(head.fields[k]);
    if (const auto colon = name.rfind(':'); colon != std::string_view::npos) name.remove_prefix(colon + 1);
    for (int c = 0; c < kNumCols; ++c)
      if (core::iequals(name, kNames[static_cast<std::size_t>(c)])) {
        if (slot[static_cast<std::size_t>(c)] >= 0)
          return err(head.where[k].first, head.where[k].second, "", head.fields[k],
                     std::string("column '") + kNames[static_cast<std::size_t>(c)] + "' appears twice");
        slot[static_cast<std::size_t>(c)] = static_cast<int>(k);
      }
  }
  auto has = [&](int c) { return slot[static_cast<std::size_t>(c)] >= 0; };
  for (int c : {kSource, kLat, kLon})
    if (!has(c))
      return err(head.line, 0, "", "", std::string("missing required column '") + kNames[static_cast<std::size_t>(c)] +
                                           "' in the exiftool header (export with exiftool -n -csv -GPSLatitude "
                                           "-GPSLongitude -AbsoluteAltitude ...)");
  if (!has(kAbsAlt) && !has(kGpsAlt))
    return err(head.line, 0, "", "", has(kRelAlt)
                                         ? "missing required column 'AbsoluteAltitude' or 'GPSAltitude' (RelativeAltitude "
                                           "is above the take-off point, not a height of the image position)"
                                         : "missing required column 'AbsoluteAltitude' or 'GPSAltitude'");
  for (auto g : {std::array<int, 3>{kStdLon, kStdLat, kStdHgt}, std::array<int, 3>{kGimbalYaw, kGimbalPitch, kGimbalRoll},
                 std::array<int, 3>{kFlightYaw, kFlightPitch, kFlightRoll}}) {
    const int n = int(has(g[0])) + int(has(g[1])) + int(has(g[2]));
    if (n != 0 && n != 3)
      return err(head.line, 0, "", "", std::string("columns ") + kNames[static_cast<std::size_t>(g[0])] + ", " +
                                           kNames[static_cast<std::size_t>(g[1])] + ", " +
                                           kNames[static_cast<std::size_t>(g[2])] + " must all be present or all absent");
  }
  std::map<std::string, int> seen;
  for (std::size_t r = 1; r < records->size(); ++r) {
    const detail::CsvRecord& rec = (*records)[r];
    if (rec.fields.size() != head.fields.size())
      return err(rec.line, 0, "", "", core::to_text(rec.fields.size()) + " fields, expected " +
                                          core::to_text(head.fields.size()) + " (as the header on line " +
                                          core::to_text(head.line) + ")");
    auto field = [&](int c) -> std::string_view { return core::trim(rec.fields[static_cast<std::size_t>(slot[static_cast<std::size_t>(c)])]); };
    auto at = [&](int c) { return rec.where[static_cast<std::size_t>(slot[static_cast<std::size_t>(c)])]; };
    auto present = [&](int c) { return has(c) && !field(c).empty(); };
    auto number = [&](int c, double* v, double lo, double hi, const char* range) -> core::Status {
      if (!present(c))
        return err(at(c).first, at(c).second, kNames[static_cast<std::size_t>(c)], "", "empty field in a required column");
      return detail::geotag_number(source, at(c).first, at(c).second, kNames[static_cast<std::size_t>(c)], field(c), v, lo, hi, range);
    };
    constexpr double kMax = std::numeric_limits<double>::max();
    ImageGeotag g;
    g.line = rec.line;
    const std::string path(field(kSource));
    if (path.empty()) return err(at(kSource).first, at(kSource).second, "SourceFile", "", "empty image path");
    g.image = path.substr(path.find_last_of("/\\") == std::string::npos ? 0 : path.find_last_of("/\\") + 1);
    if (g.image.empty()) return err(at(kSource).first, at(kSource).second, "SourceFile", path, "the path names no file");
    double lat = 0, lon = 0, h = 0;
    if (auto s = number(kLat, &lat, -90, 90, "[-90, 90] deg"); !s.ok()) return s;
    if (auto s = number(kLon, &lon, -180, 180, "[-180, 180] deg"); !s.ok()) return s;
    if (auto s = number(present(kAbsAlt) || !has(kGpsAlt) ? kAbsAlt : kGpsAlt, &h, -kMax, kMax, nullptr); !s.ok()) return s;
    if (present(kRelAlt)) {
      double rel = 0;
      if (auto s = number(kRelAlt, &rel, -kMax, kMax, nullptr); !s.ok()) return s;
    }
    g.position = Eigen::Vector3d(lat, lon, h);
    auto triple = [&](int c0, Eigen::Vector3d* v, bool* got, bool positive) -> core::Status {
      *got = false;
      if (!has(c0)) return {};
      const int n = int(present(c0)) + int(present(c0 + 1)) + int(present(c0 + 2));
      if (n == 0) return {};
      for (int k = 0; k < 3; ++k) {
        if (auto s = number(c0 + k, &(*v)[k], -kMax, kMax, nullptr); !s.ok()) return s;
        if (positive && !((*v)[k] > 0))
          return err(at(c0 + k).first, at(c0 + k).second, kNames[static_cast<std::size_t>(c0 + k)], std::string(field(c0 + k)),
                     "must be > 0 (a standard deviation)", core::StatusCode::kInvalidArgument);
      }
      *got = true;
      return {};
    };
    Eigen::Vector3d std_lon_lat_h;
    bool got = false;
    if (auto s = triple(kStdLon, &std_lon_lat_h, &got, true); !s.ok()) return s;
    if (got) g.sigma_enu_m = std_lon_lat_h;  // lon = east, lat = north, height = up
    if (auto s = triple(kGimbalYaw, &g.gimbal_ypr_rad, &g.has_gimbal, false); !s.ok()) return s;
    if (auto s = triple(kFlightYaw, &g.body_ypr_rad, &g.has_body, false); !s.ok()) return s;
    g.gimbal_ypr_rad *= core::deg_to_rad(1.0);
    g.body_ypr_rad *= core::deg_to_rad(1.0);
    auto [it, inserted] = seen.emplace(g.image, g.line);
    if (!inserted)
      return err(at(kSource).first, at(kSource).second, "SourceFile", path,
                 "duplicate image '" + g.image + "' (first on line " + core::to_text(it->second) + ")",
                 core::StatusCode::kInvalidArgument);
    out.images.push_back(std::move(g));
  }
  return out;
}

/// Reads an exiftool -n -csv export (the source in messages is the path as given).
template <class Lazy = void>
core::Result<ImageGeotags> read_exiftool_dji(const std::filesystem::path& file) {
  auto text = core::read_file(file);
  if (!text.ok()) return text.status();
  return parse_exiftool_dji(*text, file.string());
}

}  // namespace iso::io
