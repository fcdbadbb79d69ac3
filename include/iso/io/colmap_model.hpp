#pragma once
/// \file
/// The COLMAP sparse model in memory (colmap.github.io/format.html), shared by the text and the
/// binary reader and writer (`io/colmap.hpp`, `io/colmap_binary.hpp`): cameras, images with their 2D
/// points, 3D points with their tracks, the table of COLMAP's camera models (name, model id,
/// parameter count) and the cross-file consistency check.
///
/// Camera models (COLMAP's `CameraModelId`, the same in 3.8 and later):
///   0 SIMPLE_PINHOLE (3)  1 PINHOLE (4)  2 SIMPLE_RADIAL (4)  3 RADIAL (5)  4 OPENCV (8)
///   5 OPENCV_FISHEYE (8)  6 FULL_OPENCV (12)  7 FOV (5)  8 SIMPLE_RADIAL_FISHEYE (4)
///   9 RADIAL_FISHEYE (5)  10 THIN_PRISM_FISHEYE (12)
/// and the models added after 3.8, read and written unchanged only: 11 RAD_TAN_THIN_PRISM_FISHEYE (16)
/// 12 SIMPLE_DIVISION (4)  13 DIVISION (5)  14 SIMPLE_FISHEYE (3)  15 FISHEYE (4)  16 EUCM (6).
/// (COLMAP's spherical EQUIRECTANGULAR model is not known here: reading it is an error.)

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/quaternion.hpp"

namespace iso::io {

struct ColmapCamera {
  long long id = 0;
  std::string model;
  long long width = 0, height = 0;
  std::vector<double> params;
  int line = 0;  ///< line in cameras.txt; 0 when read from cameras.bin
};

struct ColmapPoint2D {
  double x = 0, y = 0;      ///< pixels (see the file comment)
  long long point3d_id = -1;  ///< -1: not triangulated
};

struct ColmapImage {
  long long id = 0;
  Eigen::Vector4d qvec{1, 0, 0, 0};  ///< R_cam_from_world, Hamilton, (w, x, y, z)
  Eigen::Vector3d tvec = Eigen::Vector3d::Zero();  ///< t_cam_from_world
  long long camera_id = 0;
  std::string name;
  std::vector<ColmapPoint2D> points2d;
  int line = 0;  ///< line of the first of its two lines in images.txt; 0 when read from images.bin

  /// R_cam_from_world (row-major convention of Eigen's operator()).
  Eigen::Matrix3d cam_from_world_rotation() const {
    double q[4] = {qvec[0], qvec[1], qvec[2], qvec[3]};
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& v : q) v /= n;
    double r[9];
    lie::quaternion_to_rotation(q, r);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = r[3 * i + j];
    return R;
  }
  /// Projection centre C = -R^T t (world frame).
  Eigen::Vector3d projection_centre() const { return -cam_from_world_rotation().transpose() * tvec; }
};

struct ColmapTrackElement {
  long long image_id = 0;
  long long point2d_idx = 0;
};

struct ColmapPoint3D {
  long long id = 0;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  std::array<int, 3> rgb{0, 0, 0};
  double error = 0;  ///< mean reprojection error [px]; -1: not computed (COLMAP's default)
  std::vector<ColmapTrackElement> track;
  int line = 0;  ///< line in points3D.txt; 0 when read from points3D.bin
};

struct ColmapModel {
  std::vector<ColmapCamera> cameras;
  std::vector<ColmapImage> images;
  std::vector<ColmapPoint3D> points;
};


/// One COLMAP camera model: name, `CameraModelId` (binary files) and parameter count.
struct ColmapModelInfo {
  std::string_view name;
  int id = -1;
  int num_params = 0;
};

/// COLMAP's camera models (see the file comment), in the order of their ids.
inline const std::array<ColmapModelInfo, 17>& colmap_camera_models() {
  static const std::array<ColmapModelInfo, 17> kModels{{{"SIMPLE_PINHOLE", 0, 3},
                                                        {"PINHOLE", 1, 4},
                                                        {"SIMPLE_RADIAL", 2, 4},
                                                        {"RADIAL", 3, 5},
                                                        {"OPENCV", 4, 8},
                                                        {"OPENCV_FISHEYE", 5, 8},
                                                        {"FULL_OPENCV", 6, 12},
                                                        {"FOV", 7, 5},
                                                        {"SIMPLE_RADIAL_FISHEYE", 8, 4},
                                                        {"RADIAL_FISHEYE", 9, 5},
                                                        {"THIN_PRISM_FISHEYE", 10, 12},
                                                        {"RAD_TAN_THIN_PRISM_FISHEYE", 11, 16},
                                                        {"SIMPLE_DIVISION", 12, 4},
                                                        {"DIVISION", 13, 5},
                                                        {"SIMPLE_FISHEYE", 14, 3},
                                                        {"FISHEYE", 15, 4},
                                                        {"EUCM", 16, 6}}};
  return kModels;
}

/// The model called `name`, nullptr when unknown.
inline const ColmapModelInfo* find_colmap_model(std::string_view name) {
  for (const auto& m : colmap_camera_models())
    if (m.name == name) return &m;
  return nullptr;
}
/// The model of a binary `CameraModelId`, nullptr when unknown.
inline const ColmapModelInfo* find_colmap_model(long long id) {
  const auto& m = colmap_camera_models();
  return id >= 0 && id < static_cast<long long>(m.size()) ? &m[static_cast<std::size_t>(id)] : nullptr;
}

/// Number of parameters of a COLMAP camera model, -1 when unknown.
inline int colmap_num_params(std::string_view model) {
  const ColmapModelInfo* m = find_colmap_model(model);
  return m ? m->num_params : -1;
}

namespace colmap_detail {
template <class Lazy = void>
core::Status err(const std::string& source, int line, int col, const std::string& field, std::string_view value,
                 const std::string& what) {
  return core::input_error(source, line, col, field, std::string(value), what).to_status();
}
/// Largest camera and image id (COLMAP's camera_t and image_t are 32-bit; iso keeps them within int).
constexpr long long kMaxId = 2147483647LL;
/// Largest 3D point id.
constexpr long long kMaxPointId = kMaxId * 4;
/// Where a record of a file is: "file:line" for text, "file: <kind> record <k>" for binary files.
inline std::string where(const std::string& source, int line, const char* kind, std::size_t record) {
  return line > 0 ? source : source + ": " + kind + " record " + core::to_text(record);
}
}  // namespace colmap_detail

/// Cross-file consistency: image cameras exist, 2D points refer to existing 3D points whose track
/// lists them, tracks refer to existing images and 2D points. Messages name file:line (text) or the
/// file and the record index (binary, `line` = 0).
template <class Lazy = void>
core::Status check_colmap_model(const ColmapModel& m, const std::string& images_source,
                                const std::string& points_source) {
  using colmap_detail::err;
  using colmap_detail::where;
  std::map<long long, const ColmapCamera*> cams;
  for (const auto& c : m.cameras) cams[c.id] = &c;
  std::map<long long, const ColmapImage*> ims;
  for (std::size_t i = 0; i < m.images.size(); ++i) {
    const auto& im = m.images[i];
    if (cams.count(im.camera_id) == 0)
      return err(where(images_source, im.line, "image", i), im.line, 0, "CAMERA_ID", core::to_text(im.camera_id),
                 "no such camera in the cameras file");
    ims[im.id] = &im;
  }
  std::map<long long, const ColmapPoint3D*> pts;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const auto& p = m.points[i];
    pts[p.id] = &p;
    for (std::size_t k = 0; k < p.track.size(); ++k) {
      const auto& e = p.track[k];
      auto it = ims.find(e.image_id);
      const std::string at = "TRACK[" + core::to_text(k) + "]";
      if (it == ims.end())
        return err(where(points_source, p.line, "point", i), p.line, 0, at + ".IMAGE_ID", core::to_text(e.image_id),
                   "no such image in the images file");
      const auto& p2 = it->second->points2d;
      if (e.point2d_idx >= static_cast<long long>(p2.size()) || p2[static_cast<std::size_t>(e.point2d_idx)].point3d_id != p.id)
        return err(where(points_source, p.line, "point", i), p.line, 0, at + ".POINT2D_IDX", core::to_text(e.point2d_idx),
                   "image " + core::to_text(e.image_id) + " has no 2D point of this index referring to point " +
                       core::to_text(p.id));
    }
  }
  for (std::size_t i = 0; i < m.images.size(); ++i) {
    const auto& im = m.images[i];
    for (std::size_t k = 0; k < im.points2d.size(); ++k)
      if (im.points2d[k].point3d_id > 0 && pts.count(im.points2d[k].point3d_id) == 0)
        return err(where(images_source, im.line, "image", i), im.line > 0 ? im.line + 1 : 0, 0,
                   "POINTS2D[" + core::to_text(k) + "].POINT3D_ID", core::to_text(im.points2d[k].point3d_id),
                   "no such point in the points3D file");
  }
  return {};
}

}  // namespace iso::io
