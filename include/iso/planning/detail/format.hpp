#pragma once
/// \file
/// Number formatting for planning messages and text exports ('.' decimal point whatever the C
/// locale, core::format).

#include <cmath>
#include <string>

#include "iso/core/text.hpp"

namespace iso::planning::detail {

/// "%.6g" text of v (messages, statistics).
inline std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return core::format("%.6g", v);
}

/// Fixed-point text with `decimals` digits (coordinates in exports).
inline std::string fixed(double v, int decimals) {
  return core::format("%.*f", decimals, v);
}

}  // namespace iso::planning::detail
