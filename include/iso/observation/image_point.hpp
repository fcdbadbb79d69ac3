#pragma once
/// \file
/// Image-point observations: collinearity (thesis eq 4.2.1) of an object point X^m seen from a camera
/// with exterior orientation (X0^m, w = m_from_c) and interior orientation / distortion parameters.
///
/// - `ImagePointBrown`: the thesis' functional model exactly, eq 4.2.1 with the Brown correction
///   eq 4.3.1 on the measured reduced coordinates, in mm (camera::CollinearityBrown, the hand-fused
///   fast kernel), with analytic Jacobians for all four blocks.
///   Residual (2, mm) v = x0 - c N_x/N_z + dx(x_m - x0, y_m - y0) - x_m (and y), N = R_c^m^T (X - X0).
/// - `ImagePointAustralis`: the same functional model with the Australis/Fraser Brown correction
///   (camera::distortion::Australis: ideal = measured + delta, P1 and P2 in Fraser's roles), io =
///   (c, x0, y0, K1, K2, K3, P1, P2) in Australis' terms. The same lens has Australis
///   (K, P1, P2) = -(thesis K, P2, P1), an exact linear map, so it evaluates the fused thesis kernel at
///   the mapped io (and maps the io Jacobian columns back): the correction stays on the measurement.
/// - `ImagePoint<Model>`: any camera model of module camera (a stage with kIn = 3, kOut = 2 that
///   declares its `kAxes`, e.g. camera::OpenCvCamera, KannalaBrandtCamera, PhotogrammetricBrown),
///   residual = Model.project(F N, params) - measured, in the model's output units (pixels for the
///   chains ending in a sensor or focal/centre stage, mm for the photogrammetric ones).
///   One camera frame for every model: w is m_from_c of the thesis camera frame c (x right, y up,
///   looking along -z). A computer-vision model (kAxes = kComputerVision: +z forward, y down) sees
///   the point in c rotated 180 deg about x, F = diag(1, -1, -1); for photogrammetric models F = I.
///   Analytic Jacobians (`evaluate`) from the model's d_out_d_in / d_out_d_params and the rotation:
///     d r/d X = J_in F R^T,  d r/d X0 = -d r/d X,  d r/d w = J_in F [N]x Jr(w),  d r/d params = J_par.
/// Blocks, in order: X0 (3, m), w (SO3), X (3, m), camera parameters (Block<kNumParams>).
/// A point behind the camera makes the observation "not evaluable" (returns false): the solver then
/// rejects the step. `why_not_evaluable` (cold, solve/observation.hpp) gives the camera model's
/// cause (point behind the camera, on the camera plane, outside the model's domain such as a fisheye
/// angle beyond its range, a distortion's own domain) with the depth of the point in front of the
/// camera (-N_z of c, m: negative behind it) and N in c.

#include <array>
#include <tuple>

#include "iso/camera/collinearity_brown.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/status.hpp"
#include "iso/core/parameter_block.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"

namespace iso::observation {

namespace image_point_detail {
/// N = R^T (X - X0) in c (R = m_from_c row-major) and the cause of `st` with the depth -N_z. Cold.
[[gnu::cold]] inline core::Status with_depth(core::Status st, const double* n) {
  if (st.ok()) return st;
  return core::Status(st.code(), st.message() + " (depth of the point in front of the camera " +
                                     core::to_text(-n[2]) + " m; N in the camera frame c (" + core::to_text(n[0]) +
                                     ", " + core::to_text(n[1]) + ", " + core::to_text(n[2]) + ") m)");
}
inline void point_in_c(const double* x0, const double* w, const double* point, double* n) {
  double R[9];
  lie::so3_exp(w, R);
  const double d[3] = {point[0] - x0[0], point[1] - x0[1], point[2] - x0[2]};
  for (int i = 0; i < 3; ++i) n[i] = R[i] * d[0] + R[3 + i] * d[1] + R[6 + i] * d[2];
}
/// d r / d w (2x3, ambient angle-axis) = d r / d e (2x3, right perturbation R exp([e]x)) Jr(w).
inline void times_right_jacobian(const double* d_r_d_e, const double* w, double* d_r_d_w) {
  double jr[9];
  lie::so3_right_jacobian(w, jr);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      d_r_d_w[3 * i + j] = d_r_d_e[3 * i] * jr[j] + d_r_d_e[3 * i + 1] * jr[3 + j] + d_r_d_e[3 * i + 2] * jr[6 + j];
}
}  // namespace image_point_detail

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
    if (d_r_d_w != nullptr) image_point_detail::times_right_jacobian(d_rot, w, d_r_d_w);
    return ok;
  }

  /// The kernel's cause (point behind the camera, on the camera plane) with the depth; ok when it
  /// finds none. parameters: X0, w, X, io. Cold.
  [[gnu::cold]] core::Status why_not_evaluable(const double* const* parameters) const {
    const double *x0 = parameters[0], *w = parameters[1], *point = parameters[2], *io = parameters[3];
    double R[9], r[2], n[3];
    lie::so3_exp(w, R);
    image_point_detail::point_in_c(x0, w, point, n);
    return image_point_detail::with_depth(camera::CollinearityBrown::residual(R, x0, point, io, measured_mm.data(), r), n);
  }
};

/// The thesis observation of a camera calibrated in Australis' terms (see file comment).
struct ImagePointAustralis {
  static constexpr int kNumResiduals = 2;
  static constexpr int kNumIo = 8;  ///< c, x0, y0, K1, K2, K3, P1, P2 (Australis sign and order)
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<kNumIo>>;

  std::array<double, 2> measured_mm{};  ///< image coordinates in c' (mm, x right, y up)

  /// Thesis io of an Australis io: (c, x0, y0, -K1, -K2, -K3, -P2, -P1).
  template <class T>
  static void to_thesis_io(const T* io, T* thesis) {
    thesis[0] = io[0];
    thesis[1] = io[1];
    thesis[2] = io[2];
    thesis[3] = -io[3];
    thesis[4] = -io[4];
    thesis[5] = -io[5];
    thesis[6] = -io[7];
    thesis[7] = -io[6];
  }

  template <class T>
  bool operator()(const T* x0, const T* w, const T* point, const T* io, T* r) const {
    T R[9];
    lie::so3_exp(w, R);
    T th[8];
    to_thesis_io(io, th);
    const T m[2] = {T(measured_mm[0]), T(measured_mm[1])};
    return camera::CollinearityBrown::residual(R, x0, point, th, m, r).ok();
  }

  /// Jacobians as `ImagePointBrown::evaluate`; d/dio in Australis' parameters (2 x 8, row-major).
  bool evaluate(const double* x0, const double* w, const double* point, const double* io, double* r,
                double* d_r_d_x0, double* d_r_d_w, double* d_r_d_point, double* d_r_d_io) const {
    double th[8];
    to_thesis_io(io, th);
    ImagePointBrown b;
    b.measured_mm = measured_mm;
    double jt[16];
    const bool ok = b.evaluate(x0, w, point, th, r, d_r_d_x0, d_r_d_w, d_r_d_point, d_r_d_io != nullptr ? jt : nullptr);
    if (d_r_d_io != nullptr)
      for (int i = 0; i < 2; ++i) {  // d/dio_A = d/dth * dth/dio_A: a signed permutation
        const double* t = jt + 8 * i;
        double* a = d_r_d_io + 8 * i;
        a[0] = t[0];
        a[1] = t[1];
        a[2] = t[2];
        a[3] = -t[3];
        a[4] = -t[4];
        a[5] = -t[5];
        a[6] = -t[7];
        a[7] = -t[6];
      }
    return ok;
  }
};

/// Generic image point for a camera model `Model` (see file comment).
template <class Model>
struct ImagePoint {
  static_assert(Model::kIn == 3 && Model::kOut == 2, "ImagePoint needs a 3D -> 2D camera model");
  static_assert(camera::kHasAxes<Model>,
                "ImagePoint: the camera model must declare its camera axes (Model::kAxes, camera/stage.hpp)");
  static constexpr int kNumResiduals = 2;
  static constexpr int kNumParams = Model::kNumParams;
  /// true: the model's frame is c rotated 180 deg about x (F = diag(1, -1, -1)).
  static constexpr bool kFlip = Model::kAxes == camera::CameraAxes::kComputerVision;
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<kNumParams>>;

  Model model{};
  std::array<double, 2> measured{};  ///< in the model's output units (pixels for the usual chains)

  template <class T>
  bool operator()(const T* x0, const T* w, const T* point, const T* params, T* r) const {
    const T d[3] = {point[0] - x0[0], point[1] - x0[1], point[2] - x0[2]};
    const T wi[3] = {-w[0], -w[1], -w[2]};  // c_from_m
    T n[3];
    lie::so3_rotate(wi, d, n);
    if constexpr (kFlip) {
      n[1] = -n[1];
      n[2] = -n[2];
    }
    T out[2];
    if (!model.project(n, params, out).ok()) return false;
    r[0] = out[0] - T(measured[0]);
    r[1] = out[1] - T(measured[1]);
    return true;
  }

  /// Residual and Jacobians (row-major, 2 x block size; any may be nullptr), see the file comment.
  bool evaluate(const double* x0, const double* w, const double* point, const double* params, double* r,
                double* d_r_d_x0, double* d_r_d_w, double* d_r_d_point, double* d_r_d_params) const {
    double R[9];  // R_c^m, row-major
    lie::so3_exp(w, R);
    const double d[3] = {point[0] - x0[0], point[1] - x0[1], point[2] - x0[2]};
    double n[3];  // N = R^T d in c
    for (int i = 0; i < 3; ++i) n[i] = R[i] * d[0] + R[3 + i] * d[1] + R[6 + i] * d[2];
    const double f1 = kFlip ? -1.0 : 1.0;  // F = diag(1, f1, f1)
    const double nm[3] = {n[0], f1 * n[1], f1 * n[2]};
    double out[2];
    double ji[6];  // d out / d (F N), 2 x 3
    const bool want_geo = d_r_d_x0 != nullptr || d_r_d_w != nullptr || d_r_d_point != nullptr;
    core::Status st;
    if (d_r_d_params != nullptr) {
      if constexpr (kNumParams > 0) st = model.project(nm, params, out, ji, d_r_d_params);
      else st = model.project(nm, params, out, ji);
    } else if (want_geo) {
      st = model.project(nm, params, out, ji);
    } else {
      st = model.project(nm, params, out);
    }
    if (!st.ok()) return false;
    r[0] = out[0] - measured[0];
    r[1] = out[1] - measured[1];
    if (!want_geo) return true;
    double jn[6];  // d out / d N = J_in F
    for (int i = 0; i < 2; ++i) {
      jn[3 * i] = ji[3 * i];
      jn[3 * i + 1] = f1 * ji[3 * i + 1];
      jn[3 * i + 2] = f1 * ji[3 * i + 2];
    }
    if (d_r_d_point != nullptr || d_r_d_x0 != nullptr) {
      double jp[6];  // J_N R^T: (R^T)_{kj} = R_{jk}
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) jp[3 * i + j] = jn[3 * i] * R[3 * j] + jn[3 * i + 1] * R[3 * j + 1] + jn[3 * i + 2] * R[3 * j + 2];
      for (int k = 0; k < 6; ++k) {
        if (d_r_d_point != nullptr) d_r_d_point[k] = jp[k];
        if (d_r_d_x0 != nullptr) d_r_d_x0[k] = -jp[k];
      }
    }
    if (d_r_d_w != nullptr) {
      // right perturbation R exp([e]x): N(e) = exp(-[e]x) N = N + [N]x e; then d e / d w = Jr(w)
      const double sk[9] = {0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0};
      double je[6];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) je[3 * i + j] = jn[3 * i] * sk[j] + jn[3 * i + 1] * sk[3 + j] + jn[3 * i + 2] * sk[6 + j];
      image_point_detail::times_right_jacobian(je, w, d_r_d_w);
    }
    return true;
  }

  /// The camera model's cause (Model::project's status: point behind the camera, outside the
  /// model's or its distortion's domain, with the value) and the depth; ok when it finds none.
  /// parameters: X0, w, X, camera parameters. Cold.
  [[gnu::cold]] core::Status why_not_evaluable(const double* const* parameters) const {
    double n[3];
    image_point_detail::point_in_c(parameters[0], parameters[1], parameters[2], n);
    const double nm[3] = {n[0], kFlip ? -n[1] : n[1], kFlip ? -n[2] : n[2]};
    double out[2];
    return image_point_detail::with_depth(model.project(nm, parameters[3], out), n);
  }
};

}  // namespace iso::observation
