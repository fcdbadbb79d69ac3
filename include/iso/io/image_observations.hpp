#pragma once
/// \file
/// Image observations table: one measured image point per line (docs/formats.md).
///
///     # image point x y sigma_x sigma_y
///     img0 t12 -3.20715 4.11802 0.0048 0.0048
///
/// | column            | required | meaning                                                   |
/// |-------------------|----------|-----------------------------------------------------------|
/// | image             | yes      | image id (matches the exterior orientation table)         |
/// | point             | yes      | object point id (control/check ids from the point table; any other id is a tie point) |
/// | x, y              | yes      | image coordinates in the file's unit (mm or px, set by the project) |
/// | sigma_x, sigma_y  | no       | standard deviations in the same unit, > 0 (both or none)  |
///
/// Coordinates are kept in the file's unit here; `load_project` converts px -> mm (see project.hpp).
/// Errors: unknown/missing columns, non-numbers, NaN/inf, sigmas <= 0, a repeated (image, point) pair.

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/io/table.hpp"

namespace iso::io {

/// One image measurement as read (file units).
struct ImageObservationRecord {
  std::string image, point;
  double x = 0.0, y = 0.0;
  double sigma_x = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not given
  double sigma_y = std::numeric_limits<double>::quiet_NaN();
  int line = 0;  ///< 1-based source line (0 when not read from a file)
  bool has_sigma() const { return std::isfinite(sigma_x) && std::isfinite(sigma_y); }
};

template <class Lazy = void>
const TableSchema& image_observations_schema() {
  static const TableSchema kSchema{"image observations",
                                   {{"image", true}, {"point", true}, {"x", true}, {"y", true},
                                    {"sigma_x", false}, {"sigma_y", false}}};
  return kSchema;
}

/// Records of an already parsed table.
template <class Lazy = void>
core::Result<std::vector<ImageObservationRecord>> image_observations_from_table(const Table& t) {
  if (auto s = t.all_or_none({"sigma_x", "sigma_y"}); !s.ok()) return s;
  std::vector<ImageObservationRecord> out;
  out.reserve(t.num_rows());
  std::map<std::pair<std::string, std::string>, int> seen;
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    ImageObservationRecord rec;
    rec.line = t.line(r);
    auto image = t.text(r, "image");
    if (!image.ok()) return image.status();
    auto point = t.text(r, "point");
    if (!point.ok()) return point.status();
    auto x = t.number(r, "x");
    if (!x.ok()) return x.status();
    auto y = t.number(r, "y");
    if (!y.ok()) return y.status();
    rec.image = *image;
    rec.point = *point;
    rec.x = *x;
    rec.y = *y;
    if (t.has_value(r, "sigma_x") || t.has_value(r, "sigma_y")) {
      auto sx = t.positive(r, "sigma_x");
      if (!sx.ok()) return sx.status();
      auto sy = t.positive(r, "sigma_y");
      if (!sy.ok()) return sy.status();
      rec.sigma_x = *sx;
      rec.sigma_y = *sy;
    }
    auto [it, inserted] = seen.emplace(std::make_pair(rec.image, rec.point), rec.line);
    if (!inserted)
      return t.row_error(r, "duplicate observation of point '" + rec.point + "' in image '" + rec.image +
                                "' (first on line " + core::to_text(it->second) + ")");
    out.push_back(std::move(rec));
  }
  return out;
}

template <class Lazy = void>
core::Result<std::vector<ImageObservationRecord>> parse_image_observations(std::string_view text,
                                                                                  const std::string& source) {
  auto t = parse_table(text, source, image_observations_schema());
  if (!t.ok()) return t.status();
  return image_observations_from_table(*t);
}

template <class Lazy = void>
core::Result<std::vector<ImageObservationRecord>> read_image_observations(const std::filesystem::path& file) {
  auto t = read_table(file, image_observations_schema());
  if (!t.ok()) return t.status();
  return image_observations_from_table(*t);
}

/// Whitespace table with shortest round-trip numbers; sigmas written when every record has them.
/// `unit` ("mm" or "px") is written into the leading comment.
template <class Lazy = void>
std::string format_image_observations(const std::vector<ImageObservationRecord>& records,
                                             const std::string& unit = "mm") {
  bool sig = !records.empty();
  for (const auto& r : records) sig = sig && r.has_sigma();
  std::vector<std::string> cols{"image", "point", "x", "y"};
  if (sig) {
    cols.push_back("sigma_x");
    cols.push_back("sigma_y");
  }
  std::vector<std::vector<std::string>> rows;
  rows.reserve(records.size());
  for (const auto& r : records) {
    std::vector<std::string> row{r.image, r.point, detail::format_double(r.x), detail::format_double(r.y)};
    if (sig) {
      row.push_back(detail::format_double(r.sigma_x));
      row.push_back(detail::format_double(r.sigma_y));
    }
    rows.push_back(std::move(row));
  }
  return format_table({"iso image observations, unit " + unit}, cols, rows);
}

template <class Lazy = void>
core::Status write_image_observations(const std::filesystem::path& file,
                                             const std::vector<ImageObservationRecord>& records,
                                             const std::string& unit = "mm") {
  return detail::write_file(file, format_image_observations(records, unit));
}

}  // namespace iso::io
