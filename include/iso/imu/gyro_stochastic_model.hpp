#pragma once
/// \file
/// `GyroStochasticModel`: the gyro model of thesis eq (4.9.2) used to weight relative attitude
/// observations between two images separated by dt:
///
///     sigma_omega^2 = sigma_phi^2 = (omega_RW sqrt(dt))^2 + (omega_b dt)^2,
///     sigma_kappa^2 = (omega_RW sqrt(dt))^2 + (k omega_b dt)^2,   k = 1.5 (thesis, empirical),
///
/// with omega_RW the angle random walk [deg/sqrt(s)] and omega_b the uncalibrated drift [deg/s],
/// valid only for dt <= 10 s within one flight line (thesis §4.9). `from_noise` takes omega_RW = N
/// and omega_b = B (bias instability) from `identify_noise` (in rad units) and converts to degrees.

#include <cmath>
#include <sstream>
#include <string>

#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/imu/noise_identification.hpp"

namespace iso::imu {

/// Which relative attitude angle: omega/phi (roll/pitch-like) or kappa (heading-like).
enum class AttitudeAxis { kOmegaPhi, kKappa };

struct GyroStochasticModel {
  double omega_rw_deg_per_sqrt_s = 0.0;  ///< angle random walk [deg/sqrt(s)]
  double omega_b_deg_per_s = 0.0;        ///< residual drift [deg/s]
  double kappa_factor = 1.5;             ///< k of eq (4.9.2) for kappa
  double max_dt_s = 10.0;                ///< validity limit of the approximation [s]

  /// From identified noise coefficients in rad units (N [rad/sqrt(s)], B [rad/s]).
  static GyroStochasticModel from_noise(const NoiseCoefficients& n) {
    GyroStochasticModel m;
    m.omega_rw_deg_per_sqrt_s = core::rad_to_deg(n.angle_random_walk);
    m.omega_b_deg_per_s = core::rad_to_deg(n.bias_instability);
    return m;
  }

  /// sigma [deg] of a relative attitude angle for the time separation dt [s], eq (4.9.2).
  /// Errors: dt negative or not finite, dt > max_dt_s (outside the thesis' validity), or negative
  /// model coefficients.
  core::Result<double> relative_attitude_sigma_deg(double dt_s, AttitudeAxis axis = AttitudeAxis::kOmegaPhi) const {
    if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) {
      std::ostringstream os;
      os << "relative_attitude_sigma: dt must be >= 0 s (value " << dt_s << ")";
      return core::Status::invalid_argument(os.str());
    }
    if (dt_s > max_dt_s) {
      std::ostringstream os;
      os << "relative_attitude_sigma: dt = " << dt_s << " s exceeds the validity of eq (4.9.2) (max_dt_s = " << max_dt_s
         << " s)";
      return core::Status::out_of_domain(os.str());
    }
    if (!(omega_rw_deg_per_sqrt_s >= 0.0) || !(omega_b_deg_per_s >= 0.0) || !(kappa_factor > 0.0)) {
      std::ostringstream os;
      os << "relative_attitude_sigma: coefficients must be non-negative (omega_RW " << omega_rw_deg_per_sqrt_s
         << " deg/sqrt(s), omega_b " << omega_b_deg_per_s << " deg/s, k " << kappa_factor << ")";
      return core::Status::invalid_argument(os.str());
    }
    const double rw = omega_rw_deg_per_sqrt_s * std::sqrt(dt_s);
    const double b = (axis == AttitudeAxis::kKappa ? kappa_factor : 1.0) * omega_b_deg_per_s * dt_s;
    return std::sqrt(rw * rw + b * b);
  }

  /// The same in radians.
  core::Result<double> relative_attitude_sigma_rad(double dt_s, AttitudeAxis axis = AttitudeAxis::kOmegaPhi) const {
    auto s = relative_attitude_sigma_deg(dt_s, axis);
    if (!s.ok()) return s.status();
    return core::deg_to_rad(*s);
  }
};

}  // namespace iso::imu
