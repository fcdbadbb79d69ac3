#pragma once
/// \file
/// The BAL (Bundle Adjustment in the Large) / Ceres angle-axis convention, and its relation to the
/// photogrammetric exterior orientation.
///
/// BAL stores a camera as 9 numbers (w, t, f, k1, k2). The first six are a pose camera_from_world in
/// the storage of se3.hpp: x_c = R(w) X + t, where R(w) X is exactly Ceres' `AngleAxisRotatePoint(w, X)`
/// (active rotation by |w| rad about w/|w|, i.e. so3_rotate). The projection is
/// p = -(x_c, y_c)/z_c, p' = f (1 + k1 |p|² + k2 |p|⁴) p: the camera looks along -z with x right and
/// y up — the same axes as the photogrammetric camera frame c (THESIS-NOTES §1). Hence
///
///     R_c^m = R(w)ᵀ,   X0 = -R(w)ᵀ t        (EO: projection centre X0, rotation camera -> mapping)
///     w = -log(R_c^m),  t = -R(w) X0.
///
/// The BAL projection itself (focal length, radial terms) belongs to the camera module.

#include "iso/lie/se3.hpp"
#include "iso/lie/so3.hpp"

namespace iso::lie {

/// x_c = R(w) X + t for a BAL camera (first 6 numbers of the 9-parameter BAL camera block).
template <class T>
void bal_camera_from_world(const T* camera, const T* X, T* x_c) {
  se3_act(camera, X, x_c);
}

/// BAL camera pose (w, t) -> photogrammetric EO: rotation vector of R_c^m (= -w) and projection
/// centre X0 = -R(w)ᵀ t.
template <class T>
void eo_from_bal_pose(const T* camera, T* w_m_from_c, T* X0) {
  T world_from_camera[6];
  se3_inverse(camera, world_from_camera);
  for (int i = 0; i < 3; ++i) {
    w_m_from_c[i] = world_from_camera[i];
    X0[i] = world_from_camera[3 + i];
  }
}

/// Photogrammetric EO (rotation vector of R_c^m, projection centre X0) -> BAL pose (w, t).
template <class T>
void bal_pose_from_eo(const T* w_m_from_c, const T* X0, T* camera) {
  const T world_from_camera[6] = {w_m_from_c[0], w_m_from_c[1], w_m_from_c[2], X0[0], X0[1], X0[2]};
  se3_inverse(world_from_camera, camera);
}

}  // namespace iso::lie
