#pragma once
/// \file
/// COLMAP sparse models (colmap.github.io/format.html): the text files `cameras.txt`, `images.txt`,
/// `points3D.txt` (reader and writer here), the binary files `cameras.bin`, `images.bin`,
/// `points3D.bin` (io/colmap_binary.hpp), a model folder in either format (`read_colmap_model`,
/// `write_colmap_model`), the camera models mapped onto iso cameras, and the conversion to and from a
/// `method::ImageBlock`. The model in memory and its consistency check: io/colmap_model.hpp.
///
/// **Text files.** Lines starting with '#' are comments.
///   cameras.txt  : CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]
///   images.txt   : two lines per image: IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME
///                                       POINTS2D[] as (X Y POINT3D_ID), POINT3D_ID = -1 when none
///                  (the second line may be empty, it is always read).
///   points3D.txt : POINT3D_ID X Y Z R G B ERROR TRACK[] as (IMAGE_ID POINT2D_IDX)
/// Numbers are written in their shortest round-trip form (exact); names with white space cannot be
/// written as text (binary can hold them).
///
/// **Folders.** `read_colmap_model(dir)` reads the binary files when all three .bin exist, else the
/// three .txt (COLMAP's own rule); `ColmapFormat::kText` / `kBinary` choose explicitly.
/// `write_colmap_model(dir, model, format)` writes text (the default) or binary.
///
/// **Pose convention.** (QW, QX, QY, QZ) is a unit Hamilton quaternion, scalar first, of the rotation
/// R_cam_from_world; T is t_cam_from_world: x_cam = R X_world + t. The COLMAP camera frame is the
/// computer-vision one: x right (columns), y down (rows), z along the viewing direction. The
/// projection centre is C = -R^T t. The thesis camera frame c (x right, y up, z backwards) is the
/// COLMAP frame rotated by 180° about x: R_c^m = R^T diag(1, -1, -1), i.e.
/// R_cam_from_world = diag(1, -1, -1) (R_c^m)^T.
///
/// **Pixels.** Origin at the upper-left corner of the upper-left pixel (its centre is (0.5, 0.5)),
/// x right, y down. The parameters are kept as COLMAP writes them, cx and cy in this convention;
/// the iso cameras below use u = fx x + cx with the same cx, so image points in COLMAP's pixels
/// are exact with them (no half-pixel shift anywhere; an iso table in the integer-centre
/// convention needs cx - 0.5, cy - 0.5). `to_iso_registry_camera` maps every model of COLMAP 3.8
/// onto a camera of the registry (camera/registry.hpp), exactly:
///   SIMPLE_PINHOLE f cx cy           -> "pinhole" (fx = fy = f)
///   PINHOLE fx fy cx cy              -> "pinhole"
///   SIMPLE_RADIAL f cx cy k          -> "opencv" (k1 = k, fx = fy = f)
///   RADIAL f cx cy k1 k2             -> "opencv" (k1, k2)
///   OPENCV fx fy cx cy k1 k2 p1 p2   -> "opencv" (k1, k2, p1, p2)
///   FULL_OPENCV fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 -> "opencv"
///   OPENCV_FISHEYE fx fy cx cy k1 k2 k3 k4 -> "kannala_brandt"
///   SIMPLE_RADIAL_FISHEYE f cx cy k  -> "kannala_brandt" (k1 = k, fx = fy = f)
///   RADIAL_FISHEYE f cx cy k1 k2     -> "kannala_brandt" (k1, k2)
///   FOV fx fy cx cy omega            -> "fov" (camera::FovCamera, distortion/fov.hpp)
///   THIN_PRISM_FISHEYE fx fy cx cy k1 k2 p1 p2 k3 k4 sx1 sy1 -> "thin_prism_fisheye"
/// (COLMAP's radial and OpenCV distortions are the OpenCV formulas on the normalised plane, its
/// fisheye models act on the equidistant plane theta (x, y)/r; the other coefficients are 0).
/// The fisheye cameras are exact where COLMAP projects (points in front of the camera, theta < 90°);
/// FOV differs from COLMAP for |omega| < 0.01, where COLMAP uses a wrong series (distortion/fov.hpp).
/// `to_iso_camera` gives the block models (method/camera_model.hpp) and reports FOV and
/// THIN_PRISM_FISHEYE as unsupported for adjustment. The models added after COLMAP 3.8 (ids 11..16)
/// are read and written unchanged, and unsupported by both.
///
/// **ImageBlock conversion, `ColmapUnits::kPixel`** (exact): every camera becomes the block camera of
/// its `to_iso_camera` model in pixels (opencv, pinhole, kannala_brandt: distortion kept), image
/// points stay COLMAP's pixels (sigma `sigma_px`), `pixel_size_mm` is optional (sensor format in mm
/// when given). Export writes PINHOLE, OPENCV (k3..s4 = 0), FULL_OPENCV (s1..s4 = 0) or
/// OPENCV_FISHEYE. The pose conversion is the same for both units.
///
/// **ImageBlock conversion, `ColmapUnits::kMillimetre`** (the default; thesis image coordinates:
/// mm, x right, y up about the sensor centre, for distortion-free COLMAP cameras).
/// With the pixel size s (mm) and the integer format W x H px (W = round(width_mm / s)):
/// u = W/2 + x_mm / s, v = H/2 - y_mm / s; a camera c, x0, y0 becomes PINHOLE fx = fy = c / s,
/// cx = W/2 + x0 / s, cy = H/2 - y0 / s. Lost on export: the thesis distortion (only cameras with
/// K1..P2 = 0 are exported; otherwise unsupported), point roles, reference coordinates and sigmas,
/// measurement sigmas, times, strips, GNSS/IMU observations and the system calibration, string
/// ids of cameras and points (COLMAP ids are index + 1), the sensor format below one pixel, and the
/// measurements of points without an estimate (written with POINT3D_ID = -1, not read back).
/// Import: images become has_eo images of camera `camera_id - 1`, every 3D point a tie point
/// with an estimate (id = the POINT3D_ID as text), every 2D point with a 3D point a measurement of
/// sigma `sigma_px * s`.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/colmap_binary.hpp"
#include "iso/io/colmap_model.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/lie/quaternion.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"

namespace iso::io {

/// A COLMAP camera as an iso camera of the registry (camera/registry.hpp): `model` is its name,
/// `params` its parameters in the registry model's order:
///   "pinhole" fx fy cx cy;  "opencv" k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 fx fy cx cy;
///   "kannala_brandt" k1 k2 k3 k4 fx fy cx cy;  "fov" omega fx fy cx cy;
///   "thin_prism_fisheye" k1 k2 p1 p2 k3 k4 sx1 sy1 fx fy cx cy.
struct IsoCameraModel {
  std::string model;
  std::vector<double> params;
};

/// The registry camera of a COLMAP camera, exact (the same function of the camera-frame point;
/// see the file comment), for the 11 models of COLMAP 3.8. unsupported for COLMAP's later models,
/// invalid_argument for a wrong parameter count.
template <class Lazy = void>
core::Result<IsoCameraModel> to_iso_registry_camera(const ColmapCamera& c) {
  const auto& p = c.params;
  if (static_cast<int>(p.size()) != colmap_num_params(c.model))
    return core::Status::invalid_argument("to_iso_camera: camera " + core::to_text(c.id) + " model '" + c.model +
                                          "' with " + core::to_text(p.size()) + " parameters");
  auto opencv = [](double fx, double fy, double cx, double cy, double k1, double k2, double p1, double p2) {
    IsoCameraModel m;
    m.model = "opencv";
    m.params = {k1, k2, p1, p2, 0, 0, 0, 0, 0, 0, 0, 0, fx, fy, cx, cy};
    return m;
  };
  if (c.model == "SIMPLE_PINHOLE") return IsoCameraModel{"pinhole", {p[0], p[0], p[1], p[2]}};
  if (c.model == "PINHOLE") return IsoCameraModel{"pinhole", {p[0], p[1], p[2], p[3]}};
  if (c.model == "SIMPLE_RADIAL") return opencv(p[0], p[0], p[1], p[2], p[3], 0, 0, 0);
  if (c.model == "RADIAL") return opencv(p[0], p[0], p[1], p[2], p[3], p[4], 0, 0);
  if (c.model == "OPENCV") return opencv(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
  if (c.model == "FULL_OPENCV") {
    IsoCameraModel m = opencv(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
    for (std::size_t k = 0; k < 4; ++k) m.params[4 + k] = p[8 + k];  // k3 k4 k5 k6
    return m;
  }
  if (c.model == "OPENCV_FISHEYE") return IsoCameraModel{"kannala_brandt", {p[4], p[5], p[6], p[7], p[0], p[1], p[2], p[3]}};
  if (c.model == "SIMPLE_RADIAL_FISHEYE") return IsoCameraModel{"kannala_brandt", {p[3], 0, 0, 0, p[0], p[0], p[1], p[2]}};
  if (c.model == "RADIAL_FISHEYE") return IsoCameraModel{"kannala_brandt", {p[3], p[4], 0, 0, p[0], p[0], p[1], p[2]}};
  if (c.model == "FOV") return IsoCameraModel{"fov", {p[4], p[0], p[1], p[2], p[3]}};
  if (c.model == "THIN_PRISM_FISHEYE")
    return IsoCameraModel{"thin_prism_fisheye", {p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11], p[0], p[1], p[2], p[3]}};
  return core::Status::unsupported("to_iso_camera: COLMAP model '" + c.model + "' of camera " + core::to_text(c.id) +
                                   " has no iso counterpart (read and written unchanged; iso cameras exist for "
                                   "the 11 models of COLMAP 3.8)");
}

/// The block camera (`method/camera_model.hpp`: "pinhole", "opencv", "kannala_brandt") of a COLMAP
/// camera, parameters in the block model's order: SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL,
/// OPENCV, FULL_OPENCV, OPENCV_FISHEYE, SIMPLE_RADIAL_FISHEYE, RADIAL_FISHEYE. FOV and
/// THIN_PRISM_FISHEYE are unsupported for adjustment (their iso cameras, camera::FovCamera and
/// camera::ThinPrismFisheyeCamera, are no block models; `to_iso_registry_camera` gives them), and
/// so are COLMAP's later models; the message names the model and the camera.
template <class Lazy = void>
core::Result<IsoCameraModel> to_iso_camera(const ColmapCamera& c) {
  auto m = to_iso_registry_camera(c);
  if (!m.ok()) return m.status();
  if (m->model == "fov" || m->model == "thin_prism_fisheye")
    return core::Status::unsupported("to_iso_camera: COLMAP model '" + c.model + "' of camera " + core::to_text(c.id) +
                                     " is unsupported for adjustment: iso evaluates it (camera registry model '" +
                                     m->model + "', to_iso_registry_camera) but it is no block camera model "
                                     "(adjustable: SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV, FULL_OPENCV, "
                                     "OPENCV_FISHEYE, SIMPLE_RADIAL_FISHEYE, RADIAL_FISHEYE)");
  return m;
}

namespace colmap_detail {
template <class Lazy = void>
bool skip(const std::vector<core::Field>& f) { return f.empty() || f[0].text[0] == '#'; }
}  // namespace colmap_detail

template <class Lazy = void>
core::Result<std::vector<ColmapCamera>> parse_colmap_cameras(std::string_view text, const std::string& source) {
  using colmap_detail::err;
  std::vector<ColmapCamera> out;
  std::map<long long, int> seen;
  core::Status st = core::for_each_line(text, [&](int n, std::string_view line) -> core::Status {
    const auto f = core::split_fields(line);
    if (colmap_detail::skip(f)) return {};
    if (f.size() < 4) return err(source, n, f.back().column, "CAMERA_ID MODEL WIDTH HEIGHT", "", "expected at least 4 fields");
    ColmapCamera c;
    if (!detail::integer(f[0].text, 1, colmap_detail::kMaxId, &c.id))
      return err(source, n, f[0].column, "CAMERA_ID", f[0].text, "expected a positive integer");
    c.model = std::string(f[1].text);
    const int np = colmap_num_params(c.model);
    if (np < 0) return err(source, n, f[1].column, "MODEL", f[1].text, "unknown COLMAP camera model");
    if (!detail::integer(f[2].text, 1, 1000000, &c.width))
      return err(source, n, f[2].column, "WIDTH", f[2].text, "expected an integer in [1, 1000000]");
    if (!detail::integer(f[3].text, 1, 1000000, &c.height))
      return err(source, n, f[3].column, "HEIGHT", f[3].text, "expected an integer in [1, 1000000]");
    if (static_cast<int>(f.size()) != 4 + np)
      return err(source, n, f.back().column, "PARAMS", "",
                 "model " + c.model + " has " + core::to_text(np) + " parameters, found " + core::to_text(f.size() - 4));
    for (std::size_t k = 4; k < f.size(); ++k) {
      double v = 0;
      if (!detail::number(f[k].text, &v))
        return err(source, n, f[k].column, "PARAMS[" + core::to_text(k - 4) + "]", f[k].text, "expected a finite number");
      c.params.push_back(v);
    }
    c.line = n;
    if (auto it = seen.find(c.id); it != seen.end())
      return err(source, n, f[0].column, "CAMERA_ID", f[0].text, "duplicate camera id (first on line " + core::to_text(it->second) + ")");
    seen[c.id] = n;
    out.push_back(std::move(c));
    return {};
  });
  if (!st.ok()) return st;
  return out;
}

template <class Lazy = void>
core::Result<std::vector<ColmapImage>> parse_colmap_images(std::string_view text, const std::string& source) {
  using colmap_detail::err;
  std::vector<ColmapImage> out;
  std::map<long long, int> seen;
  bool expect_points = false;
  core::Status st = core::for_each_line(text, [&](int n, std::string_view line) -> core::Status {
    const auto f = core::split_fields(line);
    if (expect_points) {
      expect_points = false;
      ColmapImage& im = out.back();
      if (f.size() % 3 != 0)
        return err(source, n, f.back().column, "POINTS2D", "",
                   "expected triples 'X Y POINT3D_ID', found " + core::to_text(f.size()) + " fields");
      for (std::size_t k = 0; k < f.size(); k += 3) {
        ColmapPoint2D p;
        const std::string at = "[" + core::to_text(k / 3) + "]";
        if (!detail::number(f[k].text, &p.x))
          return err(source, n, f[k].column, "POINTS2D" + at + ".X", f[k].text, "expected a finite number");
        if (!detail::number(f[k + 1].text, &p.y))
          return err(source, n, f[k + 1].column, "POINTS2D" + at + ".Y", f[k + 1].text, "expected a finite number");
        if (!detail::integer(f[k + 2].text, -1, colmap_detail::kMaxId * 4, &p.point3d_id) || p.point3d_id == 0)
          return err(source, n, f[k + 2].column, "POINTS2D" + at + ".POINT3D_ID", f[k + 2].text,
                     "expected -1 or a positive integer");
        im.points2d.push_back(p);
      }
      return {};
    }
    if (colmap_detail::skip(f)) return {};
    if (f.size() != 10)
      return err(source, n, f.back().column, "IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME", "",
                 "expected 10 fields, found " + core::to_text(f.size()) + " (image names must not contain spaces)");
    ColmapImage im;
    if (!detail::integer(f[0].text, 1, colmap_detail::kMaxId, &im.id))
      return err(source, n, f[0].column, "IMAGE_ID", f[0].text, "expected a positive integer");
    static constexpr const char* kNames[7] = {"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
    double v[7];
    for (std::size_t k = 0; k < 7; ++k)
      if (!detail::number(f[k + 1].text, &v[k]))
        return err(source, n, f[k + 1].column, kNames[k], f[k + 1].text, "expected a finite number");
    im.qvec = {v[0], v[1], v[2], v[3]};
    im.tvec = {v[4], v[5], v[6]};
    if (std::abs(im.qvec.norm() - 1.0) > 1e-6)
      return err(source, n, f[1].column, "QW QX QY QZ", f[1].text,
                 "quaternion norm " + core::to_text(im.qvec.norm()) + " is not 1 (tolerance 1e-6)");
    if (!detail::integer(f[8].text, 1, colmap_detail::kMaxId, &im.camera_id))
      return err(source, n, f[8].column, "CAMERA_ID", f[8].text, "expected a positive integer");
    im.name = std::string(f[9].text);
    im.line = n;
    if (auto it = seen.find(im.id); it != seen.end())
      return err(source, n, f[0].column, "IMAGE_ID", f[0].text, "duplicate image id (first on line " + core::to_text(it->second) + ")");
    seen[im.id] = n;
    out.push_back(std::move(im));
    expect_points = true;
    return {};
  });
  if (!st.ok()) return st;
  if (expect_points)  // last image without its POINTS2D line (COLMAP always writes it)
    return err(source, out.back().line + 1, 0, "POINTS2D", "", "file truncated: missing the POINTS2D line of image " +
                                                                 core::to_text(out.back().id));
  return out;
}

template <class Lazy = void>
core::Result<std::vector<ColmapPoint3D>> parse_colmap_points3d(std::string_view text, const std::string& source) {
  using colmap_detail::err;
  std::vector<ColmapPoint3D> out;
  std::map<long long, int> seen;
  core::Status st = core::for_each_line(text, [&](int n, std::string_view line) -> core::Status {
    const auto f = core::split_fields(line);
    if (colmap_detail::skip(f)) return {};
    if (f.size() < 8 || (f.size() - 8) % 2 != 0)
      return err(source, n, f.back().column, "POINT3D_ID X Y Z R G B ERROR TRACK[]", "",
                 "expected 8 fields and (IMAGE_ID POINT2D_IDX) pairs, found " + core::to_text(f.size()) + " fields");
    ColmapPoint3D p;
    if (!detail::integer(f[0].text, 1, colmap_detail::kMaxId * 4, &p.id))
      return err(source, n, f[0].column, "POINT3D_ID", f[0].text, "expected a positive integer");
    static constexpr const char* kXyz[3] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k)
      if (!detail::number(f[static_cast<std::size_t>(k) + 1].text, &p.xyz[k]))
        return err(source, n, f[static_cast<std::size_t>(k) + 1].column, kXyz[k], f[static_cast<std::size_t>(k) + 1].text,
                   "expected a finite number");
    static constexpr const char* kRgb[3] = {"R", "G", "B"};
    for (int k = 0; k < 3; ++k) {
      long long c = 0;
      if (!detail::integer(f[static_cast<std::size_t>(k) + 4].text, 0, 255, &c))
        return err(source, n, f[static_cast<std::size_t>(k) + 4].column, kRgb[k], f[static_cast<std::size_t>(k) + 4].text,
                   "expected an integer in [0, 255]");
      p.rgb[static_cast<std::size_t>(k)] = static_cast<int>(c);
    }
    if (!detail::number(f[7].text, &p.error) || (p.error < 0 && p.error != -1.0))
      return err(source, n, f[7].column, "ERROR", f[7].text, "expected a finite number >= 0, or -1 (not computed)");
    for (std::size_t k = 8; k < f.size(); k += 2) {
      ColmapTrackElement e;
      const std::string at = "TRACK[" + core::to_text((k - 8) / 2) + "]";
      if (!detail::integer(f[k].text, 1, colmap_detail::kMaxId, &e.image_id))
        return err(source, n, f[k].column, at + ".IMAGE_ID", f[k].text, "expected a positive integer");
      if (!detail::integer(f[k + 1].text, 0, colmap_detail::kMaxId, &e.point2d_idx))
        return err(source, n, f[k + 1].column, at + ".POINT2D_IDX", f[k + 1].text, "expected an integer >= 0");
      p.track.push_back(e);
    }
    p.line = n;
    if (auto it = seen.find(p.id); it != seen.end())
      return err(source, n, f[0].column, "POINT3D_ID", f[0].text, "duplicate point id (first on line " + core::to_text(it->second) + ")");
    seen[p.id] = n;
    out.push_back(std::move(p));
    return {};
  });
  if (!st.ok()) return st;
  return out;
}


/// File format of a COLMAP model folder.
enum class ColmapFormat {
  kAuto,    ///< read: binary when cameras.bin, images.bin and points3D.bin all exist, else text
  kText,    ///< cameras.txt, images.txt, points3D.txt
  kBinary,  ///< cameras.bin, images.bin, points3D.bin
};

/// Reads a COLMAP model folder and checks its consistency. kAuto (the default) takes the binary
/// files when all three .bin exist, else the three .txt (COLMAP's own rule, Reconstruction::Read);
/// a folder with neither complete set is an io_error listing the files found.
template <class Lazy = void>
core::Result<ColmapModel> read_colmap_model(const std::string& dir, ColmapFormat format = ColmapFormat::kAuto) {
  namespace fs = std::filesystem;
  static constexpr const char* kStem[3] = {"/cameras", "/images", "/points3D"};
  auto complete = [&](const char* ext) {
    for (const char* stem : kStem)
      if (!fs::is_regular_file(fs::path(dir + stem + ext))) return false;
    return true;
  };
  if (format == ColmapFormat::kAuto) {
    if (complete(".bin")) format = ColmapFormat::kBinary;
    else if (complete(".txt")) format = ColmapFormat::kText;
    else {
      std::string found;
      for (const char* ext : {".bin", ".txt"})
        for (const char* stem : kStem)
          if (fs::exists(fs::path(dir + stem + ext))) found += std::string(found.empty() ? "" : ", ") + (stem + 1) + ext;
      return core::Status::io_error(dir + ": no COLMAP model (needs cameras, images and points3D, all .bin or all .txt; found: " +
                                    (found.empty() ? std::string("none") : found) + ")");
    }
  }
  const std::string fc = dir + "/cameras", fi = dir + "/images", fp = dir + "/points3D";
  if (format == ColmapFormat::kBinary) {
    ColmapBinary bytes, names{fc + ".bin", fi + ".bin", fp + ".bin"};
    for (auto [file, out, what] : {std::tuple{&names.cameras, &bytes.cameras, "COLMAP cameras file"},
                                   std::tuple{&names.images, &bytes.images, "COLMAP images file"},
                                   std::tuple{&names.points3d, &bytes.points3d, "COLMAP points file"}}) {
      auto t = core::read_file(*file, what);
      if (!t.ok()) return t.status();
      *out = std::move(*t);
    }
    return parse_colmap_binary(bytes, names);
  }
  ColmapModel m;
  auto tc = core::read_file(fc + ".txt", "COLMAP cameras file");
  if (!tc.ok()) return tc.status();
  auto c = parse_colmap_cameras(*tc, fc + ".txt");
  if (!c.ok()) return c.status();
  auto ti = core::read_file(fi + ".txt", "COLMAP images file");
  if (!ti.ok()) return ti.status();
  auto i = parse_colmap_images(*ti, fi + ".txt");
  if (!i.ok()) return i.status();
  auto tp = core::read_file(fp + ".txt", "COLMAP points file");
  if (!tp.ok()) return tp.status();
  auto p = parse_colmap_points3d(*tp, fp + ".txt");
  if (!p.ok()) return p.status();
  m.cameras = std::move(*c);
  m.images = std::move(*i);
  m.points = std::move(*p);
  if (auto s = check_colmap_model(m, fi + ".txt", fp + ".txt"); !s.ok()) return s;
  return m;
}

/// The three files' text (shortest round-trip numbers, no locale: exact round trip).
struct ColmapText {
  std::string cameras, images, points3d;
};

template <class Lazy = void>
ColmapText to_colmap_text(const ColmapModel& m) {
  ColmapText t;
  auto g = [](double v) { return core::format_double(v); };
  t.cameras = "# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
              "# Number of cameras: " + core::to_text(m.cameras.size()) + "\n";
  for (const auto& c : m.cameras) {
    t.cameras += core::to_text(c.id) + " " + c.model + " " + core::to_text(c.width) + " " + core::to_text(c.height);
    for (double v : c.params) t.cameras += " " + g(v);
    t.cameras += "\n";
  }
  t.images = "# Image list with two lines of data per image:\n#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
             "#   POINTS2D[] as (X, Y, POINT3D_ID)\n# Number of images: " + core::to_text(m.images.size()) + "\n";
  for (const auto& im : m.images) {
    t.images += core::to_text(im.id);
    for (int k = 0; k < 4; ++k) t.images += " " + g(im.qvec[k]);
    for (int k = 0; k < 3; ++k) t.images += " " + g(im.tvec[k]);
    t.images += " " + core::to_text(im.camera_id) + " " + im.name + "\n";
    for (std::size_t k = 0; k < im.points2d.size(); ++k)
      t.images += (k ? " " : "") + g(im.points2d[k].x) + " " + g(im.points2d[k].y) + " " + core::to_text(im.points2d[k].point3d_id);
    t.images += "\n";
  }
  t.points3d = "# 3D point list with one line of data per point:\n"
               "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
               "# Number of points: " + core::to_text(m.points.size()) + "\n";
  for (const auto& p : m.points) {
    t.points3d += core::to_text(p.id) + " " + g(p.xyz.x()) + " " + g(p.xyz.y()) + " " + g(p.xyz.z());
    for (int c : p.rgb) t.points3d += " " + core::to_text(c);
    t.points3d += " " + g(p.error);
    for (const auto& e : p.track) t.points3d += " " + core::to_text(e.image_id) + " " + core::to_text(e.point2d_idx);
    t.points3d += "\n";
  }
  return t;
}

/// Writes the three files into `dir` (which must exist): text (the default) or binary (kAuto is
/// binary, COLMAP's own default). Text refuses image names with white space (the text format
/// cannot hold them); binary refuses what `to_colmap_binary` refuses.
template <class Lazy = void>
core::Status write_colmap_model(const std::string& dir, const ColmapModel& m, ColmapFormat format = ColmapFormat::kText) {
  if (format != ColmapFormat::kText) {
    auto b = to_colmap_binary(m);
    if (!b.ok()) return b.status();
    if (auto s = core::write_file(dir + "/cameras.bin", b->cameras, "COLMAP cameras file"); !s.ok()) return s;
    if (auto s = core::write_file(dir + "/images.bin", b->images, "COLMAP images file"); !s.ok()) return s;
    return core::write_file(dir + "/points3D.bin", b->points3d, "COLMAP points file");
  }
  for (const auto& im : m.images)
    if (im.name.empty() || im.name.find_first_of(" \t\r\n") != std::string::npos)
      return core::Status::invalid_argument("write_colmap_model: image " + core::to_text(im.id) + " name '" + im.name +
                                            "' is empty or contains white space (not representable in images.txt)");
  const ColmapText t = to_colmap_text(m);
  if (auto s = core::write_file(dir + "/cameras.txt", t.cameras, "COLMAP cameras file"); !s.ok()) return s;
  if (auto s = core::write_file(dir + "/images.txt", t.images, "COLMAP images file"); !s.ok()) return s;
  return core::write_file(dir + "/points3D.txt", t.points3d, "COLMAP points file");
}

/// Image unit of the block cameras of a COLMAP conversion (see the file comment).
enum class ColmapUnits { kMillimetre, kPixel };

/// Options of the ImageBlock conversions.
struct ColmapBlockOptions {
  double pixel_size_mm = 0.0;  ///< mm per pixel of every camera: > 0 required for kMillimetre
  double sigma_px = 0.5;       ///< import: image sigma in pixels
  /// kMillimetre: the thesis camera (distortion-free COLMAP cameras only); kPixel: the COLMAP model
  /// itself in pixels (distortion kept).
  ColmapUnits units = ColmapUnits::kMillimetre;
};

/// ImageBlock -> COLMAP (see the file comment for what is lost).
template <class Lazy = void>
core::Result<ColmapModel> to_colmap(const method::ImageBlock& b, const ColmapBlockOptions& o) {
  const double s = o.pixel_size_mm;
  const bool any_mm = std::any_of(b.cameras.begin(), b.cameras.end(), [](const method::CameraIo& c) { return !c.info().pixels(); });
  if (any_mm && !(s > 0))
    return core::Status::invalid_argument("to_colmap: pixel_size_mm must be > 0 for the mm cameras, got " + core::to_text(s));
  ColmapModel m;
  std::vector<double> half_w(b.cameras.size()), half_h(b.cameras.size());
  std::vector<bool> cam_px(b.cameras.size(), false);
  for (std::size_t k = 0; k < b.cameras.size(); ++k) {
    const method::CameraIo& c = b.cameras[k];
    if (c.info().pixels()) {  // the COLMAP model of a px camera, pixels unchanged
      cam_px[k] = true;
      if (c.width_px <= 0 || c.height_px <= 0)
        return core::Status::invalid_argument("to_colmap: camera '" + c.id + "' needs its image size (width_px, height_px)");
      ColmapCamera cc;
      cc.id = static_cast<long long>(k) + 1;
      cc.width = c.width_px;
      cc.height = c.height_px;
      const auto& q = c.io;
      auto zero = [&](std::size_t a, std::size_t e) {
        for (std::size_t j = a; j < e; ++j)
          if (q[j] != 0) return false;
        return true;
      };
      if (c.model == method::CameraModel::kPinhole) {
        cc.model = "PINHOLE";
        cc.params = {q[0], q[1], q[2], q[3]};
      } else if (c.model == method::CameraModel::kOpenCv && zero(4, 12)) {
        cc.model = "OPENCV";
        cc.params = {q[12], q[13], q[14], q[15], q[0], q[1], q[2], q[3]};
      } else if (c.model == method::CameraModel::kOpenCv && zero(8, 12)) {
        cc.model = "FULL_OPENCV";
        cc.params = {q[12], q[13], q[14], q[15], q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]};
      } else if (c.model == method::CameraModel::kKannalaBrandt) {
        cc.model = "OPENCV_FISHEYE";
        cc.params = {q[4], q[5], q[6], q[7], q[0], q[1], q[2], q[3]};
      } else {
        return core::Status::unsupported("to_colmap: camera '" + c.id + "' (model " + std::string(c.info().name) +
                                         ") has no COLMAP counterpart (thin-prism s1..s4 or the BAL model)");
      }
      m.cameras.push_back(cc);
      continue;
    }
    for (int j = 3; j < 8; ++j)
      if (c.io[static_cast<std::size_t>(j)] != 0)
        return core::Status::unsupported("to_colmap: camera '" + c.id + "' has " + std::string(method::CameraIo::kNames[static_cast<std::size_t>(j)]) +
                                         " = " + core::to_text(c.io[static_cast<std::size_t>(j)]) +
                                         "; the thesis distortion has no COLMAP equivalent (only K1..P2 = 0 is exported)");
    if (!(c.width_mm > 0) || !(c.height_mm > 0))
      return core::Status::invalid_argument("to_colmap: camera '" + c.id + "' needs its sensor format (width_mm, height_mm)");
    ColmapCamera cc;
    cc.id = static_cast<long long>(k) + 1;
    cc.model = "PINHOLE";
    cc.width = std::llround(c.width_mm / s);
    cc.height = std::llround(c.height_mm / s);
    half_w[k] = 0.5 * static_cast<double>(cc.width);
    half_h[k] = 0.5 * static_cast<double>(cc.height);
    cc.params = {c.io[0] / s, c.io[0] / s, half_w[k] + c.io[1] / s, half_h[k] - c.io[2] / s};
    m.cameras.push_back(cc);
  }
  const Eigen::Matrix3d D = Eigen::Vector3d(1, -1, -1).asDiagonal();
  std::vector<long long> point_id(b.points.size(), -1);
  for (std::size_t p = 0; p < b.points.size(); ++p)
    if (b.points[p].has_estimate) {
      point_id[p] = static_cast<long long>(p) + 1;
      ColmapPoint3D q;
      q.id = point_id[p];
      q.xyz = b.points[p].x_in_m;
      m.points.push_back(q);
    }
  std::vector<int> point_row(b.points.size(), -1);
  for (std::size_t k = 0; k < m.points.size(); ++k) point_row[static_cast<std::size_t>(m.points[k].id - 1)] = static_cast<int>(k);
  std::vector<std::vector<int>> per_image(b.images.size());
  for (std::size_t k = 0; k < b.measurements.size(); ++k)
    per_image[static_cast<std::size_t>(b.measurements[k].image)].push_back(static_cast<int>(k));
  for (std::size_t i = 0; i < b.images.size(); ++i) {
    const method::Image& im = b.images[i];
    if (!im.has_eo) return core::Status::invalid_argument("to_colmap: image '" + im.id + "' has no EO (COLMAP needs a pose)");
    if (im.id.empty() || im.id.find_first_of(" \t\n") != std::string::npos)
      return core::Status::invalid_argument("to_colmap: image name '" + im.id + "' is empty or contains white space");
    ColmapImage ci;
    ci.id = static_cast<long long>(i) + 1;
    ci.camera_id = im.camera + 1;
    ci.name = im.id;
    const Eigen::Matrix3d R = D * lie::rotation_from_angle_axis<double>(im.w_m_from_c).transpose();
    double r[9], q[4];
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) r[3 * a + c] = R(a, c);
    lie::rotation_to_quaternion(r, q);
    ci.qvec = {q[0], q[1], q[2], q[3]};
    ci.tvec = -R * im.x0_in_m;
    const auto cam = static_cast<std::size_t>(im.camera);
    for (int k : per_image[i]) {
      const method::ImageMeasurement& mm = b.measurements[static_cast<std::size_t>(k)];
      ColmapPoint2D p2;
      p2.x = cam_px[cam] ? mm.xy.x() : half_w[cam] + mm.xy.x() / s;
      p2.y = cam_px[cam] ? mm.xy.y() : half_h[cam] - mm.xy.y() / s;
      p2.point3d_id = point_id[static_cast<std::size_t>(mm.point)];
      if (p2.point3d_id > 0)
        m.points[static_cast<std::size_t>(point_row[static_cast<std::size_t>(mm.point)])].track.push_back(
            {ci.id, static_cast<long long>(ci.points2d.size())});
      ci.points2d.push_back(p2);
    }
    m.images.push_back(std::move(ci));
  }
  return m;
}

/// COLMAP -> ImageBlock (PINHOLE/SIMPLE_PINHOLE with square pixels, or the radial/OpenCV models
/// with all distortion coefficients 0; otherwise unsupported). See the file comment.
template <class Lazy = void>
core::Result<method::ImageBlock> from_colmap(const ColmapModel& m, const ColmapBlockOptions& o) {
  const double s = o.pixel_size_mm;
  const bool px = o.units == ColmapUnits::kPixel;
  if (!px && !(s > 0))
    return core::Status::invalid_argument("from_colmap: pixel_size_mm must be > 0 (or units = ColmapUnits::kPixel), got " +
                                          core::to_text(s));
  if (!(o.sigma_px > 0)) return core::Status::invalid_argument("from_colmap: sigma_px must be > 0, got " + core::to_text(o.sigma_px));
  method::ImageBlock b;
  std::map<long long, int> cam_index;
  for (const auto& c : m.cameras) {
    auto iso = to_iso_camera(c);
    if (!iso.ok()) return iso.status();
    const auto& p = iso->params;
    if (px) {
      auto model = method::camera_model_from_name(iso->model);
      if (!model.ok()) return model.status();
      method::CameraIo io = method::CameraIo::of_model(*model, "camera" + core::to_text(c.id));
      io.io = p;
      io.width_px = static_cast<int>(c.width);
      io.height_px = static_cast<int>(c.height);
      if (s > 0) {
        io.width_mm = static_cast<double>(c.width) * s;
        io.height_mm = static_cast<double>(c.height) * s;
      }
      cam_index[c.id] = static_cast<int>(b.cameras.size());
      b.cameras.push_back(io);
      continue;
    }
    const std::size_t off = iso->model == "opencv" ? 12 : iso->model == "kannala_brandt" ? 4 : 0;
    for (std::size_t k = 0; k < off; ++k)
      if (p[k] != 0)
        return core::Status::unsupported("from_colmap: camera " + core::to_text(c.id) + " (" + c.model +
                                         ") has distortion, which the thesis camera (units kMillimetre) cannot "
                                         "represent exactly; read it with units = ColmapUnits::kPixel");
    if (p[off] != p[off + 1])
      return core::Status::unsupported("from_colmap: camera " + core::to_text(c.id) + " has fx != fy (non-square pixels)");
    method::CameraIo io;
    io.id = "camera" + core::to_text(c.id);
    io.io[0] = p[off] * s;
    io.io[1] = (p[off + 2] - 0.5 * static_cast<double>(c.width)) * s;
    io.io[2] = -(p[off + 3] - 0.5 * static_cast<double>(c.height)) * s;
    io.width_mm = static_cast<double>(c.width) * s;
    io.height_mm = static_cast<double>(c.height) * s;
    cam_index[c.id] = static_cast<int>(b.cameras.size());
    b.cameras.push_back(io);
  }
  std::map<long long, int> point_index;
  for (const auto& p : m.points) {
    method::ObjectPoint q;
    q.id = core::to_text(p.id);
    q.x_in_m = p.xyz;
    q.has_estimate = true;
    point_index[p.id] = static_cast<int>(b.points.size());
    b.points.push_back(q);
  }
  const Eigen::Matrix3d D = Eigen::Vector3d(1, -1, -1).asDiagonal();
  for (const auto& ci : m.images) {
    auto cam = cam_index.find(ci.camera_id);
    if (cam == cam_index.end())
      return core::Status::not_found("from_colmap: image " + core::to_text(ci.id) + " refers to camera " +
                                     core::to_text(ci.camera_id) + " which does not exist");
    const ColmapCamera& cc = m.cameras[static_cast<std::size_t>(cam->second)];
    method::Image im;
    im.id = ci.name;
    im.camera = cam->second;
    const Eigen::Matrix3d R = ci.cam_from_world_rotation();
    im.w_m_from_c = lie::angle_axis_from_rotation<double>(Eigen::Matrix3d(R.transpose() * D));
    im.x0_in_m = -R.transpose() * ci.tvec;
    im.has_eo = true;
    const int image = static_cast<int>(b.images.size());
    b.images.push_back(im);
    for (const auto& p2 : ci.points2d) {
      if (p2.point3d_id < 0) continue;
      auto pt = point_index.find(p2.point3d_id);
      if (pt == point_index.end())
        return core::Status::not_found("from_colmap: image " + core::to_text(ci.id) + " refers to 3D point " +
                                       core::to_text(p2.point3d_id) + " which does not exist");
      method::ImageMeasurement mm;
      mm.image = image;
      mm.point = pt->second;
      if (px) {
        mm.xy = {p2.x, p2.y};
        mm.sigma = o.sigma_px;
      } else {
        mm.xy = {(p2.x - 0.5 * static_cast<double>(cc.width)) * s, -(p2.y - 0.5 * static_cast<double>(cc.height)) * s};
        mm.sigma = o.sigma_px * s;
      }
      b.measurements.push_back(mm);
    }
  }
  return b;
}

}  // namespace iso::io
