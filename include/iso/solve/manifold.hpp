#pragma once
/// \file
/// Manifold operations of the parameter-block kinds of `core::ManifoldKind`, at run time (the solver
/// stores one `core::BlockInfo` per block). Conventions are those of `core::ManifoldKind`:
/// - kEuclidean: x ⊞ δ = x + δ.
/// - kSO3 (angle-axis w): R(w ⊞ δ) = R(w) exp([δ]x) (right / body-frame perturbation, `lie::so3_plus`).
/// - kUnitQuaternion (w, x, y, z): q ⊞ δ = q ⊗ exp(δ/2), exp(δ/2) = (cos(|δ|/2), sin(|δ|/2) δ/|δ|).
/// - kSE3AngleAxis (w(3), t(3)): w ⊞ δ_r as kSO3, t + δ_t.
/// - kSphere: not supported by the iso backends (Status kUnsupported when a block is added).

#include <algorithm>
#include <cmath>

#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"

namespace iso::solve {

/// True when the iso backends can optimise a block of this kind.
constexpr bool manifold_supported(core::ManifoldKind kind) noexcept { return kind != core::ManifoldKind::kSphere; }

/// out = x ⊞ delta (out may not alias delta; it may alias x). `info.tangent_size` entries in delta.
inline void manifold_plus(const core::BlockInfo& info, const double* x, const double* delta, double* out) {
  using core::ManifoldKind;
  switch (info.kind) {
    case ManifoldKind::kSO3:
      lie::so3_plus(x, delta, out);
      return;
    case ManifoldKind::kSE3AngleAxis:
      lie::so3_plus(x, delta, out);
      for (int i = 3; i < 6; ++i) out[i] = x[i] + delta[i];
      return;
    case ManifoldKind::kUnitQuaternion: {
      const double n = std::sqrt(delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2]);
      double dq[4];
      if (n < 1e-12) {
        dq[0] = 1.0;
        dq[1] = 0.5 * delta[0];
        dq[2] = 0.5 * delta[1];
        dq[3] = 0.5 * delta[2];
      } else {
        const double s = std::sin(0.5 * n) / n;
        dq[0] = std::cos(0.5 * n);
        dq[1] = s * delta[0];
        dq[2] = s * delta[1];
        dq[3] = s * delta[2];
      }
      double q[4];
      lie::quaternion_product(x, dq, q);
      const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      for (int i = 0; i < 4; ++i) out[i] = q[i] / qn;
      return;
    }
    case ManifoldKind::kEuclidean:
    case ManifoldKind::kSphere:
    default:
      for (int i = 0; i < info.size; ++i) out[i] = x[i] + delta[i];
      return;
  }
}

/// d(x ⊞ δ)/dδ at δ = 0: `info.size` x `info.tangent_size`, row-major.
/// kSO3: Jr⁻¹(w) (valid for |w| < π); kUnitQuaternion: ½ [-x -y -z; w -z y; z w -x; -y x w].
inline void manifold_plus_jacobian(const core::BlockInfo& info, const double* x, double* d_plus_d_delta) {
  using core::ManifoldKind;
  const int n = info.size, t = info.tangent_size;
  for (int i = 0; i < n * t; ++i) d_plus_d_delta[i] = 0.0;
  switch (info.kind) {
    case ManifoldKind::kSO3:
      lie::so3_plus_jacobian(x, d_plus_d_delta);
      return;
    case ManifoldKind::kSE3AngleAxis: {
      double J[9];
      lie::so3_plus_jacobian(x, J);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) d_plus_d_delta[r * 6 + c] = J[3 * r + c];
      for (int r = 3; r < 6; ++r) d_plus_d_delta[r * 6 + r] = 1.0;
      return;
    }
    case ManifoldKind::kUnitQuaternion: {
      const double w = x[0], a = x[1], b = x[2], c = x[3];
      const double J[12] = {-a, -b, -c, w, -c, b, c, w, -a, -b, a, w};
      for (int i = 0; i < 12; ++i) d_plus_d_delta[i] = 0.5 * J[i];
      return;
    }
    case ManifoldKind::kEuclidean:
    case ManifoldKind::kSphere:
    default:
      for (int i = 0; i < std::min(n, t); ++i) d_plus_d_delta[i * t + i] = 1.0;
      return;
  }
}

/// delta = x1 ⊟ x0, so that x0 ⊞ delta == x1 (`info.tangent_size` entries).
inline void manifold_minus(const core::BlockInfo& info, const double* x1, const double* x0, double* delta) {
  using core::ManifoldKind;
  switch (info.kind) {
    case ManifoldKind::kSO3:
      lie::so3_minus(x1, x0, delta);
      return;
    case ManifoldKind::kSE3AngleAxis:
      lie::so3_minus(x1, x0, delta);
      for (int i = 3; i < 6; ++i) delta[i] = x1[i] - x0[i];
      return;
    case ManifoldKind::kUnitQuaternion: {
      double q0c[4], dq[4];
      lie::quaternion_conjugate(x0, q0c);
      lie::quaternion_product(q0c, x1, dq);
      if (dq[0] < 0)
        for (double& e : dq) e = -e;
      lie::quaternion_to_angle_axis(dq, delta);
      return;
    }
    case ManifoldKind::kEuclidean:
    case ManifoldKind::kSphere:
    default:
      for (int i = 0; i < info.size; ++i) delta[i] = x1[i] - x0[i];
      return;
  }
}

}  // namespace iso::solve
