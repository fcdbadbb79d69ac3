#pragma once
/// \file
/// Photogrammetric omega-phi-kappa angles (eq 4.2.2): R_c^m = Rx(omega) Ry(phi) Rz(kappa) with the
/// active elementary matrices of elementary.hpp. R_c^m rotates camera-frame vectors into the mapping
/// frame (camera c: x right, y up, z opposite to the viewing direction). Closed form (THESIS-NOTES §2;
/// the seed's Appendix B has a stray phi factor in r21, r31):
///
///     r11 =  cφ cκ             r12 = -cφ sκ             r13 =  sφ
///     r21 =  cω sκ + sω sφ cκ  r22 =  cω cκ - sω sφ sκ  r23 = -sω cφ
///     r31 =  sω sκ - cω sφ cκ  r32 =  sω cκ + cω sφ sκ  r33 =  cω cφ
///
/// Inverse (to_opk): φ = atan2(r13, hypot(r11, r12)) in [-π/2, π/2], ω = atan2(-r23, r33),
/// κ = atan2(-r12, r11), both in (-π, π]. Gimbal lock at φ = ±90° (cos φ < tol): only ω ± κ is
/// defined; the documented choice is ω = 0, κ = atan2(r21, r22) (see gimbal_lock.hpp).

#include <cmath>
#include <string>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/gimbal_lock.hpp"
#include "iso/lie/so3.hpp"

namespace iso::lie {

/// Omega-phi-kappa angles in radians (eq 4.2.2).
template <class T>
struct Opk {
  T omega;
  T phi;
  T kappa;
};

/// R_c^m = Rx(ω) Ry(φ) Rz(κ) (row-major, eq 4.2.2). Angles in rad.
template <class T>
void from_opk(const T& omega, const T& phi, const T& kappa, T* m_from_c) {
  using std::cos;
  using std::sin;
  const T co = cos(omega), so = sin(omega), cp = cos(phi), sp = sin(phi), ck = cos(kappa), sk = sin(kappa);
  T* r = m_from_c;
  r[0] = cp * ck;
  r[1] = -cp * sk;
  r[2] = sp;
  r[3] = co * sk + so * sp * ck;
  r[4] = co * ck - so * sp * sk;
  r[5] = -so * cp;
  r[6] = so * sk - co * sp * ck;
  r[7] = so * ck + co * sp * sk;
  r[8] = co * cp;
}

/// Eigen convenience: R_c^m from omega, phi, kappa (rad).
template <class T>
Mat3<T> from_opk(const T& omega, const T& phi, const T& kappa) {
  T r[9];
  from_opk(omega, phi, kappa, r);
  Mat3<T> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = r[3 * i + j];
  return R;
}

/// Angles of R_c^m (row-major rotation matrix). Returns invalid_argument for non-finite input; at the
/// gimbal lock (cos φ < tol) writes ω = 0, κ = atan2(r21, r22) and returns ok (kChooseZero) or
/// out_of_domain (kReportError). Round trip from_opk(to_opk(R)) == R holds everywhere.
template <class T>
core::Status to_opk(const T* m_from_c, Opk<T>* out, GimbalLock policy = GimbalLock::kChooseZero,
                    double tol = kGimbalLockTolerance) {
  using std::atan2;
  using std::sqrt;
  const T* r = m_from_c;
  for (int i = 0; i < 9; ++i)
    if (!core::is_finite(r[i]))
      return core::Status::invalid_argument("to_opk: rotation matrix element r[" + core::to_text(i) +
                                            "] is not finite");
  const T cphi2 = r[0] * r[0] + r[1] * r[1];
  if (core::value_of(cphi2) < tol * tol) {
    out->omega = T(0);
    out->phi = atan2(r[2], T(0));
    out->kappa = atan2(r[3], r[4]);
    if (policy == GimbalLock::kReportError)
      return core::Status::out_of_domain("to_opk: gimbal lock, phi = " +
                                         core::to_text(core::value_of(out->phi) * 180.0 / core::kPi<double>) +
                                         " deg (|cos phi| < " + core::to_text(tol) +
                                         "): omega and kappa are not separable; returned omega = 0");
    return core::Status();
  }
  out->phi = atan2(r[2], sqrt(cphi2));
  out->omega = atan2(-r[5], r[8]);
  out->kappa = atan2(-r[1], r[0]);
  return core::Status();
}

/// Jacobian J = ∂(ω, φ, κ)/∂d of the angles of R_c^m exp([d]x) at d = 0: the right perturbation d
/// (small rotation about the camera axes x, y, z; the tangent of iso's EO adjustment) mapped to
/// omega-phi-kappa increments. From R^T dR = [d]x for R = Rx(ω) Ry(φ) Rz(κ):
///
///     d = E [dω dφ dκ]^T,  E = | cφ cκ   sκ  0 |     J = E^-1 = | cκ/cφ      -sκ/cφ      0 |
///                              | -cφ sκ  cκ  0 |                | sκ          cκ         0 |
///                              | sφ      0   1 |                | -tφ cκ      tφ sκ      1 |
///
/// Use: Σ_opk = J Σ_d Jᵀ (sigmas of ω, φ, κ from a tangent covariance). Domain: cos φ != 0 (the
/// determinant of E is cos φ; at the gimbal lock the angles are not differentiable).
template <class T>
Mat3<T> opk_from_right_tangent_jacobian(const Opk<T>& a) {
  using std::cos;
  using std::sin;
  const T cp = cos(a.phi), tp = sin(a.phi) / cp, ck = cos(a.kappa), sk = sin(a.kappa);
  Mat3<T> J;
  J << ck / cp, -sk / cp, T(0), sk, ck, T(0), -tp * ck, tp * sk, T(1);
  return J;
}

}  // namespace iso::lie
