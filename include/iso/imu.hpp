#pragma once
/// \file
/// Module `imu`: the IMU error model, multi-position calibration without a rotation table, Allan
/// variance with confidence intervals, noise identification and the gyro stochastic model used to
/// weight relative attitude observations (thesis §5.5, §6.5.2, §4.9).
///
/// Contents
/// - `SensorModel<T>` (sensor_model.hpp): eq (6.5.1), l_hat = T l + b with the lower-triangular
///   T = [[1+Sx,0,0],[-th_xy,1+Sy,0],[th_xz,-th_yz,1+Sz]]; `apply` raw -> calibrated, `invert` back;
///   templated on T (double, float, ceres::Jet). `GyroModel<T>` adds the gyro-to-accelerometer
///   rotation.
/// - `ImuSamples`, `validate_samples` (imu_samples.hpp): raw logs; NaN, non-monotonic time, size
///   mismatch and too-short series are statuses naming index and value.
/// - `detect_static_intervals` (static_detector.hpp): sliding-window variance against a threshold
///   (factor x variance of the initial rest; defaults 1 s window, 50 s rest, factor 6, >= 1 s).
/// - `calibrate_multi_position`, `calibrate_accelerometer`, `calibrate_gyroscope`
///   (multi_position_calibration.hpp): eq (6.5.2): |f| = g at every static pose for the 9
///   accelerometer parameters; gyro scale/non-orthogonality/rotation by integrating the rates
///   between poses and matching the gravity direction at the next pose; `norm_spread` gives the
///   spread of |f| before/after (Fig. 6.19).
/// - `level_roll_pitch`, `tilt_error_from_bias` (levelling.hpp): roll/pitch from the static specific
///   force, body x forward, y right, z down: a level IMU at rest measures f = (0, 0, -g);
///   roll = atan2(-f_y, -f_z), pitch = atan2(f_x, sqrt(f_y^2 + f_z^2)); eq (6.5.3) alpha = asin(b/g).
/// - `allan_deviation` (allan_variance.hpp): non-overlapping, overlapping and modified Allan
///   deviation from rate or integrated samples, Stable32 conventions, with chi-square confidence
///   intervals from the Greenhall-Riley EDF (equivalent_degrees_of_freedom.hpp) and the lag-1
///   autocorrelation noise identification (power_law_noise.hpp).
/// - `identify_noise` (noise_identification.hpp): angle random walk (-1/2 slope read at tau = 1 s),
///   bias instability (minimum / 0.664), rate random walk (+1/2 slope read at tau = 3 s) and a
///   first-order Gauss-Markov fit.
/// - `GyroStochasticModel` (gyro_stochastic_model.hpp): eq (4.9.2), sigma^2 = (omega_RW sqrt(dt))^2 +
///   (omega_b dt)^2 [deg], k = 1.5 on omega_b for kappa, dt <= 10 s.
///
/// Units: SI and radians inside (rad/s, m/s^2, rad/sqrt(s)); eq (4.9.2) is in degrees as in the
/// thesis (members suffixed _deg_...). Raw counts are fine as input: the scale factors absorb them.
///
/// Example
/// \code
///   #include <iso/imu.hpp>
///   iso::imu::ImuSamples log = ...;                      // raw accel + gyro, shared time stamps
///   iso::imu::MultiPositionOptions opt;
///   opt.gravity_mps2 = 9.8056;                           // local gravity
///   auto cal = iso::imu::calibrate_multi_position(log, opt);
///   if (!cal.ok()) { std::cerr << cal.status().to_string() << '\n'; return 1; }
///   Eigen::Vector3d f = cal->accel.model.apply(raw_accel);  // m/s^2
///   auto rp = iso::imu::level_roll_pitch(f);
///
///   auto adev = iso::imu::allan_deviation(rate_rad_s, 0.01, iso::imu::DataKind::kRate,
///                                         iso::imu::AllanKind::kOverlapping);
///   auto noise = iso::imu::identify_noise(*adev);
///   auto gyro = iso::imu::GyroStochasticModel::from_noise(*noise);
///   double sigma_deg = gyro.relative_attitude_sigma_deg(2.0).value_or(0.0);  // dt = 2 s
/// \endcode

#include "iso/imu/allan_variance.hpp"
#include "iso/imu/equivalent_degrees_of_freedom.hpp"
#include "iso/imu/gyro_model.hpp"
#include "iso/imu/gyro_stochastic_model.hpp"
#include "iso/imu/imu_samples.hpp"
#include "iso/imu/levelling.hpp"
#include "iso/imu/multi_position_calibration.hpp"
#include "iso/imu/noise_identification.hpp"
#include "iso/imu/power_law_noise.hpp"
#include "iso/imu/sensor_model.hpp"
#include "iso/imu/static_detector.hpp"
