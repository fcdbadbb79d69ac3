#pragma once
/// \file
/// Unit quaternions, storage (w, x, y, z), Hamilton convention (i*j = k), as
/// `core::ManifoldKind::kUnitQuaternion`. q and -q are the same rotation. The rotation matrix of a
/// unit quaternion is the active rotation p' = q p q* (row-major R[3*row+col]):
///
///     R = [1-2(y²+z²)   2(xy-wz)    2(xz+wy)
///          2(xy+wz)    1-2(x²+z²)   2(yz-wx)
///          2(xz-wy)     2(yz+wx)   1-2(x²+y²)]
///
/// Angle-axis w (|w| = angle theta in rad, axis n = w/theta): q = (cos(theta/2), sin(theta/2) n).

#include <cmath>

#include "iso/core/scalar_traits.hpp"

namespace iso::lie {

/// Hamilton product c = a * b (R(c) = R(a) R(b)). c may not alias a or b.
template <class T>
void quaternion_product(const T* a, const T* b, T* c) {
  c[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  c[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  c[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  c[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/// Conjugate (= inverse for unit q): (w, -x, -y, -z).
template <class T>
void quaternion_conjugate(const T* q, T* out) {
  out[0] = q[0];
  out[1] = -q[1];
  out[2] = -q[2];
  out[3] = -q[3];
}

/// Angle-axis -> unit quaternion, q = (cos(θ/2), sin(θ/2)/θ w). Taylor series for θ² < 1e-8
/// (exact derivatives at 0 for Jet).
template <class T>
void angle_axis_to_quaternion(const T* w, T* q) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  T k;  // sin(θ/2)/θ
  if (core::value_of(theta2) > 1e-8) {
    const T theta = sqrt(theta2);
    const T half = theta * T(0.5);
    k = sin(half) / theta;
    q[0] = cos(half);
  } else {
    k = T(0.5) - theta2 / T(48);
    q[0] = T(1) - theta2 / T(8);
  }
  q[1] = k * w[0];
  q[2] = k * w[1];
  q[3] = k * w[2];
}

/// Unit quaternion -> angle-axis with |w| in [0, π] (q and -q give the same w). θ = 2 atan2(|v|, |q_w|):
/// accurate near 0 and near π. q need not be normalised (only its direction is used).
template <class T>
void quaternion_to_angle_axis(const T* q, T* w) {
  using std::atan2;
  using std::sqrt;
  // Choose the sign with q_w >= 0 so that θ <= π.
  const T s = core::value_of(q[0]) < 0 ? T(-1) : T(1);
  const T qw = s * q[0];
  const T v0 = s * q[1], v1 = s * q[2], v2 = s * q[3];
  const T vn2 = v0 * v0 + v1 * v1 + v2 * v2;
  T k;  // w = k v
  if (core::value_of(vn2) < 1e-8 * core::value_of(qw * qw)) {
    // θ/|v| = 2 atan(x)/x / q_w with x = |v|/q_w: 2/q_w (1 - x²/3 + x⁴/5).
    const T x2 = vn2 / (qw * qw);
    k = T(2) / qw * (T(1) - x2 / T(3) + x2 * x2 / T(5));
  } else {
    const T vn = sqrt(vn2);
    k = T(2) * atan2(vn, qw) / vn;
  }
  w[0] = k * v0;
  w[1] = k * v1;
  w[2] = k * v2;
}

/// Unit quaternion -> rotation matrix (row-major). q is assumed normalised.
template <class T>
void quaternion_to_rotation(const T* q, T* R) {
  const T w = q[0], x = q[1], y = q[2], z = q[3];
  R[0] = T(1) - T(2) * (y * y + z * z);
  R[1] = T(2) * (x * y - w * z);
  R[2] = T(2) * (x * z + w * y);
  R[3] = T(2) * (x * y + w * z);
  R[4] = T(1) - T(2) * (x * x + z * z);
  R[5] = T(2) * (y * z - w * x);
  R[6] = T(2) * (x * z - w * y);
  R[7] = T(2) * (y * z + w * x);
  R[8] = T(1) - T(2) * (x * x + y * y);
}

/// Rotation matrix (row-major, orthonormal, det +1) -> unit quaternion with q_w >= 0, by Shepperd's
/// method (the largest of 1+tr, 1+2R_ii-tr is the pivot, so it is accurate for every angle).
template <class T>
void rotation_to_quaternion(const T* R, T* q) {
  using std::sqrt;
  const T tr = R[0] + R[4] + R[8];
  const auto vt = core::value_of(tr);
  const auto v0 = core::value_of(R[0]), v4 = core::value_of(R[4]), v8 = core::value_of(R[8]);
  if (vt >= v0 && vt >= v4 && vt >= v8) {
    const T r = sqrt(T(1) + tr);
    const T s = T(0.5) / r;
    q[0] = T(0.5) * r;
    q[1] = (R[7] - R[5]) * s;
    q[2] = (R[2] - R[6]) * s;
    q[3] = (R[3] - R[1]) * s;
  } else if (v0 >= v4 && v0 >= v8) {
    const T r = sqrt(T(1) + R[0] - R[4] - R[8]);
    const T s = T(0.5) / r;
    q[0] = (R[7] - R[5]) * s;
    q[1] = T(0.5) * r;
    q[2] = (R[1] + R[3]) * s;
    q[3] = (R[2] + R[6]) * s;
  } else if (v4 >= v8) {
    const T r = sqrt(T(1) - R[0] + R[4] - R[8]);
    const T s = T(0.5) / r;
    q[0] = (R[2] - R[6]) * s;
    q[1] = (R[1] + R[3]) * s;
    q[2] = T(0.5) * r;
    q[3] = (R[5] + R[7]) * s;
  } else {
    const T r = sqrt(T(1) - R[0] - R[4] + R[8]);
    const T s = T(0.5) / r;
    q[0] = (R[3] - R[1]) * s;
    q[1] = (R[2] + R[6]) * s;
    q[2] = (R[5] + R[7]) * s;
    q[3] = T(0.5) * r;
  }
  if (core::value_of(q[0]) < 0) {
    for (int i = 0; i < 4; ++i) q[i] = -q[i];
  }
}

/// Rotate a point by a unit quaternion: out = R(q) p. out may alias p.
template <class T>
void quaternion_rotate(const T* q, const T* p, T* out) {
  // t = 2 v x p; out = p + w t + v x t
  const T t0 = T(2) * (q[2] * p[2] - q[3] * p[1]);
  const T t1 = T(2) * (q[3] * p[0] - q[1] * p[2]);
  const T t2 = T(2) * (q[1] * p[1] - q[2] * p[0]);
  const T o0 = p[0] + q[0] * t0 + (q[2] * t2 - q[3] * t1);
  const T o1 = p[1] + q[0] * t1 + (q[3] * t0 - q[1] * t2);
  const T o2 = p[2] + q[0] * t2 + (q[1] * t1 - q[2] * t0);
  out[0] = o0;
  out[1] = o1;
  out[2] = o2;
}

/// Normalise a quaternion in place (no-op guard for the zero quaternion is the caller's business:
/// a zero input yields NaN).
template <class T>
void quaternion_normalize(T* q) {
  using std::sqrt;
  const T n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] = q[i] / n;
}

}  // namespace iso::lie
