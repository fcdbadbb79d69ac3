// iso_calibrate: camera calibration from target observations (OpenCV's calibrateCamera in iso).
// Estimated: fx fy cx cy, OpenCV distortion (k1 k2 p1 p2 k3, or k1..k6 with opencv-rational, or the
// fisheye k1..k4 of cv::fisheye) and one pose per view; fixed: the target coordinates, s1..s4, and whatever the options fix. Observations:
// pixel coordinates of known target points (closed-form Zhang / DLT start, see
// iso/method/planar_calibration.hpp). Backend: Levenberg-Marquardt with a dense LDLT.
//
//   iso_calibrate camera OBS --model NAME [--fix-aspect-ratio] [--fix-principal-point]
//                 [--zero-tangential] [--fix-k3] [--fix-k4] [--json]
//
// OBS: one line per observation `image_id point_id X Y Z u v` (target coordinates in any unit,
// pixels with OpenCV's convention: the centre of the top-left pixel is (0, 0)); `#` starts a comment.
// Models: opencv (fx fy cx cy k1 k2 p1 p2 k3), opencv-rational (+ k4 k5 k6), fisheye (fx fy cx cy
// k1 k2 k3 k4: equidistant + Kannala-Brandt, cv::fisheye; --zero-tangential does not apply).
// Output: a table; with --json the last line is one JSON object
//   {"rms_px": ..., "parameters": {"fx": {"value": ..., "sigma": ...}, ...}, "per_view_rms_px": [...],
//    "views": ["id", ...], "num_points": N, "sigma0": ..., "correlations": [...]}
// Exit status: 0 ok, 1 input error (file, syntax, degenerate input), 2 numerical failure.
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <system_error>
#include <utility>
#include <string>
#include <vector>

#include <iso/method/planar_calibration.hpp>
#include <iso/solve/levenberg_marquardt.hpp>
#include <iso/solve/linear.hpp>

namespace {

namespace m = iso::method;

int usage() {
  std::fprintf(stderr,
               "usage: iso_calibrate camera OBS --model opencv|opencv-rational|fisheye [--fix-aspect-ratio] "
               "[--fix-principal-point] [--zero-tangential] [--fix-k3] [--fix-k4] [--json]\n");
  return 1;
}

/// Parse OBS; errors name file:line:column, the field and the offending text.
iso::core::Result<std::vector<m::TargetObservation>> read_obs(const std::string& path) {
  std::ifstream in(path);
  if (!in) return iso::core::Status::io_error(path + ": cannot open for reading");
  static const char* kFields[7] = {"image_id", "point_id", "X", "Y", "Z", "u", "v"};
  std::vector<m::TargetObservation> out;
  std::map<std::pair<std::string, std::string>, int> first_line;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::vector<std::pair<std::string, std::size_t>> tok;  // text, 1-based column
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i >= line.size()) break;
      const std::size_t b = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      tok.emplace_back(line.substr(b, i - b), b + 1);
    }
    if (tok.empty()) continue;
    const std::string where = path + ":" + std::to_string(lineno) + ":";
    if (tok.size() != 7)
      return iso::core::Status::parse_error(where + std::to_string(tok.front().second) + ": expected 7 fields " +
                                            "(image_id point_id X Y Z u v), found " + std::to_string(tok.size()) +
                                            " (value '" + line + "')");
    double v[5];
    for (int k = 2; k < 7; ++k) {
      const auto& t = tok[static_cast<std::size_t>(k)];
      const char* b = t.first.data();
      const char* e = b + t.first.size();
      if (b != e && *b == '+') ++b;
      double x = 0.0;
      const auto res = std::from_chars(b, e, x);
      if (res.ec != std::errc() || res.ptr != e || !std::isfinite(x))
        return iso::core::Status::parse_error(where + std::to_string(t.second) + ": field '" + kFields[k] +
                                              "': not a finite number (value '" + t.first + "')");
      v[k - 2] = x;
    }
    const auto key = std::make_pair(tok[0].first, tok[1].first);
    const auto [it, fresh] = first_line.emplace(key, lineno);
    if (!fresh)
      return iso::core::Status::parse_error(where + " duplicate observation of point '" + tok[1].first + "' in image '" +
                                            tok[0].first + "' (first on line " + std::to_string(it->second) + ")");
    m::TargetObservation o;
    o.image = tok[0].first;
    o.point = tok[1].first;
    o.x_in_target = Eigen::Vector3d(v[0], v[1], v[2]);
    o.uv_px = Eigen::Vector2d(v[3], v[4]);
    out.push_back(o);
  }
  if (out.empty()) return iso::core::Status::parse_error(path + ": no observations");
  return out;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", x);
  return b;
}

int exit_code(const iso::core::Status& s) {
  using iso::core::StatusCode;
  switch (s.code()) {
    case StatusCode::kInvalidArgument:
    case StatusCode::kParseError:
    case StatusCode::kIoError:
    case StatusCode::kNotFound:
    case StatusCode::kUnsupported:
      return 1;
    default:
      return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || std::strcmp(argv[1], "camera") != 0) return usage();
  const std::string obs_path = argv[2];
  std::string model;
  bool json = false;
  m::PlanarCalibrationOptions o;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--model" && i + 1 < argc) model = argv[++i];
    else if (a == "--fix-aspect-ratio") o.fix_aspect_ratio = true;
    else if (a == "--fix-principal-point") o.fix_principal_point = true;
    else if (a == "--zero-tangential") o.zero_tangential = true;
    else if (a == "--fix-k3") o.fix_k3 = true;
    else if (a == "--fix-k4") o.fix_k4 = true;
    else if (a == "--json") json = true;
    else {
      std::fprintf(stderr, "iso_calibrate: unknown argument '%s'\n", a.c_str());
      return usage();
    }
  }
  if (model == "opencv-rational") {
    o.rational_model = true;
  } else if (model == "fisheye") {
    o.lens = m::TargetLensModel::kFisheye;
    if (o.zero_tangential) {
      std::fprintf(stderr, "iso_calibrate: --zero-tangential does not apply to --model fisheye (no tangential terms)\n");
      return 1;
    }
  } else if (model != "opencv") {
    std::fprintf(stderr, "iso_calibrate: --model '%s' unknown; models: opencv, opencv-rational, fisheye\n", model.c_str());
    return 1;
  }
  if (o.fix_k4 && model == "opencv") {
    std::fprintf(stderr, "iso_calibrate: --fix-k4 needs --model opencv-rational or fisheye (opencv has no k4)\n");
    return 1;
  }
  auto obs = read_obs(obs_path);
  if (!obs.ok()) {
    std::fprintf(stderr, "iso_calibrate: %s\n", obs.status().to_string().c_str());
    return exit_code(obs.status());
  }
  iso::solve::LevenbergMarquardt<iso::solve::linear::DenseLdlt> lm;
  lm.options.max_iterations = 200;
  lm.options.function_tolerance = 1e-12;
  lm.options.parameter_tolerance = 1e-12;
  auto r = m::calibrate_planar(*obs, o, lm);
  if (!r.ok()) {
    std::fprintf(stderr, "iso_calibrate: %s: %s\n", obs_path.c_str(), r.status().to_string().c_str());
    return exit_code(r.status());
  }
  std::printf("%s target, %zu views, %d points; %s after %d iterations\n", r->initial.planar_target ? "planar" : "3D",
              r->views.size(), r->num_points, r->summary.message.c_str(), r->summary.iterations);
  std::printf("rms %.4f px, sigma0 %.4f px, redundancy %d\n", r->rms_px, r->sigma0, r->redundancy);
  for (const auto& p : r->parameters)
    std::printf("  %-3s %14.8g  +- %.3g%s\n", p.name.c_str(), p.value, p.sigma, p.free ? "" : "  (fixed)");
  for (const auto& v : r->views) std::printf("  view %-12s %3d points  rms %.4f px\n", v.image.c_str(), v.num_points, v.rms_px);
  for (const auto& c : r->correlations) std::printf("  correlation %s-%s %+.3f\n", c.a.c_str(), c.b.c_str(), c.rho);
  if (json) {
    std::string s = "{\"rms_px\": " + num(r->rms_px) + ", \"parameters\": {";
    for (std::size_t i = 0; i < r->parameters.size(); ++i)
      s += (i ? ", " : "") + json_string(r->parameters[i].name) + ": {\"value\": " + num(r->parameters[i].value) +
           ", \"sigma\": " + num(r->parameters[i].sigma) + "}";
    s += "}, \"per_view_rms_px\": [";
    for (std::size_t i = 0; i < r->views.size(); ++i) s += (i ? ", " : "") + num(r->views[i].rms_px);
    s += "], \"views\": [";
    for (std::size_t i = 0; i < r->views.size(); ++i) s += (i ? ", " : "") + json_string(r->views[i].image);
    s += "], \"num_points\": " + std::to_string(r->num_points) + ", \"sigma0\": " + num(r->sigma0) +
         ", \"correlations\": [";
    for (std::size_t i = 0; i < r->correlations.size(); ++i)
      s += (i ? ", " : "") + std::string("{\"a\": ") + json_string(r->correlations[i].a) +
           ", \"b\": " + json_string(r->correlations[i].b) + ", \"rho\": " + num(r->correlations[i].rho) + "}";
    s += "]}";
    std::printf("%s\n", s.c_str());
  }
  return 0;
}
