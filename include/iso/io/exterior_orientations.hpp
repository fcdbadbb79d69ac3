#pragma once
/// \file
/// Exterior orientation / GNSS-IMU table: one event per image (docs/formats.md).
///
///     # image time X Y Z omega phi kappa sigma_X sigma_Y sigma_Z sigma_omega sigma_phi sigma_kappa strip camera
///     img0 1000.0 -200.0 -62.5 120.3 0.51 -1.2 0.3 0.02 0.02 0.04 0.014 0.014 0.014 0 cam0
///
/// | column                                | required | meaning                                        |
/// |---------------------------------------|----------|------------------------------------------------|
/// | image                                 | yes      | image id, unique per `set`                     |
/// | time                                  | no       | event time mark, s                             |
/// | X, Y, Z                               | yes      | GNSS antenna (or projection centre) position, m, in the table's CRS |
/// | omega, phi, kappa                     | no       | attitude R_c^m = Rx(omega) Ry(phi) Rz(kappa) (eq 4.2.2) of the camera-aligned body, mapping frame |
/// | roll, pitch, yaw                      | no       | IMU body attitude w.r.t. local NED (eqs 2.6.1-2.6.2); not with omega phi kappa |
/// | sigma_X, sigma_Y, sigma_Z             | no       | position sigmas, m, > 0                        |
/// | sigma_omega.. / sigma_roll..          | no       | attitude sigmas (angle unit), > 0, about the body axes |
/// | vx, vy, vz, sigma_vx, sigma_vy, sigma_vz | no    | antenna velocity in the mapping frame axes, m/s |
/// | rate_x, rate_y, rate_z, sigma_rate_*  | no       | body angular rate omega_nb^b (angle unit / s)  |
/// | strip                                 | no       | flight line index >= 0 (-1: none)              |
/// | camera                                | no       | camera id (default: the only / first camera)   |
/// | set                                   | no       | navigation system index >= 0 (redundant IMUs), default 0 |
/// | position_control, attitude_control    | no       | how this event's GNSS position / IMU attitude enters: `config` (default: the method's), `absolute`, `relative`, `none` (`method::EventControl`; thesis CR1 B2/C2 mixes absolute and relative events) |
///
/// Angles are in the unit given by the caller (project key `units.angles`: deg, gon or rad); the
/// records hold radians. Errors: as every table, plus a mixed attitude convention, incomplete
/// column groups and a repeated (image, set).

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/io/detail/nav_columns.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/io/table.hpp"
#include "iso/method/image_block.hpp"

namespace iso::io {

/// One event as read: SI units and radians (attitude still in its convention, not yet in the block).
struct ExteriorOrientationRecord {
  std::string image;
  bool has_time = false;
  double time_s = 0.0;
  detail::NavFields nav;
  int strip = -1;
  std::string camera;  ///< empty: not given
  int set = 0;
  method::EventControl position_control = method::EventControl::kFromConfig;
  method::EventControl attitude_control = method::EventControl::kFromConfig;
  int line = 0;
};

/// The table text of a per-event control choice, and back (`config`, `absolute`, `relative`, `none`).
inline const char* to_string(method::EventControl c) {
  switch (c) {
    case method::EventControl::kFromConfig: return "config";
    case method::EventControl::kNone: return "none";
    case method::EventControl::kAbsolute: return "absolute";
    case method::EventControl::kRelative: return "relative";
  }
  return "config";
}
inline bool event_control_from_string(const std::string& s, method::EventControl* c) {
  for (auto v : {method::EventControl::kFromConfig, method::EventControl::kNone, method::EventControl::kAbsolute,
                 method::EventControl::kRelative})
    if (s == to_string(v)) {
      *c = v;
      return true;
    }
  return false;
}

template <class Lazy = void>
const TableSchema& exterior_orientations_schema() {
  static const TableSchema kSchema = [] {
    TableSchema s{"exterior orientations", {{"image", true}, {"time", false}}};
    for (auto& c : detail::nav_columns()) s.columns.push_back(c);
    s.columns.insert(s.columns.end(), {{"strip", false}, {"camera", false}, {"set", false}, {"position_control", false},
                                       {"attitude_control", false}});
    return s;
  }();
  return kSchema;
}

template <class Lazy = void>
core::Result<std::vector<ExteriorOrientationRecord>> exterior_orientations_from_table(const Table& t,
                                                                                             core::AngleUnit unit) {
  if (auto s = detail::check_nav_header(t); !s.ok()) return s;
  std::vector<ExteriorOrientationRecord> out;
  std::map<std::pair<std::string, int>, int> seen;
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    ExteriorOrientationRecord rec;
    rec.line = t.line(r);
    auto id = t.text(r, "image");
    if (!id.ok()) return id.status();
    rec.image = *id;
    if (t.has_value(r, "time")) {
      auto v = t.number(r, "time");
      if (!v.ok()) return v.status();
      rec.has_time = true;
      rec.time_s = *v;
    }
    if (auto s = detail::read_nav_fields(t, r, unit, &rec.nav); !s.ok()) return s;
    if (t.has_value(r, "strip")) {
      auto v = t.integer(r, "strip");
      if (!v.ok()) return v.status();
      if (*v < -1)
        return t.error(r, "strip", "must be >= 0 (or -1: no strip)", *t.text(r, "strip"), core::StatusCode::kInvalidArgument)
            .to_status();
      rec.strip = *v;
    }
    if (t.has_value(r, "camera")) rec.camera = *t.text(r, "camera");
    if (t.has_value(r, "set")) {
      auto v = t.integer(r, "set");
      if (!v.ok()) return v.status();
      if (*v < 0 || *v > 1000)
        return t.error(r, "set", "must be in [0, 1000]", *t.text(r, "set"), core::StatusCode::kInvalidArgument).to_status();
      rec.set = *v;
    }
    for (auto [col, dst] : {std::pair<const char*, method::EventControl*>{"position_control", &rec.position_control},
                            {"attitude_control", &rec.attitude_control}}) {
      if (!t.has_value(r, col)) continue;
      const std::string v = *t.text(r, col);
      if (!event_control_from_string(v, dst))
        return t.error(r, col, "expected config, absolute, relative or none", v, core::StatusCode::kInvalidArgument).to_status();
    }
    auto [it, inserted] = seen.emplace(std::make_pair(rec.image, rec.set), rec.line);
    if (!inserted)
      return t.error(r, "image",
                     "duplicate image id in navigation set " + core::to_text(rec.set) + " (first on line " +
                         core::to_text(it->second) + ")",
                     rec.image, core::StatusCode::kInvalidArgument)
          .to_status();
    out.push_back(std::move(rec));
  }
  return out;
}

template <class Lazy = void>
core::Result<std::vector<ExteriorOrientationRecord>> parse_exterior_orientations(std::string_view text,
                                                                                        const std::string& source,
                                                                                        core::AngleUnit unit) {
  auto t = parse_table(text, source, exterior_orientations_schema());
  if (!t.ok()) return t.status();
  return exterior_orientations_from_table(*t, unit);
}

template <class Lazy = void>
core::Result<std::vector<ExteriorOrientationRecord>> read_exterior_orientations(const std::filesystem::path& file,
                                                                                       core::AngleUnit unit) {
  auto t = read_table(file, exterior_orientations_schema());
  if (!t.ok()) return t.status();
  return exterior_orientations_from_table(*t, unit);
}

/// Whitespace table in `unit`. Optional groups are written when every record has them; the
/// attitude convention is that of the first record with attitude (all must agree, else the others
/// are written without attitude — callers convert first).
template <class Lazy = void>
std::string format_exterior_orientations(const std::vector<ExteriorOrientationRecord>& records,
                                                core::AngleUnit unit) {
  detail::NavWriter w;
  w.unit = unit;
  bool time = !records.empty(), strip = false, camera = !records.empty(), set = false, control = false;
  w.attitude = !records.empty();
  w.convention = records.empty() ? AttitudeConvention::kOpk : records.front().nav.attitude;
  w.attitude = w.convention != AttitudeConvention::kNone;
  for (const auto& r : records) {
    time = time && r.has_time;
    strip = strip || r.strip >= 0;
    camera = camera && !r.camera.empty();
    set = set || r.set != 0;
    control = control || r.position_control != method::EventControl::kFromConfig ||
              r.attitude_control != method::EventControl::kFromConfig;
    w.sigma_position = w.sigma_position && r.nav.sigma_position.allFinite();
    w.attitude = w.attitude && r.nav.attitude == w.convention;
    w.sigma_attitude = w.sigma_attitude && r.nav.sigma_angles_rad.allFinite();
    w.velocity = w.velocity && r.nav.has_velocity;
    w.sigma_velocity = w.sigma_velocity && r.nav.sigma_velocity_mps.allFinite();
    w.rate = w.rate && r.nav.has_angular_rate;
    w.sigma_rate = w.sigma_rate && r.nav.sigma_angular_rate_radps.allFinite();
  }
  if (records.empty()) w.sigma_position = w.sigma_attitude = w.velocity = w.rate = false;
  std::vector<std::string> cols{"image"};
  if (time) cols.push_back("time");
  w.columns(&cols);
  if (strip) cols.push_back("strip");
  if (camera) cols.push_back("camera");
  if (set) cols.push_back("set");
  if (control) cols.insert(cols.end(), {"position_control", "attitude_control"});
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : records) {
    std::vector<std::string> row{r.image};
    if (time) row.push_back(detail::format_double(r.time_s));
    w.values(r.nav, &row);
    if (strip) row.push_back(core::to_text(r.strip));
    if (camera) row.push_back(r.camera);
    if (set) row.push_back(core::to_text(r.set));
    if (control) row.insert(row.end(), {to_string(r.position_control), to_string(r.attitude_control)});
    rows.push_back(std::move(row));
  }
  return format_table({"iso exterior orientations, angles in " + std::string(core::to_string(unit))}, cols, rows);
}

template <class Lazy = void>
core::Status write_exterior_orientations(const std::filesystem::path& file,
                                                const std::vector<ExteriorOrientationRecord>& records,
                                                core::AngleUnit unit) {
  return detail::write_file(file, format_exterior_orientations(records, unit));
}

}  // namespace iso::io
