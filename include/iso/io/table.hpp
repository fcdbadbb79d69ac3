#pragma once
/// \file
/// `Table`: the plain-text table reader behind every iso table format (image observations, control
/// points, exterior orientations, trajectories; docs/formats.md).
///
/// Format
/// - One record per line. Fields separated by whitespace, or by commas (CSV) when the header line
///   contains a comma: detected per file. In CSV an empty field means "not given" for that row.
/// - `#` starts a comment (whole line or the rest of a line). Blank lines are ignored. CR LF and
///   a UTF-8 byte order mark are accepted.
/// - Header: the column names, in any order. It is either the first non-comment line when every
///   one of its fields is a column name of the schema (`image,point,x,y`), or else the last comment
///   line before the first data line (`# image point x y sigma_x sigma_y`). Column names are
///   case-insensitive. Unknown and repeated columns are errors (typo protection); optional columns
///   may be absent.
/// - Numbers: decimal or scientific (`-1.5`, `+2e-3`), parsed with std::from_chars (no locale),
///   the whole field must be consumed; NaN, infinity and values beyond the double range are
///   rejected.
///
/// Errors are `core::InputError` messages `source:line:column: field 'name': what (value 'text')`,
/// with the 1-based line and the 1-based character column where the field starts.

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/detail/text.hpp"

namespace iso::io {

/// One column of a schema.
struct ColumnSpec {
  std::string name;       ///< canonical (lower-case) name, e.g. "sigma_x"
  bool required = true;   ///< false: the column may be absent
};

/// What a table may contain. `what` names the table in messages ("image observations").
struct TableSchema {
  std::string what;
  std::vector<ColumnSpec> columns;

  /// "image, point, x, y, sigma_x (optional), ..." for messages.
  std::string describe() const {
    std::string s;
    for (const auto& c : columns) s += (s.empty() ? "" : ", ") + c.name + (c.required ? "" : " (optional)");
    return s;
  }
  int find(std::string_view name) const {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (detail::iequals(columns[k].name, name)) return static_cast<int>(k);
    return -1;
  }
};

enum class Delimiter { kWhitespace, kComma };

/// A parsed table: header and the data rows as text, with typed access by column name.
class Table {
 public:
  const std::string& source() const noexcept { return source_; }
  Delimiter delimiter() const noexcept { return delimiter_; }
  std::size_t num_rows() const noexcept { return rows_.size(); }
  int header_line() const noexcept { return header_line_; }
  /// 1-based line number of a data row.
  int line(std::size_t row) const { return rows_[row].line; }
  /// True when the header names `column` (a schema name).
  bool has(std::string_view column) const { return slot(column) >= 0; }
  /// True when the column is present and the row's field is not empty.
  bool has_value(std::size_t row, std::string_view column) const {
    const int s = slot(column);
    return s >= 0 && !rows_[row].fields[static_cast<std::size_t>(s)].empty();
  }

  /// The field as text; error when the column is absent or the field empty.
  core::Result<std::string> text(std::size_t row, std::string_view column) const {
    const int s = slot(column);
    if (s < 0) return error(row, column, "column is missing", "").to_status();
    const std::string& f = rows_[row].fields[static_cast<std::size_t>(s)];
    if (f.empty()) return error(row, column, "empty field", f).to_status();
    return f;
  }
  /// The field as a finite double.
  core::Result<double> number(std::size_t row, std::string_view column) const {
    auto t = text(row, column);
    if (!t.ok()) return t.status();
    double v = 0.0;
    if (std::string why = detail::parse_double(*t, &v); !why.empty()) return error(row, column, why, *t).to_status();
    return v;
  }
  /// The field as a finite double > 0 (standard deviations, sizes).
  core::Result<double> positive(std::size_t row, std::string_view column) const {
    auto v = number(row, column);
    if (!v.ok()) return v;
    if (!(*v > 0.0))
      return error(row, column, "must be > 0 (a standard deviation or size)", *text(row, column),
                   core::StatusCode::kInvalidArgument)
          .to_status();
    return v;
  }
  /// The field as an int.
  core::Result<int> integer(std::size_t row, std::string_view column) const {
    auto t = text(row, column);
    if (!t.ok()) return t.status();
    int v = 0;
    if (std::string why = detail::parse_int(*t, &v); !why.empty()) return error(row, column, why, *t).to_status();
    return v;
  }

  /// An error located at a field of a row (column = character column of the field).
  core::InputError error(std::size_t row, std::string_view column, std::string message, std::string value,
                         core::StatusCode code = core::StatusCode::kParseError) const {
    const int s = slot(column);
    const Row& r = rows_[row];
    const int col = s >= 0 ? r.columns[static_cast<std::size_t>(s)] : 0;
    return core::input_error(source_, r.line, col, std::string(column), std::move(value), std::move(message), code);
  }
  /// An error about a whole row (no field).
  core::Status row_error(std::size_t row, std::string message,
                         core::StatusCode code = core::StatusCode::kInvalidArgument) const {
    return core::input_error(source_, rows_[row].line, 0, "", "", std::move(message), code).to_status();
  }
  /// An error about the header (a missing column combination, ...).
  core::Status header_error(std::string message) const {
    return core::input_error(source_, header_line_, 0, "", "", std::move(message)).to_status();
  }
  /// Number of the given columns that are present (for "all or none" groups).
  int count_present(std::initializer_list<std::string_view> names) const {
    int n = 0;
    for (auto c : names) n += has(c) ? 1 : 0;
    return n;
  }
  /// Error unless all or none of `names` are present.
  core::Status all_or_none(std::initializer_list<std::string_view> names) const {
    const int n = count_present(names);
    if (n == 0 || n == static_cast<int>(names.size())) return {};
    std::string list;
    for (auto c : names) list += (list.empty() ? "" : ", ") + std::string(c);
    return header_error("columns " + list + " must all be present or all absent");
  }

 private:
  friend core::Result<Table> parse_table(std::string_view, std::string, const TableSchema&);
  struct Row {
    int line = 0;
    std::vector<std::string> fields;  ///< by header slot
    std::vector<int> columns;         ///< 1-based character column of each field
  };
  int slot(std::string_view column) const {
    for (std::size_t k = 0; k < header_.size(); ++k)
      if (detail::iequals(header_[k], column)) return static_cast<int>(k);
    return -1;
  }

  std::string source_;
  Delimiter delimiter_ = Delimiter::kWhitespace;
  int header_line_ = 0;
  std::vector<std::string> header_;  ///< canonical names in file order
  std::vector<Row> rows_;
};

namespace detail {
/// Splits one (comment-stripped) line into fields with their 1-based character columns: at
/// whitespace, or at commas (each field trimmed; an empty field is kept).
inline std::vector<core::Field> split_line(std::string_view line, Delimiter d) {
  if (d == Delimiter::kWhitespace) return core::split_fields(line);
  std::vector<core::Field> out;
  std::size_t b = 0;
  while (true) {
    const std::size_t e = std::min(line.find(',', b), line.size());
    std::size_t fb = b;
    while (fb < e && core::is_space(line[fb])) ++fb;
    out.push_back({core::trim(line.substr(b, e - b)), static_cast<int>(fb) + 1, static_cast<int>(out.size()) + 1});
    if (e >= line.size()) break;
    b = e + 1;
  }
  return out;
}
}  // namespace detail

/// Parses `text` against `schema`. `source` names the input in messages (usually the file path).
inline core::Result<Table> parse_table(std::string_view text, std::string source, const TableSchema& schema) {
  Table t;
  t.source_ = std::move(source);
  auto fail = [&](int line, int col, std::string field, std::string value, std::string msg) {
    return core::input_error(t.source_, line, col, std::move(field), std::move(value), std::move(msg)).to_status();
  };
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);
  // Lines.
  struct Line {
    int number;
    std::string_view content;  // before '#', not trimmed
    std::string_view comment;  // after '#', or empty
    bool is_comment;           // line is only a comment
  };
  std::vector<Line> lines;
  {
    core::Lines cursor(text);
    std::string_view l;
    while (cursor.next(&l)) {
      const int n = cursor.number();
      if (l.find('\0') != std::string_view::npos)
        return fail(n, static_cast<int>(l.find('\0')) + 1, "", "", "NUL byte: not a text table");
      const std::size_t h = l.find('#');
      Line rec{n, l.substr(0, std::min(h, l.size())), h == std::string_view::npos ? std::string_view() : l.substr(h + 1),
               false};
      rec.is_comment = detail::trim(rec.content).empty() && h != std::string_view::npos;
      if (!detail::trim(rec.content).empty() || rec.is_comment) lines.push_back(rec);
    }
  }
  // Header.
  std::size_t first_data = lines.size();
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (!lines[k].is_comment) {
      first_data = k;
      break;
    }
  std::string_view header_text;
  int header_line = 0, header_offset = 0;
  bool header_is_data_line = false;
  if (first_data < lines.size()) {
    const std::string_view l = lines[first_data].content;
    const auto d = l.find(',') != std::string_view::npos ? Delimiter::kComma : Delimiter::kWhitespace;
    bool all_names = true;
    for (const auto& p : detail::split_line(l, d)) all_names = all_names && schema.find(p.text) >= 0;
    if (all_names) {
      header_text = l;
      header_line = lines[first_data].number;
      header_is_data_line = true;
    }
  }
  if (!header_is_data_line) {
    for (std::size_t k = first_data; k-- > 0;)
      if (lines[k].is_comment) {
        header_text = lines[k].comment;
        header_line = lines[k].number;
        header_offset = static_cast<int>(lines[k].content.size()) + 1;
        break;
      }
  }
  if (header_line == 0)
    return fail(first_data < lines.size() ? lines[first_data].number : 1, 0, "", "",
                "no header line naming the columns of the " + schema.what + " table (expected e.g. '# " +
                    schema.describe() + "')");
  t.header_line_ = header_line;
  t.delimiter_ = header_text.find(',') != std::string_view::npos ? Delimiter::kComma : Delimiter::kWhitespace;
  const auto head = detail::split_line(header_text, t.delimiter_);
  for (const auto& p : head) {
    const int col = p.column + header_offset;
    if (p.text.empty()) return fail(header_line, col, "", "", "empty column name in the header");
    const std::string name(p.text);
    const int k = schema.find(name);
    if (k < 0)
      return fail(header_line, col, "", name,
                  "unknown column '" + name + "' in the " + schema.what + " header (valid: " + schema.describe() + ")");
    for (const auto& h : t.header_)
      if (detail::iequals(h, name)) return fail(header_line, col, "", name, "column '" + name + "' appears twice");
    t.header_.push_back(schema.columns[static_cast<std::size_t>(k)].name);
  }
  for (const auto& c : schema.columns)
    if (c.required && t.slot(c.name) < 0)
      return fail(header_line, 0, "", "",
                  "missing required column '" + c.name + "' in the " + schema.what + " header (valid: " +
                      schema.describe() + ")");
  // Rows.
  for (std::size_t k = first_data + (header_is_data_line ? 1 : 0); k < lines.size(); ++k) {
    if (lines[k].is_comment) continue;
    auto pieces = detail::split_line(lines[k].content, t.delimiter_);
    if (pieces.size() != t.header_.size())
      return fail(lines[k].number, 0, "", "",
                  core::to_text(pieces.size()) + " fields, expected " + core::to_text(t.header_.size()) + " (" +
                      (t.delimiter_ == Delimiter::kComma ? "comma" : "whitespace") + "-separated, as the header on line " +
                      core::to_text(header_line) + ")");
    Table::Row r;
    r.line = lines[k].number;
    for (const auto& p : pieces) {
      r.fields.emplace_back(p.text);
      r.columns.push_back(p.column);
    }
    for (std::size_t s = 0; s < r.fields.size(); ++s)
      if (r.fields[s].empty() && schema.columns[static_cast<std::size_t>(schema.find(t.header_[s]))].required)
        return fail(r.line, r.columns[s], t.header_[s], "", "empty field in a required column");
    t.rows_.push_back(std::move(r));
  }
  return t;
}

/// Reads and parses a table file; the source in messages is the path as given.
inline core::Result<Table> read_table(const std::filesystem::path& file, const TableSchema& schema) {
  auto text = detail::read_file(file);
  if (!text.ok()) return text.status();
  return parse_table(*text, file.string(), schema);
}

/// Formats a header line and rows as a whitespace table (for the writers).
inline std::string format_table(const std::vector<std::string>& comments, const std::vector<std::string>& columns,
                                const std::vector<std::vector<std::string>>& rows) {
  std::string s;
  for (const auto& c : comments) s += "# " + c + "\n";
  s += "#";
  for (const auto& c : columns) s += " " + c;
  s += "\n";
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) s += (k ? " " : "") + r[k];
    s += "\n";
  }
  return s;
}

}  // namespace iso::io
