#pragma once
/// \file
/// Number formatting for planning messages and text exports (C locale).

#include <cmath>
#include <cstdio>
#include <string>

namespace iso::planning::detail {

/// "%.6g" text of v (messages, statistics).
inline std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Fixed-point text with `decimals` digits (coordinates in exports).
inline std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace iso::planning::detail
