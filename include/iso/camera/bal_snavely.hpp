#pragma once
/// \file
/// `BalSnavely`: the complete BAL / Bundler camera with its pose, so that BAL problems
/// (grail.cs.washington.edu/projects/bal) can be read and evaluated unchanged.
///
/// Camera block (9): w (angle-axis, 3, rad), t (3), f [px], k1, k2. World point X (3).
///   P = R(w) X + t            (world -> camera, R(w) = exp([w]x), Rodrigues)
///   pixel = projection::Bal(P; f, k1, k2) = f (1 + k1 r2 + k2 r2^2) p,  p = -(P_x, P_y) / P_z.
/// Residual of an observation (u, v): pixel - (u, v) (Ceres' SnavelyReprojectionError).
/// The rotation is implemented locally (module camera does not depend on lie); its Jacobian w.r.t. w
/// is the additive one of the angle-axis vector, -[R X]x J_l(w), matching BAL's parametrisation
/// (core::ManifoldKind::kSE3AngleAxis updates w additively in Euclidean solvers; a solver working on
/// the SO(3) manifold composes this with its own plus-Jacobian).

#include "iso/camera/detail/angle_axis.hpp"
#include "iso/camera/projection/bal.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera {

struct BalSnavely {
  static constexpr int kNumCameraParams = 9;
  static constexpr int kNumResiduals = 2;
  static constexpr std::array<std::string_view, 9> kCameraParamNames{"w1", "w2", "w3", "t1", "t2", "t3", "f", "k1", "k2"};

  /// camera (9) + point_in_world (3) -> pixels (2).
  /// d_px_d_camera: 2x9 row-major; d_px_d_point: 2x3 row-major. Status as projection::Bal
  /// (out_of_domain for a point behind the camera, pixels still written).
  template <class T, class JCam = core::NoJac, class JPt = core::NoJac>
  static core::Status project(const T* camera, const T* point_in_world, T* px, JCam d_px_d_camera = {},
                              JPt d_px_d_point = {}) {
    constexpr bool kWantCam = core::kWantsJacobian<JCam>;
    constexpr bool kWantPt = core::kWantsJacobian<JPt>;
    T p[3];
    if constexpr (kWantCam || kWantPt) {
      T dp_dw[9], dp_dx[9], dpx_dp[6]{}, dpx_dk[6]{};
      detail::angle_axis_rotate(camera, point_in_world, p, dp_dw, dp_dx);
      for (int i = 0; i < 3; ++i) p[i] = p[i] + camera[3 + i];
      core::Status s = projection::Bal::project(p, camera + 6, px, dpx_dp, dpx_dk);
      if constexpr (kWantCam) {
        if (d_px_d_camera != nullptr) {
          detail::mat_mul_fixed<2, 3, 3, 3, 9>(dpx_dp, dp_dw, d_px_d_camera);
          detail::copy_block<2, 3, 3, 9>(dpx_dp, d_px_d_camera + 3);
          detail::copy_block<2, 3, 3, 9>(dpx_dk, d_px_d_camera + 6);
        }
      }
      if constexpr (kWantPt) {
        if (d_px_d_point != nullptr) detail::mat_mul_fixed<2, 3, 3>(dpx_dp, dp_dx, d_px_d_point);
      }
      return s;
    } else {
      (void)d_px_d_camera;
      (void)d_px_d_point;
      detail::angle_axis_rotate(camera, point_in_world, p);
      for (int i = 0; i < 3; ++i) p[i] = p[i] + camera[3 + i];
      return projection::Bal::project(p, camera + 6, px);
    }
  }

  /// Residual pixel(camera, point) - observed (2), with the same Jacobians as project.
  template <class T, class JCam = core::NoJac, class JPt = core::NoJac>
  static core::Status residual(const T* camera, const T* point_in_world, const T* observed_px, T* residual,
                               JCam d_r_d_camera = {}, JPt d_r_d_point = {}) {
    core::Status s = project(camera, point_in_world, residual, d_r_d_camera, d_r_d_point);
    residual[0] = residual[0] - observed_px[0];
    residual[1] = residual[1] - observed_px[1];
    return s;
  }
};

}  // namespace iso::camera
