#pragma once
/// \file
/// Aerospace roll-pitch-yaw of the body frame b (x forward, y right, z down) with respect to the
/// local-level NED frame (eqs 2.6.1-2.6.2): R_l^b = Rx(r) Ry(p) Rz(y) with the passive elementary
/// matrices of eq 2.6.2, hence R_b^l = Rz_act(y) Ry_act(p) Rx_act(r) (THESIS-NOTES §2):
///
///     R_b^l = [cp cy   sp sr cy - sy cr   sp cr cy + sr sy
///              cp sy   sp sr sy + cr cy   sp cr sy - sr cy
///              -sp     sr cp              cp cr          ]
///
/// Yaw is the heading (clockwise from north seen from above), pitch is nose-up positive, roll is
/// right-wing-down positive. Inverse: p = atan2(-r31, hypot(r11, r21)) in [-π/2, π/2],
/// r = atan2(r32, r33), y = atan2(r21, r11), both in (-π, π]. Gimbal lock at p = ±90° (cos p < tol):
/// the documented choice is roll = 0, yaw = atan2(-r12, r22) (see gimbal_lock.hpp).

#include <cmath>
#include <string>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/gimbal_lock.hpp"
#include "iso/lie/so3.hpp"

namespace iso::lie {

/// Roll, pitch, yaw in radians of the body w.r.t. NED (eqs 2.6.1-2.6.2).
template <class T>
struct RpyNed {
  T roll;
  T pitch;
  T yaw;
};

/// R_b^l (body -> local-level NED, row-major) from roll, pitch, yaw (rad), eqs 2.6.1-2.6.2 transposed.
template <class T>
void from_rpy_ned(const T& roll, const T& pitch, const T& yaw, T* ned_from_body) {
  using std::cos;
  using std::sin;
  const T cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw);
  T* r = ned_from_body;
  r[0] = cp * cy;
  r[1] = sp * sr * cy - sy * cr;
  r[2] = sp * cr * cy + sr * sy;
  r[3] = cp * sy;
  r[4] = sp * sr * sy + cr * cy;
  r[5] = sp * cr * sy - sr * cy;
  r[6] = -sp;
  r[7] = sr * cp;
  r[8] = cp * cr;
}

/// Eigen convenience: R_b^l(NED) from roll, pitch, yaw (rad).
template <class T>
Mat3<T> from_rpy_ned(const T& roll, const T& pitch, const T& yaw) {
  T r[9];
  from_rpy_ned(roll, pitch, yaw, r);
  Mat3<T> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = r[3 * i + j];
  return R;
}

/// Roll, pitch, yaw of R_b^l(NED). invalid_argument for non-finite input; at the gimbal lock
/// (cos p < tol) writes roll = 0, yaw = atan2(-r12, r22) and returns ok (kChooseZero) or out_of_domain
/// (kReportError). from_rpy_ned(to_rpy_ned(R)) == R everywhere.
template <class T>
core::Status to_rpy_ned(const T* ned_from_body, RpyNed<T>* out, GimbalLock policy = GimbalLock::kChooseZero,
                        double tol = kGimbalLockTolerance) {
  using std::atan2;
  using std::sqrt;
  const T* r = ned_from_body;
  for (int i = 0; i < 9; ++i)
    if (!core::is_finite(r[i]))
      return core::Status::invalid_argument("to_rpy_ned: rotation matrix element r[" + core::to_text(i) +
                                            "] is not finite");
  const T cp2 = r[0] * r[0] + r[3] * r[3];
  if (core::value_of(cp2) < tol * tol) {
    out->roll = T(0);
    out->pitch = atan2(-r[6], T(0));
    out->yaw = atan2(-r[1], r[4]);
    if (policy == GimbalLock::kReportError)
      return core::Status::out_of_domain("to_rpy_ned: gimbal lock, pitch = " +
                                         core::to_text(core::value_of(out->pitch) * 180.0 / core::kPi<double>) +
                                         " deg (|cos pitch| < " + core::to_text(tol) +
                                         "): roll and yaw are not separable; returned roll = 0");
    return core::Status();
  }
  out->pitch = atan2(-r[6], sqrt(cp2));
  out->roll = atan2(r[7], r[8]);
  out->yaw = atan2(r[3], r[0]);
  return core::Status();
}

}  // namespace iso::lie
