#pragma once
/// \file
/// Control / check point table (GCP, ChP): surveyed object points (docs/formats.md).
///
///     # id X Y Z sigma_X sigma_Y sigma_Z role
///     gcp1 512345.120 5401234.560 412.300 0.01 0.01 0.02 control
///
/// | column                    | required | meaning                                               |
/// |---------------------------|----------|-------------------------------------------------------|
/// | id                        | yes      | point id, unique                                      |
/// | X, Y, Z                   | yes      | coordinates in the table's CRS (project key `crs`; default the mapping frame), m (deg for EPSG:4326: X = lat, Y = lon) |
/// | sigma_X, sigma_Y, sigma_Z | no       | standard deviations, m, > 0 (all three or none)       |
/// | role                      | no       | `control` (default), `check` or `tie` (aliases gcp, chp) |
///
/// Errors: unknown/missing columns, non-numbers, NaN/inf, sigmas <= 0, unknown role, duplicate id.

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/io/table.hpp"
#include "iso/method/image_block.hpp"

namespace iso::io {

struct ControlPointRecord {
  std::string id;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< NaN: not given
  method::PointRole role = method::PointRole::kControl;
  int line = 0;
  bool has_sigma() const { return sigma.allFinite(); }
};

template <class Lazy = void>
const char* role_name(method::PointRole r) {
  switch (r) {
    case method::PointRole::kControl: return "control";
    case method::PointRole::kCheck: return "check";
    case method::PointRole::kTie: return "tie";
  }
  return "control";
}

/// "control"/"gcp", "check"/"chp", "tie" (case-insensitive) -> role.
template <class Lazy = void>
core::Result<method::PointRole> parse_role(std::string_view s) {
  if (detail::iequals(s, "control") || detail::iequals(s, "gcp")) return method::PointRole::kControl;
  if (detail::iequals(s, "check") || detail::iequals(s, "chp")) return method::PointRole::kCheck;
  if (detail::iequals(s, "tie")) return method::PointRole::kTie;
  return core::Status::invalid_argument("unknown role (valid: control, check, tie; aliases gcp, chp)");
}

template <class Lazy = void>
const TableSchema& control_points_schema() {
  static const TableSchema kSchema{"control points",
                                   {{"id", true}, {"x", true}, {"y", true}, {"z", true}, {"sigma_x", false},
                                    {"sigma_y", false}, {"sigma_z", false}, {"role", false}}};
  return kSchema;
}

template <class Lazy = void>
core::Result<std::vector<ControlPointRecord>> control_points_from_table(const Table& t) {
  if (auto s = t.all_or_none({"sigma_X", "sigma_Y", "sigma_Z"}); !s.ok()) return s;
  std::vector<ControlPointRecord> out;
  std::map<std::string, int> seen;
  static const char* const kXyz[3] = {"X", "Y", "Z"};
  static const char* const kSig[3] = {"sigma_X", "sigma_Y", "sigma_Z"};
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    ControlPointRecord rec;
    rec.line = t.line(r);
    auto id = t.text(r, "id");
    if (!id.ok()) return id.status();
    rec.id = *id;
    for (int k = 0; k < 3; ++k) {
      auto v = t.number(r, kXyz[k]);
      if (!v.ok()) return v.status();
      rec.xyz[k] = *v;
    }
    bool any_sigma = false;
    for (int k = 0; k < 3; ++k) any_sigma = any_sigma || t.has_value(r, kSig[k]);
    if (any_sigma)
      for (int k = 0; k < 3; ++k) {
        auto v = t.positive(r, kSig[k]);
        if (!v.ok()) return v.status();
        rec.sigma[k] = *v;
      }
    if (t.has_value(r, "role")) {
      const std::string text = *t.text(r, "role");
      auto role = parse_role(text);
      if (!role.ok())
        return t.error(r, "role", role.status().message(), text, core::StatusCode::kInvalidArgument).to_status();
      rec.role = *role;
    }
    auto [it, inserted] = seen.emplace(rec.id, rec.line);
    if (!inserted)
      return t.error(r, "id", "duplicate point id (first on line " + core::to_text(it->second) + ")", rec.id,
                     core::StatusCode::kInvalidArgument)
          .to_status();
    out.push_back(std::move(rec));
  }
  return out;
}

template <class Lazy = void>
core::Result<std::vector<ControlPointRecord>> parse_control_points(std::string_view text,
                                                                          const std::string& source) {
  auto t = parse_table(text, source, control_points_schema());
  if (!t.ok()) return t.status();
  return control_points_from_table(*t);
}

template <class Lazy = void>
core::Result<std::vector<ControlPointRecord>> read_control_points(const std::filesystem::path& file) {
  auto t = read_table(file, control_points_schema());
  if (!t.ok()) return t.status();
  return control_points_from_table(*t);
}

/// Whitespace table; sigmas written when every record has them; role always written.
template <class Lazy = void>
std::string format_control_points(const std::vector<ControlPointRecord>& records,
                                         const std::string& crs_comment = "") {
  bool sig = !records.empty();
  for (const auto& r : records) sig = sig && r.has_sigma();
  std::vector<std::string> cols{"id", "X", "Y", "Z"};
  if (sig) cols.insert(cols.end(), {"sigma_X", "sigma_Y", "sigma_Z"});
  cols.push_back("role");
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : records) {
    std::vector<std::string> row{r.id};
    for (int k = 0; k < 3; ++k) row.push_back(detail::format_double(r.xyz[k]));
    if (sig)
      for (int k = 0; k < 3; ++k) row.push_back(detail::format_double(r.sigma[k]));
    row.push_back(role_name(r.role));
    rows.push_back(std::move(row));
  }
  std::vector<std::string> comments{"iso control points" + (crs_comment.empty() ? std::string() : ", " + crs_comment)};
  return format_table(comments, cols, rows);
}

template <class Lazy = void>
core::Status write_control_points(const std::filesystem::path& file, const std::vector<ControlPointRecord>& records,
                                         const std::string& crs_comment = "") {
  return detail::write_file(file, format_control_points(records, crs_comment));
}

}  // namespace iso::io
