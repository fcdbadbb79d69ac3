#pragma once
/// \file
/// Accelerometer levelling: initial roll and pitch from the mean specific force of a static IMU.
///
/// Conventions: body axes x forward, y right, z down; local level NED; R_b^l = Rz(y) Ry(p) Rx(r) as in
/// THESIS-NOTES §2. At rest the accelerometers measure the specific force f = -g, i.e. in NED
/// f^l = (0, 0, -g), hence f^b = (R_b^l)^T f^l = (g sin p, -g sin r cos p, -g cos r cos p):
/// a level IMU at rest measures f = (0, 0, -g) (z axis down), nose up (p > 0) gives f_x > 0, right
/// wing down (r > 0) gives f_y < 0. Therefore
///
///     roll = atan2(-f_y, -f_z),   pitch = atan2(f_x, sqrt(f_y^2 + f_z^2)),
///
/// valid for |pitch| < 90 deg; heading is not observable from gravity. A residual accelerometer bias
/// f_bias tilts the result by alpha = asin(f_bias / g), thesis eq (6.5.3) (`tilt_error_from_bias`).

#include <Eigen/Core>
#include <cmath>
#include <sstream>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::imu {

template <class T>
struct RollPitch {
  T roll = T(0);   ///< [rad], rotation about body x
  T pitch = T(0);  ///< [rad], rotation about body y, in [-pi/2, pi/2]
};

/// Roll and pitch [rad] from the mean static specific force f^b (any unit, m/s^2 usually).
/// Errors: non-finite components or |f| = 0.
template <class T>
core::Result<RollPitch<T>> level_roll_pitch(const Eigen::Matrix<T, 3, 1>& f) {
  using std::atan2;
  using std::sqrt;
  for (int i = 0; i < 3; ++i) {
    if (!core::is_finite(f(i))) {
      std::ostringstream os;
      os << "level_roll_pitch: specific force component " << i << " is not finite (value " << core::value_of(f(i)) << ")";
      return core::Status::invalid_argument(os.str());
    }
  }
  if (core::value_of(f(0)) == 0 && core::value_of(f(1)) == 0 && core::value_of(f(2)) == 0)
    return core::Status::invalid_argument("level_roll_pitch: zero specific force (free fall or no data): levelling needs gravity");
  RollPitch<T> rp;
  rp.roll = atan2(-f(1), -f(2));
  rp.pitch = atan2(f(0), sqrt(f(1) * f(1) + f(2) * f(2)));
  return rp;
}

/// Thesis eq (6.5.3): tilt error alpha = asin(f_bias / g) [rad] caused by an accelerometer bias
/// f_bias [m/s^2] in levelling; 28 mg gives 1.60 deg. Errors: g <= 0 or |f_bias| > g.
inline core::Result<double> tilt_error_from_bias(double f_bias_mps2, double g_mps2 = 9.80665) {
  if (!(g_mps2 > 0.0) || !std::isfinite(g_mps2)) {
    std::ostringstream os;
    os << "tilt_error_from_bias: gravity must be positive (value " << g_mps2 << " m/s^2)";
    return core::Status::invalid_argument(os.str());
  }
  if (!(std::abs(f_bias_mps2) <= g_mps2)) {
    std::ostringstream os;
    os << "tilt_error_from_bias: |f_bias| = " << f_bias_mps2 << " m/s^2 exceeds g = " << g_mps2 << " m/s^2";
    return core::Status::out_of_domain(os.str());
  }
  return std::asin(f_bias_mps2 / g_mps2);
}

}  // namespace iso::imu
