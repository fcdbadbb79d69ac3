#pragma once
/// \file
/// SO(3) kernels on raw pointers, templated on the scalar T (float, double, ceres::Jet).
///
/// Conventions (binding for every module):
/// - A rotation is stored as a rotation vector (angle-axis) w in R^3: θ = |w| in rad, axis n = w/θ,
///   R(w) = exp([w]x) (active rotation of points: p' = R p, right-handed, counter-clockwise about n).
/// - 3x3 matrices are row-major, R[3*row + col]; Jacobians d_out_d_in are row-major, rows = outputs.
/// - The manifold `core::ManifoldKind::kSO3` is perturbed on the right (local / body frame):
///   plus(w, δ) = log(exp(w) exp(δ)).
/// - log returns |w| in [0, π]; every kernel is safe near θ = 0 (Taylor series, exact derivatives for
///   Jet) and near θ = π (log via Shepperd's quaternion extraction).

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/lie/quaternion.hpp"

namespace iso::lie {

template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

namespace detail {
// A Jacobian argument that is really requested: a pointer, not NoJac and not a bare nullptr literal.
template <class J>
inline constexpr bool kJacobianArg = core::kWantsJacobian<J> && !std::is_null_pointer_v<std::decay_t<J>>;

// θ² below which the Taylor series are used (θ < 1e-3: truncation error < 1e-19 relative).
inline constexpr double kSo3SmallTheta2 = 1e-6;

// a = sin θ / θ, b = (1 - cos θ)/θ², c = cos θ, by half-angle identities (two trig calls, no
// cancellation): sin θ = 2 s c_h, 1 - cos θ = 2 s², s = sin(θ/2), c_h = cos(θ/2).
template <class T>
void rodrigues_coefficients(const T& theta2, T& a, T& b, T& c) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (core::value_of(theta2) > kSo3SmallTheta2) {
    const T theta = sqrt(theta2);
    const T half = theta * T(0.5);
    const T sh = sin(half), ch = cos(half);
    a = T(2) * sh * ch / theta;
    b = T(2) * sh * sh / theta2;
    c = T(1) - T(2) * sh * sh;
  } else {
    a = T(1) - theta2 / T(6) + theta2 * theta2 / T(120);
    b = T(0.5) - theta2 / T(24) + theta2 * theta2 / T(720);
    c = T(1) - theta2 / T(2) + theta2 * theta2 / T(24);
  }
}

// Third coefficient of the right Jacobian, (θ - sin θ)/θ³ = (1 - a)/θ², from a = sin θ/θ.
template <class T>
T right_jacobian_c(const T& theta2, const T& a) {
  if (core::value_of(theta2) > kSo3SmallTheta2) return (T(1) - a) / theta2;
  return T(1) / T(6) - theta2 / T(120) + theta2 * theta2 / T(5040);
}

// R = A + B [w]x + C [w]x² given scalar coefficients (row-major). [w]x² = w wᵀ - θ² I.
template <class T>
void so3_poly(const T* w, const T& theta2, const T& alpha, const T& beta, const T& gamma, T* M) {
  const T diag = alpha - gamma * theta2;
  M[0] = diag + gamma * w[0] * w[0];
  M[4] = diag + gamma * w[1] * w[1];
  M[8] = diag + gamma * w[2] * w[2];
  const T xy = gamma * w[0] * w[1], xz = gamma * w[0] * w[2], yz = gamma * w[1] * w[2];
  M[1] = xy - beta * w[2];
  M[3] = xy + beta * w[2];
  M[2] = xz + beta * w[1];
  M[6] = xz - beta * w[1];
  M[5] = yz - beta * w[0];
  M[7] = yz + beta * w[0];
}
}  // namespace detail

/// Skew-symmetric matrix S = [v]x (row-major) with S p = v x p.
template <class T>
void skew(const T* v, T* S) {
  S[0] = T(0);
  S[1] = -v[2];
  S[2] = v[1];
  S[3] = v[2];
  S[4] = T(0);
  S[5] = -v[0];
  S[6] = -v[1];
  S[7] = v[0];
  S[8] = T(0);
}

/// Exponential map (Rodrigues): R = I + sin θ/θ [w]x + (1 - cos θ)/θ² [w]x², θ = |w|.
/// Any w in R^3; Taylor series for θ < 1e-3.
template <class T>
void so3_exp(const T* w, T* R) {
  const T theta2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  T a, b, c;
  detail::rodrigues_coefficients(theta2, a, b, c);
  detail::so3_poly(w, theta2, T(1), a, b, R);
}

/// Logarithm map: w with R = exp([w]x), |w| in [0, π]. R must be a rotation matrix (orthonormal,
/// det +1; small deviations are tolerated and projected). At θ = π exactly, w and -w are the same
/// rotation; the sign is the one of Shepperd's pivot component (deterministic).
template <class T>
void so3_log(const T* R, T* w) {
  T q[4];
  rotation_to_quaternion(R, q);
  quaternion_to_angle_axis(q, w);
}

/// Rotate a point: out = R(w) p (out may not alias w; it may alias p). Same as Ceres'
/// AngleAxisRotatePoint. Jacobians (3x3, row-major, T* or NoJac/nullptr when not requested):
/// d_out_d_w = -R(w) [p]x Jr(w) (ambient angle-axis coordinates); d_out_d_p = R(w).
template <class T, class JW = core::NoJac, class JP = core::NoJac>
void so3_rotate(const T* w, const T* p, T* out, JW d_out_d_w = {}, JP d_out_d_p = {});

/// Right Jacobian: exp(w + d) ≈ exp(w) exp(Jr(w) d),
/// Jr = I - (1 - cos θ)/θ² [w]x + (θ - sin θ)/θ³ [w]x².
template <class T>
void so3_right_jacobian(const T* w, T* Jr) {
  const T theta2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  T a, b, c;
  detail::rodrigues_coefficients(theta2, a, b, c);
  detail::so3_poly(w, theta2, T(1), -b, detail::right_jacobian_c(theta2, a), Jr);
}

/// Inverse right Jacobian: Jr⁻¹ = I + ½[w]x + (1 - (θ/2) cot(θ/2))/θ² [w]x². Defined for θ < 2π.
template <class T>
void so3_right_jacobian_inverse(const T* w, T* Jr_inv) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  T d;
  if (core::value_of(theta2) > detail::kSo3SmallTheta2) {
    const T theta = sqrt(theta2);
    const T half = theta * T(0.5);
    d = (T(1) - half * cos(half) / sin(half)) / theta2;
  } else {
    d = T(1) / T(12) + theta2 / T(720) + theta2 * theta2 / T(30240);
  }
  detail::so3_poly(w, theta2, T(1), T(0.5), d, Jr_inv);
}

template <class T, class JW, class JP>
void so3_rotate(const T* w, const T* p, T* out, JW d_out_d_w, JP d_out_d_p) {
  const T theta2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  T a, b, c;
  detail::rodrigues_coefficients(theta2, a, b, c);
  const bool want_w = core::wants(d_out_d_w);
  const bool want_p = core::wants(d_out_d_p);
  if (want_w || want_p) {
    T R[9];
    detail::so3_poly(w, theta2, T(1), a, b, R);
    const T p0 = p[0], p1 = p[1], p2 = p[2];
    if constexpr (detail::kJacobianArg<JW>) {
      if (want_w) {
        // d_out_d_w = A Jr with A = -R [p]x (row i of A = p x r_i) and
        // Jr = I - b [w]x + cj [w]x², so row i of A Jr = a_i - b (a_i x w) + cj ((a_i x w) x w).
        const T cj = detail::right_jacobian_c(theta2, a);
        for (int i = 0; i < 3; ++i) {
          const T* r = R + 3 * i;
          const T a0 = p1 * r[2] - p2 * r[1], a1 = p2 * r[0] - p0 * r[2], a2 = p0 * r[1] - p1 * r[0];
          const T u0 = a1 * w[2] - a2 * w[1], u1 = a2 * w[0] - a0 * w[2], u2 = a0 * w[1] - a1 * w[0];
          const T v0 = u1 * w[2] - u2 * w[1], v1 = u2 * w[0] - u0 * w[2], v2 = u0 * w[1] - u1 * w[0];
          d_out_d_w[3 * i] = a0 - b * u0 + cj * v0;
          d_out_d_w[3 * i + 1] = a1 - b * u1 + cj * v1;
          d_out_d_w[3 * i + 2] = a2 - b * u2 + cj * v2;
        }
      }
    }
    if constexpr (detail::kJacobianArg<JP>) {
      if (want_p)
        for (int i = 0; i < 9; ++i) d_out_d_p[i] = R[i];
    }
    out[0] = R[0] * p0 + R[1] * p1 + R[2] * p2;
    out[1] = R[3] * p0 + R[4] * p1 + R[5] * p2;
    out[2] = R[6] * p0 + R[7] * p1 + R[8] * p2;
    return;
  }
  // out = p + a (w x p) + b (w x (w x p))
  const T cx = w[1] * p[2] - w[2] * p[1];
  const T cy = w[2] * p[0] - w[0] * p[2];
  const T cz = w[0] * p[1] - w[1] * p[0];
  const T ccx = w[1] * cz - w[2] * cy;
  const T ccy = w[2] * cx - w[0] * cz;
  const T ccz = w[0] * cy - w[1] * cx;
  out[0] = p[0] + a * cx + b * ccx;
  out[1] = p[1] + a * cy + b * ccy;
  out[2] = p[2] + a * cz + b * ccz;
}

/// Composition: R(out) = R(w1) R(w2), |out| in [0, π]. out may alias w1 or w2.
template <class T>
void so3_compose(const T* w1, const T* w2, T* out) {
  T q1[4], q2[4], q[4];
  angle_axis_to_quaternion(w1, q1);
  angle_axis_to_quaternion(w2, q2);
  quaternion_product(q1, q2, q);
  quaternion_to_angle_axis(q, out);
}

/// Inverse: R(out) = R(w)ᵀ, i.e. out = -w.
template <class T>
void so3_inverse(const T* w, T* out) {
  out[0] = -w[0];
  out[1] = -w[1];
  out[2] = -w[2];
}

/// Manifold plus (right / local perturbation): R(out) = R(w) exp([δ]x), |out| in [0, π].
template <class T>
void so3_plus(const T* w, const T* delta, T* out) {
  so3_compose(w, delta, out);
}

/// Manifold minus: δ = log(R(w0)ᵀ R(w1)), so that so3_plus(w0, δ) == w1 (as rotations; as vectors
/// when |w1| <= π). |δ| in [0, π].
template <class T>
void so3_minus(const T* w1, const T* w0, T* delta) {
  T q0[4], q1[4], q0c[4], q[4];
  angle_axis_to_quaternion(w0, q0);
  angle_axis_to_quaternion(w1, q1);
  quaternion_conjugate(q0, q0c);
  quaternion_product(q0c, q1, q);
  quaternion_to_angle_axis(q, delta);
}

/// d so3_plus(w, δ)/dδ at δ = 0 (3x3, row-major) = Jr⁻¹(w). Valid for |w| < π (the result of plus is
/// the principal log, so the Jacobian of the stored vector is the one of the unwrapped branch).
template <class T>
void so3_plus_jacobian(const T* w, T* d_plus_d_delta) {
  so3_right_jacobian_inverse(w, d_plus_d_delta);
}

/// d so3_minus(y, w)/dy at y = w (3x3, row-major) = Jr(w); the inverse of so3_plus_jacobian.
template <class T>
void so3_minus_jacobian(const T* w, T* d_minus_d_y) {
  so3_right_jacobian(w, d_minus_d_y);
}

/// Eigen convenience: R = exp([w]x) as a 3x3 Eigen matrix.
template <class T>
Mat3<T> rotation_from_angle_axis(const Vec3<T>& w) {
  T r[9];
  const T wa[3] = {w[0], w[1], w[2]};
  so3_exp(wa, r);
  Mat3<T> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = r[3 * i + j];
  return R;
}

/// Eigen convenience: w = log(R), |w| in [0, π].
template <class T>
Vec3<T> angle_axis_from_rotation(const Mat3<T>& R) {
  T r[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = R(i, j);
  T w[3];
  so3_log(r, w);
  return Vec3<T>(w[0], w[1], w[2]);
}

}  // namespace iso::lie
