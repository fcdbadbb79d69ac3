#pragma once
// Text helpers shared by the GNSS readers of module planning (YUMA, RINEX navigation, SP3): thin
// wrappers of core/text.hpp for fixed-column Fortran-style fields.

#include <cstdint>
#include <string>
#include <string_view>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/time.hpp"

namespace iso::planning::detail {

using core::trim;

/// Parses the whole (trimmed) text as a finite floating-point number (core::parse_double); Fortran
/// 'D' exponents ("0.1234D+05", RINEX) accepted.
inline bool parse_double(std::string_view text, double& out) {
  const std::string_view t = trim(text);
  core::Result<double> v = 0.0;
  if (t.find_first_of("Dd") == std::string_view::npos) {
    v = core::parse_double(t);
  } else {
    std::string s(t);
    for (char& c : s)
      if (c == 'D' || c == 'd') c = 'E';
    v = core::parse_double(s);
  }
  if (!v) return false;
  out = *v;
  return true;
}

/// Parses the whole (trimmed) text as a decimal int (core::parse_int).
inline bool parse_int(std::string_view text, int& out) {
  auto v = core::parse_int(trim(text));
  if (!v) return false;
  out = *v;
  return true;
}

/// Column slice [begin, begin + n) of a line, empty beyond its end.
inline std::string_view columns(std::string_view line, std::size_t begin, std::size_t n) {
  if (begin >= line.size()) return {};
  return line.substr(begin, n);
}

/// Seconds since the GPS epoch 1980-01-06 of a calendar date already in GPS time (no leap seconds).
inline double gps_seconds_from_calendar(int y, int mo, int d, int h, int mi, double s) {
  const std::int64_t day = core::days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) - core::days_from_civil(1980, 1, 6);
  return static_cast<double>(day) * 86400.0 + h * 3600.0 + mi * 60.0 + s;
}

inline core::Status parse_error(const std::string& source, int line, const std::string& field, std::string_view value,
                                const std::string& message) {
  return core::input_error(source, line, 0, field, std::string(trim(value)), message).to_status();
}

}  // namespace iso::planning::detail
