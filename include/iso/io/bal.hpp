#pragma once
/// \file
/// BAL ("Bundle Adjustment in the Large", Agarwal et al. 2010, grail.cs.washington.edu/projects/bal)
/// problem files: reader and writer.
///
/// Format (whitespace separated, line breaks are not significant):
///   num_cameras num_points num_observations
///   num_observations x "camera_index point_index u v"      (u, v in pixels, origin at the image
///                                                           centre, y up: camera::BalSnavely)
///   num_cameras x 9 values  w1 w2 w3 t1 t2 t3 f k1 k2      (angle-axis, translation, focal, radial)
///   num_points  x 3 values  X Y Z
/// The model is `iso::camera::BalSnavely` (P = R(w) X + t, pixel = f d(p) p, p = -P_xy / P_z).
///
/// Errors (`core::Status`, code parse_error, message `file:line:column: field 'f': what (value 'v')`):
/// a non-number or out-of-range index names its field and text; a file that ends early names the
/// first missing value; values after the last point ("counts do not match the data") and header
/// counts that the file cannot hold are reported before anything is allocated.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"

namespace iso::io {

/// A BAL problem: the values of the file (parameter vectors laid out as in the file).
struct BalProblem {
  int num_cameras = 0, num_points = 0;
  std::vector<int> camera_index, point_index;  ///< per observation
  std::vector<double> observations;            ///< u, v per observation (pixels)
  std::vector<double> cameras;                 ///< 9 per camera: w(3) rad, t(3), f px, k1, k2
  std::vector<double> points;                  ///< 3 per point
  int num_observations() const { return static_cast<int>(camera_index.size()); }
};

/// Lexing helpers shared by the foreign-format readers of this module (bal, colmap, opensfm_gcp,
/// micmac): whitespace tokens with 1-based line/column, strict number parsing, line splitting.
namespace text_detail {

/// Whitespace token stream over a whole text with 1-based line/column tracking.
class Tokens {
 public:
  Tokens(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}
  /// Next token; false at the end of the text.
  bool next(std::string_view* tok) {
    while (pos_ < text_.size() && is_space(text_[pos_])) advance();
    if (pos_ >= text_.size()) return false;
    tok_line_ = line_;
    tok_col_ = col_;
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) advance();
    *tok = text_.substr(b, pos_ - b);
    return true;
  }
  int line() const { return tok_line_; }
  int column() const { return tok_col_; }
  int end_line() const { return line_; }
  const std::string& source() const { return source_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1, tok_line_ = 0, tok_col_ = 0;
};

inline bool parse_double(std::string_view tok, double* out) {
  if (tok.empty() || tok.size() > 64) return false;
  char buf[72];
  tok.copy(buf, tok.size());
  buf[tok.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(buf, &end);
  if (end != buf + tok.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

inline bool parse_int(std::string_view tok, long long lo, long long hi, long long* out) {
  if (tok.empty() || tok.size() > 20) return false;
  char buf[24];
  tok.copy(buf, tok.size());
  buf[tok.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(buf, &end, 10);
  if (end != buf + tok.size() || errno == ERANGE || v < lo || v > hi) return false;
  *out = v;
  return true;
}

/// One whitespace-separated field of a line with its 1-based column.
struct Field {
  std::string_view text;
  int column = 0;
};

/// Splits a line (without its '\n') at spaces, tabs and stray '\r' (files with "\r \n" or
/// "\r\n" line ends, as the IGN ones).
inline std::vector<Field> split_fields(std::string_view line) {
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
  std::vector<Field> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t b = i;
    while (i < line.size() && !blank(line[i])) ++i;
    out.push_back({line.substr(b, i - b), static_cast<int>(b) + 1});
  }
  return out;
}

/// Calls f(line_number, line) for every line of text (1-based; the last line may lack '\n').
template <class F>
core::Status for_each_line(std::string_view text, F&& f) {
  std::size_t b = 0;
  int n = 0;
  while (b < text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string_view::npos) e = text.size();
    ++n;
    if (core::Status s = f(n, text.substr(b, e - b)); !s.ok()) return s;
    b = e + 1;
  }
  return {};
}

/// The whole file as a string; io_error naming `what` and the path when it cannot be read.
inline core::Result<std::string> read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::Status::io_error("cannot open " + what + " '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return core::Status::io_error("reading " + what + " '" + path + "' failed");
  return ss.str();
}

/// Writes text to a file; io_error naming the path on failure.
inline core::Status write_text_file(const std::string& path, const std::string& text, const std::string& what) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return core::Status::io_error("cannot create " + what + " '" + path + "'");
  out << text;
  out.flush();
  if (!out) return core::Status::io_error("writing " + what + " '" + path + "' failed");
  return {};
}

}  // namespace text_detail

/// Parses BAL text; `source` names it in messages (file name).
inline core::Result<BalProblem> parse_bal(std::string_view text, const std::string& source) {
  text_detail::Tokens tk(text, source);
  std::string_view tok;
  auto err = [&](const std::string& field, std::string_view value, const std::string& what) {
    return core::input_error(source, tk.line(), tk.column(), field, std::string(value), what).to_status();
  };
  auto truncated = [&](const std::string& field) {
    return core::input_error(source, tk.end_line(), 0, field, "",
                             "file truncated: end of file where this value was expected")
        .to_status();
  };
  auto get_int = [&](const std::string& field, long long lo, long long hi, long long* v) -> core::Status {
    if (!tk.next(&tok)) return truncated(field);
    if (!text_detail::parse_int(tok, lo, hi, v))
      return err(field, tok, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return {};
  };
  auto get_double = [&](const std::string& field, double* v) -> core::Status {
    if (!tk.next(&tok)) return truncated(field);
    if (!text_detail::parse_double(tok, v)) return err(field, tok, "expected a finite number");
    return {};
  };
  constexpr long long kMax = 100000000;  // 1e8 of anything: far above the largest BAL problem
  long long nc = 0, np = 0, no = 0;
  if (auto s = get_int("num_cameras", 1, kMax, &nc); !s.ok()) return s;
  if (auto s = get_int("num_points", 1, kMax, &np); !s.ok()) return s;
  if (auto s = get_int("num_observations", 1, kMax, &no); !s.ok()) return s;
  // Every value needs at least 2 bytes (a digit and a separator): reject impossible counts before
  // allocating, naming them.
  const long long values = 4 * no + 9 * nc + 3 * np;
  if (2 * values > static_cast<long long>(text.size()) + 1)
    return core::input_error(source, 1, 0, "header", std::to_string(nc) + " " + std::to_string(np) + " " + std::to_string(no),
                             "header counts need " + std::to_string(values) + " values but the file has only " +
                                 std::to_string(text.size()) + " bytes (truncated file or wrong counts)")
        .to_status();
  BalProblem d;
  d.num_cameras = static_cast<int>(nc);
  d.num_points = static_cast<int>(np);
  d.camera_index.resize(static_cast<std::size_t>(no));
  d.point_index.resize(static_cast<std::size_t>(no));
  d.observations.resize(2 * static_cast<std::size_t>(no));
  for (std::size_t i = 0; i < static_cast<std::size_t>(no); ++i) {
    const std::string at = " of observation " + std::to_string(i);
    long long c = 0, p = 0;
    if (auto s = get_int("camera_index" + at, 0, nc - 1, &c); !s.ok()) return s;
    if (auto s = get_int("point_index" + at, 0, np - 1, &p); !s.ok()) return s;
    d.camera_index[i] = static_cast<int>(c);
    d.point_index[i] = static_cast<int>(p);
    if (auto s = get_double("u" + at, &d.observations[2 * i]); !s.ok()) return s;
    if (auto s = get_double("v" + at, &d.observations[2 * i + 1]); !s.ok()) return s;
  }
  static constexpr const char* kCam[9] = {"w1", "w2", "w3", "t1", "t2", "t3", "f", "k1", "k2"};
  d.cameras.resize(9 * static_cast<std::size_t>(nc));
  for (std::size_t k = 0; k < d.cameras.size(); ++k)
    if (auto s = get_double(std::string(kCam[k % 9]) + " of camera " + std::to_string(k / 9), &d.cameras[k]); !s.ok())
      return s;
  static constexpr const char* kPt[3] = {"X", "Y", "Z"};
  d.points.resize(3 * static_cast<std::size_t>(np));
  for (std::size_t k = 0; k < d.points.size(); ++k)
    if (auto s = get_double(std::string(kPt[k % 3]) + " of point " + std::to_string(k / 3), &d.points[k]); !s.ok())
      return s;
  if (tk.next(&tok))
    return err("after the last point", tok,
               "counts do not match the data: more values than the header declares (" + std::to_string(nc) +
                   " cameras, " + std::to_string(np) + " points, " + std::to_string(no) + " observations)");
  return d;
}

/// Reads a BAL file (see parse_bal). io_error when it cannot be opened.
inline core::Result<BalProblem> read_bal(const std::string& path) {
  auto text = text_detail::read_text_file(path, "BAL file");
  if (!text.ok()) return text.status();
  return parse_bal(*text, path);
}

/// BAL text with 17 significant digits (a write/read round trip is exact).
inline core::Result<std::string> to_bal_text(const BalProblem& d) {
  const std::size_t no = d.camera_index.size();
  if (d.num_cameras <= 0 || d.num_points <= 0 || no == 0 || d.point_index.size() != no ||
      d.observations.size() != 2 * no || d.cameras.size() != 9 * static_cast<std::size_t>(d.num_cameras) ||
      d.points.size() != 3 * static_cast<std::size_t>(d.num_points))
    return core::Status::invalid_argument("to_bal_text: inconsistent sizes (cameras " + std::to_string(d.num_cameras) +
                                          ", points " + std::to_string(d.num_points) + ", observations " +
                                          std::to_string(no) + ")");
  std::string out;
  out.reserve(no * 48 + (d.cameras.size() + d.points.size()) * 26 + 64);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d %d %zu\n", d.num_cameras, d.num_points, no);
  out += buf;
  for (std::size_t i = 0; i < no; ++i) {
    if (d.camera_index[i] < 0 || d.camera_index[i] >= d.num_cameras || d.point_index[i] < 0 ||
        d.point_index[i] >= d.num_points)
      return core::Status::invalid_argument("to_bal_text: observation " + std::to_string(i) + " has an index out of range");
    std::snprintf(buf, sizeof buf, "%d %d %.17g %.17g\n", d.camera_index[i], d.point_index[i], d.observations[2 * i],
                  d.observations[2 * i + 1]);
    out += buf;
  }
  for (double v : d.cameras) {
    std::snprintf(buf, sizeof buf, "%.17g\n", v);
    out += buf;
  }
  for (double v : d.points) {
    std::snprintf(buf, sizeof buf, "%.17g\n", v);
    out += buf;
  }
  return out;
}

/// Writes a BAL file; io_error when the file cannot be written.
inline core::Status write_bal(const std::string& path, const BalProblem& d) {
  auto text = to_bal_text(d);
  if (!text.ok()) return text.status();
  return text_detail::write_text_file(path, *text, "BAL file");
}

}  // namespace iso::io
