#pragma once
/// \file
/// Image-point observations: collinearity (thesis eq 4.2.1) of an object point X^m seen from a camera
/// with exterior orientation (X0^m, w = m_from_c) and interior orientation / distortion parameters.
///
/// - `ImagePointBrown`: the thesis' functional model exactly, eq 4.2.1 with the Brown correction
///   eq 4.3.1 on the measured reduced coordinates, in mm (camera::CollinearityBrown, the hand-fused
///   fast kernel), with analytic Jacobians for all four blocks.
///   Residual (2, mm) v = x0 - c N_x/N_z + dx(x_m - x0, y_m - y0) - x_m (and y), N = R_c^m^T (X - X0).
/// - `ImagePoint<Model>`: any camera model of module camera (a stage with kIn = 3, kOut = 2, e.g.
///   camera::OpenCvCamera, PhotogrammetricBrown), residual = Model.project(N, params) - measured, in the
///   model's output units (pixels for the chains ending in a sensor or focal/centre stage).
///   The camera frame c is the model's: photogrammetric models look along -z (y up), computer-vision
///   models along +z (y down); w is m_from_c for that c.
/// Blocks, in order: X0 (3, m), w (SO3), X (3, m), camera parameters (Block<kNumParams>).
/// A point behind the camera makes the observation "not evaluable" (returns false): the solver then
/// rejects the step.

#include <array>
#include <tuple>

#include "iso/camera/collinearity_brown.hpp"
#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"

namespace iso::observation {

struct ImagePointBrown {
  static constexpr int kNumResiduals = 2;
  static constexpr int kNumIo = camera::CollinearityBrown::kNumIo;  ///< c, x0, y0, K1, K2, K3, P1, P2
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<kNumIo>>;

  std::array<double, 2> measured_mm{};  ///< image coordinates in c' (mm, x right, y up)

  template <class T>
  bool operator()(const T* x0, const T* w, const T* point, const T* io, T* r) const {
    T R[9];
    lie::so3_exp(w, R);
    const T m[2] = {T(measured_mm[0]), T(measured_mm[1])};
    return camera::CollinearityBrown::residual(R, x0, point, io, m, r).ok();
  }

  /// Jacobians (row-major, 2 x block size; any may be nullptr): d/dX0, d/dw (ambient angle-axis:
  /// the kernel's right-perturbation Jacobian times Jr(w)), d/dX, d/dio.
  bool evaluate(const double* x0, const double* w, const double* point, const double* io, double* r,
                double* d_r_d_x0, double* d_r_d_w, double* d_r_d_point, double* d_r_d_io) const {
    double R[9];
    lie::so3_exp(w, R);
    double d_rot[6];
    const bool ok = camera::CollinearityBrown::residual(R, x0, point, io, measured_mm.data(), r,
                                                        d_r_d_w != nullptr ? d_rot : nullptr, d_r_d_x0,
                                                        d_r_d_point, d_r_d_io)
                        .ok();
    if (d_r_d_w != nullptr) {
      double jr[9];
      lie::so3_right_jacobian(w, jr);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j)
          d_r_d_w[3 * i + j] = d_rot[3 * i] * jr[j] + d_rot[3 * i + 1] * jr[3 + j] + d_rot[3 * i + 2] * jr[6 + j];
    }
    return ok;
  }
};

/// Generic image point for a camera model `Model` (see file comment).
template <class Model>
struct ImagePoint {
  static_assert(Model::kIn == 3 && Model::kOut == 2, "ImagePoint needs a 3D -> 2D camera model");
  static constexpr int kNumResiduals = 2;
  static constexpr int kNumParams = Model::kNumParams;
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<kNumParams>>;

  Model model{};
  std::array<double, 2> measured{};  ///< in the model's output units (pixels for the usual chains)

  template <class T>
  bool operator()(const T* x0, const T* w, const T* point, const T* params, T* r) const {
    const T d[3] = {point[0] - x0[0], point[1] - x0[1], point[2] - x0[2]};
    const T wi[3] = {-w[0], -w[1], -w[2]};  // c_from_m
    T n[3];
    lie::so3_rotate(wi, d, n);
    T out[2];
    if (!model.project(n, params, out).ok()) return false;
    r[0] = out[0] - T(measured[0]);
    r[1] = out[1] - T(measured[1]);
    return true;
  }
};

}  // namespace iso::observation
