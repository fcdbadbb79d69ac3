#pragma once
/// \file
/// Broadcast GPS navigation messages from RINEX navigation files, versions 2.x ("N: GPS NAV DATA",
/// IGS brdc*.yyn files) and 3.x (GPS records "Gnn" of GPS-only or mixed files; records of other
/// systems are skipped by their record length). Fixed-format fields (RINEX 2.11 Table A4 /
/// RINEX 3.04 Table A6): epoch and clock line, then 7 "broadcast orbit" lines of 4 D19.12 fields.
/// The two spare fields of the last line are not read (absent in some files, unparseable garbage
/// such as `0.499063314480-269` in IGS brdc3050.12n); the fit interval may be absent; every other
/// field must be a number. Errors name file:line, the field and the offending text, e.g.
/// `brdc.10n:12: field 'sqrt_a': not a number (value '0.5154X+04')`.
///
/// Times: RINEX navigation epochs (Toc) are GPS time; 2-digit years 80-99 are 19xx, 00-79 are
/// 20xx. Toe is given as seconds of the GPS week of the "GPS week" field (continuous, not mod 1024).

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/time.hpp"
#include "iso/planning/detail/gnss_text.hpp"

namespace iso::planning {

/// One GPS broadcast ephemeris (IS-GPS-200 Table 20-III quantities, SI units, radians).
struct GpsEphemeris {
  int prn = 0;
  core::GpsSeconds toc;  ///< clock reference time
  double af0 = 0, af1 = 0, af2 = 0;  ///< clock polynomial [s, s/s, s/s^2]
  double iode = 0, crs = 0, delta_n = 0, m0 = 0;
  double cuc = 0, e = 0, cus = 0, sqrt_a = 0;
  double toe_sow = 0, cic = 0, omega0 = 0, cis = 0;
  double i0 = 0, crc = 0, omega = 0, omega_dot = 0;
  double idot = 0, codes_on_l2 = 0, week = 0, l2p_flag = 0;
  double sv_accuracy_m = 0, health = 0, tgd_s = 0, iodc = 0;
  double transmission_time_sow = 0, fit_interval_h = 0;
  core::GpsSeconds toe;  ///< week * 604800 + toe_sow
  int line = 0;          ///< 1-based line of the record (diagnostics)
};

struct GpsNavigation {
  std::string source;
  double version = 0;
  std::vector<GpsEphemeris> ephemerides;  ///< in file order
  /// Healthy ephemeris of `prn` with Toe closest to `t` within `max_age_s` (default 2 h, the
  /// nominal validity of a 4 h fit interval); nullptr when none.
  const GpsEphemeris* select(int prn, core::GpsSeconds t, double max_age_s = 7200.0) const {
    const GpsEphemeris* best = nullptr;
    double best_age = max_age_s;
    for (const auto& e : ephemerides) {
      if (e.prn != prn || e.health != 0) continue;
      const double age = std::abs(t - e.toe);
      if (age <= best_age) best = &e, best_age = age;
    }
    return best;
  }
  /// PRNs present, ascending, without duplicates.
  std::vector<int> prns() const {
    std::vector<int> out;
    for (const auto& e : ephemerides) {
      bool have = false;
      for (int p : out) have = have || p == e.prn;
      if (!have) out.push_back(e.prn);
    }
    for (std::size_t i = 1; i < out.size(); ++i)
      for (std::size_t j = i; j > 0 && out[j - 1] > out[j]; --j) std::swap(out[j - 1], out[j]);
    return out;
  }
};

namespace detail {
inline const char* const kRinexNavFields[29] = {
    "af0", "af1", "af2", "iode", "crs", "delta_n", "m0", "cuc", "e", "cus", "sqrt_a", "toe", "cic", "omega0", "cis",
    "i0", "crc", "omega", "omega_dot", "idot", "codes_on_l2", "week", "l2p_flag", "sv_accuracy", "health", "tgd",
    "iodc", "transmission_time", "fit_interval"};
}  // namespace detail

/// Parses RINEX 2.x / 3.x GPS navigation text. Errors: unsupported version or file type, a header
/// without END OF HEADER, a truncated record, a field that does not parse, values out of domain
/// (eccentricity outside [0, 1), sqrt(A) <= 0).
inline core::Result<GpsNavigation> parse_rinex_nav(std::string_view text, const std::string& source = "<rinex nav>") {
  GpsNavigation nav;
  nav.source = source;
  core::Lines lines(text);
  std::string_view line;
  bool header_done = false, have_version = false;
  bool mixed = false;
  while (lines.next(&line)) {
    const std::string_view label = detail::trim(detail::columns(line, 60, 20));
    if (label == "RINEX VERSION / TYPE") {
      const std::string_view v = detail::columns(line, 0, 9);
      if (!detail::parse_double(v, nav.version))
        return detail::parse_error(source, lines.number(), "RINEX version", v, "not a number");
      if (!(nav.version >= 2.0 && nav.version < 4.0))
        return detail::parse_error(source, lines.number(), "RINEX version", v, "supported versions are 2.x and 3.x");
      const char type = detail::columns(line, 20, 1).empty() ? ' ' : line[20];
      const char sys = detail::columns(line, 40, 1).empty() ? ' ' : line[40];
      if (type != 'N')
        return detail::parse_error(source, lines.number(), "file type", detail::columns(line, 20, 20),
                                   "not a navigation file (type 'N' expected in column 21)");
      if (nav.version >= 3.0) {
        if (sys == 'M') mixed = true;
        else if (sys != 'G')
          return detail::parse_error(source, lines.number(), "satellite system", detail::columns(line, 40, 20),
                                     "GPS ('G') or mixed ('M') navigation data expected");
      }
      have_version = true;
    } else if (label == "END OF HEADER") {
      header_done = true;
      break;
    }
  }
  if (!have_version) return core::Status::parse_error(source + ": no 'RINEX VERSION / TYPE' header line");
  if (!header_done) return core::Status::parse_error(source + ": no 'END OF HEADER' line");
  const bool v3 = nav.version >= 3.0;
  const std::size_t off = v3 ? 4 : 3;  // first column of the 4 D19.12 fields of orbit lines
  (void)mixed;
  while (lines.next(&line)) {
    if (detail::trim(line).empty()) continue;
    const int rec_line = lines.number();
    GpsEphemeris eph;
    eph.line = rec_line;
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    double sec = 0;
    std::size_t clock_col = 0;
    if (v3) {
      const char sys = line[0];
      int n_orbit = 7;
      if (sys == 'R' || sys == 'S') n_orbit = 3;
      else if (sys == 'I') n_orbit = 7;
      if (sys != 'G') {  // skip the record of another system
        for (int k = 0; k < n_orbit; ++k)
          if (!lines.next(&line))
            return core::Status::parse_error(source + ":" + core::to_text(rec_line) + ": truncated navigation record");
        continue;
      }
      if (!detail::parse_int(detail::columns(line, 1, 2), eph.prn))
        return detail::parse_error(source, rec_line, "PRN", detail::columns(line, 0, 3), "not an integer");
      const std::string_view f[6] = {detail::columns(line, 4, 4), detail::columns(line, 9, 2), detail::columns(line, 12, 2),
                                     detail::columns(line, 15, 2), detail::columns(line, 18, 2), detail::columns(line, 21, 2)};
      int sec_i = 0;
      if (!detail::parse_int(f[0], y) || !detail::parse_int(f[1], mo) || !detail::parse_int(f[2], d) ||
          !detail::parse_int(f[3], h) || !detail::parse_int(f[4], mi) || !detail::parse_int(f[5], sec_i))
        return detail::parse_error(source, rec_line, "epoch (Toc)", detail::columns(line, 4, 19), "not a valid date/time");
      sec = sec_i;
      clock_col = 23;
    } else {
      if (!detail::parse_int(detail::columns(line, 0, 2), eph.prn))
        return detail::parse_error(source, rec_line, "PRN", detail::columns(line, 0, 2), "not an integer");
      const std::string_view f[5] = {detail::columns(line, 3, 2), detail::columns(line, 6, 2), detail::columns(line, 9, 2),
                                     detail::columns(line, 12, 2), detail::columns(line, 15, 2)};
      if (!detail::parse_int(f[0], y) || !detail::parse_int(f[1], mo) || !detail::parse_int(f[2], d) ||
          !detail::parse_int(f[3], h) || !detail::parse_int(f[4], mi) || !detail::parse_double(detail::columns(line, 17, 5), sec))
        return detail::parse_error(source, rec_line, "epoch (Toc)", detail::columns(line, 3, 19), "not a valid date/time");
      y += y < 80 ? 2000 : 1900;
      clock_col = 22;
    }
    if (eph.prn < 1 || eph.prn > 63)
      return detail::parse_error(source, rec_line, "PRN", core::to_text(eph.prn), "GPS PRN must be in [1, 63]");
    if (mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || !(sec >= 0 && sec < 61))
      return detail::parse_error(source, rec_line, "epoch (Toc)", detail::columns(line, 0, clock_col), "date/time out of range");
    eph.toc = core::GpsSeconds{detail::gps_seconds_from_calendar(y, mo, d, h, mi, sec)};
    double v[29] = {};
    for (int k = 0; k < 3; ++k) {
      const std::string_view fld = detail::columns(line, clock_col + 19 * static_cast<std::size_t>(k), 19);
      if (!detail::parse_double(fld, v[k]))
        return detail::parse_error(source, rec_line, detail::kRinexNavFields[k], fld, "not a number");
    }
    for (int l = 0; l < 7; ++l) {
      if (!lines.next(&line))
        return core::Status::parse_error(source + ":" + core::to_text(rec_line) + ": truncated navigation record (" +
                                         core::to_text(l) + " of 7 broadcast orbit lines)");
      for (int k = 0; k < 4; ++k) {
        const int idx = 3 + 4 * l + k;
        const std::string_view fld = detail::columns(line, off + 19 * static_cast<std::size_t>(k), 19);
        if (idx >= 29) continue;  // spare fields: not read (IGS brdc files hold garbage there)
        if (idx == 28 && detail::trim(fld).empty()) continue;  // fit interval may be absent
        if (!detail::parse_double(fld, v[idx]))
          return detail::parse_error(source, lines.number(), detail::kRinexNavFields[idx], fld, "not a number");
      }
    }
    eph.af0 = v[0], eph.af1 = v[1], eph.af2 = v[2];
    eph.iode = v[3], eph.crs = v[4], eph.delta_n = v[5], eph.m0 = v[6];
    eph.cuc = v[7], eph.e = v[8], eph.cus = v[9], eph.sqrt_a = v[10];
    eph.toe_sow = v[11], eph.cic = v[12], eph.omega0 = v[13], eph.cis = v[14];
    eph.i0 = v[15], eph.crc = v[16], eph.omega = v[17], eph.omega_dot = v[18];
    eph.idot = v[19], eph.codes_on_l2 = v[20], eph.week = v[21], eph.l2p_flag = v[22];
    eph.sv_accuracy_m = v[23], eph.health = v[24], eph.tgd_s = v[25], eph.iodc = v[26];
    eph.transmission_time_sow = v[27], eph.fit_interval_h = v[28];
    if (!(eph.e >= 0 && eph.e < 1))
      return detail::parse_error(source, rec_line + 2, "e", core::to_text(eph.e), "eccentricity must be in [0, 1)");
    if (!(eph.sqrt_a > 0))
      return detail::parse_error(source, rec_line + 2, "sqrt_a", core::to_text(eph.sqrt_a), "must be > 0");
    if (!(eph.week >= 0 && eph.week == std::floor(eph.week)))
      return detail::parse_error(source, rec_line + 5, "week", core::to_text(eph.week), "must be a non-negative integer");
    if (!(eph.toe_sow >= 0 && eph.toe_sow < core::kSecondsPerWeek))
      return detail::parse_error(source, rec_line + 3, "toe", core::to_text(eph.toe_sow), "must be in [0, 604800) s");
    eph.toe = core::GpsSeconds{eph.week * core::kSecondsPerWeek + eph.toe_sow};
    nav.ephemerides.push_back(eph);
  }
  if (nav.ephemerides.empty()) return core::Status::parse_error(source + ": no GPS navigation record found");
  return nav;
}

/// Reads a RINEX navigation file (io_error when it cannot be opened; parse errors as `parse_rinex_nav`).
inline core::Result<GpsNavigation> read_rinex_nav(const std::string& path) {
  auto text = core::read_file(path, "RINEX navigation file");
  if (!text.ok()) return text.status();
  return parse_rinex_nav(*text, path);
}

}  // namespace iso::planning
