#pragma once
/// \file
/// The project file: one JSON document (comments allowed) that names the input tables, the mapping
/// frame, the units, the stochastic model, the free parameters, the orientation method, the backend,
/// data snooping and the outputs; `load_project` turns it into a validated `method::ImageBlock` and an
/// `method::OrientationConfig` (thesis §4.11, the TopoBun data flow of Fig. 4.5). docs/formats.md has
/// the complete key reference and a commented example.
///
/// Conversions done by `load_project` (the block is SI, radians, image coordinates in each camera
/// model's image unit: mm in the thesis convention for brown, px for opencv, pinhole,
/// kannala_brandt and bal):
/// - Image coordinates in px for a mm camera -> mm with the camera's `camera::Sensor` (pixel size
///   and count from the camera file, `units.pixel_convention` integer_centres (default) or
///   half_integer_centres): x_mm = (col - col_c) * pixel_width_mm, y_mm = -(row - row_c) *
///   pixel_height_mm, with col_c = (W - 1) / 2, row_c = (H - 1) / 2 for integer centres (W / 2,
///   H / 2 for half-integer); mm for a px camera the inverse. Sigmas likewise (the block holds one
///   isotropic sigma per measurement: sigma_x and sigma_y must agree after conversion). Without a
///   sensor such a mismatch is an error naming the file and line: nothing is converted silently.
///   Pixel values for a px camera are taken as they are (the calibration's own pixel convention).
/// - Angles in `units.angles` (deg, gon, rad) -> rad.
/// - Coordinates of a table with its own `crs` -> the mapping frame (`geodesy::convert`, through
///   WGS 84; heights are ellipsoidal). Omega-phi-kappa attitudes are mapping-frame quantities and
///   need the table in the mapping frame.
/// - Roll/pitch/yaw (body w.r.t. local NED) -> R_b^m = R_NED^m(x) R_b^NED, with R_NED^m at the event
///   position (meridian convergence and the local-level tilt included; frame "none" is taken as ENU
///   axes: R_NED^m = [[0,1,0],[1,0,0],[0,0,-1]]). Omega-phi-kappa give the camera-aligned body:
///   R_b^m = R(omega, phi, kappa) M with the nominal mounting M (`system.mounting`).
/// - Approximate EO of an image (if its event has attitude): X0 = event position, R_c^m = R_b^m M^T.
///
/// Ids are resolved to indices: images from the exterior orientation table (else from the image
/// observations in order of first appearance), points from the control point table, any other
/// point id of the image observations becomes a tie point. Every problem is an error whose message
/// starts with the file it is in (`gcp.txt:7:12: field 'sigma_Z': must be > 0 (value '-0.01')`,
/// `project.json: field 'observations.image.sigma_px': must be > 0 (value '-1')`).

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "iso/camera/sensor.hpp"
#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/crs.hpp"
#include "iso/io/camera_file.hpp"
#include "iso/io/control_points.hpp"
#include "iso/io/detail/eo_input.hpp"
#include "iso/io/detail/json.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/io/exterior_orientations.hpp"
#include "iso/io/image_observations.hpp"
#include "iso/io/trajectory_table.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/rpy.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/trajectory/nav_sample.hpp"

namespace iso::io {

// ---- Backends -----------------------------------------------------------------------------------

/// The solver backends a project may name. The CLI maps each to a compile-time backend:
/// kLmSchurDense -> solve::LevenbergMarquardt<solve::linear::SchurDense>, kLmSchurSparse ->
/// LevenbergMarquardt<SchurSparse>, kLmSchurPcg -> LevenbergMarquardt<SchurPcg>, kGnSchurDense ->
/// GaussNewton<SchurDense>, kLmSparseCholesky -> LevenbergMarquardt<SparseCholesky>, kLmDense ->
/// LevenbergMarquardt<DenseLdlt>, kAuto (the default) -> LevenbergMarquardt<SchurAuto> (dense or
/// sparse reduced camera system by its size and fill, solve/linear.hpp).
enum class BackendKind { kLmSchurDense, kLmSchurSparse, kLmSchurPcg, kGnSchurDense, kLmSparseCholesky, kLmDense, kAuto };

inline constexpr std::array<std::pair<const char*, BackendKind>, 7> kBackendNames{{
    {"auto", BackendKind::kAuto},
    {"lm-schur-dense", BackendKind::kLmSchurDense},
    {"lm-schur-sparse", BackendKind::kLmSchurSparse},
    {"lm-schur-pcg", BackendKind::kLmSchurPcg},
    {"gn-schur-dense", BackendKind::kGnSchurDense},
    {"lm-sparse-cholesky", BackendKind::kLmSparseCholesky},
    {"lm-dense", BackendKind::kLmDense},
}};

template <class Lazy = void>
const char* to_string(BackendKind b) {
  for (const auto& [n, k] : kBackendNames)
    if (k == b) return n;
  return "lm-schur-dense";
}

/// Name -> backend; not_found listing the valid names.
template <class Lazy = void>
core::Result<BackendKind> parse_backend(std::string_view name) {
  std::string valid;
  for (const auto& [n, k] : kBackendNames) {
    if (name == n) return k;
    valid += (valid.empty() ? "" : ", ") + std::string(n);
  }
  return core::Status::not_found("unknown backend '" + std::string(name) + "' (valid: " + valid + ")");
}

/// The canonical name when `name` is a valid backend name, else not_found listing the valid names.
template <class Lazy = void>
core::Result<std::string> backend_name_check(const std::string& name) {
  auto b = parse_backend(name);
  if (!b.ok()) return b.status();
  return std::string(to_string(*b));
}

// ---- Method presets -----------------------------------------------------------------------------

inline constexpr std::array<const char*, 7> kPresetNames{"indirect_so",           "iso_absolute_position",
                                                         "iso_relative_position", "iso_full_aerial_control",
                                                         "iso_relative_attitude", "fast_at",
                                                         "spatio_temporal"};

/// The OrientationConfig preset called `name`; not_found listing the presets.
template <class Lazy = void>
core::Result<method::OrientationConfig> preset_config(std::string_view name) {
  using C = method::OrientationConfig;
  if (name == "indirect_so") return C::indirect_so();
  if (name == "iso_absolute_position") return C::iso_absolute_position();
  if (name == "iso_relative_position") return C::iso_relative_position();
  if (name == "iso_full_aerial_control") return C::iso_full_aerial_control();
  if (name == "iso_relative_attitude") return C::iso_relative_attitude();
  if (name == "fast_at") return C::fast_at();
  if (name == "spatio_temporal") return C::spatio_temporal();
  std::string valid;
  for (const char* n : kPresetNames) valid += (valid.empty() ? "" : ", ") + std::string(n);
  return core::Status::not_found("unknown method preset '" + std::string(name) + "' (valid: " + valid + ")");
}

// ---- The project --------------------------------------------------------------------------------

/// The mapping frame of a project.
struct FrameInfo {
  std::string crs = "none";  ///< "none" or a geodesy::Crs name ("EPSG:32632", "local:47.3,8.5,400")
  std::string description = "none: the data are already in a local metric frame (x, y, z [m])";
};

struct Project {
  std::filesystem::path file, dir;  ///< the project file and its folder (tables are relative to it)
  method::ImageBlock block;
  method::OrientationConfig config;
  std::string backend = "auto";  ///< io::kBackendNames; "auto": dense or sparse reduced system by size
  /// Output paths as written in the project file: relative ones are relative to `dir` (see
  /// `resolve`). Empty: not wanted.
  struct Outputs {
    std::string json, report, svg_dir, ply;
  } outputs;
  FrameInfo frame;
  std::string name;                 ///< optional "name" key
  core::AngleUnit angle_unit = core::AngleUnit::kDeg;  ///< units.angles (what tables use)
  std::string image_unit = "mm";    ///< units.image of the image observations ("mm" or "px")
  std::vector<trajectory::NavSample> trajectory;  ///< the optional trajectory table (n as in the file)
  std::vector<std::string> notes;   ///< non-fatal findings (points with one ray, unobserved images)

  /// `p` relative to the project folder (absolute paths unchanged).
  std::filesystem::path resolve(const std::string& p) const {
    const std::filesystem::path q(p);
    return q.is_absolute() ? q : (dir / q).lexically_normal();
  }
};

namespace detail {

/// R_NED^m at a point of the mapping frame (numerically from the CRS; exact axes up to ~1e-10 rad).
template <class Lazy = void>
core::Result<Eigen::Matrix3d> m_from_ned_at(const std::optional<geodesy::Crs>& mapping, const Eigen::Vector3d& x) {
  if (!mapping) return (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();
  auto g = mapping->to_wgs84(x);
  if (!g.ok()) return g.status();
  const double d = 1e-6;  // rad (~6 m), central differences
  auto at = [&](double dlat, double dlon, double dh) -> core::Result<Eigen::Vector3d> {
    geodesy::Geodetic<double> q = *g;
    q.lat += dlat;
    q.lon += dlon;
    q.h += dh;
    return mapping->from_wgs84(q);
  };
  Eigen::Matrix3d A;
  const double steps[3][3] = {{d, 0, 0}, {0, d, 0}, {0, 0, -1.0}};
  for (int k = 0; k < 3; ++k) {
    auto p = at(steps[k][0], steps[k][1], steps[k][2]);
    auto m = at(-steps[k][0], -steps[k][1], -steps[k][2]);
    if (!p.ok()) return p.status();
    if (!m.ok()) return m.status();
    const Eigen::Vector3d v = *p - *m;
    if (!(v.norm() > 0)) return core::Status::numerical_failure("local NED axes degenerate at this position");
    A.col(k) = v.normalized();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose());
}

struct Stochastic {
  double image_sigma_mm = 0.0, image_sigma_px = 0.0;  // project defaults (0: none)
  Eigen::Vector3d gcp_sigma_m = Eigen::Vector3d::Zero();
  bool gnss_use = true, imu_use = true;
  Eigen::Vector3d gnss_sigma_m = Eigen::Vector3d::Zero(), velocity_sigma_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_sigma_rad = Eigen::Vector3d::Zero(), rate_sigma_radps = Eigen::Vector3d::Zero();
};

struct BoolKey {
  const char* key;
  bool method::OrientationConfig::*member;
};
struct DoubleKey {
  const char* key;
  double method::OrientationConfig::*member;
  JsonReader::Domain domain;
};
template <class Lazy = void>
const std::array<BoolKey, 14>& bool_keys() {
  using C = method::OrientationConfig;
  static const std::array<BoolKey, 14> k{{{"use_tie_points", &C::use_tie_points},
                                          {"use_control_points", &C::use_control_points},
                                          {"gnss_shift_per_strip", &C::gnss_shift_per_strip},
                                          {"gnss_drift_per_strip", &C::gnss_drift_per_strip},
                                          {"estimate_delay", &C::estimate_delay},
                                          {"use_velocity", &C::use_velocity},
                                          {"use_angular_rate", &C::use_angular_rate},
                                          {"free_lever_arm", &C::free_lever_arm},
                                          {"free_boresight", &C::free_boresight},
                                          {"shared_boresight", &C::shared_boresight},
                                          {"covariance", &C::covariance},
                                          {"redundancy_numbers", &C::redundancy_numbers},
                                          {"data_snooping", &C::data_snooping},
                                          {"snooping_multiple", &C::snooping_multiple}}};
  return k;
}
template <class Lazy = void>
const std::array<DoubleKey, 4>& double_keys() {
  using C = method::OrientationConfig;
  using D = JsonReader::Domain;
  static const std::array<DoubleKey, 4> k{{{"lever_arm_prior_sigma_m", &C::lever_arm_prior_sigma_m, D::kNonNegative},
                                           {"max_pair_separation_s", &C::max_pair_separation_s, D::kPositive},
                                           {"correlation_threshold", &C::correlation_threshold, D::kNonNegative},
                                           {"snooping_critical_value", &C::snooping_critical_value, D::kPositive}}};
  return k;
}
template <class Lazy = void>
const char* mode_name(method::ControlMode m) {
  return m == method::ControlMode::kAbsolute ? "absolute" : m == method::ControlMode::kRelative ? "relative" : "none";
}

template <class Lazy = void>
std::vector<std::string> override_keys() {
  std::vector<std::string> keys{"position", "attitude", "gyro"};
  for (const auto& b : bool_keys()) keys.push_back(b.key);
  for (const auto& d : double_keys()) keys.push_back(d.key);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

/// method.overrides -> config.
template <class Lazy = void>
core::Status apply_overrides(const JsonReader& jr, const Json& o, const std::string& path,
                                    method::OrientationConfig* c) {
  if (auto s = jr.object(o, path, override_keys()); !s.ok()) return s;
  for (const auto& b : bool_keys())
    if (auto s = jr.boolean(o, path, b.key, &(c->*b.member)); !s.ok()) return s;
  for (const auto& d : double_keys())
    if (auto s = jr.number(o, path, d.key, &(c->*d.member), d.domain); !s.ok()) return s;
  for (auto [key, mode] : {std::pair<const char*, method::ControlMode*>{"position", &c->position}, {"attitude", &c->attitude}}) {
    std::string v;
    if (auto s = jr.string(o, path, key, &v); !s.ok()) return s;
    if (v.empty()) continue;
    if (v == "none") *mode = method::ControlMode::kNone;
    else if (v == "absolute") *mode = method::ControlMode::kAbsolute;
    else if (v == "relative") *mode = method::ControlMode::kRelative;
    else return jr.error(join(path, key), &o.at(key), "expected none, absolute or relative");
  }
  if (o.contains("gyro")) {
    const Json& g = o.at("gyro");
    const std::string gp = join(path, "gyro");
    if (auto s = jr.object(g, gp, {"angle_random_walk_rad_per_sqrt_s", "residual_drift_rad_per_s", "kappa_factor",
                                   "max_separation_s"});
        !s.ok())
      return s;
    using D = JsonReader::Domain;
    if (auto s = jr.number(g, gp, "angle_random_walk_rad_per_sqrt_s", &c->gyro.angle_random_walk_rad_per_sqrt_s, D::kNonNegative); !s.ok()) return s;
    if (auto s = jr.number(g, gp, "residual_drift_rad_per_s", &c->gyro.residual_drift_rad_per_s, D::kNonNegative); !s.ok()) return s;
    if (auto s = jr.number(g, gp, "kappa_factor", &c->gyro.kappa_factor, D::kPositive); !s.ok()) return s;
    if (auto s = jr.number(g, gp, "max_separation_s", &c->gyro.max_separation_s, D::kPositive); !s.ok()) return s;
  }
  return {};
}

/// Overrides that turn preset `base` into `c` (for write_project).
template <class Lazy = void>
Json overrides_between(const method::OrientationConfig& base, const method::OrientationConfig& c) {
  Json o = Json::object();
  for (const auto& b : bool_keys())
    if (base.*b.member != c.*b.member) o[b.key] = c.*b.member;
  for (const auto& d : double_keys())
    if (base.*d.member != c.*d.member) o[d.key] = c.*d.member;
  if (base.position != c.position) o["position"] = mode_name(c.position);
  if (base.attitude != c.attitude) o["attitude"] = mode_name(c.attitude);
  const auto& g0 = base.gyro;
  const auto& g = c.gyro;
  if (g0.angle_random_walk_rad_per_sqrt_s != g.angle_random_walk_rad_per_sqrt_s || g0.residual_drift_rad_per_s != g.residual_drift_rad_per_s ||
      g0.kappa_factor != g.kappa_factor || g0.max_separation_s != g.max_separation_s)
    o["gyro"] = Json{{"angle_random_walk_rad_per_sqrt_s", g.angle_random_walk_rad_per_sqrt_s},
                     {"residual_drift_rad_per_s", g.residual_drift_rad_per_s},
                     {"kappa_factor", g.kappa_factor},
                     {"max_separation_s", g.max_separation_s}};
  return o;
}

/// "frame": string or object -> Crs (nullopt for "none") and its description.
template <class Lazy = void>
core::Status parse_frame(const JsonReader& jr, const Json& root, std::optional<geodesy::Crs>* crs, FrameInfo* info) {
  if (!root.contains("frame")) return jr.error("frame", nullptr, "required key is missing (use \"none\" for data in a local metric frame)");
  const Json& f = root.at("frame");
  std::string text;
  if (f.is_string()) {
    text = f.get<std::string>();
  } else if (f.is_object()) {
    if (auto s = jr.object(f, "frame", {"type", "origin_lat_deg", "origin_lon_deg", "origin_h_m", "zone", "hemisphere"}); !s.ok())
      return s;
    std::string type;
    if (auto s = jr.string(f, "frame", "type", &type, true); !s.ok()) return s;
    if (type == "none") {
      text = "none";
    } else if (type == "local") {
      double lat = 0, lon = 0, h = 0;
      if (auto s = jr.number(f, "frame", "origin_lat_deg", &lat, JsonReader::Domain::kAny, true); !s.ok()) return s;
      if (auto s = jr.number(f, "frame", "origin_lon_deg", &lon, JsonReader::Domain::kAny, true); !s.ok()) return s;
      if (auto s = jr.number(f, "frame", "origin_h_m", &h, JsonReader::Domain::kAny, true); !s.ok()) return s;
      text = "local:" + format_double(lat) + "," + format_double(lon) + "," + format_double(h);
    } else if (type == "utm") {
      int zone = 0;
      if (auto s = jr.integer(f, "frame", "zone", &zone, 1, 60, true); !s.ok()) return s;
      std::string hemi = "north";
      if (auto s = jr.string(f, "frame", "hemisphere", &hemi); !s.ok()) return s;
      if (hemi != "north" && hemi != "south") return jr.error("frame.hemisphere", &f.at("hemisphere"), "expected north or south");
      text = std::string("EPSG:") + (hemi == "north" ? "326" : "327") + (zone < 10 ? "0" : "") + core::to_text(zone);
    } else if (type == "lv95") {
      text = "EPSG:2056";
    } else if (type == "lambert93") {
      text = "EPSG:2154";
    } else {
      return jr.error("frame.type", &f.at("type"), "expected none, local, utm, lv95 or lambert93");
    }
  } else {
    return jr.error("frame", &f, "expected \"none\", a CRS text such as \"EPSG:32632\" or \"local:LAT,LON,H\", or an object {\"type\": ...}");
  }
  if (text == "none") {
    crs->reset();
    *info = FrameInfo{};
    return {};
  }
  auto c = geodesy::Crs::parse(text);
  if (!c.ok()) return jr.error("frame", &f, c.status().message(), c.status().code());
  if (c->kind() == geodesy::CrsKind::kGeographic || c->kind() == geodesy::CrsKind::kGeocentric)
    return jr.error("frame", &f, "a mapping frame must be metric and local-level: local, UTM, LV95 or Lambert-93 (not " + c->name() + ")");
  *crs = *c;
  info->crs = c->name();
  std::string kind;
  switch (c->kind()) {
    case geodesy::CrsKind::kLocal: kind = "local Cartesian ENU frame"; break;
    case geodesy::CrsKind::kUtm: kind = "UTM"; break;
    case geodesy::CrsKind::kLv95: kind = "Swiss LV95"; break;
    case geodesy::CrsKind::kLambert93: kind = "Lambert-93"; break;
    default: kind = "CRS"; break;
  }
  info->description = kind + " " + c->name() + " (" + c->axes() + ")";
  return {};
}

/// Resolves a table's optional "crs" against the mapping frame: nullopt = no conversion.
template <class Lazy = void>
core::Status table_crs(const JsonReader& jr, const Json& o, const std::string& path,
                              const std::optional<geodesy::Crs>& mapping, std::optional<geodesy::Crs>* out) {
  out->reset();
  std::string text;
  if (auto s = jr.string(o, path, "crs", &text); !s.ok()) return s;
  if (text.empty() || (mapping && text == mapping->name()) || (!mapping && text == "none")) return {};
  if (!mapping) return jr.error(join(path, "crs"), &o.at("crs"), "the mapping frame is \"none\": coordinates cannot be converted; set \"frame\"");
  auto c = geodesy::Crs::parse(text);
  if (!c.ok()) return jr.error(join(path, "crs"), &o.at("crs"), c.status().message(), c.status().code());
  if (c->name() == mapping->name()) return {};
  *out = *c;
  return {};
}

template <class Lazy = void>
core::Result<Eigen::Vector3d> to_mapping(const std::optional<geodesy::Crs>& from, const std::optional<geodesy::Crs>& mapping,
                                                const Eigen::Vector3d& x) {
  if (!from) return x;
  return geodesy::convert(*from, *mapping, x);
}

template <class Lazy = void>
core::Status at_line(const std::string& file, int line, const std::string& message,
                            core::StatusCode code = core::StatusCode::kInvalidArgument) {
  return core::input_error(file, line, 0, "", "", message, code).to_status();
}

template <class Lazy = void>
core::Status load_project_impl(const std::filesystem::path& project_json, Project* P) {
  P->file = project_json;
  P->dir = project_json.has_parent_path() ? project_json.parent_path() : std::filesystem::path(".");
  const std::string src = project_json.string();
  const JsonReader jr{src};
  auto text = read_file(project_json);
  if (!text.ok()) return text.status();
  auto parsed = parse_json(*text, src);
  if (!parsed.ok()) return parsed.status();
  const Json& root = *parsed;
  using D = JsonReader::Domain;
  if (auto s = jr.object(root, "", {"format", "version", "name", "frame", "units", "cameras", "observations", "system",
                                    "parameters", "method", "backend", "data_snooping", "correlation_threshold", "outputs"});
      !s.ok())
    return s;
  if (root.contains("format")) {
    std::string f;
    if (auto s = jr.string(root, "", "format", &f); !s.ok()) return s;
    if (f != "iso-project") return jr.error("format", &root.at("format"), "expected \"iso-project\"");
  }
  if (root.contains("version")) {
    int v = 0;
    if (auto s = jr.integer(root, "", "version", &v, 1, 1); !s.ok()) return s;
  }
  if (auto s = jr.string(root, "", "name", &P->name); !s.ok()) return s;

  // Frame and units.
  std::optional<geodesy::Crs> mapping;
  if (auto s = parse_frame(jr, root, &mapping, &P->frame); !s.ok()) return s;
  camera::PixelConvention pixel_convention = camera::PixelConvention::kIntegerCentres;
  if (root.contains("units")) {
    const Json& u = root.at("units");
    if (auto s = jr.object(u, "units", {"angles", "image", "pixel_convention"}); !s.ok()) return s;
    std::string a;
    if (auto s = jr.string(u, "units", "angles", &a); !s.ok()) return s;
    if (!a.empty()) {
      auto unit = core::parse_angle_unit(a);
      if (!unit.ok()) return jr.error("units.angles", &u.at("angles"), "expected deg, gon or rad");
      P->angle_unit = *unit;
    }
    if (auto s = jr.string(u, "units", "image", &P->image_unit); !s.ok()) return s;
    if (P->image_unit != "mm" && P->image_unit != "px") return jr.error("units.image", &u.at("image"), "expected mm or px");
    std::string pc;
    if (auto s = jr.string(u, "units", "pixel_convention", &pc); !s.ok()) return s;
    if (pc == "half_integer_centres") pixel_convention = camera::PixelConvention::kHalfIntegerCentres;
    else if (!pc.empty() && pc != "integer_centres")
      return jr.error("units.pixel_convention", &u.at("pixel_convention"), "expected integer_centres or half_integer_centres");
  }
  const double arad = core::to_rad(1.0, P->angle_unit);

  // Cameras (file name or inline array).
  std::vector<CameraRecord> cams;
  std::string cam_src = src;
  if (!root.contains("cameras")) return jr.error("cameras", nullptr, "required key is missing (a camera file name or an inline array)");
  if (root.at("cameras").is_string()) {
    const auto path = P->resolve(root.at("cameras").get<std::string>());
    cam_src = path.string();
    auto c = read_cameras(path);
    if (!c.ok()) return c.status();
    cams = std::move(*c);
  } else {
    auto c = cameras_from_json(root.at("cameras"), src, "cameras");
    if (!c.ok()) return c.status();
    cams = std::move(*c);
  }
  method::ImageBlock& B = P->block;
  std::map<std::string, int> cam_index;
  for (const auto& c : cams) {
    auto io = to_camera_io(c, cam_src);
    if (!io.ok()) return io.status();
    cam_index[c.id] = static_cast<int>(B.cameras.size());
    B.cameras.push_back(*io);
  }

  // Stochastic settings and file names.
  Stochastic st;
  Json obs = root.contains("observations") ? root.at("observations") : Json::object();
  if (auto s = jr.object(obs, "observations", {"image", "control_points", "exterior_orientations", "gnss", "imu", "trajectory"});
      !s.ok())
    return s;
  auto section = [&](const char* key, const std::vector<std::string>& keys, const Json** out) -> core::Status {
    static const Json kEmpty = Json::object();
    *out = &kEmpty;
    if (!obs.contains(key)) return {};
    *out = &obs.at(key);
    return jr.object(**out, join("observations", key), keys);
  };
  const Json *oi = nullptr, *oc = nullptr, *oe = nullptr, *og = nullptr, *om = nullptr, *ot = nullptr;
  if (auto s = section("image", {"file", "sigma_px", "sigma_mm"}, &oi); !s.ok()) return s;
  if (auto s = section("control_points", {"file", "crs", "sigma_m"}, &oc); !s.ok()) return s;
  if (auto s = section("exterior_orientations", {"file", "crs", "use_as", "format", "attitude"}, &oe); !s.ok()) return s;
  if (auto s = section("gnss", {"use", "sigma_m", "sigma_velocity_mps"}, &og); !s.ok()) return s;
  if (auto s = section("imu", {"use", "sigma", "sigma_rate"}, &om); !s.ok()) return s;
  if (auto s = section("trajectory", {"file", "crs"}, &ot); !s.ok()) return s;
  if (auto s = jr.number(*oi, "observations.image", "sigma_px", &st.image_sigma_px, D::kPositive); !s.ok()) return s;
  if (auto s = jr.number(*oi, "observations.image", "sigma_mm", &st.image_sigma_mm, D::kPositive); !s.ok()) return s;
  if (st.image_sigma_px > 0 && st.image_sigma_mm > 0)
    return jr.error("observations.image.sigma_mm", &oi->at("sigma_mm"), "give either sigma_px or sigma_mm");
  if (auto s = jr.vec3(*oc, "observations.control_points", "sigma_m", &st.gcp_sigma_m, D::kPositive); !s.ok()) return s;
  if (auto s = jr.boolean(*og, "observations.gnss", "use", &st.gnss_use); !s.ok()) return s;
  if (auto s = jr.vec3(*og, "observations.gnss", "sigma_m", &st.gnss_sigma_m, D::kPositive); !s.ok()) return s;
  if (auto s = jr.vec3(*og, "observations.gnss", "sigma_velocity_mps", &st.velocity_sigma_mps, D::kPositive); !s.ok()) return s;
  if (auto s = jr.boolean(*om, "observations.imu", "use", &st.imu_use); !s.ok()) return s;
  if (auto s = jr.vec3(*om, "observations.imu", "sigma", &st.imu_sigma_rad, D::kPositive); !s.ok()) return s;
  if (auto s = jr.vec3(*om, "observations.imu", "sigma_rate", &st.rate_sigma_radps, D::kPositive); !s.ok()) return s;
  st.imu_sigma_rad *= arad;
  st.rate_sigma_radps *= arad;

  // System calibration.
  if (root.contains("system")) {
    const Json& sy = root.at("system");
    if (auto s = jr.object(sy, "system", {"lever_arm_m", "boresight", "boresight_per_set", "delay_s", "mounting"}); !s.ok())
      return s;
    if (auto s = jr.vec3(sy, "system", "lever_arm_m", &B.system.lever_arm_in_c, D::kAny); !s.ok()) return s;
    if (auto s = jr.vec3(sy, "system", "boresight", &B.system.boresight_delta, D::kAny); !s.ok()) return s;
    B.system.boresight_delta *= arad;
    if (sy.contains("boresight_per_set")) {  // navigation sets 1, 2, ... (set 0 is "boresight")
      const Json& ps = sy.at("boresight_per_set");
      if (!ps.is_array()) return jr.error("system.boresight_per_set", &ps, "expected an array of [3] (sets 1, 2, ...)");
      for (std::size_t k = 0; k < ps.size(); ++k) {
        const Json& e = ps[k];
        const std::string where = "system.boresight_per_set[" + core::to_text(k) + "]";
        if (!e.is_array() || e.size() != 3 || !e[0].is_number() || !e[1].is_number() || !e[2].is_number())
          return jr.error(where, &e, "expected an array of three numbers (navigation set " + core::to_text(k + 1) + ")");
        const Eigen::Vector3d d(e[0].get<double>(), e[1].get<double>(), e[2].get<double>());
        if (!d.allFinite()) return jr.error(where, &e, "not finite");
        B.system.boresight_delta_per_set.push_back(d * arad);
      }
    }
    if (auto s = jr.number(sy, "system", "delay_s", &B.system.delay_s); !s.ok()) return s;
    if (sy.contains("mounting")) {
      const Json& m = sy.at("mounting");
      bool ok = m.is_array() && m.size() == 3;
      Eigen::Matrix3d M;
      for (std::size_t r = 0; ok && r < 3; ++r) {
        ok = m[r].is_array() && m[r].size() == 3;
        for (std::size_t c = 0; ok && c < 3; ++c) {
          ok = m[r][c].is_number();
          if (ok) M(static_cast<int>(r), static_cast<int>(c)) = m[r][c].get<double>();
        }
      }
      if (!ok) return jr.error("system.mounting", &m, "expected a 3x3 array of rows (the nominal c_from_b)");
      if (!M.allFinite() || (M * M.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 || M.determinant() < 0)
        return jr.error("system.mounting", &m, "not a proper rotation (orthonormal, det +1, to 1e-9)");
      B.system.nominal_c_from_b = M;
    }
  }
  const Eigen::Matrix3d M = B.system.nominal_c_from_b;

  // Exterior orientations -> images and aerial observations.
  std::map<std::string, int> image_index;
  const std::string eo_file_key = "observations.exterior_orientations.file";
  std::string eo_name;
  if (auto s = jr.string(*oe, "observations.exterior_orientations", "file", &eo_name); !s.ok()) return s;
  std::string use_as = "observations";
  if (auto s = jr.string(*oe, "observations.exterior_orientations", "use_as", &use_as); !s.ok()) return s;
  if (use_as != "observations" && use_as != "approximate")
    return jr.error("observations.exterior_orientations.use_as", &oe->at("use_as"), "expected observations or approximate");
  auto camera_of = [&](const std::string& id, const std::string& file, int line, int* out) -> core::Status {
    if (id.empty()) {
      if (B.cameras.size() != 1)
        return at_line(file, line, "no camera column: the project has " + core::to_text(B.cameras.size()) +
                                       " cameras, name the camera of each image");
      *out = 0;
      return {};
    }
    auto it = cam_index.find(id);
    if (it == cam_index.end()) return at_line(file, line, "unknown camera id '" + id + "' (not in the camera file)", core::StatusCode::kNotFound);
    *out = it->second;
    return {};
  };
  if (!eo_name.empty()) {
    const auto path = P->resolve(eo_name);
    const std::string f = path.string();
    std::optional<geodesy::Crs> from;
    if (auto s = table_crs(jr, *oe, "observations.exterior_orientations", mapping, &from); !s.ok()) return s;
    // The input's format: iso's table, or a drone program's metadata whose file fixes the CRS.
    const std::string ek = "observations.exterior_orientations";
    EoInputSpec spec;
    if (auto s = jr.string(*oe, ek, "format", &spec.format); !s.ok()) return s;
    if (spec.format.empty()) spec.format = "iso";
    if (auto s = jr.string(*oe, ek, "attitude", &spec.attitude); !s.ok()) return s;
    bool format_wrong = false;
    if (auto why = check_eo_input_spec(spec, &format_wrong); !why.empty())
      return format_wrong ? jr.error(ek + ".format", &oe->at("format"), why) : jr.error(ek + ".attitude", &oe->at("attitude"), why);
    auto input = read_eo_input(spec, path, P->angle_unit, M);
    if (!input.ok()) return input.status();
    if (!input->crs.empty()) {  // positions in the file's CRS (a "crs" key must agree with it)
      std::string key_crs;
      if (auto s = jr.string(*oe, ek, "crs", &key_crs); !s.ok()) return s;
      auto c = geodesy::Crs::parse(input->crs);
      if (!c.ok()) return at_line(f, 1, c.status().message(), c.status().code());
      if (!key_crs.empty() && key_crs != c->name())
        return jr.error(ek + ".crs", &oe->at("crs"), "the " + spec.format + " file's positions are in " + c->name() +
                                                         ": leave \"crs\" out or give " + c->name());
      if (!mapping)
        return jr.error(ek + ".format", &oe->at("format"), "the " + spec.format + " positions are in " + c->name() +
                                                               " and the mapping frame is \"none\": set \"frame\"");
      from.reset();
      if (c->name() != mapping->name()) from = *c;
    }
    const auto& recs = input->records;
    for (const auto& r : recs) {
      auto x = to_mapping(from, mapping, r.nav.position);
      if (!x.ok()) return at_line(f, r.line, "position: " + x.status().message(), x.status().code());
      if (from && r.nav.attitude == AttitudeConvention::kOpk)
        return at_line(f, r.line, "omega phi kappa are mapping-frame angles: the table's crs must be the mapping frame (use roll pitch yaw)");
      Eigen::Matrix3d m_from_b = Eigen::Matrix3d::Identity();
      if (r.nav.attitude == AttitudeConvention::kOpk) {
        m_from_b = lie::from_opk(r.nav.angles_rad[0], r.nav.angles_rad[1], r.nav.angles_rad[2]) * M;
      } else if (r.nav.attitude == AttitudeConvention::kRpyNed) {
        auto mn = m_from_ned_at(mapping, *x);
        if (!mn.ok()) return at_line(f, r.line, "attitude: " + mn.status().message(), mn.status().code());
        m_from_b = *mn * lie::from_rpy_ned(r.nav.angles_rad[0], r.nav.angles_rad[1], r.nav.angles_rad[2]);
      }
      int cam = 0;
      if (auto s = camera_of(r.camera, f, r.line, &cam); !s.ok()) return s;
      auto it = image_index.find(r.image);
      if (it == image_index.end()) {
        method::Image im;
        im.id = r.image;
        im.camera = cam;
        im.time_s = r.time_s;
        im.strip = r.strip;
        im.x0_in_m = *x;
        if (r.nav.attitude != AttitudeConvention::kNone) {
          im.w_m_from_c = lie::angle_axis_from_rotation<double>(Eigen::Matrix3d(m_from_b * M.transpose()));
          im.has_eo = true;
        }
        it = image_index.emplace(r.image, static_cast<int>(B.images.size())).first;
        B.images.push_back(im);
      } else {
        const method::Image& im = B.images[static_cast<std::size_t>(it->second)];
        if (im.camera != cam || im.strip != r.strip || im.time_s != r.time_s)
          return at_line(f, r.line, "image '" + r.image + "' appears in another navigation set with a different camera, strip or time");
      }
      if (use_as != "observations") continue;
      method::AerialObservation a;
      a.image = it->second;
      a.set = r.set;
      a.position_control = r.position_control;
      a.attitude_control = r.attitude_control;
      a.position_in_m = *x;
      a.has_position = st.gnss_use;
      if (a.has_position) {
        if (r.nav.sigma_position.allFinite()) a.sigma_position_m = r.nav.sigma_position;
        else if (st.gnss_sigma_m.minCoeff() > 0) a.sigma_position_m = st.gnss_sigma_m;
        else return at_line(f, r.line, "no position sigmas: add columns sigma_X sigma_Y sigma_Z or set observations.gnss.sigma_m in " + src);
      }
      a.m_from_b = m_from_b;
      a.has_attitude = st.imu_use && r.nav.attitude != AttitudeConvention::kNone;
      if (a.has_attitude) {
        if (r.nav.sigma_angles_rad.allFinite()) a.sigma_attitude_rad = r.nav.sigma_angles_rad;
        else if (st.imu_sigma_rad.minCoeff() > 0) a.sigma_attitude_rad = st.imu_sigma_rad;
        else return at_line(f, r.line, "no attitude sigmas: add the sigma columns of the attitude or set observations.imu.sigma in " + src);
      }
      a.has_velocity = st.gnss_use && r.nav.has_velocity;
      a.velocity_in_m = r.nav.velocity_mps;
      if (a.has_velocity) {
        if (r.nav.sigma_velocity_mps.allFinite()) a.sigma_velocity_mps = r.nav.sigma_velocity_mps;
        else if (st.velocity_sigma_mps.minCoeff() > 0) a.sigma_velocity_mps = st.velocity_sigma_mps;
        else return at_line(f, r.line, "no velocity sigmas: add sigma_vx sigma_vy sigma_vz or set observations.gnss.sigma_velocity_mps in " + src);
      }
      a.has_angular_rate = st.imu_use && r.nav.has_angular_rate;
      a.angular_rate_in_b = r.nav.angular_rate_radps;
      if (a.has_angular_rate) {
        if (r.nav.sigma_angular_rate_radps.allFinite()) a.sigma_angular_rate_radps = r.nav.sigma_angular_rate_radps;
        else if (st.rate_sigma_radps.minCoeff() > 0) a.sigma_angular_rate_radps = st.rate_sigma_radps;
        else return at_line(f, r.line, "no angular-rate sigmas: add sigma_rate_x sigma_rate_y sigma_rate_z or set observations.imu.sigma_rate in " + src);
      }
      B.aerial.push_back(a);
    }
  }

  // Control / check points.
  std::map<std::string, int> point_index;
  std::string gcp_name;
  if (auto s = jr.string(*oc, "observations.control_points", "file", &gcp_name); !s.ok()) return s;
  if (!gcp_name.empty()) {
    const auto path = P->resolve(gcp_name);
    const std::string f = path.string();
    std::optional<geodesy::Crs> from;
    if (auto s = table_crs(jr, *oc, "observations.control_points", mapping, &from); !s.ok()) return s;
    auto recs = read_control_points(path);
    if (!recs.ok()) return recs.status();
    for (const auto& r : *recs) {
      auto x = to_mapping(from, mapping, r.xyz);
      if (!x.ok()) return at_line(f, r.line, "point '" + r.id + "': " + x.status().message(), x.status().code());
      method::ObjectPoint p;
      p.id = r.id;
      p.role = r.role;
      p.reference_in_m = *x;
      p.x_in_m = *x;
      p.has_estimate = r.role != method::PointRole::kCheck;
      if (r.has_sigma()) p.sigma_m = r.sigma;
      else if (st.gcp_sigma_m.minCoeff() > 0) p.sigma_m = st.gcp_sigma_m;
      else if (r.role != method::PointRole::kTie)
        return at_line(f, r.line, "point '" + r.id + "': no sigmas: add columns sigma_X sigma_Y sigma_Z or set observations.control_points.sigma_m in " + src);
      point_index[r.id] = static_cast<int>(B.points.size());
      B.points.push_back(p);
    }
  }

  // Image observations.
  std::string obs_name;
  if (auto s = jr.string(*oi, "observations.image", "file", &obs_name, true); !s.ok()) return s;
  {
    const auto path = P->resolve(obs_name);
    const std::string f = path.string();
    auto recs = read_image_observations(path);
    if (!recs.ok()) return recs.status();
    const bool px = P->image_unit == "px";
    std::vector<std::optional<camera::Sensor>> sensors(cams.size());
    for (std::size_t c = 0; c < cams.size(); ++c) {
      auto s = to_sensor(cams[c], pixel_convention);
      if (s.ok()) sensors[c] = *s;
    }
    std::vector<int> first_line;
    for (const auto& r : *recs) {
      auto it = image_index.find(r.image);
      if (it == image_index.end()) {
        if (!eo_name.empty())
          return core::input_error(f, r.line, 0, "image", r.image,
                                   "image id not in the exterior orientation table " + P->resolve(eo_name).string(),
                                   core::StatusCode::kNotFound)
              .to_status();
        method::Image im;
        im.id = r.image;
        if (auto s = camera_of("", f, r.line, &im.camera); !s.ok()) return s;
        it = image_index.emplace(r.image, static_cast<int>(B.images.size())).first;
        B.images.push_back(im);
      }
      auto pt = point_index.find(r.point);
      if (pt == point_index.end()) {
        method::ObjectPoint p;
        p.id = r.point;
        p.role = method::PointRole::kTie;
        pt = point_index.emplace(r.point, static_cast<int>(B.points.size())).first;
        B.points.push_back(p);
        first_line.resize(B.points.size(), 0);
      }
      first_line.resize(B.points.size(), 0);
      if (first_line[static_cast<std::size_t>(pt->second)] == 0) first_line[static_cast<std::size_t>(pt->second)] = r.line;
      method::ImageMeasurement m;
      m.image = it->second;
      m.point = pt->second;
      const int cam = B.images[static_cast<std::size_t>(m.image)].camera;
      double sx = r.sigma_x, sy = r.sigma_y;
      if (!r.has_sigma()) {
        if (st.image_sigma_mm > 0) {
          sx = sy = st.image_sigma_mm;
        } else if (st.image_sigma_px > 0) {
          sx = sy = st.image_sigma_px;
        } else {
          return at_line(f, r.line, "no image sigma: add columns sigma_x sigma_y or set observations.image.sigma_px / sigma_mm in " + src);
        }
      }
      const bool sigma_in_px = r.has_sigma() ? px : (st.image_sigma_mm > 0 ? false : true);
      const method::CameraIo& bc = B.cameras[static_cast<std::size_t>(cam)];
      const bool cam_px = bc.info().pixels();  // the camera model measures in px (else mm)
      if (px != cam_px || sigma_in_px != cam_px) {
        const auto& sensor = sensors[static_cast<std::size_t>(cam)];
        if (!sensor)
          return at_line(f, r.line, std::string(px != cam_px ? "image coordinates" : "image sigmas") + " in " +
                                        (cam_px ? "mm" : "px") + " for camera '" + bc.id + "' (model " +
                                        std::string(bc.info().name) + ", measured in " + (cam_px ? "px" : "mm") +
                                        ") need its sensor to convert (sensor.width_px, height_px and a pixel size in " +
                                        cam_src + "); nothing is converted without it");
        if (px && !cam_px) {  // px table -> mm camera
          const double in[2] = {r.x, r.y};
          double out[2];
          (void)sensor->unproject(in, static_cast<const double*>(nullptr), out);
          m.xy = Eigen::Vector2d(out[0], out[1]);
        } else if (!px && cam_px) {  // mm table -> px camera
          const double in[2] = {r.x, r.y};
          double out[2];
          (void)sensor->project(in, static_cast<const double*>(nullptr), out);
          m.xy = Eigen::Vector2d(out[0], out[1]);
        }
        if (sigma_in_px && !cam_px) {
          sx *= sensor->pixel_width_mm_;
          sy *= sensor->pixel_height_mm_;
        } else if (!sigma_in_px && cam_px) {
          sx /= sensor->pixel_width_mm_;
          sy /= sensor->pixel_height_mm_;
        }
      }
      if (px == cam_px) m.xy = Eigen::Vector2d(r.x, r.y);
      if (std::abs(sx - sy) > 1e-9 * std::max(sx, sy))
        return at_line(f, r.line, "sigma_x and sigma_y differ (" + format_double(sx) + " vs " + format_double(sy) + " " +
                                      std::string(B.cameras[static_cast<std::size_t>(cam)].image_unit()) +
                                      "): the block holds one isotropic sigma per image point");
      m.sigma = sx;
      B.measurements.push_back(m);
    }
    // Notes: rays per point, observations per image.
    std::vector<int> rays(B.points.size(), 0), per_image(B.images.size(), 0);
    for (const auto& m : B.measurements) {
      ++rays[static_cast<std::size_t>(m.point)];
      ++per_image[static_cast<std::size_t>(m.image)];
    }
    first_line.resize(B.points.size(), 0);
    for (std::size_t p = 0; p < B.points.size(); ++p) {
      const auto& pt = B.points[p];
      if (rays[p] == 1)
        P->notes.push_back(f + ":" + core::to_text(first_line[p]) + ": " + role_name(pt.role) + " point '" + pt.id +
                           "' is observed in only one image (one ray): it cannot be intersected and orient() excludes it");
      else if (rays[p] == 0 && pt.role != method::PointRole::kTie)
        P->notes.push_back(f + ": " + std::string(role_name(pt.role)) + " point '" + pt.id + "' is not observed in any image");
    }
    for (std::size_t i = 0; i < B.images.size(); ++i)
      if (per_image[i] == 0) P->notes.push_back(f + ": image '" + B.images[i].id + "' has no observations");
  }

  // Trajectory.
  std::string traj_name;
  if (auto s = jr.string(*ot, "observations.trajectory", "file", &traj_name); !s.ok()) return s;
  if (!traj_name.empty()) {
    std::optional<geodesy::Crs> from;
    if (auto s = table_crs(jr, *ot, "observations.trajectory", mapping, &from); !s.ok()) return s;
    const auto path = P->resolve(traj_name);
    auto t = read_trajectory(path, P->angle_unit);
    if (!t.ok()) return t.status();
    for (std::size_t k = 0; k < t->size(); ++k) {
      auto x = to_mapping(from, mapping, (*t)[k].position_in_n);
      if (!x.ok()) return core::Status(x.status()).with_context(path.string() + ": sample " + core::to_text(k));
      (*t)[k].position_in_n = *x;
    }
    P->trajectory = std::move(*t);
  }

  // Method, parameters, snooping, backend, outputs.
  std::string preset = "indirect_so";
  const Json* overrides = nullptr;
  if (root.contains("method")) {
    const Json& m = root.at("method");
    if (m.is_string()) {
      preset = m.get<std::string>();
    } else {
      if (auto s = jr.object(m, "method", {"preset", "overrides"}); !s.ok()) return s;
      if (auto s = jr.string(m, "method", "preset", &preset); !s.ok()) return s;
      if (m.contains("overrides")) overrides = &m.at("overrides");
    }
  }
  auto cfg = preset_config(preset);
  if (!cfg.ok()) {
    const Json& m = root.at("method");
    const bool str = m.is_string();
    return jr.error(str ? "method" : "method.preset", str ? &m : &m.at("preset"), cfg.status().message(),
                    core::StatusCode::kNotFound);
  }
  P->config = *cfg;
  method::OrientationConfig& C = P->config;
  if (root.contains("parameters")) {
    const Json& pa = root.at("parameters");
    if (auto s = jr.object(pa, "parameters", {"interior", "lever_arm", "boresight", "delay", "gnss_shift_per_strip",
                                                   "gnss_drift_per_strip"}); !s.ok()) return s;
    if (pa.contains("interior")) {
      const Json& in = pa.at("interior");
      auto apply = [&](const Json& list, const std::string& path, method::CameraIo& cam) -> core::Status {
        std::string valid;
        for (int k = 0; k < cam.num_params(); ++k) valid += (k ? ", " : "") + std::string(cam.param_name(k));
        if (!list.is_array())
          return jr.error(path, &list, "expected an array of parameter names (camera '" + cam.id + "': " + valid + ")");
        cam.free.assign(cam.io.size(), false);
        for (std::size_t q = 0; q < list.size(); ++q) {
          int k = -1;
          if (list[q].is_string()) {
            const std::string n = list[q].get<std::string>();
            if (method::is_photogrammetric(cam.model)) {
              k = brown_index(n);
            } else if (auto ki = cam.index_of(n); ki.ok()) {
              k = *ki;
            }
          }
          if (k < 0)
            return jr.error(path + "[" + core::to_text(q) + "]", &list[q],
                            "unknown parameter of camera '" + cam.id + "' (model " + std::string(cam.info().name) +
                                "; valid: " + valid + ")");
          cam.free[static_cast<std::size_t>(k)] = true;
        }
        return {};
      };
      if (in.is_array()) {
        for (auto& cam : B.cameras)
          if (auto s = apply(in, "parameters.interior", cam); !s.ok()) return s;
      } else if (in.is_object()) {
        for (auto it = in.begin(); it != in.end(); ++it) {
          auto c = cam_index.find(it.key());
          if (c == cam_index.end()) return jr.error("parameters.interior." + it.key(), nullptr, "unknown camera id");
          if (auto s = apply(it.value(), "parameters.interior." + it.key(), B.cameras[static_cast<std::size_t>(c->second)]); !s.ok()) return s;
        }
      } else {
        return jr.error("parameters.interior", &in, "expected an array of IO parameter names or an object {camera id: [names]}");
      }
    }
    if (pa.contains("lever_arm")) {
      const Json& l = pa.at("lever_arm");
      if (l.is_boolean()) {
        C.free_lever_arm = l.get<bool>();
      } else {
        if (auto s = jr.object(l, "parameters.lever_arm", {"free", "prior_sigma_m"}); !s.ok()) return s;
        if (auto s = jr.boolean(l, "parameters.lever_arm", "free", &C.free_lever_arm); !s.ok()) return s;
        if (auto s = jr.number(l, "parameters.lever_arm", "prior_sigma_m", &C.lever_arm_prior_sigma_m, D::kNonNegative); !s.ok()) return s;
      }
    }
    if (auto s = jr.boolean(pa, "parameters", "boresight", &C.free_boresight); !s.ok()) return s;
    if (auto s = jr.boolean(pa, "parameters", "delay", &C.estimate_delay); !s.ok()) return s;
    if (auto s = jr.boolean(pa, "parameters", "gnss_shift_per_strip", &C.gnss_shift_per_strip); !s.ok()) return s;
    if (auto s = jr.boolean(pa, "parameters", "gnss_drift_per_strip", &C.gnss_drift_per_strip); !s.ok()) return s;
  }
  if (root.contains("data_snooping")) {
    const Json& d = root.at("data_snooping");
    if (auto s = jr.object(d, "data_snooping", {"enabled", "critical_value", "multiple"}); !s.ok()) return s;
    if (auto s = jr.boolean(d, "data_snooping", "enabled", &C.data_snooping); !s.ok()) return s;
    if (auto s = jr.number(d, "data_snooping", "critical_value", &C.snooping_critical_value, D::kPositive); !s.ok()) return s;
    if (auto s = jr.boolean(d, "data_snooping", "multiple", &C.snooping_multiple); !s.ok()) return s;
  }
  if (auto s = jr.number(root, "", "correlation_threshold", &C.correlation_threshold, D::kNonNegative); !s.ok()) return s;
  if (C.correlation_threshold > 1) return jr.error("correlation_threshold", &root.at("correlation_threshold"), "must be in [0, 1]");
  if (overrides != nullptr)
    if (auto s = apply_overrides(jr, *overrides, "method.overrides", &C); !s.ok()) return s;
  if (C.correlation_threshold > 1) return jr.error("method.overrides.correlation_threshold", nullptr, "must be in [0, 1]");
  if (root.contains("backend")) {
    std::string b;
    if (auto s = jr.string(root, "", "backend", &b); !s.ok()) return s;
    auto name = backend_name_check(b);
    if (!name.ok()) return jr.error("backend", &root.at("backend"), name.status().message(), core::StatusCode::kNotFound);
    P->backend = *name;
  }
  if (root.contains("outputs")) {
    const Json& o = root.at("outputs");
    if (auto s = jr.object(o, "outputs", {"json", "report", "svg_dir", "ply"}); !s.ok()) return s;
    if (auto s = jr.string(o, "outputs", "json", &P->outputs.json); !s.ok()) return s;
    if (auto s = jr.string(o, "outputs", "report", &P->outputs.report); !s.ok()) return s;
    if (auto s = jr.string(o, "outputs", "svg_dir", &P->outputs.svg_dir); !s.ok()) return s;
    if (auto s = jr.string(o, "outputs", "ply", &P->outputs.ply); !s.ok()) return s;
  }
  if (auto s = B.validate(); !s.ok()) return core::Status(s.code(), src + ": the block is invalid: " + s.message());
  return {};
}

}  // namespace detail

/// Reads the project file and everything it names into a validated block (see the file comment).
/// Never throws; every error names its file (and line/column or key path).
template <class Lazy = void>
core::Result<Project> load_project(const std::filesystem::path& project_json) {
  Project p;
  try {
    if (core::Status s = detail::load_project_impl(project_json, &p); !s.ok()) return s;
  } catch (const std::exception& e) {
    return core::Status::parse_error(project_json.string() + ": unexpected error while reading the project: " + e.what());
  } catch (...) {
    return core::Status::parse_error(project_json.string() + ": unexpected error while reading the project");
  }
  return p;
}

/// Writes `dir`/project.json and the tables it names (cameras.json, image_observations.txt in mm,
/// control_points.txt, exterior_orientations.txt with omega phi kappa in `p.angle_unit`,
/// trajectory.txt) so that load_project(dir / "project.json") gives the same block (ids, values to
/// round-trip precision; points reordered: table points first, then ties in order of observation).
/// Limits: images without an aerial observation are written to the EO table only when no image
/// has one (use_as approximate); per-image EO that differs from the GNSS/IMU-derived approximation
/// is not kept. `p.config.name` must be a preset name (the config is written as preset + overrides).
template <class Lazy = void>
core::Status write_project(const std::filesystem::path& dir, const Project& p) {
  using detail::Json;
  try {
    const method::ImageBlock& B = p.block;
    if (core::Status s = B.validate(); !s.ok()) return s.with_context("write_project");
    auto base = preset_config(p.config.name);
    if (!base.ok()) return core::Status(base.status()).with_context("write_project: config.name");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return core::Status::io_error(dir.string() + ": cannot create folder: " + ec.message());
    const Eigen::Matrix3d M = B.system.nominal_c_from_b;
    const core::AngleUnit unit = p.angle_unit;
    const double a = core::from_rad(1.0, unit);

    // one image unit per project file: the cameras' (all mm or all px)
    std::string image_unit = B.cameras.empty() ? "mm" : std::string(B.cameras[0].image_unit());
    for (const auto& c : B.cameras)
      if (c.image_unit() != image_unit)
        return core::Status::unsupported("write_project: camera '" + c.id + "' measures in " + std::string(c.image_unit()) +
                                         ", camera '" + B.cameras[0].id + "' in " + std::string(B.cameras[0].image_unit()) +
                                         "; a project file has one image unit (units.image)");
    std::vector<CameraRecord> cams;
    for (const auto& c : B.cameras) cams.push_back(camera_record_from_io(c));
    if (auto s = write_cameras(dir / "cameras.json", cams); !s.ok()) return s;

    std::vector<ImageObservationRecord> obs;
    for (const auto& m : B.measurements) {
      ImageObservationRecord r;
      r.image = B.images[static_cast<std::size_t>(m.image)].id;
      r.point = B.points[static_cast<std::size_t>(m.point)].id;
      r.x = m.xy.x();
      r.y = m.xy.y();
      r.sigma_x = r.sigma_y = m.sigma;
      obs.push_back(r);
    }
    if (auto s = write_image_observations(dir / "image_observations.txt", obs, image_unit); !s.ok()) return s;

    std::vector<ControlPointRecord> gcp;
    for (const auto& pt : B.points) {
      if (pt.role == method::PointRole::kTie) continue;
      ControlPointRecord r;
      r.id = pt.id;
      r.xyz = pt.reference_in_m;
      r.sigma = pt.sigma_m;
      r.role = pt.role;
      gcp.push_back(r);
    }
    if (!gcp.empty())
      if (auto s = write_control_points(dir / "control_points.txt", gcp, "mapping frame " + p.frame.crs); !s.ok()) return s;

    std::vector<ExteriorOrientationRecord> eo;
    const bool aerial = !B.aerial.empty();
    bool all_eo = !B.images.empty();
    for (const auto& im : B.images) all_eo = all_eo && im.has_eo;
    auto opk_of = [&](const Eigen::Matrix3d& m_from_c, Eigen::Vector3d* out) -> core::Status {
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = m_from_c;
      lie::Opk<double> o{};
      core::Status s = lie::to_opk(R.data(), &o);
      *out = Eigen::Vector3d(o.omega, o.phi, o.kappa);
      return s;
    };
    bool gnss = false, imu = false;
    if (aerial) {
      for (const auto& ao : B.aerial) {
        const method::Image& im = B.images[static_cast<std::size_t>(ao.image)];
        ExteriorOrientationRecord r;
        r.image = im.id;
        r.has_time = true;
        r.time_s = im.time_s;
        r.strip = im.strip;
        r.camera = B.cameras[static_cast<std::size_t>(im.camera)].id;
        r.set = ao.set;
        r.position_control = ao.position_control;
        r.attitude_control = ao.attitude_control;
        r.nav.position = ao.position_in_m;
        r.nav.sigma_position = ao.sigma_position_m;
        gnss = gnss || ao.has_position;
        imu = imu || ao.has_attitude;
        r.nav.attitude = AttitudeConvention::kOpk;
        if (auto s = opk_of(ao.m_from_b * M.transpose(), &r.nav.angles_rad); !s.ok()) return s.with_context("write_project");
        r.nav.sigma_angles_rad = ao.sigma_attitude_rad;
        r.nav.has_velocity = ao.has_velocity;
        r.nav.velocity_mps = ao.velocity_in_m;
        r.nav.sigma_velocity_mps = ao.sigma_velocity_mps;
        r.nav.has_angular_rate = ao.has_angular_rate;
        r.nav.angular_rate_radps = ao.angular_rate_in_b;
        r.nav.sigma_angular_rate_radps = ao.sigma_angular_rate_radps;
        eo.push_back(r);
      }
    } else if (all_eo) {
      for (const auto& im : B.images) {
        ExteriorOrientationRecord r;
        r.image = im.id;
        r.has_time = true;
        r.time_s = im.time_s;
        r.strip = im.strip;
        r.camera = B.cameras[static_cast<std::size_t>(im.camera)].id;
        r.nav.position = im.x0_in_m;
        r.nav.attitude = AttitudeConvention::kOpk;
        if (auto s = opk_of(lie::rotation_from_angle_axis<double>(im.w_m_from_c), &r.nav.angles_rad); !s.ok())
          return s.with_context("write_project");
        eo.push_back(r);
      }
    }
    if (!eo.empty())
      if (auto s = write_exterior_orientations(dir / "exterior_orientations.txt", eo, unit); !s.ok()) return s;
    if (!p.trajectory.empty()) {
      auto t = format_trajectory(p.trajectory, AttitudeConvention::kOpk, unit);
      if (!t.ok()) return core::Status(t.status()).with_context("write_project");
      if (auto s = detail::write_file(dir / "trajectory.txt", *t); !s.ok()) return s;
    }

    Json j;
    j["format"] = "iso-project";
    j["version"] = 1;
    if (!p.name.empty()) j["name"] = p.name;
    j["frame"] = p.frame.crs;
    j["units"] = Json{{"angles", std::string(core::to_string(unit))}, {"image", image_unit}};
    j["cameras"] = "cameras.json";
    Json o = Json::object();
    o["image"] = Json{{"file", "image_observations.txt"}};
    if (!gcp.empty()) o["control_points"] = Json{{"file", "control_points.txt"}};
    if (!eo.empty()) o["exterior_orientations"] = Json{{"file", "exterior_orientations.txt"}, {"use_as", aerial ? "observations" : "approximate"}};
    if (aerial) {
      o["gnss"] = Json{{"use", gnss}};
      o["imu"] = Json{{"use", imu}};
    }
    if (!p.trajectory.empty()) o["trajectory"] = Json{{"file", "trajectory.txt"}};
    j["observations"] = o;
    j["system"] = Json{{"lever_arm_m", detail::json_vec3(B.system.lever_arm_in_c)},
                       {"boresight", detail::json_vec3(B.system.boresight_delta * a)},
                       {"delay_s", B.system.delay_s}};
    if (!B.system.boresight_delta_per_set.empty()) {
      Json ps = Json::array();
      for (const auto& d : B.system.boresight_delta_per_set) ps.push_back(detail::json_vec3(d * a));
      j["system"]["boresight_per_set"] = ps;
    }
    if (M != method::SystemCalibration{}.nominal_c_from_b) {
      Json rows = Json::array();
      for (int r = 0; r < 3; ++r) rows.push_back(Json::array({M(r, 0), M(r, 1), M(r, 2)}));
      j["system"]["mounting"] = rows;
    }
    j["method"] = Json{{"preset", p.config.name}, {"overrides", detail::overrides_between(*base, p.config)}};
    j["backend"] = p.backend;
    Json out = Json::object();
    if (!p.outputs.json.empty()) out["json"] = p.outputs.json;
    if (!p.outputs.report.empty()) out["report"] = p.outputs.report;
    if (!p.outputs.svg_dir.empty()) out["svg_dir"] = p.outputs.svg_dir;
    if (!p.outputs.ply.empty()) out["ply"] = p.outputs.ply;
    if (!out.empty()) j["outputs"] = out;
    return detail::write_file(dir / "project.json", j.dump(2) + "\n");
  } catch (const std::exception& e) {
    return core::Status::io_error("write_project(" + dir.string() + "): " + e.what());
  }
}

}  // namespace iso::io
