#pragma once
/// \file
/// `GyroModel<T>`: the gyroscope triad model of the multi-position calibration,
///
///     omega^a = R(w) (T_g l + b_g),
///
/// the eq (6.5.1) triad model (`SensorModel`: scale factors, non-orthogonality, bias) followed by the
/// rotation R(w) = exp([w]x) (rotation vector w, `lie::so3_exp`) from the gyro triad frame into the
/// accelerometer (body) frame a. Any invertible 3x3 gain with positive determinant is R L with L
/// lower triangular, so the 9 parameters (S, th, w) span every linear gyro error; the bias comes from
/// the initial rest.

#include <Eigen/Core>

#include "iso/imu/sensor_model.hpp"
#include "iso/lie/so3.hpp"

namespace iso::imu {

template <class T>
struct GyroModel {
  SensorModel<T> triad;                                 ///< eq (6.5.1) in the gyro triad frame
  Vec3<T> accel_from_gyro_rotvec = Vec3<T>::Zero();     ///< rotation vector of R(w) [rad]

  /// R(w) as a matrix.
  Mat3<T> rotation() const {
    Eigen::Matrix<T, 3, 3, Eigen::RowMajor> r;
    lie::so3_exp(accel_from_gyro_rotvec.data(), r.data());
    return r;
  }
  /// The full linear gain R(w) T_g.
  Mat3<T> matrix() const { return rotation() * triad.matrix(); }
  /// Raw -> calibrated angular rate in the accelerometer frame [rad/s].
  Vec3<T> apply(const Vec3<T>& raw) const { return rotation() * triad.apply(raw); }
  /// Calibrated (accelerometer frame) -> raw.
  Vec3<T> invert(const Vec3<T>& calibrated) const { return triad.invert(rotation().transpose() * calibrated); }
};

}  // namespace iso::imu
