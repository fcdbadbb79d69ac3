#pragma once
/// \file
/// Angle and length units at the edges. Inside iso everything is SI (metres, seconds) and radians;
/// values in other units carry the suffix in their names (`lat_deg`, `kappa_gon`, `c_mm`, `sigma_px`).
/// Full circle: 2 pi rad = 360 deg = 400 gon.

#include <string>
#include <string_view>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::core {

/// Degrees -> radians.
template <class T>
constexpr T deg_to_rad(const T& deg) {
  return deg * static_cast<RealOf<T>>(kPi<long double> / 180.0L);
}
/// Radians -> degrees.
template <class T>
constexpr T rad_to_deg(const T& rad) {
  return rad * static_cast<RealOf<T>>(180.0L / kPi<long double>);
}
/// Gon (grad, 400 per circle) -> radians.
template <class T>
constexpr T gon_to_rad(const T& gon) {
  return gon * static_cast<RealOf<T>>(kPi<long double> / 200.0L);
}
/// Radians -> gon.
template <class T>
constexpr T rad_to_gon(const T& rad) {
  return rad * static_cast<RealOf<T>>(200.0L / kPi<long double>);
}
/// Arc seconds -> radians.
template <class T>
constexpr T arcsec_to_rad(const T& as) {
  return as * static_cast<RealOf<T>>(kPi<long double> / (180.0L * 3600.0L));
}
/// Millimetres -> metres and back.
template <class T>
constexpr T mm_to_m(const T& mm) { return mm * static_cast<RealOf<T>>(1e-3); }
template <class T>
constexpr T m_to_mm(const T& m) { return m * static_cast<RealOf<T>>(1e3); }

/// Angle units accepted at the edges (files, command lines).
enum class AngleUnit { kRad, kDeg, kGon };

constexpr std::string_view to_string(AngleUnit u) noexcept {
  switch (u) {
    case AngleUnit::kRad: return "rad";
    case AngleUnit::kDeg: return "deg";
    case AngleUnit::kGon: return "gon";
  }
  return "?";
}

/// Parse "rad" | "deg" | "gon" (also "radian(s)", "degree(s)", "grad").
inline Result<AngleUnit> parse_angle_unit(std::string_view s) {
  if (s == "rad" || s == "radian" || s == "radians") return AngleUnit::kRad;
  if (s == "deg" || s == "degree" || s == "degrees") return AngleUnit::kDeg;
  if (s == "gon" || s == "grad") return AngleUnit::kGon;
  return Status::invalid_argument("unknown angle unit '" + std::string(s) + "' (expected rad, deg or gon)");
}

/// Value in `unit` -> radians.
template <class T>
constexpr T to_rad(const T& value, AngleUnit unit) {
  switch (unit) {
    case AngleUnit::kDeg: return deg_to_rad(value);
    case AngleUnit::kGon: return gon_to_rad(value);
    case AngleUnit::kRad: break;
  }
  return value;
}
/// Radians -> value in `unit`.
template <class T>
constexpr T from_rad(const T& rad, AngleUnit unit) {
  switch (unit) {
    case AngleUnit::kDeg: return rad_to_deg(rad);
    case AngleUnit::kGon: return rad_to_gon(rad);
    case AngleUnit::kRad: break;
  }
  return rad;
}

/// Wrap an angle to (-pi, pi].
template <class T>
T wrap_pi(T a) {
  using std::floor;
  const auto two_pi = static_cast<RealOf<T>>(2 * kPi<long double>);
  const auto pi = static_cast<RealOf<T>>(kPi<long double>);
  a = a - two_pi * floor((a + pi) / two_pi);
  if (value_of(a) <= -pi) a = a + two_pi;
  return a;
}

/// Length units at the edges.
enum class LengthUnit { kM, kMm, kUm, kPx };

inline Result<LengthUnit> parse_length_unit(std::string_view s) {
  if (s == "m") return LengthUnit::kM;
  if (s == "mm") return LengthUnit::kMm;
  if (s == "um") return LengthUnit::kUm;
  if (s == "px" || s == "pixel" || s == "pixels") return LengthUnit::kPx;
  return Status::invalid_argument("unknown length unit '" + std::string(s) + "' (expected m, mm, um or px)");
}

}  // namespace iso::core
