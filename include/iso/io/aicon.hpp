#pragma once
/// \file
/// AICON 3D Studio flat files (close-range photogrammetry; ../shared/data/jaicov_aicon_closerange):
/// readers for .ior (cameras), .eor (images), .phc (image points), .obc (object points) and .scale
/// (scale bars), the selection of the observations that enter AICON's bundle adjustment, and the
/// mapping of AICON's camera model to iso's (`AiconCameraModel`). Full description: docs/aicon.md.
///
/// Units are those of the files (mm, rad) and carry suffixes; convert at the edge (object
/// coordinates mm -> m) when building a problem. Lines starting with '#' and blank lines are skipped.
///
/// Formats (whitespace separated; field numbers are 1-based as in the error messages):
/// - .ior, 5 lines per camera: (1) id, internal, ck, xh, yh, A1, A2, R0; (2) A3; (3) B1, B2;
///   (4) C1, C2; (5) sensor width mm, height mm, columns px, rows px. ck < 0 (AICON: image plane at
///   z = ck, camera looking along -z), iso's principal distance is c = -ck.
/// - .eor: image, camera, X0, Y0, Z0 [mm], omega, phi, kappa [rad, R_c^m = Rx Ry Rz, lie::from_opk],
///   rotation order (0 = omega-phi-kappa), status (0 = inactive), orientation status
///   (1 = not oriented, 2 = from pre-orientation, 3 = from the bundle adjustment).
/// - .phc: image, point, x, y [mm, x right, y up], two per-measurement sigmas [mm] (not the weights
///   of the adjustment, see docs/aicon.md), residuals vx, vy [mm] of the last AICON adjustment
///   (v = adjusted - measured), measuring method, status (0 = inactive), internal.
/// - .obc: point, X, Y, Z, sX, sY, sZ [mm], rays, status (0 = inactive), new point, datum point;
///   a 4-field line (point X Y Z) is an active point without the rest.
/// - .scale: id, "name", point A, point B, length, sigma [mm], status (0 = inactive).
///
/// Errors: `core::Status` (parse_error; out_of_domain for values out of range), message
/// `file:line:field: field 'name': what (value 'text')` (core::InputError). A malformed file is
/// rejected as a whole; nothing is returned half-loaded.
///
/// Example:
/// \code
///   auto project = iso::io::read_aicon("data/example");      // example.ior/.eor/.phc/.obc[/.scale]
///   if (!project) return fail(project.status());
///   auto net = iso::io::select_aicon_network(*project);        // active images/points/observations
///   // net->num_observations() == 19945 for the shipped network (AICON's n)
/// \endcode

#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "iso/camera/chain.hpp"
#include "iso/camera/distortion/aicon.hpp"
#include "iso/camera/intrinsics/principal_point.hpp"
#include "iso/camera/projection/principal_distance.hpp"
#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/opk.hpp"

namespace iso::io {

/// AICON's camera model in iso stages: point in the camera frame (looking along -z) -> image mm:
/// PrincipalDistance(c = -ck) -> distortion::Aicon(A1 A2 A3 B1 B2 C1 C2 R0) -> PrincipalPoint(xh yh).
/// Parameters (11): c, A1, A2, A3, B1, B2, C1, C2, R0, x0, y0 (mm units as in the .ior file).
using AiconCameraModel =
    camera::Chain<camera::projection::PrincipalDistance, camera::distortion::Aicon, camera::intrinsics::PrincipalPoint>;

/// One camera of an .ior file.
struct AiconCamera {
  long long id = 0;
  long long internal = 0;
  double ck_mm = 0;  ///< AICON principal distance (negative)
  double xh_mm = 0, yh_mm = 0;
  double a1 = 0, a2 = 0, a3 = 0;  ///< mm^-2, mm^-4, mm^-6
  double b1 = 0, b2 = 0;          ///< mm^-1
  double c1 = 0, c2 = 0;          ///< unitless
  double r0_mm = 0;               ///< second zero crossing of the radial distortion
  double sensor_width_mm = 0, sensor_height_mm = 0;
  int columns_px = 0, rows_px = 0;
  int line = 0;  ///< first line in the file

  /// Parameters of AiconCameraModel: c = -ck, A1, A2, A3, B1, B2, C1, C2, R0, x0 = xh, y0 = yh.
  std::array<double, 11> model_parameters() const {
    return {-ck_mm, a1, a2, a3, b1, b2, c1, c2, r0_mm, xh_mm, yh_mm};
  }
};

/// One image (exterior orientation) of an .eor file.
struct AiconImage {
  long long id = 0, camera_id = 0;
  double x_mm = 0, y_mm = 0, z_mm = 0;  ///< projection centre
  double omega_rad = 0, phi_rad = 0, kappa_rad = 0;
  int rotation_order = 0;      ///< 0 = omega-phi-kappa (the only one supported by the selection)
  int status = 0;              ///< 0 = inactive
  int orientation_status = 0;  ///< 1 = not oriented, 2 = pre-orientation, 3 = bundle adjustment
  int line = 0;

  /// Usable in an adjustment: active, oriented, omega-phi-kappa.
  bool active() const { return status != 0 && orientation_status != 1 && rotation_order == 0; }
  /// R_c^m (row-major 3x3) = Rx(omega) Ry(phi) Rz(kappa), camera frame x right, y up, looking along -z.
  void m_from_c(double* r) const { lie::from_opk(omega_rad, phi_rad, kappa_rad, r); }
};

/// One image measurement of a .phc file.
struct AiconImagePoint {
  long long image_id = 0;
  std::string point_id;
  double x_mm = 0, y_mm = 0;
  double sigma_x_mm = 0, sigma_y_mm = 0;        ///< columns 5, 6 (see docs/aicon.md)
  double residual_x_mm = 0, residual_y_mm = 0;  ///< v of AICON's adjustment
  int method = 0, status = 0, internal = 0;
  int line = 0;
  bool active() const { return status != 0; }
};

/// One object point of an .obc file.
struct AiconObjectPoint {
  std::string id;
  double x_mm = 0, y_mm = 0, z_mm = 0;
  double sigma_x_mm = 0, sigma_y_mm = 0, sigma_z_mm = 0;
  int num_rays = 0;
  int status = 1;     ///< 0 = inactive
  int new_point = 1;  ///< != 0: a new (unknown) point
  int datum = 0;      ///< != 0: datum point
  int line = 0;
  bool active() const { return status != 0; }
};

/// One scale bar of a .scale file.
struct AiconScaleBar {
  long long id = 0;
  std::string name;
  std::string from, to;  ///< object point ids
  double length_mm = 0, sigma_mm = 0;
  int status = 0;
  int line = 0;
  bool active() const { return status != 0; }
};

/// The files of one AICON project.
struct AiconProject {
  std::vector<AiconCamera> cameras;
  std::vector<AiconImage> images;
  std::vector<AiconImagePoint> image_points;
  std::vector<AiconObjectPoint> object_points;
  std::vector<AiconScaleBar> scale_bars;
};

/// The part of a project that enters AICON's adjustment (indices into AiconProject's vectors):
/// active images and object points, image points that are active with an active image and an
/// active object point listed in the .obc, active scale bars between active points.
struct AiconNetwork {
  std::vector<std::size_t> images, object_points, image_points, scale_bars;
  std::size_t unmatched_image_points = 0;  ///< active measurements of points missing from the .obc
  /// n = 2 per image point + 1 per scale bar.
  int num_observations() const { return static_cast<int>(2 * image_points.size() + scale_bars.size()); }
  /// u = free camera parameters + 6 per image + 3 per object point.
  int num_unknowns(int free_camera_parameters) const {
    return free_camera_parameters + static_cast<int>(6 * images.size() + 3 * object_points.size());
  }
};

namespace aicon_detail {

using core::Field;

template <class Lazy = void>
std::vector<Field> split(std::string_view line) {
  return core::split_fields(line);
}

/// Line cursor over a text: non-empty, non-comment lines with their 1-based numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) : lines_(text) {}
  bool next(std::string_view* line, int* number) {
    while (lines_.next(line)) {
      const std::string_view t = core::trim(*line);
      if (t.empty() || t[0] == '#') continue;
      *number = lines_.number();
      return true;
    }
    return false;
  }

 private:
  core::Lines lines_;
};

/// Context of one line for error messages.
struct Where {
  const std::string* source;
  int line;
};

template <class Lazy = void>
core::Status error(const Where& w, int field, std::string_view name, std::string_view value, std::string message,
                          core::StatusCode code = core::StatusCode::kParseError) {
  return core::input_error(*w.source, w.line, field, std::string(name), std::string(value), std::move(message), code)
      .to_status();
}

template <class Lazy = void>
core::Status parse_double(const Where& w, const Field& f, std::string_view name, double* out) {
  auto v = core::parse_double(f.text);
  if (!v) return error(w, f.index, name, f.text, v.status().message(), v.status().code());
  *out = *v;
  return {};
}

template <class Lazy = void>
core::Status parse_integer(const Where& w, const Field& f, std::string_view name, long long* out) {
  auto v = core::parse_int64(f.text);
  if (!v) return error(w, f.index, name, f.text, v.status().message(), v.status().code());
  *out = *v;
  return {};
}

template <class Lazy = void>
core::Status parse_int(const Where& w, const Field& f, std::string_view name, int* out) {
  auto v = core::parse_int(f.text);
  if (!v) return error(w, f.index, name, f.text, v.status().message(), v.status().code());
  *out = *v;
  return {};
}

template <class Lazy = void>
core::Status field_count(const Where& w, const std::vector<Field>& f, std::size_t expected,
                                std::string_view what) {
  if (f.size() == expected) return {};
  const int idx = f.size() < expected ? static_cast<int>(f.size()) + 1 : static_cast<int>(expected) + 1;
  const std::string_view val = f.size() > expected ? f[expected].text : std::string_view();
  return error(w, idx, f.size() < expected ? "missing" : "extra", val,
               std::string(what) + ": expected " + core::to_text(expected) + " fields, found " +
                   core::to_text(f.size()));
}

template <class Lazy = void>
core::Status non_negative(const Where& w, const Field& f, std::string_view name, double v) {
  if (v >= 0) return {};
  return error(w, f.index, name, f.text, "must be >= 0", core::StatusCode::kOutOfDomain);
}

}  // namespace aicon_detail

/// Parse the text of an .ior file (`source` names it in messages). At least one camera.
template <class Lazy = void>
core::Result<std::vector<AiconCamera>> parse_aicon_ior(std::string_view text, const std::string& source) {
  using namespace aicon_detail;
  std::vector<AiconCamera> cams;
  Lines lines(text);
  std::string_view l;
  int n = 0, k = 0;
  AiconCamera cam;
  static constexpr std::size_t kCounts[5] = {8, 1, 2, 2, 4};
  static constexpr const char* kWhat[5] = {"camera line 1 (id internal ck xh yh A1 A2 R0)", "camera line 2 (A3)",
                                           "camera line 3 (B1 B2)", "camera line 4 (C1 C2)",
                                           "camera line 5 (width_mm height_mm columns rows)"};
  while (lines.next(&l, &n)) {
    const Where w{&source, n};
    const auto f = split(l);
    if (core::Status s = field_count(w, f, kCounts[k], kWhat[k]); !s.ok()) return s;
    core::Status s;
    switch (k) {
      case 0: {
        cam = AiconCamera{};
        cam.line = n;
        if (s = parse_integer(w, f[0], "camera", &cam.id); !s.ok()) return s;
        if (s = parse_integer(w, f[1], "internal", &cam.internal); !s.ok()) return s;
        double* dst[6] = {&cam.ck_mm, &cam.xh_mm, &cam.yh_mm, &cam.a1, &cam.a2, &cam.r0_mm};
        const char* names[6] = {"ck", "xh", "yh", "A1", "A2", "R0"};
        for (int i = 0; i < 6; ++i)
          if (s = parse_double(w, f[static_cast<std::size_t>(2 + i)], names[i], dst[i]); !s.ok()) return s;
        if (!(cam.ck_mm < 0))
          return error(w, 3, "ck", f[2].text, "principal distance must be < 0 (AICON convention, image plane at z = ck)",
                       core::StatusCode::kOutOfDomain);
        if (s = non_negative(w, f[7], "R0", cam.r0_mm); !s.ok()) return s;
        break;
      }
      case 1:
        if (s = parse_double(w, f[0], "A3", &cam.a3); !s.ok()) return s;
        break;
      case 2:
        if (s = parse_double(w, f[0], "B1", &cam.b1); !s.ok()) return s;
        if (s = parse_double(w, f[1], "B2", &cam.b2); !s.ok()) return s;
        break;
      case 3:
        if (s = parse_double(w, f[0], "C1", &cam.c1); !s.ok()) return s;
        if (s = parse_double(w, f[1], "C2", &cam.c2); !s.ok()) return s;
        break;
      case 4: {
        if (s = parse_double(w, f[0], "sensor_width_mm", &cam.sensor_width_mm); !s.ok()) return s;
        if (s = parse_double(w, f[1], "sensor_height_mm", &cam.sensor_height_mm); !s.ok()) return s;
        if (s = parse_int(w, f[2], "columns", &cam.columns_px); !s.ok()) return s;
        if (s = parse_int(w, f[3], "rows", &cam.rows_px); !s.ok()) return s;
        if (!(cam.sensor_width_mm > 0))
          return error(w, 1, "sensor_width_mm", f[0].text, "must be > 0", core::StatusCode::kOutOfDomain);
        if (!(cam.sensor_height_mm > 0))
          return error(w, 2, "sensor_height_mm", f[1].text, "must be > 0", core::StatusCode::kOutOfDomain);
        if (cam.columns_px <= 0) return error(w, 3, "columns", f[2].text, "must be > 0", core::StatusCode::kOutOfDomain);
        if (cam.rows_px <= 0) return error(w, 4, "rows", f[3].text, "must be > 0", core::StatusCode::kOutOfDomain);
        for (const auto& c : cams)
          if (c.id == cam.id)
            return error(Where{&source, cam.line}, 1, "camera", core::to_text(cam.id),
                         "duplicate camera id (first on line " + core::to_text(c.line) + ")");
        cams.push_back(cam);
        break;
      }
      default: break;
    }
    k = (k + 1) % 5;
  }
  if (k != 0)
    return core::input_error(source, n + 1, 0, "", "", "file ends inside a camera block: " + std::string(kWhat[k]) +
                                                           " missing").to_status();
  if (cams.empty()) return core::input_error(source, 0, 0, "", "", "no camera in the file").to_status();
  return cams;
}

/// Parse the text of an .eor file (11 fields per line). Image ids must be unique.
template <class Lazy = void>
core::Result<std::vector<AiconImage>> parse_aicon_eor(std::string_view text, const std::string& source) {
  using namespace aicon_detail;
  std::vector<AiconImage> out;
  std::map<long long, int> seen;
  Lines lines(text);
  std::string_view l;
  int n = 0;
  while (lines.next(&l, &n)) {
    const Where w{&source, n};
    const auto f = split(l);
    if (core::Status s = field_count(w, f, 11, "image (image camera X0 Y0 Z0 omega phi kappa order status oriented)");
        !s.ok())
      return s;
    AiconImage im;
    im.line = n;
    core::Status s;
    if (s = parse_integer(w, f[0], "image", &im.id); !s.ok()) return s;
    if (s = parse_integer(w, f[1], "camera", &im.camera_id); !s.ok()) return s;
    double* dst[6] = {&im.x_mm, &im.y_mm, &im.z_mm, &im.omega_rad, &im.phi_rad, &im.kappa_rad};
    const char* names[6] = {"X0", "Y0", "Z0", "omega", "phi", "kappa"};
    for (int i = 0; i < 6; ++i)
      if (s = parse_double(w, f[static_cast<std::size_t>(2 + i)], names[i], dst[i]); !s.ok()) return s;
    if (s = parse_int(w, f[8], "rotation_order", &im.rotation_order); !s.ok()) return s;
    if (s = parse_int(w, f[9], "status", &im.status); !s.ok()) return s;
    if (s = parse_int(w, f[10], "orientation_status", &im.orientation_status); !s.ok()) return s;
    auto [it, fresh] = seen.emplace(im.id, n);
    if (!fresh)
      return error(w, 1, "image", f[0].text, "duplicate image id (first on line " + core::to_text(it->second) + ")");
    out.push_back(im);
  }
  return out;
}

/// Parse the text of a .phc file (11 fields per line). Sigmas must be >= 0.
template <class Lazy = void>
core::Result<std::vector<AiconImagePoint>> parse_aicon_phc(std::string_view text, const std::string& source) {
  using namespace aicon_detail;
  std::vector<AiconImagePoint> out;
  Lines lines(text);
  std::string_view l;
  int n = 0;
  while (lines.next(&l, &n)) {
    const Where w{&source, n};
    const auto f = split(l);
    if (core::Status s = field_count(w, f, 11, "image point (image point x y sx sy vx vy method status internal)");
        !s.ok())
      return s;
    AiconImagePoint p;
    p.line = n;
    core::Status s;
    if (s = parse_integer(w, f[0], "image", &p.image_id); !s.ok()) return s;
    p.point_id = std::string(f[1].text);
    double* dst[6] = {&p.x_mm, &p.y_mm, &p.sigma_x_mm, &p.sigma_y_mm, &p.residual_x_mm, &p.residual_y_mm};
    const char* names[6] = {"x", "y", "sigma_x", "sigma_y", "vx", "vy"};
    for (int i = 0; i < 6; ++i)
      if (s = parse_double(w, f[static_cast<std::size_t>(2 + i)], names[i], dst[i]); !s.ok()) return s;
    if (s = non_negative(w, f[4], "sigma_x", p.sigma_x_mm); !s.ok()) return s;
    if (s = non_negative(w, f[5], "sigma_y", p.sigma_y_mm); !s.ok()) return s;
    if (s = parse_int(w, f[8], "method", &p.method); !s.ok()) return s;
    if (s = parse_int(w, f[9], "status", &p.status); !s.ok()) return s;
    if (s = parse_int(w, f[10], "internal", &p.internal); !s.ok()) return s;
    out.push_back(std::move(p));
  }
  return out;
}

/// Parse the text of an .obc file (11 fields, or 4: id X Y Z). Point ids must be unique.
template <class Lazy = void>
core::Result<std::vector<AiconObjectPoint>> parse_aicon_obc(std::string_view text, const std::string& source) {
  using namespace aicon_detail;
  std::vector<AiconObjectPoint> out;
  std::map<std::string, int, std::less<>> seen;
  Lines lines(text);
  std::string_view l;
  int n = 0;
  while (lines.next(&l, &n)) {
    const Where w{&source, n};
    const auto f = split(l);
    if (f.size() != 4) {
      if (core::Status s = field_count(w, f, 11, "object point (point X Y Z sX sY sZ rays status new datum; or point X Y Z)");
          !s.ok())
        return s;
    }
    AiconObjectPoint p;
    p.line = n;
    p.id = std::string(f[0].text);
    core::Status s;
    double* dst[6] = {&p.x_mm, &p.y_mm, &p.z_mm, &p.sigma_x_mm, &p.sigma_y_mm, &p.sigma_z_mm};
    const char* names[6] = {"X", "Y", "Z", "sigma_X", "sigma_Y", "sigma_Z"};
    const int nd = f.size() == 4 ? 3 : 6;
    for (int i = 0; i < nd; ++i)
      if (s = parse_double(w, f[static_cast<std::size_t>(1 + i)], names[i], dst[i]); !s.ok()) return s;
    if (f.size() == 11) {
      for (int i = 3; i < 6; ++i)
        if (s = non_negative(w, f[static_cast<std::size_t>(1 + i)], names[i], *dst[i]); !s.ok()) return s;
      if (s = parse_int(w, f[7], "rays", &p.num_rays); !s.ok()) return s;
      if (p.num_rays < 0) return error(w, 8, "rays", f[7].text, "must be >= 0", core::StatusCode::kOutOfDomain);
      if (s = parse_int(w, f[8], "status", &p.status); !s.ok()) return s;
      if (s = parse_int(w, f[9], "new_point", &p.new_point); !s.ok()) return s;
      if (s = parse_int(w, f[10], "datum", &p.datum); !s.ok()) return s;
    }
    auto [it, fresh] = seen.emplace(p.id, n);
    if (!fresh)
      return error(w, 1, "point", f[0].text, "duplicate point id (first on line " + core::to_text(it->second) + ")");
    out.push_back(std::move(p));
  }
  return out;
}

/// Parse the text of a .scale file: id "name" A B length sigma status (name in double quotes).
template <class Lazy = void>
core::Result<std::vector<AiconScaleBar>> parse_aicon_scale(std::string_view text, const std::string& source) {
  using namespace aicon_detail;
  std::vector<AiconScaleBar> out;
  Lines lines(text);
  std::string_view l;
  int n = 0;
  while (lines.next(&l, &n)) {
    const Where w{&source, n};
    const std::size_t q1 = l.find('"');
    const std::size_t q2 = q1 == std::string_view::npos ? q1 : l.find('"', q1 + 1);
    if (q2 == std::string_view::npos)
      return error(w, 2, "name", l, "expected a quoted name: id \"name\" A B length sigma status");
    const auto head = split(l.substr(0, q1));
    auto tail = split(l.substr(q2 + 1));
    for (auto& t : tail) t.index += 2;  // fields 3.. after id and name
    if (head.size() != 1) return error(w, 1, "id", l.substr(0, q1), "expected one id before the quoted name");
    if (tail.size() != 5) {
      std::vector<Field> all{head[0], Field{l.substr(q1, q2 - q1 + 1), 2}};
      all.insert(all.end(), tail.begin(), tail.end());
      return field_count(w, all, 7, "scale bar (id \"name\" A B length sigma status)");
    }
    AiconScaleBar b;
    b.line = n;
    core::Status s;
    if (s = parse_integer(w, head[0], "id", &b.id); !s.ok()) return s;
    b.name = std::string(l.substr(q1 + 1, q2 - q1 - 1));
    b.from = std::string(tail[0].text);
    b.to = std::string(tail[1].text);
    if (s = parse_double(w, tail[2], "length", &b.length_mm); !s.ok()) return s;
    if (s = parse_double(w, tail[3], "sigma", &b.sigma_mm); !s.ok()) return s;
    if (s = parse_int(w, tail[4], "status", &b.status); !s.ok()) return s;
    if (!(b.length_mm > 0)) return error(w, tail[2].index, "length", tail[2].text, "must be > 0", core::StatusCode::kOutOfDomain);
    if (!(b.sigma_mm > 0)) return error(w, tail[3].index, "sigma", tail[3].text, "must be > 0", core::StatusCode::kOutOfDomain);
    if (b.from == b.to)
      return error(w, tail[1].index, "point_b", tail[1].text, "scale bar from a point to itself",
                   core::StatusCode::kOutOfDomain);
    out.push_back(std::move(b));
  }
  return out;
}

namespace aicon_detail {
template <class V, class P>
core::Result<V> read_with(const std::filesystem::path& path, P parse) {
  auto text = core::read_file(path, "AICON file");
  if (!text) return text.status();
  return parse(*text, path.filename().string());
}
}  // namespace aicon_detail

template <class Lazy = void>
core::Result<std::vector<AiconCamera>> read_aicon_ior(const std::filesystem::path& path) {
  return aicon_detail::read_with<std::vector<AiconCamera>>(path, parse_aicon_ior);
}
template <class Lazy = void>
core::Result<std::vector<AiconImage>> read_aicon_eor(const std::filesystem::path& path) {
  return aicon_detail::read_with<std::vector<AiconImage>>(path, parse_aicon_eor);
}
template <class Lazy = void>
core::Result<std::vector<AiconImagePoint>> read_aicon_phc(const std::filesystem::path& path) {
  return aicon_detail::read_with<std::vector<AiconImagePoint>>(path, parse_aicon_phc);
}
template <class Lazy = void>
core::Result<std::vector<AiconObjectPoint>> read_aicon_obc(const std::filesystem::path& path) {
  return aicon_detail::read_with<std::vector<AiconObjectPoint>>(path, parse_aicon_obc);
}
template <class Lazy = void>
core::Result<std::vector<AiconScaleBar>> read_aicon_scale(const std::filesystem::path& path) {
  return aicon_detail::read_with<std::vector<AiconScaleBar>>(path, parse_aicon_scale);
}

/// Cross-file consistency: every image's camera is in the .ior, every measurement's image in the
/// .eor, every scale bar's points in the .obc. (Measurements of points missing from the .obc are
/// allowed, as in AICON, which warns "missing data" and skips them.)
template <class Lazy = void>
core::Status check_aicon_project(const AiconProject& p, const std::string& eor_source = "eor",
                                        const std::string& phc_source = "phc", const std::string& scale_source = "scale") {
  std::map<long long, int> cams, imgs;
  std::map<std::string, int, std::less<>> pts;
  for (const auto& c : p.cameras) cams.emplace(c.id, c.line);
  for (const auto& i : p.images) imgs.emplace(i.id, i.line);
  for (const auto& o : p.object_points) pts.emplace(o.id, o.line);
  for (const auto& i : p.images)
    if (!cams.count(i.camera_id))
      return core::input_error(eor_source, i.line, 2, "camera", core::to_text(i.camera_id),
                               "camera not defined in the .ior file").to_status();
  for (const auto& m : p.image_points)
    if (!imgs.count(m.image_id))
      return core::input_error(phc_source, m.line, 1, "image", core::to_text(m.image_id),
                               "image not defined in the .eor file").to_status();
  for (const auto& b : p.scale_bars) {
    if (!pts.count(b.from))
      return core::input_error(scale_source, b.line, 3, "point_a", b.from, "point not defined in the .obc file")
          .to_status();
    if (!pts.count(b.to))
      return core::input_error(scale_source, b.line, 4, "point_b", b.to, "point not defined in the .obc file")
          .to_status();
  }
  return {};
}

/// Read `<stem>.ior`, `.eor`, `.phc`, `.obc` and, when present, `.scale`, and check them together.
template <class Lazy = void>
core::Result<AiconProject> read_aicon(const std::filesystem::path& stem) {
  auto with = [&](const char* ext) {
    std::filesystem::path q = stem;
    q += ext;
    return q;
  };
  AiconProject p;
  {
    auto r = read_aicon_ior(with(".ior"));
    if (!r) return r.status();
    p.cameras = std::move(*r);
  }
  {
    auto r = read_aicon_eor(with(".eor"));
    if (!r) return r.status();
    p.images = std::move(*r);
  }
  {
    auto r = read_aicon_phc(with(".phc"));
    if (!r) return r.status();
    p.image_points = std::move(*r);
  }
  {
    auto r = read_aicon_obc(with(".obc"));
    if (!r) return r.status();
    p.object_points = std::move(*r);
  }
  std::error_code ec;
  if (std::filesystem::exists(with(".scale"), ec)) {
    auto r = read_aicon_scale(with(".scale"));
    if (!r) return r.status();
    p.scale_bars = std::move(*r);
  }
  const std::string base = stem.filename().string();
  if (core::Status s = check_aicon_project(p, base + ".eor", base + ".phc", base + ".scale"); !s.ok()) return s;
  return p;
}

/// The observations and unknowns of AICON's adjustment (see AiconNetwork and docs/aicon.md).
/// Images without an active measurement are left out (their orientation would be undetermined);
/// an active object point with fewer than two active rays is an error naming the point.
template <class Lazy = void>
core::Result<AiconNetwork> select_aicon_network(const AiconProject& p) {
  AiconNetwork net;
  std::map<long long, std::size_t> img;
  std::map<std::string, std::size_t, std::less<>> pt;
  for (std::size_t i = 0; i < p.images.size(); ++i)
    if (p.images[i].active()) img.emplace(p.images[i].id, i);
  for (std::size_t i = 0; i < p.object_points.size(); ++i)
    if (p.object_points[i].active()) pt.emplace(p.object_points[i].id, i);
  std::vector<int> rays(p.object_points.size(), 0);
  std::vector<char> img_used(p.images.size(), 0);
  std::map<std::string, int, std::less<>> known;
  for (std::size_t i = 0; i < p.object_points.size(); ++i) known.emplace(p.object_points[i].id, 0);
  for (std::size_t k = 0; k < p.image_points.size(); ++k) {
    const auto& m = p.image_points[k];
    if (!m.active()) continue;
    auto ii = img.find(m.image_id);
    if (ii == img.end()) continue;
    auto pi = pt.find(m.point_id);
    if (pi == pt.end()) {
      if (!known.count(m.point_id)) ++net.unmatched_image_points;
      continue;
    }
    net.image_points.push_back(k);
    ++rays[pi->second];
    img_used[ii->second] = 1;
  }
  for (std::size_t i = 0; i < p.images.size(); ++i)
    if (img_used[i]) net.images.push_back(i);
  for (std::size_t i = 0; i < p.object_points.size(); ++i) {
    if (!p.object_points[i].active()) continue;
    if (rays[i] < 2)
      return core::input_error("obc", p.object_points[i].line, 1, "point", p.object_points[i].id,
                               "active object point with " + core::to_text(rays[i]) +
                                   " active ray(s); at least 2 are needed (deactivate it: status 0)",
                               core::StatusCode::kOutOfDomain)
          .to_status();
    net.object_points.push_back(i);
  }
  for (std::size_t i = 0; i < p.scale_bars.size(); ++i) {
    const auto& b = p.scale_bars[i];
    if (b.active() && pt.count(b.from) && pt.count(b.to)) net.scale_bars.push_back(i);
  }
  return net;
}

}  // namespace iso::io
