#pragma once
/// \file
/// YUMA GPS almanac reader (thesis §3.4.6: satellite orbits for the visibility planning are computed
/// from an almanac's Keplerian elements). A YUMA file is a sequence of records
///   ******** Week 38 almanac for PRN-01 ********
///   ID:                         01
///   Health:                     000
///   Eccentricity:               0.9250164032E-002
///   Time of Applicability(s):  503808.0000
///   Orbital Inclination(rad):   0.9785563052            (full inclination i0, not delta i)
///   Rate of Right Ascen(r/s):  -0.7771752296E-008
///   SQRT(A)  (m 1/2):           5153.594238
///   Right Ascen at Week(rad):  -0.5806106047E+000       (Omega0, at the start of the GPS week)
///   Argument of Perigee(rad):   0.758720904
///   Mean Anom(rad):             0.2779790776E+001
///   Af0(s):                    -0.2508163452E-003
///   Af1(s/s):                  -0.1091393642E-010
///   week:                        38                     (usually modulo 1024, see `resolve_gps_week`)
/// Labels are matched by their leading words ("Right Ascen at TOA" is accepted too); blank lines
/// and "*" header lines separate records; a DOS end-of-file mark (Ctrl-Z) ends the text. Every other line must be `label: number`: a line that does
/// not parse, an unknown label, a duplicate or missing field is an error naming file:line, the field
/// and the offending text, e.g. `alm.txt:7: field 'Orbital Inclination': not a number (value '0.97x')`.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/time.hpp"
#include "iso/planning/detail/gnss_text.hpp"

namespace iso::planning {

/// One satellite of a YUMA almanac (SI units, radians; IS-GPS-200 Table 20-VI quantities).
struct AlmanacEntry {
  int prn = 0;
  int health = 0;
  double e = 0;                ///< eccentricity [-]
  double toa_s = 0;            ///< time of applicability [s of GPS week]
  double i0_rad = 0;           ///< inclination [rad]
  double omega_dot_radps = 0;  ///< rate of right ascension [rad/s]
  double sqrt_a = 0;           ///< square root of the semi-major axis [m^1/2]
  double omega0_rad = 0;       ///< longitude of the ascending node at the weekly epoch [rad]
  double argp_rad = 0;         ///< argument of perigee [rad]
  double m0_rad = 0;           ///< mean anomaly at toa [rad]
  double af0_s = 0;            ///< clock bias [s]
  double af1 = 0;              ///< clock drift [s/s]
  int week = 0;                ///< as written (usually GPS week modulo 1024)
  int line = 0;                ///< 1-based line of the record's first field (diagnostics)
};

struct Almanac {
  std::string source;
  std::vector<AlmanacEntry> satellites;
  /// The entry of `prn`, nullptr when absent.
  const AlmanacEntry* find(int prn) const {
    for (const auto& s : satellites)
      if (s.prn == prn) return &s;
    return nullptr;
  }
};

/// Full GPS week of a week number given modulo 1024 (YUMA, legacy navigation message): the week
/// congruent to `week` modulo 1024 closest to the week of `near`. Weeks >= 1024 are returned as is.
inline int resolve_gps_week(int week, core::GpsSeconds near) {
  if (week >= 1024) return week;
  const int ref = core::to_week_time(near).week;
  int best = week;
  for (int k = 0; k < 8; ++k) {
    const int w = week + 1024 * k;
    if (std::abs(w - ref) < std::abs(best - ref)) best = w;
  }
  return best;
}

namespace detail {
enum class YumaField { kId, kHealth, kE, kToa, kI0, kOmegaDot, kSqrtA, kOmega0, kArgp, kM0, kAf0, kAf1, kWeek, kCount };
inline const char* yuma_field_name(YumaField f) {
  static const char* const kNames[] = {"ID", "Health", "Eccentricity", "Time of Applicability", "Orbital Inclination",
                                       "Rate of Right Ascen", "SQRT(A)", "Right Ascen at Week", "Argument of Perigee",
                                       "Mean Anom", "Af0", "Af1", "week"};
  return kNames[static_cast<int>(f)];
}
inline bool starts_with_ci(std::string_view s, std::string_view p) {
  if (s.size() < p.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    char a = s[i], b = p[i];
    if (a >= 'A' && a <= 'Z') a = static_cast<char>(a - 'A' + 'a');
    if (b >= 'A' && b <= 'Z') b = static_cast<char>(b - 'A' + 'a');
    if (a != b) return false;
  }
  return true;
}
inline int yuma_field_of(std::string_view label) {
  struct Key { const char* prefix; YumaField f; };
  static const Key kKeys[] = {{"id", YumaField::kId}, {"prn", YumaField::kId}, {"health", YumaField::kHealth},
                              {"eccentricity", YumaField::kE}, {"time of applicability", YumaField::kToa},
                              {"orbital inclination", YumaField::kI0}, {"rate of right ascen", YumaField::kOmegaDot},
                              {"sqrt(a)", YumaField::kSqrtA}, {"right ascen at", YumaField::kOmega0},
                              {"argument of perigee", YumaField::kArgp}, {"mean anom", YumaField::kM0},
                              {"af0", YumaField::kAf0}, {"af1", YumaField::kAf1}, {"week", YumaField::kWeek}};
  for (const auto& k : kKeys)
    if (label == k.prefix || (starts_with_ci(label, k.prefix) &&
                              (std::string_view(k.prefix) != "id" || label.size() == 2)))
      return static_cast<int>(k.f);
  return -1;
}
}  // namespace detail

/// Parses YUMA text (`source` names it in messages). Errors: see the file comment; an empty
/// almanac is an error too.
inline core::Result<Almanac> parse_yuma(std::string_view text, const std::string& source = "<yuma>") {
  using detail::YumaField;
  constexpr int kN = static_cast<int>(YumaField::kCount);
  Almanac alm;
  alm.source = source;
  core::Lines lines(text);
  std::string_view line;
  double values[kN] = {};
  int seen[kN] = {};
  int record_line = 0, count = 0;
  auto flush = [&]() -> core::Status {
    if (count == 0) return {};
    for (int f = 0; f < kN; ++f)
      if (seen[f] == 0)
        return core::input_error(source, record_line, 0, detail::yuma_field_name(static_cast<YumaField>(f)), "",
                                 "missing in the almanac record starting here")
            .to_status();
    AlmanacEntry a;
    a.prn = static_cast<int>(values[0]);
    a.health = static_cast<int>(values[1]);
    a.e = values[2];
    a.toa_s = values[3];
    a.i0_rad = values[4];
    a.omega_dot_radps = values[5];
    a.sqrt_a = values[6];
    a.omega0_rad = values[7];
    a.argp_rad = values[8];
    a.m0_rad = values[9];
    a.af0_s = values[10];
    a.af1 = values[11];
    a.week = static_cast<int>(values[12]);
    a.line = record_line;
    alm.satellites.push_back(a);
    for (int f = 0; f < kN; ++f) seen[f] = 0;
    count = 0;
    return {};
  };
  while (lines.next(&line)) {
    const std::string_view t = detail::trim(line);
    const int ln = lines.number();
    if (t == "\x1a") break;  // DOS end-of-file mark (Ctrl-Z) written by old almanac tools
    if (t.empty() || t.front() == '*') {
      if (auto s = flush(); !s.ok()) return s;
      continue;
    }
    const std::size_t colon = t.find(':');
    if (colon == std::string_view::npos)
      return detail::parse_error(source, ln, "", t, "not a YUMA 'label: value' line");
    const std::string_view label = detail::trim(t.substr(0, colon));
    const std::string_view value = detail::trim(t.substr(colon + 1));
    const int f = detail::yuma_field_of(label);
    if (f < 0) return detail::parse_error(source, ln, std::string(label), value, "unknown YUMA field");
    const char* name = detail::yuma_field_name(static_cast<YumaField>(f));
    if (seen[f] != 0)
      return detail::parse_error(source, ln, name, value,
                                 "given twice in one record (first on line " + core::to_text(seen[f]) +
                                     "; records are separated by '*' header lines)");
    double v = 0;
    if (!detail::parse_double(value, v) || !std::isfinite(v))
      return detail::parse_error(source, ln, name, value, "not a number");
    const auto yf = static_cast<YumaField>(f);
    if (yf == YumaField::kId && !(v >= 1 && v <= 255 && v == std::floor(v)))
      return detail::parse_error(source, ln, name, value, "PRN must be an integer in [1, 255]");
    if (yf == YumaField::kE && !(v >= 0 && v < 1)) return detail::parse_error(source, ln, name, value, "eccentricity must be in [0, 1)");
    if (yf == YumaField::kSqrtA && !(v > 0)) return detail::parse_error(source, ln, name, value, "sqrt(A) must be > 0");
    if (yf == YumaField::kToa && !(v >= 0 && v < core::kSecondsPerWeek))
      return detail::parse_error(source, ln, name, value, "time of applicability must be in [0, 604800) s");
    if (yf == YumaField::kWeek && !(v >= 0 && v == std::floor(v)))
      return detail::parse_error(source, ln, name, value, "week must be a non-negative integer");
    if (count == 0) record_line = ln;
    values[f] = v;
    seen[f] = ln;
    ++count;
  }
  if (auto s = flush(); !s.ok()) return s;
  if (alm.satellites.empty()) return core::Status::parse_error(source + ": no almanac record found");
  return alm;
}

/// Reads a YUMA file (io_error when it cannot be opened; parse errors as `parse_yuma`).
inline core::Result<Almanac> read_yuma(const std::string& path) {
  auto text = core::read_file(path, "YUMA almanac");
  if (!text.ok()) return text.status();
  return parse_yuma(*text, path);
}

}  // namespace iso::planning
