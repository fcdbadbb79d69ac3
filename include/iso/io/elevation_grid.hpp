#pragma once
/// \file
/// ESRI ASCII grid (`.asc`, GDAL driver AAIGrid) -> `frames::ElevationGrid` (a DEM for the
/// simulator, direct georeferencing on terrain and planning).
///
///     ncols        111
///     nrows        111
///     xllcorner    288776.25        (or xllcenter)
///     yllcorner    9110771.41       (or yllcenter)
///     cellsize     89.994           (or dx and dy, as GDAL writes for non-square cells)
///     NODATA_value -32768           (optional)
///      38.0 49 64 ...               nrows lines of ncols heights, the FIRST line is the NORTHERN edge
///
/// Conventions
/// - Header keys are case-insensitive, in any order, one `key value` per line; each of ncols, nrows,
///   x, y and the cell size exactly once. The header ends at the first line that starts with a
///   number. Blank lines are ignored.
/// - Grid nodes are the cell centres: with `xllcorner`, x0 = xllcorner + dx / 2 (with `xllcenter`,
///   x0 = xllcenter); the southern row's centre is at yllcorner + dy / 2 (or yllcenter).
/// - Rows are kept in file order: grid row i = i-th data line, so row 0 is the NORTHERN row; the
///   ElevationGrid has its origin at the north-west node and a NEGATIVE node step dy = -cellsize
///   (node(col, row) at x0 + col dx, y_north - row cellsize). Bilinear sampling covers the node
///   extent [x0, x0 + (ncols - 1) dx] x [y_south, y_north], i.e. half a cell less than the raster
///   footprint on each side.
/// - Each grid row is one text line with exactly ncols values (what GDAL and ArcGIS write); a short
///   or long row, missing or extra rows are errors. Cells equal to NODATA_value become NaN.
/// - Coordinates are in the file's CRS (the `.prj` beside it, not read here) and are not
///   converted: metres for a projected CRS, degrees for a geographic one.
/// - Numbers are parsed locale-independently (std::from_chars); NaN/inf text is rejected.
///
/// Errors (parse_error / invalid_argument): `source:line:column: field 'name': what (value 'text')`,
/// for a missing key `source: field 'name': missing header key ...`. Nothing is half-loaded.
///
/// Written as templates (`template <class Lazy = void>`) so a TU pays only for what it calls.

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/io/detail/text.hpp"

namespace iso::io {

/// Parses the text of an ESRI ASCII grid; `source` names it in messages (a file name).
/// Returns the grid with row 0 = northern row and dy = -cellsize (see the file comment).
template <class Lazy = void>
core::Result<frames::ElevationGrid> parse_esri_ascii_grid(std::string_view text, const std::string& source) {
  auto fail = [&](int line, int column, const std::string& field, std::string_view value, const std::string& msg,
                  core::StatusCode code = core::StatusCode::kParseError) {
    return core::input_error(source, line, column, field, std::string(value), msg, code).to_status();
  };
  using Token = core::Field;  // text, 1-based column
  auto split = [](std::string_view l, std::vector<Token>& out) { core::split_fields(l, &out); };
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM

  // Header.
  enum Key { kNcols, kNrows, kXCorner, kXCenter, kYCorner, kYCenter, kCellsize, kDx, kDy, kNodata, kNumKeys };
  static const char* const kNames[kNumKeys] = {"ncols",     "nrows",    "xllcorner", "xllcenter", "yllcorner",
                                               "yllcenter", "cellsize", "dx",        "dy",        "nodata_value"};
  double value[kNumKeys] = {};
  int line_of[kNumKeys] = {};  // 0: not given
  int ivalue[2] = {0, 0};
  std::vector<Token> tok;
  core::Lines lines(text);  // without "\n" / "\r\n"
  int line_no = 0;
  auto next_line = [&](std::string_view& out) {
    if (!lines.next(&out)) return false;
    line_no = lines.number();
    return true;
  };
  std::string_view line;
  bool have_data_line = false;
  while (next_line(line)) {
    split(line, tok);
    if (tok.empty()) continue;
    const char c0 = tok[0].text[0];
    const bool is_key = (c0 >= 'a' && c0 <= 'z') || (c0 >= 'A' && c0 <= 'Z');
    if (!is_key) {
      have_data_line = true;
      break;
    }
    int key = -1;
    for (int k = 0; k < kNumKeys; ++k)
      if (detail::iequals(tok[0].text, kNames[k])) key = k;
    if (key < 0)
      return fail(line_no, tok[0].column, "header", tok[0].text,
                  "unknown header key (valid, case-insensitive: ncols, nrows, xllcorner or xllcenter, yllcorner or "
                  "yllcenter, cellsize or dx and dy, NODATA_value)");
    const std::string name = kNames[key];
    if (line_of[key] > 0)
      return fail(line_no, tok[0].column, name, tok[0].text,
                  "header key given twice (first on line " + core::to_text(line_of[key]) + ")");
    if (tok.size() != 2)
      return fail(line_no, tok.size() < 2 ? tok[0].column : tok[2].column, name,
                  tok.size() < 2 ? std::string_view() : tok[2].text,
                  tok.size() < 2 ? "header key without a value" : "expected one value after the key");
    const Token& v = tok[1];
    if (key == kNcols || key == kNrows) {
      int n = 0;
      if (std::string why = detail::parse_int(v.text, &n); !why.empty()) return fail(line_no, v.column, name, v.text, why);
      if (n < 2)
        return fail(line_no, v.column, name, v.text, "must be >= 2 (a bilinear grid needs 2 x 2 nodes)",
                    core::StatusCode::kInvalidArgument);
      ivalue[key] = n;
    } else {
      double d = 0;
      if (std::string why = detail::parse_double(v.text, &d); !why.empty())
        return fail(line_no, v.column, name, v.text, why);
      if ((key == kCellsize || key == kDx || key == kDy) && !(d > 0))
        return fail(line_no, v.column, name, v.text, "cell size must be > 0", core::StatusCode::kInvalidArgument);
      value[key] = d;
    }
    line_of[key] = line_no;
  }
  const std::string where = have_data_line ? "before the data on line " + core::to_text(line_no) : "no data lines";
  auto missing = [&](const std::string& name, const std::string& why) {
    return fail(0, 0, name, "", "missing header key (" + why + "; " + where + ")");
  };
  if (!line_of[kNcols]) return missing("ncols", "number of columns");
  if (!line_of[kNrows]) return missing("nrows", "number of rows");
  if (line_of[kXCorner] && line_of[kXCenter])
    return fail(line_of[kXCenter], 1, "xllcenter", "", "both xllcorner (line " + core::to_text(line_of[kXCorner]) +
                                                             ") and xllcenter given, expected one");
  if (line_of[kYCorner] && line_of[kYCenter])
    return fail(line_of[kYCenter], 1, "yllcenter", "", "both yllcorner (line " + core::to_text(line_of[kYCorner]) +
                                                             ") and yllcenter given, expected one");
  if (!line_of[kXCorner] && !line_of[kXCenter]) return missing("xllcorner", "or xllcenter");
  if (!line_of[kYCorner] && !line_of[kYCenter]) return missing("yllcorner", "or yllcenter");
  if (line_of[kCellsize] && (line_of[kDx] || line_of[kDy]))
    return fail(line_of[line_of[kDx] ? kDx : kDy], 1, line_of[kDx] ? "dx" : "dy", "",
                "both cellsize (line " + core::to_text(line_of[kCellsize]) + ") and dx/dy given, expected one");
  if (!line_of[kCellsize] && !(line_of[kDx] && line_of[kDy]))
    return missing(line_of[kDx] ? "dy" : line_of[kDy] ? "dx" : "cellsize", "cellsize, or dx and dy");
  const int cols = ivalue[kNcols], rows = ivalue[kNrows];
  constexpr long long kMaxNodes = 100000000LL;  // 800 MB of doubles
  if (static_cast<long long>(cols) * rows > kMaxNodes)
    return fail(line_of[kNcols], 1, "ncols", core::to_text(cols) + " x " + core::to_text(rows),
                "grid too large (more than 1e8 nodes)", core::StatusCode::kInvalidArgument);
  const double dx = line_of[kCellsize] ? value[kCellsize] : value[kDx];
  const double step_y = line_of[kCellsize] ? value[kCellsize] : value[kDy];
  const double x0 = line_of[kXCorner] ? value[kXCorner] + 0.5 * dx : value[kXCenter];
  const double y_south = line_of[kYCorner] ? value[kYCorner] + 0.5 * step_y : value[kYCenter];
  const double y_north = y_south + (rows - 1) * step_y;
  const bool has_nodata = line_of[kNodata] > 0;
  const double nodata = value[kNodata];

  // Data: one line per grid row, the first the northern one.
  std::vector<double> h(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  int row = 0;
  bool first = true;
  while (first ? have_data_line : next_line(line)) {
    if (!first) split(line, tok);
    first = false;
    if (tok.empty()) continue;
    if (row == rows)
      return fail(line_no, tok[0].column, "height", tok[0].text,
                  "too many rows: the header declares nrows = " + core::to_text(rows) + " (line " +
                      core::to_text(line_of[kNrows]) + ")");
    if (tok.size() != static_cast<std::size_t>(cols)) {
      const bool too_many = tok.size() > static_cast<std::size_t>(cols);
      const Token& t = too_many ? tok[static_cast<std::size_t>(cols)] : tok.back();
      return fail(line_no, t.column, "height", t.text,
                  "grid row " + core::to_text(row + 1) + " has " + core::to_text(tok.size()) + " values, expected ncols = " +
                      core::to_text(cols) + (too_many ? " (too many values)" : " (short row)"));
    }
    for (int j = 0; j < cols; ++j) {
      const Token& t = tok[static_cast<std::size_t>(j)];
      double d = 0;
      if (std::string why = detail::parse_double(t.text, &d); !why.empty())
        return fail(line_no, t.column, "height", t.text,
                    "grid row " + core::to_text(row + 1) + ", column " + core::to_text(j + 1) + ": " + why);
      if (has_nodata && d == nodata) d = std::numeric_limits<double>::quiet_NaN();
      h[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(j)] = d;
    }
    ++row;
  }
  if (row < rows)
    return fail(line_no, 0, "nrows", core::to_text(rows),
                "file ends after " + core::to_text(row) + " grid rows, the header (line " +
                    core::to_text(line_of[kNrows]) + ") declares " + core::to_text(rows));
  auto g = frames::ElevationGrid::create(x0, y_north, dx, -step_y, cols, rows, std::move(h));
  if (!g.ok()) {
    core::Status s = g.status();
    return s.with_context(source);
  }
  return g;
}

/// Reads an ESRI ASCII grid file (see parse_esri_ascii_grid); io_error when it cannot be read.
template <class Lazy = void>
core::Result<frames::ElevationGrid> read_esri_ascii_grid(const std::filesystem::path& file) {
  auto text = detail::read_file(file);
  if (!text.ok()) return text.status();
  return parse_esri_ascii_grid(*text, file.string());
}

}  // namespace iso::io
