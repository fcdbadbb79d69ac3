#pragma once
// Text helpers shared by the GNSS readers of module planning (YUMA, RINEX navigation, SP3).

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/time.hpp"

namespace iso::planning::detail {

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

/// Parses the whole (trimmed) text as a floating-point number; Fortran 'D' exponents accepted.
inline bool parse_double(std::string_view text, double& out) {
  std::string s(trim(text));
  if (s.empty()) return false;
  for (char& c : s)
    if (c == 'D' || c == 'd') c = 'E';
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE) return false;
  out = v;
  return true;
}

/// Parses the whole (trimmed) text as a decimal integer.
inline bool parse_int(std::string_view text, int& out) {
  std::string s(trim(text));
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE || v < -2147483647L || v > 2147483647L) return false;
  out = static_cast<int>(v);
  return true;
}

/// Column slice [begin, begin + n) of a line, empty beyond its end.
inline std::string_view columns(std::string_view line, std::size_t begin, std::size_t n) {
  if (begin >= line.size()) return {};
  return line.substr(begin, n);
}

/// Reads a whole file; io_error naming the path when it cannot be opened.
inline core::Result<std::string> read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::Status::io_error("cannot open '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Seconds since the GPS epoch 1980-01-06 of a calendar date already in GPS time (no leap seconds).
inline double gps_seconds_from_calendar(int y, int mo, int d, int h, int mi, double s) {
  const std::int64_t day = core::days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) - core::days_from_civil(1980, 1, 6);
  return static_cast<double>(day) * 86400.0 + h * 3600.0 + mi * 60.0 + s;
}

/// Line splitter that keeps the 1-based line number.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t e = text_.find('\n', pos_);
    const std::size_t end = e == std::string_view::npos ? text_.size() : e;
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    return true;
  }
  int line_number() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

inline core::Status parse_error(const std::string& source, int line, const std::string& field, std::string_view value,
                                const std::string& message) {
  return core::input_error(source, line, 0, field, std::string(trim(value)), message).to_status();
}

}  // namespace iso::planning::detail
