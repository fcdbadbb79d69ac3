#pragma once
// Private helpers of module geodesy: number formatting for status messages.
#include <string>

#include "iso/core/text.hpp"
#include "iso/core/units.hpp"

namespace iso::geodesy::detail {

/// A real number with 12 significant digits ("nan", "inf" as printf writes them; '.' whatever the
/// C locale).
inline std::string num(double v) { return core::format("%.12g", v); }

/// An angle given in radians, printed in degrees with the unit: "91 deg".
inline std::string deg(double rad) { return num(core::rad_to_deg(rad)) + " deg"; }

}  // namespace iso::geodesy::detail
