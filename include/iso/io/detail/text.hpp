#pragma once
/// \file
/// Locale-independent text helpers of module io (private): number parsing with full consumption,
/// shortest round-trip number formatting, trimming, case-insensitive comparison, file reading.

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "iso/core/status.hpp"

namespace iso::io::detail {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

inline std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

inline char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

inline std::string to_lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = lower(c);
  return r;
}

/// Parses a finite double from the whole of `s` (decimal or scientific, optional leading '+').
/// Returns an empty string on success, else why it is not valid.
inline std::string parse_double(std::string_view s, double* out) {
  if (s.empty()) return "empty field, expected a number";
  std::string_view t = s;
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  // from_chars accepts "inf"/"nan": reject them by name first (clearer message).
  std::string low = to_lower(t[0] == '-' ? t.substr(1) : t);
  if (low.rfind("inf", 0) == 0 || low.rfind("nan", 0) == 0)
    return "not a finite number (NaN and infinity are not accepted)";
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) return "number out of the range of double (|x| < 1.8e308)";
  if (r.ec != std::errc() || r.ptr == t.data()) return "not a number";
  if (r.ptr != t.data() + t.size())
    return "not a number (unexpected '" + std::string(r.ptr, t.data() + t.size()) + "' after '" +
           std::string(t.data(), r.ptr) + "')";
  if (!std::isfinite(v)) return "not a finite number";
  *out = v;
  return {};
}

/// Parses an int from the whole of `s` (optional leading '+'). Empty string on success.
inline std::string parse_int(std::string_view s, int* out) {
  if (s.empty()) return "empty field, expected an integer";
  std::string_view t = s;
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  int v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, 10);
  if (r.ec == std::errc::result_out_of_range) return "integer out of range";
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return "not an integer";
  *out = v;
  return {};
}

/// Shortest text that reads back to exactly `v` (std::to_chars, locale independent).
inline std::string format_double(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  if (r.ec != std::errc()) return "nan";
  return std::string(buf, r.ptr);
}

/// Reads a whole file. io_error naming the file when it cannot be opened or read.
inline core::Result<std::string> read_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    return core::Status::io_error(file.string() + ": is a directory, expected a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) return core::Status::io_error(file.string() + ": cannot open file for reading");
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) return core::Status::io_error(file.string() + ": read error");
  return os.str();
}

/// Writes a whole file (creating parent folders). io_error naming the file on failure.
inline core::Status write_file(const std::filesystem::path& file, const std::string& text) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return core::Status::io_error(file.string() + ": cannot open file for writing");
  out << text;
  out.flush();
  if (!out) return core::Status::io_error(file.string() + ": write error");
  return {};
}

}  // namespace iso::io::detail
