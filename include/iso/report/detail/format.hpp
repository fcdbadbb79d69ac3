#pragma once
// Private helpers of module report: printf-style formatting into std::string (locale independent),
// XML escaping.
#include <cmath>
#include <cstdarg>
#include <string>
#include <string_view>

#include "iso/core/text.hpp"

namespace iso::report::detail {

/// printf-style, with '.' as decimal point whatever the C locale (core::format).
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
inline std::string fmt(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::string out = core::vformat(format, args);
  va_end(args);
  return out;
}

/// Coordinate for SVG/PLY output: fixed decimals, "0" for non-finite (callers skip those anyway).
inline std::string num(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "0";
  std::string s = fmt("%.*f", decimals, v);
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) {
    if (s[0] == '-') s.erase(0, 1);
  }
  return s;
}

inline std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab/newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r')
          out += '?';
        else
          out += ch;
    }
  }
  return out;
}

inline bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace iso::report::detail
