#pragma once
/// \file
/// SE(3) kernels on raw pointers, templated on the scalar T.
///
/// A pose is stored as 6 numbers (w, t): rotation vector w (angle-axis, see so3.hpp) and translation
/// t, meaning the rigid motion x_in_a = R(w) x_in_b + t for a pose `a_from_b`. This is the storage of
/// `core::ManifoldKind::kSE3AngleAxis` and of BAL cameras (camera_from_world, see bal.hpp).
///
/// Two different "tangent" notions are provided and must not be mixed:
/// - The group exponential se3_exp/se3_log with twist ξ = (φ, ρ) (rotation part first, matching the
///   storage order): R = exp([φ]x), t = V(φ) ρ, V = I + (1 - cos θ)/θ² [φ]x + (θ - sin θ)/θ³ [φ]x².
/// - The solver's manifold se3_plus/se3_minus: rotation and translation updated independently,
///   R <- R exp([δ_r]x) (right), t <- t + δ_t, exactly as kSE3AngleAxis prescribes.

#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/lie/so3.hpp"

namespace iso::lie {

/// Apply a pose: out = R(w) p + t (out may alias p).
/// Jacobians (row-major): d_out_d_pose 3x6 with respect to the stored (w, t) = [d(Rp)/dw | I];
/// d_out_d_p 3x3 = R(w).
template <class T, class JX = core::NoJac, class JP = core::NoJac>
void se3_act(const T* pose, const T* p, T* out, JX d_out_d_pose = {}, JP d_out_d_p = {}) {
  T q[3];
  if constexpr (detail::kJacobianArg<JX>) {
    if (core::wants(d_out_d_pose)) {
      T Jw[9];
      so3_rotate(pose, p, q, Jw, d_out_d_p);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          d_out_d_pose[6 * i + j] = Jw[3 * i + j];
          d_out_d_pose[6 * i + 3 + j] = T(i == j ? 1 : 0);
        }
      for (int i = 0; i < 3; ++i) out[i] = q[i] + pose[3 + i];
      return;
    }
  }
  so3_rotate(pose, p, q, core::NoJac{}, d_out_d_p);
  for (int i = 0; i < 3; ++i) out[i] = q[i] + pose[3 + i];
}

/// Composition a_from_c = a_from_b ∘ b_from_c: R = R_ab R_bc, t = R_ab t_bc + t_ab.
/// out may alias either input.
template <class T>
void se3_compose(const T* a_from_b, const T* b_from_c, T* a_from_c) {
  T t[3], w[3];
  so3_rotate(a_from_b, b_from_c + 3, t);
  so3_compose(a_from_b, b_from_c, w);
  for (int i = 0; i < 3; ++i) {
    a_from_c[3 + i] = t[i] + a_from_b[3 + i];
    a_from_c[i] = w[i];
  }
}

/// Inverse b_from_a of a_from_b: R' = Rᵀ, t' = -Rᵀ t. out may alias the input.
template <class T>
void se3_inverse(const T* a_from_b, T* b_from_a) {
  const T wi[3] = {-a_from_b[0], -a_from_b[1], -a_from_b[2]};
  T t[3];
  so3_rotate(wi, a_from_b + 3, t);
  for (int i = 0; i < 3; ++i) {
    b_from_a[i] = wi[i];
    b_from_a[3 + i] = -t[i];
  }
}

/// Group exponential of the twist ξ = (φ, ρ): pose = (φ, V(φ) ρ). V(φ) = Jr(-φ) (left Jacobian).
template <class T>
void se3_exp(const T* xi, T* pose) {
  const T mphi[3] = {-xi[0], -xi[1], -xi[2]};
  T V[9];
  so3_right_jacobian(mphi, V);
  const T r0 = xi[3], r1 = xi[4], r2 = xi[5];
  for (int i = 0; i < 3; ++i) pose[3 + i] = V[3 * i] * r0 + V[3 * i + 1] * r1 + V[3 * i + 2] * r2;
  for (int i = 0; i < 3; ++i) pose[i] = xi[i];
}

/// Group logarithm: ξ = (φ, V(φ)⁻¹ t) with φ = log(R(w)) in the principal range |φ| <= π.
template <class T>
void se3_log(const T* pose, T* xi) {
  T R[9], phi[3];
  so3_exp(pose, R);
  so3_log(R, phi);
  const T mphi[3] = {-phi[0], -phi[1], -phi[2]};
  T Vi[9];
  so3_right_jacobian_inverse(mphi, Vi);
  const T t0 = pose[3], t1 = pose[4], t2 = pose[5];
  for (int i = 0; i < 3; ++i) xi[3 + i] = Vi[3 * i] * t0 + Vi[3 * i + 1] * t1 + Vi[3 * i + 2] * t2;
  for (int i = 0; i < 3; ++i) xi[i] = phi[i];
}

/// Manifold plus of kSE3AngleAxis: (w, t) ⊞ (δ_r, δ_t) = (so3_plus(w, δ_r), t + δ_t).
template <class T>
void se3_plus(const T* pose, const T* delta, T* out) {
  so3_plus(pose, delta, out);
  for (int i = 3; i < 6; ++i) out[i] = pose[i] + delta[i];
}

/// Manifold minus of kSE3AngleAxis: δ = (so3_minus(w1, w0), t1 - t0), so se3_plus(p0, δ) == p1.
template <class T>
void se3_minus(const T* pose1, const T* pose0, T* delta) {
  so3_minus(pose1, pose0, delta);
  for (int i = 3; i < 6; ++i) delta[i] = pose1[i] - pose0[i];
}

/// d se3_plus(pose, δ)/dδ at δ = 0 (6x6, row-major) = blockdiag(Jr⁻¹(w), I). Valid for |w| < π.
template <class T>
void se3_plus_jacobian(const T* pose, T* d_plus_d_delta) {
  T J[9];
  so3_plus_jacobian(pose, J);
  core::set_zero<6, 6>(d_plus_d_delta);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) d_plus_d_delta[6 * i + j] = J[3 * i + j];
    d_plus_d_delta[6 * (3 + i) + 3 + i] = T(1);
  }
}

}  // namespace iso::lie
