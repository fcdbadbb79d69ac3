#pragma once
/// \file
/// Geodesic interpolation of rotations (slerp) and of poses.

#include "iso/lie/so3.hpp"

namespace iso::lie {

/// Geodesic interpolation: R(out) = R(w0) exp(s log(R(w0)ᵀ R(w1))), s in [0, 1] (extrapolates
/// outside). Follows the shorter arc (the relative angle is in [0, π]); constant angular rate in s.
/// Equivalent to quaternion slerp.
template <class T>
void so3_interpolate(const T* w0, const T* w1, const T& s, T* out) {
  T d[3];
  so3_minus(w1, w0, d);
  const T sd[3] = {s * d[0], s * d[1], s * d[2]};
  so3_plus(w0, sd, out);
}

/// Quaternion slerp between unit quaternions (w, x, y, z) along the shorter arc; same curve as
/// so3_interpolate. out may not alias q0 or q1.
template <class T>
void quaternion_slerp(const T* q0, const T* q1, const T& s, T* out) {
  T w0[3], w1[3], w[3];
  quaternion_to_angle_axis(q0, w0);
  quaternion_to_angle_axis(q1, w1);
  so3_interpolate(w0, w1, s, w);
  angle_axis_to_quaternion(w, out);
}

}  // namespace iso::lie
