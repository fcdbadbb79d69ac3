#pragma once
/// \file
/// Columns shared by the exterior-orientation and trajectory tables (private): position, attitude
/// (omega phi kappa or roll pitch yaw), velocity, angular rate and their sigmas.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/io/table.hpp"

namespace iso::io {

/// How a table gives attitude. kOpk: omega phi kappa of R_c^m (eq 4.2.2); kRpyNed: roll pitch yaw of
/// the IMU body w.r.t. the local-level NED frame (eqs 2.6.1-2.6.2).
enum class AttitudeConvention { kNone, kOpk, kRpyNed };

inline const char* to_string(AttitudeConvention c) {
  switch (c) {
    case AttitudeConvention::kNone: return "none";
    case AttitudeConvention::kOpk: return "opk";
    case AttitudeConvention::kRpyNed: return "rpy";
  }
  return "none";
}

namespace detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The navigation part of a row, SI units and radians.
struct NavFields {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_position = Eigen::Vector3d::Constant(kNaN);
  AttitudeConvention attitude = AttitudeConvention::kNone;
  Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_angles_rad = Eigen::Vector3d::Constant(kNaN);
  bool has_velocity = false;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_velocity_mps = Eigen::Vector3d::Constant(kNaN);
  bool has_angular_rate = false;
  Eigen::Vector3d angular_rate_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_angular_rate_radps = Eigen::Vector3d::Constant(kNaN);
};

inline const char* const kPos[3] = {"X", "Y", "Z"};
inline const char* const kSigPos[3] = {"sigma_X", "sigma_Y", "sigma_Z"};
inline const char* const kOpkNames[3] = {"omega", "phi", "kappa"};
inline const char* const kRpyNames[3] = {"roll", "pitch", "yaw"};
inline const char* const kSigOpk[3] = {"sigma_omega", "sigma_phi", "sigma_kappa"};
inline const char* const kSigRpy[3] = {"sigma_roll", "sigma_pitch", "sigma_yaw"};
inline const char* const kVel[3] = {"vx", "vy", "vz"};
inline const char* const kSigVel[3] = {"sigma_vx", "sigma_vy", "sigma_vz"};
inline const char* const kRate[3] = {"rate_x", "rate_y", "rate_z"};
inline const char* const kSigRate[3] = {"sigma_rate_x", "sigma_rate_y", "sigma_rate_z"};

inline std::vector<ColumnSpec> nav_columns() {
  std::vector<ColumnSpec> c;
  for (auto n : kPos) c.push_back({to_lower(n), true});
  for (const char* const* g : {kSigPos, kOpkNames, kRpyNames, kSigOpk, kSigRpy, kVel, kSigVel, kRate, kSigRate})
    for (int k = 0; k < 3; ++k) c.push_back({to_lower(g[k]), false});
  return c;
}

/// Header checks: groups complete, one attitude convention, sigmas of the convention used.
inline core::Status check_nav_header(const Table& t) {
  auto group = [&](const char* const* g) { return t.all_or_none({g[0], g[1], g[2]}); };
  for (const char* const* g : {kSigPos, kOpkNames, kRpyNames, kSigOpk, kSigRpy, kVel, kSigVel, kRate, kSigRate})
    if (auto s = group(g); !s.ok()) return s;
  const bool opk = t.has("omega"), rpy = t.has("roll");
  if (opk && rpy) return t.header_error("give the attitude either as omega phi kappa or as roll pitch yaw, not both");
  if (t.has("sigma_omega") && !opk) return t.header_error("columns sigma_omega, sigma_phi, sigma_kappa need omega phi kappa");
  if (t.has("sigma_roll") && !rpy) return t.header_error("columns sigma_roll, sigma_pitch, sigma_yaw need roll pitch yaw");
  if (t.has("sigma_vx") && !t.has("vx")) return t.header_error("columns sigma_vx, sigma_vy, sigma_vz need vx vy vz");
  if (t.has("sigma_rate_x") && !t.has("rate_x"))
    return t.header_error("columns sigma_rate_x, sigma_rate_y, sigma_rate_z need rate_x rate_y rate_z");
  return {};
}

/// Three numbers of a row (`positive`: > 0; `optional`: all empty -> false without error).
inline core::Status read3(const Table& t, std::size_t r, const char* const* names, bool positive, bool* present,
                          Eigen::Vector3d* out, double scale = 1.0) {
  *present = false;
  if (!t.has(names[0])) return {};
  bool any = false;
  for (int k = 0; k < 3; ++k) any = any || t.has_value(r, names[k]);
  if (!any) return {};
  for (int k = 0; k < 3; ++k) {
    auto v = positive ? t.positive(r, names[k]) : t.number(r, names[k]);
    if (!v.ok()) return v.status();
    (*out)[k] = *v * scale;
  }
  *present = true;
  return {};
}

inline core::Status read_nav_fields(const Table& t, std::size_t r, core::AngleUnit unit, NavFields* f) {
  bool present = false;
  const double a = core::to_rad(1.0, unit);
  if (auto s = read3(t, r, kPos, false, &present, &f->position); !s.ok()) return s;
  if (!present) return t.row_error(r, "position X Y Z missing");
  if (auto s = read3(t, r, kSigPos, true, &present, &f->sigma_position); !s.ok()) return s;
  const bool opk = t.has("omega");
  if (opk || t.has("roll")) {
    if (auto s = read3(t, r, opk ? kOpkNames : kRpyNames, false, &present, &f->angles_rad, a); !s.ok()) return s;
    f->attitude = present ? (opk ? AttitudeConvention::kOpk : AttitudeConvention::kRpyNed) : AttitudeConvention::kNone;
    if (auto s = read3(t, r, opk ? kSigOpk : kSigRpy, true, &present, &f->sigma_angles_rad, a); !s.ok()) return s;
  }
  if (auto s = read3(t, r, kVel, false, &f->has_velocity, &f->velocity_mps); !s.ok()) return s;
  if (auto s = read3(t, r, kSigVel, true, &present, &f->sigma_velocity_mps); !s.ok()) return s;
  if (auto s = read3(t, r, kRate, false, &f->has_angular_rate, &f->angular_rate_radps, a); !s.ok()) return s;
  if (auto s = read3(t, r, kSigRate, true, &present, &f->sigma_angular_rate_radps, a); !s.ok()) return s;
  return {};
}

/// Column names and formatted values of the navigation part (written in `unit`).
struct NavWriter {
  bool sigma_position = true, attitude = true, sigma_attitude = true, velocity = true, sigma_velocity = true,
       rate = true, sigma_rate = true;
  AttitudeConvention convention = AttitudeConvention::kOpk;
  core::AngleUnit unit = core::AngleUnit::kDeg;

  void columns(std::vector<std::string>* c) const {
    auto add = [&](const char* const* g) { c->insert(c->end(), {g[0], g[1], g[2]}); };
    add(kPos);
    if (sigma_position) add(kSigPos);
    const bool rpy = convention == AttitudeConvention::kRpyNed;
    if (attitude) add(rpy ? kRpyNames : kOpkNames);
    if (attitude && sigma_attitude) add(rpy ? kSigRpy : kSigOpk);
    if (velocity) add(kVel);
    if (velocity && sigma_velocity) add(kSigVel);
    if (rate) add(kRate);
    if (rate && sigma_rate) add(kSigRate);
  }
  void values(const NavFields& f, std::vector<std::string>* v) const {
    auto add = [&](const Eigen::Vector3d& x, double scale) {
      for (int k = 0; k < 3; ++k) v->push_back(format_double(x[k] * scale));
    };
    const double a = core::from_rad(1.0, unit);
    add(f.position, 1.0);
    if (sigma_position) add(f.sigma_position, 1.0);
    if (attitude) add(f.angles_rad, a);
    if (attitude && sigma_attitude) add(f.sigma_angles_rad, a);
    if (velocity) add(f.velocity_mps, 1.0);
    if (velocity && sigma_velocity) add(f.sigma_velocity_mps, 1.0);
    if (rate) add(f.angular_rate_radps, a);
    if (rate && sigma_rate) add(f.sigma_angular_rate_radps, a);
  }
};

}  // namespace detail
}  // namespace iso::io
