#pragma once
/// \file
/// IGN / MicMac aerial-block files (the MMVII use case "Aerien-Sat", data set
/// micmac_ign_aerial_ucem3): the IGN OPK list, MicMac image measurements (.mes / .MES, "NIXY"),
/// ground points (.APP, "NAXYZ"), the IGN camera XML and MMVII image sets, and their conversion into
/// a `method::ImageBlock`.
///
/// **OPK list** (`ID X Y Z O P K CAMERA`, whitespace separated). Optional header lines `KEY : value`
/// (CHANTIER, PROJECTION, REFERENTIEL ALTIMETRIQUE, UNITE ANGLE) and one column line starting with
/// `ID` or `NOM`. X Y Z: projection centre in the projected system of the header (Lambert-93 for the
/// IGN data, metres); O P K: angles in the header's unit (`degre`, `grade`, `radian`; degrees when
/// there is no header, as MMVII's `AngU=degree`).
///
/// Which rotation the OPK denotes (worked out on the data, checked by tests/io/ign_opk_test.cpp):
/// R = Rx(O) Ry(P) Rz(K) is R_c^m = m_from_c (`lie::from_opk`, thesis eq 4.2.2) of the
/// photogrammetric camera frame c: x along increasing image columns, y opposite to increasing rows,
/// z = x × y pointing up, away from the viewing direction. This is MMVII's `KIsUp=true` ("the K axis
/// of the camera points up"): MMVII's own camera frame (x right, y down, z viewing) is c rotated by
/// 180° about x. With this reading the GCP 724046 projects within 10 px of its five measurements
/// (trajectograhie.opk); transposing R or using Rz Ry Rx puts it thousands of pixels away.
///
/// **Heights.** trajectograhie.opk (Z ≈ 6748 m, GNSS/IMU trajectory) and the GCP of
/// Filtered_Terrain.APP are in one vertical system: with it the GCP projects within ~9 px; with
/// 21FD2447_alt.OPK (Z ≈ 52 m lower, "REFERENTIEL ALTIMETRIQUE : inconnu", ~ the geoid undulation
/// there) the same check is off by ~70 px radially (a 0.7 % scale error). The GNSS-derived heights are
/// taken as ellipsoidal (IAG GRS80) heights; the GCP height is assumed to be in the same system.
///
/// **Image measurements** (`.mes`, `.MES`: `point image x y`): pixels, MicMac convention, x = column
/// (right), y = row (down), origin at the image corner. Image names without the `.tif` of the
/// image sets. **Ground points** (`.APP`: `name code X Y Z`): `code` is the point type of the IGN
/// file, kept as text.
///
/// **Camera XML** (`<sensor>` of IGN): `<focal><pt3d><x>PPx <y>PPy <z>f` in pixels, `<pixel_size>`
/// in metres, `<usefull-frame><rect><w>, <h>` format in pixels.
///
/// **To ImageBlock** (thesis image convention): image coordinates in mm, x right, y up about the
/// sensor centre (w/2, h/2): x_mm = (col - w/2) s, y_mm = -(row - h/2) s with s the pixel size in
/// mm; c_mm = f_px s, x0_mm = (PPx - w/2) s, y0_mm = -(PPy - h/2) s; no distortion (the file has
/// none). EO: X0 from the OPK list, w = log(R_c^m). Aerial observations (GNSS/IMU, absolute control)
/// from the same OPK: position = X0 (the list holds projection centres: lever-arm 0), attitude
/// R_b^m = R_c^m M with the block's nominal mounting M, so that R_b^m M^T = R_c^m (boresight delta 0).
/// Strips from the name `<flight>x<strip>_<exposure>`; `time_s` is the exposure number (the list has
/// no times: an ordinal, monotonic within a strip).

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/core/text.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"

namespace iso::io {

/// One image of an IGN OPK list.
struct OpkRecord {
  std::string id;
  Eigen::Vector3d x0_m = Eigen::Vector3d::Zero();  ///< projection centre (projected system, m)
  Eigen::Vector3d opk_rad = Eigen::Vector3d::Zero();  ///< omega, phi, kappa (rad)
  std::string camera;  ///< camera name ("" when the column is absent)
  int line = 0;
  /// R_c^m = Rx(omega) Ry(phi) Rz(kappa) (see the file comment for the convention).
  Eigen::Matrix3d m_from_c() const { return lie::from_opk(opk_rad.x(), opk_rad.y(), opk_rad.z()); }
};

struct OpkList {
  std::string projection;        ///< header PROJECTION ("" without header)
  std::string height_reference;  ///< header REFERENTIEL ALTIMETRIQUE
  core::AngleUnit angle_unit = core::AngleUnit::kDeg;
  std::vector<OpkRecord> records;
  /// Index of the record with this id (exact match), -1 when absent.
  int find(const std::string& id) const {
    for (std::size_t k = 0; k < records.size(); ++k)
      if (records[k].id == id) return static_cast<int>(k);
    return -1;
  }
};

/// One MicMac image measurement (pixels, x = column right, y = row down).
struct MicmacMeasurement {
  std::string point, image;
  double x_px = 0, y_px = 0;
  int line = 0;
};

/// One ground point of a MicMac .APP file.
struct MicmacGroundPoint {
  std::string id, code;
  Eigen::Vector3d x_m = Eigen::Vector3d::Zero();
  int line = 0;
};

/// IGN camera (sensor XML). Pixel values in pixels, pixel size in metres.
struct IgnCamera {
  std::string name;
  double focal_px = 0, pp_x_px = 0, pp_y_px = 0, width_px = 0, height_px = 0, pixel_size_m = 0;
  double pixel_size_mm() const { return pixel_size_m * 1e3; }
};

namespace micmac_detail {
template <class Lazy = void>
core::Status err(const std::string& source, int line, int col, const std::string& field, std::string_view value,
                        const std::string& what) {
  return core::input_error(source, line, col, field, std::string(value), what).to_status();
}
template <class Lazy = void>
int line_of(std::string_view text, std::size_t offset) {
  int n = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) n += text[i] == '\n' ? 1 : 0;
  return n;
}
}  // namespace micmac_detail

/// Parses an IGN OPK list (see the file comment). Errors name file:line:column, the field and text.
template <class Lazy = void>
core::Result<OpkList> parse_ign_opk(std::string_view text, const std::string& source) {
  using micmac_detail::err;
  OpkList out;
  bool data_started = false;
  core::Status st = core::for_each_line(text, [&](int n, std::string_view line) -> core::Status {
    const auto f = core::split_fields(line);
    if (f.empty() || f[0].text[0] == '#') return {};
    const std::size_t colon = line.find(':');
    if (!data_started && colon != std::string_view::npos) {
      const std::string key(core::trim(line.substr(0, colon)));
      const std::string value(core::trim(line.substr(colon + 1)));
      if (key == "PROJECTION") out.projection = value;
      if (key == "REFERENTIEL ALTIMETRIQUE") out.height_reference = value;
      if (key == "UNITE ANGLE") {
        if (value == "degre" || value == "degres" || value == "degree") out.angle_unit = core::AngleUnit::kDeg;
        else if (value == "grade" || value == "grades" || value == "gon") out.angle_unit = core::AngleUnit::kGon;
        else if (value == "radian" || value == "radians") out.angle_unit = core::AngleUnit::kRad;
        else
          return err(source, n, static_cast<int>(colon) + 2, "UNITE ANGLE", value,
                     "unknown angle unit (expected degre, grade or radian)");
      }
      return {};
    }
    if (!data_started && (f[0].text == "ID" || f[0].text == "NOM")) {
      static constexpr const char* kCols[7] = {"", "X", "Y", "Z", "O", "P", "K"};
      for (std::size_t k = 1; k < 7; ++k)
        if (f.size() <= k || f[k].text != kCols[k])
          return err(source, n, f.size() > k ? f[k].column : 0, "column header", f.size() > k ? f[k].text : "",
                     std::string("expected column '") + kCols[k] + "' (header 'ID X Y Z O P K CAMERA')");
      return {};
    }
    data_started = true;
    if (f.size() != 7 && f.size() != 8)
      return err(source, n, f.back().column, "record", "",
                 "expected 7 or 8 fields 'ID X Y Z O P K [CAMERA]', found " + core::to_text(f.size()));
    static constexpr const char* kNames[6] = {"X", "Y", "Z", "O", "P", "K"};
    double v[6];
    for (std::size_t k = 0; k < 6; ++k)
      if (!detail::number(f[k + 1].text, &v[k]))
        return err(source, n, f[k + 1].column, kNames[k], f[k + 1].text, "expected a finite number");
    OpkRecord r;
    r.id = std::string(f[0].text);
    r.x0_m = {v[0], v[1], v[2]};
    r.opk_rad = {core::to_rad(v[3], out.angle_unit), core::to_rad(v[4], out.angle_unit), core::to_rad(v[5], out.angle_unit)};
    if (f.size() == 8) r.camera = std::string(f[7].text);
    r.line = n;
    out.records.push_back(std::move(r));
    return {};
  });
  if (!st.ok()) return st;
  if (out.records.empty()) return err(source, 0, 0, "", "", "no OPK record in the file");
  return out;
}

template <class Lazy = void>
core::Result<OpkList> read_ign_opk(const std::string& path) {
  auto t = core::read_file(path, "OPK list");
  if (!t.ok()) return t.status();
  return parse_ign_opk(*t, path);
}

/// Parses MicMac image measurements `point image x y` (tie points .mes, GCP measurements .MES).
/// A point measured twice in one image is an error naming both lines.
template <class Lazy = void>
core::Result<std::vector<MicmacMeasurement>> parse_micmac_measurements(std::string_view text,
                                                                             const std::string& source) {
  using micmac_detail::err;
  std::vector<MicmacMeasurement> out;
  std::map<std::pair<std::string, std::string>, int> seen;
  core::Status st = core::for_each_line(text, [&](int n, std::string_view line) -> core::Status {
    const auto f = core::split_fields(line);
    if (f.empty() || f[0].text[0] == '#') return {};
    if (f.size() != 4)
      return err(source, n, f.back().column, "record", "",
                 "expected 4 fields 'point image x y', found " + core::to_text(f.size()));
    MicmacMeasurement m;
    m.point = std::string(f[0].text);
    m.image = std::string(f[1].text);
    if (!detail::number(f[2].text, &m.x_px)) return err(source, n, f[2].column, "x", f[2].text, "expected a finite number (pixels)");
    if (!detail::number(f[3].text, &m.y_px)) return err(source, n, f[3].column, "y", f[3].text, "expected a finite number (pixels)");
    m.line = n;
    auto ins = seen.emplace(std::make_pair(m.point, m.image), n);
    if (!ins.second)
      return err(source, n, f[0].column, "point", f[0].text,
                 "measured twice in image '" + m.image + "' (first on line " + core::to_text(ins.first->second) + ")");
    out.push_back(std::move(m));
    return {};
  });
  if (!st.ok()) return st;
  return out;
}

template <class Lazy = void>
core::Result<std::vector<MicmacMeasurement>> read_micmac_measurements(const std::string& path) {
  auto t = core::read_file(path, "MicMac measurement file");
  if (!t.ok()) return t.status();
  return parse_micmac_measurements(*t, path);
}

/// Parses a MicMac ground-point file `name code X Y Z` (.APP, "NAXYZ").
template <class Lazy = void>
core::Result<std::vector<MicmacGroundPoint>> parse_micmac_ground_points(std::string_view text,
                                                                              const std::string& source) {
  using micmac_detail::err;
  std::vector<MicmacGroundPoint> out;
  core::Status st = core::for_each_line(text, [&](int n, std::string_view line) -> core::Status {
    const auto f = core::split_fields(line);
    if (f.empty() || f[0].text[0] == '#') return {};
    if (f.size() != 5)
      return err(source, n, f.back().column, "record", "",
                 "expected 5 fields 'name code X Y Z', found " + core::to_text(f.size()));
    MicmacGroundPoint g;
    g.id = std::string(f[0].text);
    g.code = std::string(f[1].text);
    static constexpr const char* kNames[3] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k)
      if (!detail::number(f[static_cast<std::size_t>(k) + 2].text, &g.x_m[k]))
        return err(source, n, f[static_cast<std::size_t>(k) + 2].column, kNames[k], f[static_cast<std::size_t>(k) + 2].text,
                   "expected a finite number (m)");
    for (const auto& o : out)
      if (o.id == g.id)
        return err(source, n, f[0].column, "name", f[0].text, "duplicate point (first on line " + core::to_text(o.line) + ")");
    g.line = n;
    out.push_back(std::move(g));
    return {};
  });
  if (!st.ok()) return st;
  return out;
}

template <class Lazy = void>
core::Result<std::vector<MicmacGroundPoint>> read_micmac_ground_points(const std::string& path) {
  auto t = core::read_file(path, "MicMac ground-point file");
  if (!t.ok()) return t.status();
  return parse_micmac_ground_points(*t, path);
}

/// Parses the values of an IGN camera XML (`<sensor>`): name, focal/PP (pixels), pixel size (m),
/// format (pixels). Missing or non-numeric elements are named with their line.
template <class Lazy = void>
core::Result<IgnCamera> parse_ign_camera_xml(std::string_view text, const std::string& source) {
  using micmac_detail::err;
  // Content of the first <tag> at or after `from` (and before `until`), with its offset.
  auto element = [&](std::string_view tag, std::size_t from, std::size_t until, std::size_t* at) -> std::string_view {
    const std::string open = "<" + std::string(tag) + ">", close = "</" + std::string(tag) + ">";
    const std::size_t b = text.find(open, from);
    if (b == std::string_view::npos || b >= until) return {};
    const std::size_t e = text.find(close, b);
    if (e == std::string_view::npos || e > until) return {};
    *at = b;
    return text.substr(b + open.size(), e - b - open.size());
  };
  IgnCamera cam;
  std::size_t at = 0;
  const std::size_t all = text.size();
  auto number = [&](std::string_view parent, std::string_view tag, double* v) -> core::Status {
    std::size_t p0 = 0, p1 = all, tmp = 0;
    if (!parent.empty()) {
      std::string_view body = element(parent, 0, all, &tmp);
      if (body.data() == nullptr)
        return err(source, 0, 0, std::string(parent), "", "element <" + std::string(parent) + "> not found");
      p0 = static_cast<std::size_t>(body.data() - text.data());
      p1 = p0 + body.size();
    }
    std::string_view s = element(tag, p0, p1, &at);
    const std::string name = (parent.empty() ? "" : std::string(parent) + "/") + std::string(tag);
    if (s.data() == nullptr) return err(source, 0, 0, name, "", "element not found");
    const std::string value(core::trim(s));
    if (!detail::number(value, v))
      return err(source, micmac_detail::line_of(text, at), 0, name, value, "expected a finite number");
    return {};
  };
  std::string_view nm = element("name", 0, all, &at);
  if (nm.data() != nullptr) cam.name = std::string(core::trim(nm));
  if (auto s = number("usefull-frame", "w", &cam.width_px); !s.ok()) return s;
  if (auto s = number("usefull-frame", "h", &cam.height_px); !s.ok()) return s;
  if (auto s = number("focal", "x", &cam.pp_x_px); !s.ok()) return s;
  if (auto s = number("focal", "y", &cam.pp_y_px); !s.ok()) return s;
  if (auto s = number("focal", "z", &cam.focal_px); !s.ok()) return s;
  if (auto s = number("", "pixel_size", &cam.pixel_size_m); !s.ok()) return s;
  if (!(cam.focal_px > 0) || !(cam.pixel_size_m > 0) || !(cam.width_px > 0) || !(cam.height_px > 0))
    return err(source, 0, 0, "sensor", "", "focal, pixel_size, w and h must be > 0 (focal " + core::to_text(cam.focal_px) +
                                             " px, pixel " + core::to_text(cam.pixel_size_m) + " m)");
  return cam;
}

template <class Lazy = void>
core::Result<IgnCamera> read_ign_camera_xml(const std::string& path) {
  auto t = core::read_file(path, "IGN camera file");
  if (!t.ok()) return t.status();
  return parse_ign_camera_xml(*t, path);
}

/// Image names of an MMVII set file (`<el>"name"</el>`), quotes removed.
template <class Lazy = void>
core::Result<std::vector<std::string>> parse_mmvii_image_set(std::string_view text, const std::string& source) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while ((pos = text.find("<el>", pos)) != std::string_view::npos) {
    const std::size_t e = text.find("</el>", pos);
    if (e == std::string_view::npos)
      return micmac_detail::err(source, micmac_detail::line_of(text, pos), 0, "el", "", "unterminated <el>");
    std::string v(core::trim(text.substr(pos + 4, e - pos - 4)));
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
    if (v.empty()) return micmac_detail::err(source, micmac_detail::line_of(text, pos), 0, "el", "", "empty image name");
    out.push_back(v);
    pos = e + 5;
  }
  if (out.empty()) return micmac_detail::err(source, 0, 0, "SetOfName", "", "no <el> image name in the file");
  return out;
}

template <class Lazy = void>
core::Result<std::vector<std::string>> read_mmvii_image_set(const std::string& path) {
  auto t = core::read_file(path, "MMVII image set");
  if (!t.ok()) return t.status();
  return parse_mmvii_image_set(*t, path);
}

/// Options of the conversion into an ImageBlock (the stochastic model of the aerial observations).
struct IgnBlockOptions {
  double sigma_image_px = 0.5;  ///< tie and GCP image measurements
  Eigen::Vector3d sigma_position_m = Eigen::Vector3d::Constant(0.10);
  Eigen::Vector3d sigma_attitude_rad = Eigen::Vector3d::Constant(core::deg_to_rad(0.005));
  Eigen::Vector3d sigma_gcp_m = Eigen::Vector3d::Constant(0.05);
  method::PointRole gcp_role = method::PointRole::kControl;
  std::string image_suffix = ".tif";  ///< removed from the image-set names to match the list and .mes
};

/// What the conversion skipped.
struct IgnBlockReport {
  int measurements_outside_set = 0;   ///< tie measurements on images not in the set
  int single_ray_points = 0;          ///< tie points measured in one image of the set (kept, orient drops them)
  int gcp_measurements_unknown = 0;   ///< GCP measurements of unknown points or images
};

/// Builds the block of `images` (names as in the image set, suffix removed). Every image must be in
/// the OPK list (not_found names it). Tie points become kTie points; ground points with their
/// measurements become `options.gcp_role` points with reference coordinates.
template <class Lazy = void>
core::Result<method::ImageBlock> to_image_block(const IgnCamera& cam, const OpkList& opk,
                                                       const std::vector<std::string>& images,
                                                       const std::vector<MicmacMeasurement>& ties,
                                                       const std::vector<MicmacGroundPoint>& ground,
                                                       const std::vector<MicmacMeasurement>& ground_measurements,
                                                       const IgnBlockOptions& options = {},
                                                       IgnBlockReport* report = nullptr) {
  IgnBlockReport rep;
  method::ImageBlock b;
  const double s = cam.pixel_size_mm();
  if (!(s > 0) || !(cam.focal_px > 0))
    return core::Status::invalid_argument("to_image_block: camera '" + cam.name + "' needs focal and pixel size > 0");
  if (!(options.sigma_image_px > 0) || !(options.sigma_position_m.minCoeff() > 0) ||
      !(options.sigma_attitude_rad.minCoeff() > 0) || !(options.sigma_gcp_m.minCoeff() > 0))
    return core::Status::invalid_argument("to_image_block: all sigmas must be > 0 (image " +
                                          core::to_text(options.sigma_image_px) + " px)");
  method::CameraIo io;
  io.id = cam.name;
  io.io[0] = cam.focal_px * s;
  io.io[1] = (cam.pp_x_px - cam.width_px / 2) * s;
  io.io[2] = -(cam.pp_y_px - cam.height_px / 2) * s;
  io.width_mm = cam.width_px * s;
  io.height_mm = cam.height_px * s;
  b.cameras.push_back(io);
  const Eigen::Matrix3d M = b.system.nominal_c_from_b;
  std::map<std::string, int> image_index, strip_index;
  for (const std::string& full : images) {
    std::string name = full;
    if (!options.image_suffix.empty() && name.size() > options.image_suffix.size() &&
        name.compare(name.size() - options.image_suffix.size(), options.image_suffix.size(), options.image_suffix) == 0)
      name.resize(name.size() - options.image_suffix.size());
    const int r = opk.find(name);
    if (r < 0) return core::Status::not_found("to_image_block: image '" + name + "' is not in the OPK list");
    if (image_index.count(name) != 0) return core::Status::invalid_argument("to_image_block: image '" + name + "' listed twice");
    const OpkRecord& rec = opk.records[static_cast<std::size_t>(r)];
    method::Image im;
    im.id = name;
    im.camera = 0;
    // "<flight>x<strip>_<exposure>": strip and exposure number.
    const std::size_t xpos = name.rfind('x'), upos = name.rfind('_');
    if (xpos != std::string::npos && upos != std::string::npos && upos > xpos) {
      const std::string strip = name.substr(xpos + 1, upos - xpos - 1);
      auto it = strip_index.emplace(strip, static_cast<int>(strip_index.size())).first;
      im.strip = it->second;
      long long e = 0;
      if (detail::integer(name.substr(upos + 1), 0, 1000000000, &e)) im.time_s = static_cast<double>(e);
    }
    im.x0_in_m = rec.x0_m;
    const Eigen::Matrix3d R = rec.m_from_c();
    im.w_m_from_c = lie::angle_axis_from_rotation<double>(R);
    im.has_eo = true;
    image_index[name] = static_cast<int>(b.images.size());
    b.images.push_back(im);
    method::AerialObservation a;
    a.image = image_index[name];
    a.has_position = true;
    a.position_in_m = rec.x0_m;
    a.sigma_position_m = options.sigma_position_m;
    a.has_attitude = true;
    a.m_from_b = R * M;
    a.sigma_attitude_rad = options.sigma_attitude_rad;
    b.aerial.push_back(a);
  }
  const double sigma_mm = options.sigma_image_px * s;
  auto to_mm = [&](const MicmacMeasurement& m) {
    return Eigen::Vector2d((m.x_px - cam.width_px / 2) * s, -(m.y_px - cam.height_px / 2) * s);
  };
  std::map<std::string, int> point_index;
  std::map<int, int> rays;
  for (const MicmacMeasurement& m : ties) {
    auto im = image_index.find(m.image);
    if (im == image_index.end()) {
      ++rep.measurements_outside_set;
      continue;
    }
    auto it = point_index.find(m.point);
    if (it == point_index.end()) {
      method::ObjectPoint p;
      p.id = m.point;
      p.role = method::PointRole::kTie;
      it = point_index.emplace(m.point, static_cast<int>(b.points.size())).first;
      b.points.push_back(p);
    }
    method::ImageMeasurement im_m;
    im_m.image = im->second;
    im_m.point = it->second;
    im_m.xy = to_mm(m);
    im_m.sigma = sigma_mm;
    b.measurements.push_back(im_m);
    ++rays[it->second];
  }
  for (const auto& [p, n] : rays) rep.single_ray_points += n < 2 ? 1 : 0;
  std::map<std::string, int> ground_index;
  for (const MicmacGroundPoint& g : ground) {
    if (point_index.count(g.id) != 0)
      return core::Status::invalid_argument("to_image_block: ground point '" + g.id + "' has the name of a tie point");
    method::ObjectPoint p;
    p.id = g.id;
    p.role = options.gcp_role;
    p.reference_in_m = g.x_m;
    p.x_in_m = g.x_m;
    p.sigma_m = options.sigma_gcp_m;
    ground_index[g.id] = static_cast<int>(b.points.size());
    b.points.push_back(p);
  }
  for (const MicmacMeasurement& m : ground_measurements) {
    auto im = image_index.find(m.image);
    auto gp = ground_index.find(m.point);
    if (im == image_index.end() || gp == ground_index.end()) {
      ++rep.gcp_measurements_unknown;
      continue;
    }
    method::ImageMeasurement im_m;
    im_m.image = im->second;
    im_m.point = gp->second;
    im_m.xy = to_mm(m);
    im_m.sigma = sigma_mm;
    b.measurements.push_back(im_m);
  }
  if (report != nullptr) *report = rep;
  if (auto st = b.validate(); !st.ok()) return st.with_context("to_image_block");
  return b;
}

}  // namespace iso::io
