#pragma once
/// \file
/// Minimal SP3-c/-d precise orbit reader (positions only; velocity 'V' records are skipped), used
/// to check broadcast orbits. Epoch lines "*  yyyy mm dd hh mm ss.ssssssss" in the file's time
/// system (GPS for IGS products: accepted are 'GPS' and the SP3-a default); position lines
/// "PGnn x y z clock" in km and microseconds (999999.999999 = no clock). Positions are ITRF ECEF
/// at the epoch (the satellite's centre of mass for IGS finals). Errors name file:line, field and
/// text, e.g. `igs.sp3:25: field 'x': not a number (value '18392.6x')`.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/time.hpp"
#include "iso/planning/detail/gnss_text.hpp"

namespace iso::planning {

struct Sp3Record {
  core::GpsSeconds t;
  std::string satellite;                                 ///< e.g. "G01"
  Eigen::Vector3d x_in_ecef = Eigen::Vector3d::Zero();  ///< [m]
  double clock_s = 0;                                   ///< [s]; NaN when unknown
};

struct Sp3Orbit {
  std::string source;
  std::vector<core::GpsSeconds> epochs;
  std::vector<Sp3Record> records;
  /// Record of `satellite` at epoch `t` (exact match), nullptr when absent.
  const Sp3Record* find(const std::string& satellite, core::GpsSeconds t) const {
    for (const auto& r : records)
      if (r.t == t && r.satellite == satellite) return &r;
    return nullptr;
  }
};

inline core::Result<Sp3Orbit> parse_sp3(std::string_view text, const std::string& source = "<sp3>") {
  Sp3Orbit orb;
  orb.source = source;
  core::Lines lines(text);
  std::string_view line;
  bool have_epoch = false, first = true;
  core::GpsSeconds t;
  while (lines.next(&line)) {
    const int ln = lines.number();
    if (first) {
      first = false;
      if (line.size() < 2 || line[0] != '#' || (line[1] != 'a' && line[1] != 'b' && line[1] != 'c' && line[1] != 'd'))
        return detail::parse_error(source, ln, "version", detail::columns(line, 0, 2), "not an SP3 file ('#a'..'#d' expected)");
      continue;
    }
    if (line.rfind("%c", 0) == 0 && !have_epoch && orb.epochs.empty()) {
      const std::string_view ts = detail::trim(detail::columns(line, 9, 3));
      if (!ts.empty() && ts != "GPS" && ts != "ccc")
        return detail::parse_error(source, ln, "time system", ts, "only GPS time is supported");
      continue;
    }
    if (line.rfind("EOF", 0) == 0) break;
    if (line.empty() || line[0] == '#' || line[0] == '+' || line[0] == '%' || line[0] == '/' || line[0] == 'V' ||
        line.rfind("EP", 0) == 0 || line.rfind("EV", 0) == 0)
      continue;
    if (line[0] == '*') {
      int y = 0, mo = 0, d = 0, h = 0, mi = 0;
      double s = 0;
      if (!detail::parse_int(detail::columns(line, 3, 4), y) || !detail::parse_int(detail::columns(line, 8, 2), mo) ||
          !detail::parse_int(detail::columns(line, 11, 2), d) || !detail::parse_int(detail::columns(line, 14, 2), h) ||
          !detail::parse_int(detail::columns(line, 17, 2), mi) || !detail::parse_double(detail::columns(line, 20, 11), s) ||
          mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || !(s >= 0 && s < 61))
        return detail::parse_error(source, ln, "epoch", detail::columns(line, 3, 28), "not a valid date/time");
      t = core::GpsSeconds{detail::gps_seconds_from_calendar(y, mo, d, h, mi, s)};
      orb.epochs.push_back(t);
      have_epoch = true;
      continue;
    }
    if (line[0] == 'P') {
      if (!have_epoch) return detail::parse_error(source, ln, "record", detail::columns(line, 0, 4), "position before the first epoch");
      Sp3Record r;
      r.t = t;
      r.satellite = std::string(detail::columns(line, 1, 3));
      if (r.satellite.size() == 3 && r.satellite[0] == ' ') r.satellite[0] = 'G';
      static const char* const kNames[4] = {"x", "y", "z", "clock"};
      double v[4] = {};
      for (int k = 0; k < 4; ++k) {
        const std::string_view f = detail::columns(line, 4 + 14 * static_cast<std::size_t>(k), 14);
        if (!detail::parse_double(f, v[k])) return detail::parse_error(source, ln, kNames[k], f, "not a number");
      }
      r.x_in_ecef = 1e3 * Eigen::Vector3d(v[0], v[1], v[2]);
      r.clock_s = v[3] > 999999.0 ? std::nan("") : v[3] * 1e-6;
      orb.records.push_back(r);
      continue;
    }
    return detail::parse_error(source, ln, "record", detail::columns(line, 0, 10), "unknown SP3 line");
  }
  if (orb.records.empty()) return core::Status::parse_error(source + ": no SP3 position record found");
  return orb;
}

inline core::Result<Sp3Orbit> read_sp3(const std::string& path) {
  auto text = core::read_file(path, "SP3 file");
  if (!text.ok()) return text.status();
  return parse_sp3(*text, path);
}

}  // namespace iso::planning
