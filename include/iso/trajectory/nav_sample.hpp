#pragma once
/// \file
/// `NavSample`: one epoch of a GNSS/IMU navigation solution (thesis §4.4, §7.2.3): time, position,
/// velocity, attitude and angular rate, each with its standard deviations.

#include <Eigen/Core>
#include <limits>

namespace iso::trajectory {

/// One navigation epoch, all in SI units and radians.
///
/// Frames: positions and velocities are in the trajectory's navigation/mapping frame n (a local
/// Cartesian frame, or a map projection with ellipsoidal heights; the trajectory does not care, it
/// only interpolates). Attitude is the rotation `n_from_b` from the IMU body frame b (x forward,
/// y right, z down) to n. Angular rates are the body rates omega_nb^b (rad/s), expressed in b.
///
/// Sigmas: a component with sigma <= 0 is "unknown/not observed"; `kNoSigma` (quiet NaN) means the
/// source gave none. Attitude sigmas are about the body axes (small-angle, rad).
struct NavSample {
  static constexpr double kNoSigma = std::numeric_limits<double>::quiet_NaN();

  double time_s = 0.0;  ///< time stamp in the trajectory's time scale (e.g. GPS seconds of week)
  Eigen::Vector3d position_in_n = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d velocity_in_n = Eigen::Vector3d::Zero();  ///< m/s
  Eigen::Matrix3d n_from_b = Eigen::Matrix3d::Identity();   ///< attitude, proper rotation
  Eigen::Vector3d angular_rate_in_b = Eigen::Vector3d::Zero();  ///< rad/s

  bool has_velocity = false;      ///< velocity_in_n is valid
  bool has_attitude = false;      ///< n_from_b is valid
  bool has_angular_rate = false;  ///< angular_rate_in_b is valid

  Eigen::Vector3d sigma_position_m = Eigen::Vector3d::Constant(kNoSigma);
  Eigen::Vector3d sigma_velocity_mps = Eigen::Vector3d::Constant(kNoSigma);
  Eigen::Vector3d sigma_attitude_rad = Eigen::Vector3d::Constant(kNoSigma);
  Eigen::Vector3d sigma_angular_rate_radps = Eigen::Vector3d::Constant(kNoSigma);
};

}  // namespace iso::trajectory
