#pragma once
/// \file
/// Trajectory table: a GNSS/IMU navigation solution, one epoch per line, read into
/// `trajectory::NavSample` (docs/formats.md).
///
///     # time X Y Z vx vy vz roll pitch yaw rate_x rate_y rate_z sigma_X sigma_Y sigma_Z
///     1000.00 -200.0 -62.5 120.3 15.0 0.0 0.1 1.2 -0.4 90.0 0.1 -0.2 0.0 0.02 0.02 0.04
///
/// Columns: `time` (s, required, strictly increasing), `X Y Z` (m, required), and the optional groups
/// of the exterior orientation table: `vx vy vz` (m/s), `omega phi kappa` or `roll pitch yaw`
/// (angle unit), `rate_x rate_y rate_z` (angle unit / s, body axes) and their `sigma_*` columns.
/// Attitude: roll pitch yaw give n_from_b = R_b^NED (eqs 2.6.1-2.6.2, n = local NED); omega phi kappa
/// give n_from_b = Rx(omega) Ry(phi) Rz(kappa) (n = the mapping frame). Missing sigmas are
/// `NavSample::kNoSigma`.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/io/detail/nav_columns.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/io/table.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/rpy.hpp"
#include "iso/trajectory/nav_sample.hpp"

namespace iso::io {

template <class Lazy = void>
const TableSchema& trajectory_schema() {
  static const TableSchema kSchema = [] {
    TableSchema s{"trajectory", {{"time", true}}};
    for (auto& c : detail::nav_columns()) s.columns.push_back(c);
    return s;
  }();
  return kSchema;
}

/// The table's attitude convention (kNone when it has no attitude columns).
template <class Lazy = void>
AttitudeConvention attitude_convention(const Table& t) {
  return t.has("omega") ? AttitudeConvention::kOpk : t.has("roll") ? AttitudeConvention::kRpyNed : AttitudeConvention::kNone;
}

template <class Lazy = void>
core::Result<std::vector<trajectory::NavSample>> trajectory_from_table(const Table& t, core::AngleUnit unit) {
  if (auto s = detail::check_nav_header(t); !s.ok()) return s;
  std::vector<trajectory::NavSample> out;
  out.reserve(t.num_rows());
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    trajectory::NavSample n;
    auto time = t.number(r, "time");
    if (!time.ok()) return time.status();
    n.time_s = *time;
    if (!out.empty() && !(n.time_s > out.back().time_s))
      return t.error(r, "time", "times must be strictly increasing (previous " + detail::format_double(out.back().time_s) + ")",
                     *t.text(r, "time"), core::StatusCode::kInvalidArgument)
          .to_status();
    detail::NavFields f;
    if (auto s = detail::read_nav_fields(t, r, unit, &f); !s.ok()) return s;
    n.position_in_n = f.position;
    if (f.sigma_position.allFinite()) n.sigma_position_m = f.sigma_position;
    n.has_velocity = f.has_velocity;
    n.velocity_in_n = f.velocity_mps;
    if (f.sigma_velocity_mps.allFinite()) n.sigma_velocity_mps = f.sigma_velocity_mps;
    n.has_attitude = f.attitude != AttitudeConvention::kNone;
    if (f.attitude == AttitudeConvention::kOpk) n.n_from_b = lie::from_opk(f.angles_rad[0], f.angles_rad[1], f.angles_rad[2]);
    if (f.attitude == AttitudeConvention::kRpyNed)
      n.n_from_b = lie::from_rpy_ned(f.angles_rad[0], f.angles_rad[1], f.angles_rad[2]);
    if (f.sigma_angles_rad.allFinite()) n.sigma_attitude_rad = f.sigma_angles_rad;
    n.has_angular_rate = f.has_angular_rate;
    n.angular_rate_in_b = f.angular_rate_radps;
    if (f.sigma_angular_rate_radps.allFinite()) n.sigma_angular_rate_radps = f.sigma_angular_rate_radps;
    out.push_back(n);
  }
  return out;
}

template <class Lazy = void>
core::Result<std::vector<trajectory::NavSample>> parse_trajectory(std::string_view text, const std::string& source,
                                                                         core::AngleUnit unit) {
  auto t = parse_table(text, source, trajectory_schema());
  if (!t.ok()) return t.status();
  return trajectory_from_table(*t, unit);
}

template <class Lazy = void>
core::Result<std::vector<trajectory::NavSample>> read_trajectory(const std::filesystem::path& file,
                                                                        core::AngleUnit unit) {
  auto t = read_table(file, trajectory_schema());
  if (!t.ok()) return t.status();
  return trajectory_from_table(*t, unit);
}

/// Writes samples with attitude as `convention` (kRpyNed: n is NED; kOpk: n is the mapping frame)
/// in `unit`. Optional groups are written when every sample has them. Fails on a non-finite value.
template <class Lazy = void>
core::Result<std::string> format_trajectory(const std::vector<trajectory::NavSample>& samples,
                                                   AttitudeConvention convention, core::AngleUnit unit) {
  detail::NavWriter w;
  w.unit = unit;
  w.convention = convention == AttitudeConvention::kNone ? AttitudeConvention::kOpk : convention;
  w.attitude = !samples.empty() && convention != AttitudeConvention::kNone;
  if (samples.empty()) w.sigma_position = w.velocity = w.rate = w.sigma_attitude = false;
  for (const auto& s : samples) {
    w.sigma_position = w.sigma_position && s.sigma_position_m.allFinite();
    w.attitude = w.attitude && s.has_attitude;
    w.sigma_attitude = w.sigma_attitude && s.sigma_attitude_rad.allFinite();
    w.velocity = w.velocity && s.has_velocity;
    w.sigma_velocity = w.sigma_velocity && s.sigma_velocity_mps.allFinite();
    w.rate = w.rate && s.has_angular_rate;
    w.sigma_rate = w.sigma_rate && s.sigma_angular_rate_radps.allFinite();
  }
  std::vector<std::string> cols{"time"};
  w.columns(&cols);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const auto& s = samples[k];
    detail::NavFields f;
    f.position = s.position_in_n;
    f.sigma_position = s.sigma_position_m;
    if (w.attitude) {
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = s.n_from_b;
      core::Status st;
      if (w.convention == AttitudeConvention::kOpk) {
        lie::Opk<double> a{};
        st = lie::to_opk(R.data(), &a);
        f.angles_rad = {a.omega, a.phi, a.kappa};
      } else {
        lie::RpyNed<double> a{};
        st = lie::to_rpy_ned(R.data(), &a);
        f.angles_rad = {a.roll, a.pitch, a.yaw};
      }
      if (!st.ok()) return st.with_context("trajectory sample " + core::to_text(k));
    }
    f.sigma_angles_rad = s.sigma_attitude_rad;
    f.velocity_mps = s.velocity_in_n;
    f.sigma_velocity_mps = s.sigma_velocity_mps;
    f.angular_rate_radps = s.angular_rate_in_b;
    f.sigma_angular_rate_radps = s.sigma_angular_rate_radps;
    std::vector<std::string> row{detail::format_double(s.time_s)};
    w.values(f, &row);
    for (const auto& v : row)
      if (v == "nan" || v == "inf" || v == "-inf")
        return core::Status::invalid_argument("trajectory sample " + core::to_text(k) + ": non-finite value");
    rows.push_back(std::move(row));
  }
  return format_table({"iso trajectory, angles in " + std::string(core::to_string(unit))}, cols, rows);
}

}  // namespace iso::io
