#pragma once
/// \file
/// Forward intersection of an object point from images with known exterior and interior orientation:
/// a linear least-squares intersection of the rays (the point minimising the sum of squared
/// distances to the rays r^m = R_c^m q, q the measurement's ray in c from `ideal_ray_in_c`: eq 2.6.3
/// with the distortion removed for the thesis model, the unprojection for the others), then
/// Gauss-Newton on the camera's full image model (`image_residual`: eq 4.2.1 + Brown 4.3.1 for the
/// thesis camera, `observation::ImagePoint<Model>` for the others) with the measurement sigmas as
/// weights. Works for every camera model of the block; the RMS is in the cameras' image unit.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/camera_model.hpp"
#include "iso/method/image_block.hpp"

namespace iso::method {

struct IntersectionResult {
  Eigen::Vector3d x_in_m = Eigen::Vector3d::Zero();
  double rms = 0.0;                    ///< RMS of the image residuals (the cameras' image unit, mm or px)
  double max_intersection_angle_rad = 0.0;  ///< widest ray pair: small angles mean a weak height
  int rays = 0;
};

/// Intersects one point from the measurements `meas` (indices into block.measurements) using the
/// block's current EO/IO. Errors: fewer than 2 rays, images without EO, rays (nearly) parallel
/// (max angle < min_angle_rad), or a point behind a camera.
template <class Lazy = void>
core::Result<IntersectionResult> intersect_point(const ImageBlock& block, const std::vector<int>& meas,
                                                        double min_angle_rad = 1e-3) {
  if (meas.size() < 2)
    return core::Status::invalid_argument("forward intersection needs >= 2 rays (got " + core::to_text(meas.size()) + ")");
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> dirs;
  for (int k : meas) {
    const ImageMeasurement& m = block.measurements[static_cast<std::size_t>(k)];
    const Image& im = block.images[static_cast<std::size_t>(m.image)];
    if (!im.has_eo) return core::Status::invalid_argument("forward intersection: image '" + im.id + "' has no EO");
    const CameraIo& cam = block.cameras[static_cast<std::size_t>(im.camera)];
    const Eigen::Matrix3d R = lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    Eigen::Vector3d q;
    if (core::Status s = ideal_ray_in_c(cam.model, cam.io.data(), m.xy, &q); !s.ok())
      return s.with_context("forward intersection: image '" + im.id + "'");
    Eigen::Vector3d d = R * q;
    d.normalize();
    dirs.push_back(d);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    A += P;
    b += P * im.x0_in_m;
  }
  double max_angle = 0;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = i + 1; j < dirs.size(); ++j)
      max_angle = std::max(max_angle, std::acos(std::min(1.0, std::max(-1.0, dirs[i].dot(dirs[j])))));
  if (max_angle < min_angle_rad)
    return core::Status::rank_deficient("forward intersection: rays nearly parallel (max angle " +
                                        core::to_text(max_angle) + " rad < " + core::to_text(min_angle_rad) + ")");
  IntersectionResult res;
  res.max_intersection_angle_rad = max_angle;
  res.rays = static_cast<int>(meas.size());
  res.x_in_m = A.ldlt().solve(b);
  // Gauss-Newton on the image model, EO/IO fixed. `normal` linearises at res.x_in_m (N, g and the
  // sum of squared residuals in the image unit squared); the RMS is of the final point.
  Eigen::Matrix3d N;
  Eigen::Vector3d g;
  double ss = 0;
  auto normal = [&]() -> core::Status {
    N.setZero();
    g.setZero();
    ss = 0;
    for (int k : meas) {
      const ImageMeasurement& m = block.measurements[static_cast<std::size_t>(k)];
      const Image& im = block.images[static_cast<std::size_t>(m.image)];
      const CameraIo& cam = block.cameras[static_cast<std::size_t>(im.camera)];
      double r[2], J[6];
      if (!image_residual(cam.model, cam.io.data(), m.xy, im.x0_in_m.data(), im.w_m_from_c.data(), res.x_in_m.data(), r,
                          nullptr, nullptr, J))
        return core::Status::out_of_domain("forward intersection: point behind image '" + im.id + "'");
      const double w = 1.0 / (m.sigma * m.sigma);
      Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> Jm(J);
      N += w * Jm.transpose() * Jm;
      g += w * Jm.transpose() * Eigen::Vector2d(r[0], r[1]);
      ss += r[0] * r[0] + r[1] * r[1];
    }
    return {};
  };
  for (int it = 0; it < 10; ++it) {
    if (core::Status s = normal(); !s.ok()) return s;
    const Eigen::Vector3d dx = -N.ldlt().solve(g);
    res.x_in_m += dx;
    if (dx.norm() < 1e-10 * (1 + res.x_in_m.norm())) break;
  }
  if (core::Status s = normal(); !s.ok()) return s;
  res.rms = std::sqrt(ss / (2.0 * static_cast<double>(meas.size())));
  return res;
}

}  // namespace iso::method
