#pragma once
/// \file
/// `SensorModel<T>`: the deterministic error model of one IMU sensor triad, thesis eq (6.5.1)
/// (Titterton and Weston 1997):
///
///     l_hat = T l + b,   T = [[1+Sx,     0,      0  ],
///                             [-th_xy, 1+Sy,     0  ],
///                             [ th_xz, -th_yz, 1+Sz ]]
///
/// l is the raw observation (any unit: ADC counts, m/s^2, rad/s), l_hat the calibrated measurement
/// (m/s^2 for accelerometers, rad/s for gyroscopes), S the scale-factor errors (dimension
/// [unit of l_hat / unit of l] - 1; for raw counts 1+S is the full count-to-SI factor), th the
/// non-orthogonality angles in rad (small-angle form), b the bias in the unit of l_hat.
/// The lower-triangular form fixes the calibrated frame: x along the sensor x axis, y in the plane of
/// the sensor x and y axes (no rotation of the triad is estimated; see `GyroModel` for the gyro
/// triad, whose orientation with respect to the accelerometer frame is estimated as well).
///
/// `apply` maps raw -> calibrated, `invert` calibrated -> raw (l = T^-1 (l_hat - b)); both are
/// templated on the scalar (double, float, ceres::Jet).

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <string>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::imu {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

/// Eq (6.5.1): l_hat = T l + b. Parameter vector order (`kNumParams` = 9, used by the calibration
/// and its covariance): [Sx, Sy, Sz, th_xy, th_xz, th_yz, bx, by, bz].
template <class T>
struct SensorModel {
  static constexpr int kNumParams = 9;

  Vec3<T> scale_error = Vec3<T>::Zero();  ///< Sx, Sy, Sz (dimensionless; T diagonal is 1 + S)
  T th_xy = T(0);                         ///< non-orthogonality [rad], T(1,0) = -th_xy
  T th_xz = T(0);                         ///< non-orthogonality [rad], T(2,0) = +th_xz
  T th_yz = T(0);                         ///< non-orthogonality [rad], T(2,1) = -th_yz
  Vec3<T> bias = Vec3<T>::Zero();         ///< b [unit of the calibrated measurement]

  /// The identity model (no error).
  static SensorModel identity() { return SensorModel(); }

  /// The lower-triangular matrix T of eq (6.5.1).
  Mat3<T> matrix() const {
    Mat3<T> m;
    m << T(1) + scale_error.x(), T(0), T(0),
         -th_xy, T(1) + scale_error.y(), T(0),
         th_xz, -th_yz, T(1) + scale_error.z();
    return m;
  }

  /// Raw -> calibrated: l_hat = T l + b.
  Vec3<T> apply(const Vec3<T>& raw) const { return matrix() * raw + bias; }

  /// Calibrated -> raw: l = T^-1 (l_hat - b) by forward substitution (T lower triangular).
  /// Precondition: 1 + S_i != 0 (checked by `validate`).
  Vec3<T> invert(const Vec3<T>& calibrated) const {
    const Vec3<T> r = calibrated - bias;
    const T dx = T(1) + scale_error.x(), dy = T(1) + scale_error.y(), dz = T(1) + scale_error.z();
    Vec3<T> l;
    l.x() = r.x() / dx;
    l.y() = (r.y() + th_xy * l.x()) / dy;
    l.z() = (r.z() - th_xz * l.x() + th_yz * l.y()) / dz;
    return l;
  }

  /// Parameters as [Sx, Sy, Sz, th_xy, th_xz, th_yz, bx, by, bz].
  Eigen::Matrix<T, 9, 1> to_vector() const {
    Eigen::Matrix<T, 9, 1> p;
    p << scale_error, th_xy, th_xz, th_yz, bias;
    return p;
  }
  static SensorModel from_vector(const Eigen::Matrix<T, 9, 1>& p) {
    SensorModel m;
    m.scale_error = p.template segment<3>(0);
    m.th_xy = p(3);
    m.th_xz = p(4);
    m.th_yz = p(5);
    m.bias = p.template segment<3>(6);
    return m;
  }

  /// The same model with another scalar type (e.g. double -> ceres::Jet).
  template <class U>
  SensorModel<U> cast() const {
    SensorModel<U> m;
    m.scale_error = scale_error.template cast<U>();
    m.th_xy = U(th_xy);
    m.th_xz = U(th_xz);
    m.th_yz = U(th_yz);
    m.bias = bias.template cast<U>();
    return m;
  }

  /// ok when every parameter is finite and no diagonal element 1 + S_i is zero (T invertible).
  core::Status validate() const {
    const auto p = to_vector();
    static const char* kNames[9] = {"Sx", "Sy", "Sz", "th_xy", "th_xz", "th_yz", "bx", "by", "bz"};
    for (int i = 0; i < 9; ++i) {
      if (!core::is_finite(p(i))) {
        std::ostringstream os;
        os << "SensorModel: parameter " << kNames[i] << " is not finite (value " << core::value_of(p(i)) << ")";
        return core::Status::invalid_argument(os.str());
      }
    }
    for (int i = 0; i < 3; ++i) {
      using std::abs;
      if (abs(core::value_of(scale_error(i)) + 1.0) == 0.0) {
        std::ostringstream os;
        os << "SensorModel: 1 + " << kNames[i] << " is zero (T singular; value S = " << core::value_of(scale_error(i))
           << ", need S != -1)";
        return core::Status::invalid_argument(os.str());
      }
    }
    return core::Status();
  }
};

}  // namespace iso::imu
