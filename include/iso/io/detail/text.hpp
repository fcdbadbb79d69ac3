#pragma once
/// \file
/// Module io's names for the text primitives of core/text.hpp (private), plus the io policies:
/// the string-reason number parsers of the table readers and a writer that creates parent folders.

#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::io::detail {

using core::format_double;
using core::iequals;
using core::is_space;
using core::read_file;
using core::to_lower;
using core::trim;

/// core::parse_double with the reason as a string: empty on success.
inline std::string parse_double(std::string_view s, double* out) {
  auto v = core::parse_double(s);
  if (!v) return v.status().message();
  *out = *v;
  return {};
}

/// core::parse_int with the reason as a string: empty on success.
inline std::string parse_int(std::string_view s, int* out) {
  auto v = core::parse_int(s);
  if (!v) return v.status().message();
  *out = *v;
  return {};
}

/// True and `*out` set when `s` is a finite double (core::parse_double); for readers whose message
/// names the expectation themselves.
inline bool number(std::string_view s, double* out) {
  auto v = core::parse_double(s);
  if (!v) return false;
  *out = *v;
  return true;
}

/// True and `*out` set when `s` is an integer in [lo, hi] (core::parse_int64).
inline bool integer(std::string_view s, long long lo, long long hi, long long* out) {
  auto v = core::parse_int64(s, lo, hi);
  if (!v) return false;
  *out = *v;
  return true;
}

/// Writes a whole file, creating its parent folders. io_error naming the file on failure.
inline core::Status write_file(const std::filesystem::path& file, std::string_view text) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  return core::write_file(file, text);
}

}  // namespace iso::io::detail
