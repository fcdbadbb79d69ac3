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

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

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

/// Parses BAL text; `source` names it in messages (file name). Field names for messages are built
/// only on error: reading allocates nothing per value.
inline core::Result<BalProblem> parse_bal(std::string_view text, const std::string& source) {
  core::Tokens tk(text);
  std::string_view tok;
  core::Status failure;
  auto err = [&](const std::string& field, std::string_view value, const std::string& what) {
    return core::input_error(source, tk.line(), tk.column(), field, std::string(value), what).to_status();
  };
  auto truncated = [&](const std::string& field) {
    return core::input_error(source, tk.end_line(), 0, field, "",
                             "file truncated: end of file where this value was expected")
        .to_status();
  };
  // `name()` gives the field's name (called on error only).
  auto get_int = [&](auto&& name, std::int64_t lo, std::int64_t hi, std::int64_t* v) -> bool {
    if (!tk.next(&tok)) {
      failure = truncated(name());
      return false;
    }
    auto r = core::parse_int64(tok, lo, hi);
    if (!r) {
      std::string what = r.status().message();
      if (what.rfind("integer out of range", 0) != 0)
        what += ", expected an integer in [" + core::to_text(lo) + ", " + core::to_text(hi) + "]";
      failure = err(name(), tok, what);
      return false;
    }
    *v = *r;
    return true;
  };
  auto get_double = [&](auto&& name, double* v) -> bool {
    if (!tk.next(&tok)) {
      failure = truncated(name());
      return false;
    }
    auto r = core::parse_double(tok);
    if (!r) {
      failure = err(name(), tok, r.status().message());
      return false;
    }
    *v = *r;
    return true;
  };
  auto named = [](const char* n) { return [n] { return std::string(n); }; };
  constexpr std::int64_t kMax = 100000000;  // 1e8 of anything: far above the largest BAL problem
  std::int64_t nc = 0, np = 0, no = 0;
  if (!get_int(named("num_cameras"), 1, kMax, &nc) || !get_int(named("num_points"), 1, kMax, &np) ||
      !get_int(named("num_observations"), 1, kMax, &no))
    return failure;
  // Every value needs at least 2 bytes (a digit and a separator): reject impossible counts before
  // allocating, naming them.
  const std::int64_t values = 4 * no + 9 * nc + 3 * np;
  if (2 * values > static_cast<std::int64_t>(text.size()) + 1)
    return core::input_error(source, 1, 0, "header", core::to_text(nc) + " " + core::to_text(np) + " " + core::to_text(no),
                             "header counts need " + core::to_text(values) + " values but the file has only " +
                                 core::to_text(text.size()) + " bytes (truncated file or wrong counts)")
        .to_status();
  BalProblem d;
  d.num_cameras = static_cast<int>(nc);
  d.num_points = static_cast<int>(np);
  d.camera_index.resize(static_cast<std::size_t>(no));
  d.point_index.resize(static_cast<std::size_t>(no));
  d.observations.resize(2 * static_cast<std::size_t>(no));
  for (std::size_t i = 0; i < static_cast<std::size_t>(no); ++i) {
    auto at = [i](const char* what) { return [what, i] { return std::string(what) + " of observation " + core::to_text(i); }; };
    std::int64_t c = 0, p = 0;
    if (!get_int(at("camera_index"), 0, nc - 1, &c) || !get_int(at("point_index"), 0, np - 1, &p)) return failure;
    d.camera_index[i] = static_cast<int>(c);
    d.point_index[i] = static_cast<int>(p);
    if (!get_double(at("u"), &d.observations[2 * i]) || !get_double(at("v"), &d.observations[2 * i + 1])) return failure;
  }
  static constexpr const char* kCam[9] = {"w1", "w2", "w3", "t1", "t2", "t3", "f", "k1", "k2"};
  d.cameras.resize(9 * static_cast<std::size_t>(nc));
  for (std::size_t k = 0; k < d.cameras.size(); ++k)
    if (!get_double([k] { return std::string(kCam[k % 9]) + " of camera " + core::to_text(k / 9); }, &d.cameras[k]))
      return failure;
  static constexpr const char* kPt[3] = {"X", "Y", "Z"};
  d.points.resize(3 * static_cast<std::size_t>(np));
  for (std::size_t k = 0; k < d.points.size(); ++k)
    if (!get_double([k] { return std::string(kPt[k % 3]) + " of point " + core::to_text(k / 3); }, &d.points[k]))
      return failure;
  if (tk.next(&tok))
    return err("after the last point", tok,
               "counts do not match the data: more values than the header declares (" + core::to_text(nc) +
                   " cameras, " + core::to_text(np) + " points, " + core::to_text(no) + " observations)");
  return d;
}

/// Reads a BAL file (see parse_bal). io_error when it cannot be opened.
inline core::Result<BalProblem> read_bal(const std::string& path) {
  auto text = core::read_file(path, "BAL file");
  if (!text.ok()) return text.status();
  return parse_bal(*text, path);
}

/// BAL text, numbers in their shortest round-trip form (a write/read round trip is exact; no locale).
inline core::Result<std::string> to_bal_text(const BalProblem& d) {
  const std::size_t no = d.camera_index.size();
  if (d.num_cameras <= 0 || d.num_points <= 0 || no == 0 || d.point_index.size() != no ||
      d.observations.size() != 2 * no || d.cameras.size() != 9 * static_cast<std::size_t>(d.num_cameras) ||
      d.points.size() != 3 * static_cast<std::size_t>(d.num_points))
    return core::Status::invalid_argument("to_bal_text: inconsistent sizes (cameras " + core::to_text(d.num_cameras) +
                                          ", points " + core::to_text(d.num_points) + ", observations " +
                                          core::to_text(no) + ")");
  std::string out;
  out.reserve(no * 48 + (d.cameras.size() + d.points.size()) * 26 + 64);
  out += core::to_text(d.num_cameras) + " " + core::to_text(d.num_points) + " " + core::to_text(no) + "\n";
  for (std::size_t i = 0; i < no; ++i) {
    if (d.camera_index[i] < 0 || d.camera_index[i] >= d.num_cameras || d.point_index[i] < 0 ||
        d.point_index[i] >= d.num_points)
      return core::Status::invalid_argument("to_bal_text: observation " + core::to_text(i) + " has an index out of range");
    out += core::to_text(d.camera_index[i]);
    out += ' ';
    out += core::to_text(d.point_index[i]);
    out += ' ';
    core::append_double(d.observations[2 * i], &out);
    out += ' ';
    core::append_double(d.observations[2 * i + 1], &out);
    out += '\n';
  }
  for (const auto* values : {&d.cameras, &d.points})
    for (double v : *values) {
      core::append_double(v, &out);
      out += '\n';
    }
  return out;
}

/// Writes a BAL file; io_error when the file cannot be written.
inline core::Status write_bal(const std::string& path, const BalProblem& d) {
  auto text = to_bal_text(d);
  if (!text.ok()) return text.status();
  return core::write_file(path, *text, "BAL file");
}

}  // namespace iso::io
