#pragma once
// Private helpers of module geodesy: number formatting for status messages.
#include <cstdio>
#include <string>

#include "iso/core/units.hpp"

namespace iso::geodesy::detail {

/// A real number with 12 significant digits ("nan", "inf" as printf writes them).
inline std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

/// An angle given in radians, printed in degrees with the unit: "91 deg".
inline std::string deg(double rad) { return num(core::rad_to_deg(rad)) + " deg"; }

}  // namespace iso::geodesy::detail
