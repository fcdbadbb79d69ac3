#pragma once
/// \file
/// Linear (DLT) forward intersection of a tie point from images with known EO and IO (Hartley &
/// Zisserman, "Multiple View Geometry", §12.2, the homogeneous method), used for approximate values
/// before an adjustment and as a check of `intersect_point` (the iterative one, `intersection.hpp`).
///
/// Each ray gives two linear equations in the homogeneous point X_h = (Y, 1) (normalised object
/// coordinates, below). With the ideal reduced image coordinates (Brown correction eq 4.3.1 applied
/// to the measurement, ideal = red - delta(red)), the camera-frame ray direction is
/// d^c = (x_ideal, y_ideal, -c) / |.| (camera looks along -z, eq 4.2.1; for the other camera models
/// the unprojected ray in c, `ideal_ray_in_c`), and its mapping-frame planes
/// through the ray have the normals u_i = R_c^m e_i, e_i ⟂ d^c (i = 1, 2, orthonormal). Every row
///   [u_i^T, -u_i^T X0']  X_h = 0          (X0' = (X0 - m) / s, normalised centre)
/// states "the point lies in a plane containing the ray" (the cross-product form d x (R^T (X - X0))
/// = 0 of H&Z eq 12.3 with unit-norm rows). The 2n x 4 system A X_h = 0 is solved by the SVD: X_h
/// is the right singular vector of the smallest singular value s_4, and X = m + s Y. The object
/// coordinates are normalised (H&Z §4.4.4) with m = mean of the projection centres and s = their
/// RMS distance from m (1 m if all centres coincide).
///
/// Conditioning: `singular_values` (s_1 >= ... >= s_4) are reported with
///   `residual_ratio` = s_4 / s_3   (0 for exactly intersecting rays, grows with ray inconsistency;
///                                   near 1: the smallest direction is not distinguished)
///   `conditioning`   = s_3 / s_1   (small: the null space is (nearly) 2-D, e.g. coincident rays).
/// Degenerate geometry is an error: fewer than 2 rays, an image without EO, rays (nearly) parallel
/// (widest angle between two rays < min_angle_rad; the DLT solution is then at infinity), a
/// (nearly) rank-2 system (conditioning < 1e-12) or a solution behind a camera.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/camera_model.hpp"
#include "iso/method/image_block.hpp"

namespace iso::method {

struct LinearIntersectionResult {
  Eigen::Vector3d x_in_m = Eigen::Vector3d::Zero();
  Eigen::Vector4d singular_values = Eigen::Vector4d::Zero();  ///< of the normalised 2n x 4 system
  double residual_ratio = 0.0;  ///< s_4 / s_3 (see file comment)
  double conditioning = 0.0;    ///< s_3 / s_1
  double max_intersection_angle_rad = 0.0;  ///< widest ray pair
  int rays = 0;
};

namespace detail {

/// Mapping-frame unit direction of the ray of measurement `m` (`ideal_ray_in_c`: Brown-corrected for
/// the thesis camera, unprojected for the others).
template <class Lazy = void>
core::Result<Eigen::Vector3d> ray_direction_in_m(const ImageBlock& block, const ImageMeasurement& m) {
  const Image& im = block.images[static_cast<std::size_t>(m.image)];
  const CameraIo& cam = block.cameras[static_cast<std::size_t>(im.camera)];
  Eigen::Vector3d q;
  if (core::Status s = ideal_ray_in_c(cam.model, cam.io.data(), m.xy, &q); !s.ok()) return s.with_context("image '" + im.id + "'");
  const Eigen::Vector3d d_c = q.normalized();
  return Eigen::Vector3d(lie::rotation_from_angle_axis<double>(im.w_m_from_c) * d_c);
}

}  // namespace detail

/// Linear intersection of one point from the measurements `meas` (indices into block.measurements,
/// all of the same point) with the block's EO/IO. Messages name the point (see file comment).
template <class Lazy = void>
core::Result<LinearIntersectionResult> intersect_point_linear(const ImageBlock& block, const std::vector<int>& meas,
                                                                     double min_angle_rad = 1e-3) {
  for (int k : meas)
    if (k < 0 || k >= static_cast<int>(block.measurements.size()))
      return core::Status::invalid_argument("linear intersection: measurement index " + core::to_text(k) +
                                            " out of range [0, " + core::to_text(block.measurements.size()) + ")");
  if (meas.empty()) return core::Status::invalid_argument("linear intersection: no rays given (needs >= 2)");
  const int point = block.measurements[static_cast<std::size_t>(meas[0])].point;
  const std::string pname = "point '" + block.points[static_cast<std::size_t>(point)].id + "'";
  if (meas.size() < 2)
    return core::Status::invalid_argument("linear intersection of " + pname + ": needs >= 2 rays (got " +
                                          core::to_text(meas.size()) + ")");
  std::vector<Eigen::Vector3d> dirs, centres;
  for (int k : meas) {
    const ImageMeasurement& m = block.measurements[static_cast<std::size_t>(k)];
    if (m.point != point)
      return core::Status::invalid_argument("linear intersection of " + pname + ": measurement " + core::to_text(k) +
                                            " belongs to point '" + block.points[static_cast<std::size_t>(m.point)].id + "'");
    const Image& im = block.images[static_cast<std::size_t>(m.image)];
    if (!im.has_eo)
      return core::Status::invalid_argument("linear intersection of " + pname + ": image '" + im.id + "' has no EO");
    auto d = detail::ray_direction_in_m(block, m);
    if (!d.ok()) return core::Status(d.status()).with_context("linear intersection of " + pname);
    dirs.push_back(*d);
    centres.push_back(im.x0_in_m);
  }
  double max_angle = 0;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = i + 1; j < dirs.size(); ++j)
      max_angle = std::max(max_angle, std::acos(std::min(1.0, std::max(-1.0, dirs[i].dot(dirs[j])))));
  if (max_angle < min_angle_rad)
    return core::Status::rank_deficient("linear intersection of " + pname + ": rays nearly parallel (max angle " +
                                        core::to_text(max_angle) + " rad < " + core::to_text(min_angle_rad) + ")");
  // Normalisation (H&Z §4.4.4): centroid and RMS distance of the projection centres.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& c : centres) mean += c;
  mean /= static_cast<double>(centres.size());
  double ss = 0;
  for (const auto& c : centres) ss += (c - mean).squaredNorm();
  double scale = std::sqrt(ss / static_cast<double>(centres.size()));
  if (!(scale > 1e-9)) scale = 1.0;
  const int n = static_cast<int>(dirs.size());
  Eigen::MatrixXd A(2 * n, 4);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& d = dirs[static_cast<std::size_t>(k)];
    // orthonormal complement of d
    const Eigen::Vector3d a = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u1 = d.cross(a).normalized();
    const Eigen::Vector3d u2 = d.cross(u1);
    const Eigen::Vector3d c = (centres[static_cast<std::size_t>(k)] - mean) / scale;
    A.row(2 * k) << u1.transpose(), -u1.dot(c);
    A.row(2 * k + 1) << u2.transpose(), -u2.dot(c);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  LinearIntersectionResult res;
  res.singular_values = svd.singularValues().head<4>();
  res.rays = n;
  res.max_intersection_angle_rad = max_angle;
  const Eigen::Vector4d& s = res.singular_values;
  res.conditioning = s(0) > 0 ? s(2) / s(0) : 0.0;
  res.residual_ratio = s(2) > 0 ? s(3) / s(2) : 1.0;
  if (!(res.conditioning > 1e-12))
    return core::Status::rank_deficient("linear intersection of " + pname + ": the ray system has rank < 3 (s3/s1 = " +
                                        core::to_text(res.conditioning) + "): coincident rays");
  const Eigen::Vector4d xh = svd.matrixV().col(3);
  if (!(std::abs(xh(3)) > 1e-12 * xh.head<3>().norm()))
    return core::Status::rank_deficient("linear intersection of " + pname +
                                        ": the solution is at infinity (parallel rays)");
  res.x_in_m = mean + scale * xh.head<3>() / xh(3);
  for (int k = 0; k < n; ++k)
    if (!(dirs[static_cast<std::size_t>(k)].dot(res.x_in_m - centres[static_cast<std::size_t>(k)]) > 0)) {
      const ImageMeasurement& m = block.measurements[static_cast<std::size_t>(meas[static_cast<std::size_t>(k)])];
      return core::Status::out_of_domain("linear intersection of " + pname + ": the solution lies behind image '" +
                                         block.images[static_cast<std::size_t>(m.image)].id + "'");
    }
  return res;
}

/// Linear intersection of point `point` (index into block.points) from all its measurements in
/// images with EO.
template <class Lazy = void>
core::Result<LinearIntersectionResult> intersect_point_linear(const ImageBlock& block, int point,
                                                                     double min_angle_rad = 1e-3) {
  if (point < 0 || point >= static_cast<int>(block.points.size()))
    return core::Status::invalid_argument("linear intersection: point index " + core::to_text(point) +
                                          " out of range [0, " + core::to_text(block.points.size()) + ")");
  std::vector<int> meas;
  for (std::size_t k = 0; k < block.measurements.size(); ++k) {
    const ImageMeasurement& m = block.measurements[k];
    if (m.point == point && m.image >= 0 && m.image < static_cast<int>(block.images.size()) &&
        block.images[static_cast<std::size_t>(m.image)].has_eo)
      meas.push_back(static_cast<int>(k));
  }
  if (meas.size() < 2)
    return core::Status::invalid_argument("linear intersection of point '" + block.points[static_cast<std::size_t>(point)].id +
                                          "': needs >= 2 rays from images with EO (got " + core::to_text(meas.size()) + ")");
  return intersect_point_linear(block, meas, min_angle_rad);
}

}  // namespace iso::method
