#pragma once
/// \file
/// Stochastic models of aerial control (thesis §4.9). All inputs and outputs SI / radians.

#include <array>
#include <cmath>
#include <string>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::observation {

/// Eq 4.9.1: per-axis sigma of a relative position from the absolute sigmas of its two epochs,
/// sigma_rel = sqrt(sigma_i^2 + sigma_j^2) (uncorrelated epochs; a conservative upper bound when the
/// GNSS errors of close epochs are positively correlated, which is why relative control helps).
inline std::array<double, 3> relative_position_sigma(const std::array<double, 3>& sigma_i_m,
                                                     const std::array<double, 3>& sigma_j_m) {
  std::array<double, 3> s{};
  for (int k = 0; k < 3; ++k) s[k] = std::hypot(sigma_i_m[k], sigma_j_m[k]);
  return s;
}

/// Gyro error parameters for eq 4.9.2.
struct GyroRelativeModel {
  double angle_random_walk_rad_per_sqrt_s = 0.0;  ///< omega_RW (thesis: deg/sqrt(s); convert at the edge)
  double residual_drift_rad_per_s = 0.0;           ///< omega_b, residual bias after calibration
  double kappa_factor = 1.5;                       ///< k applied to omega_b for the heading (kappa)
  double max_separation_s = 10.0;                  ///< the model is valid for |dt| <= this
};

/// Eq 4.9.2: sigmas (omega, phi, kappa order, rad) of a relative attitude over a time separation
/// dt (s): sigma^2 = (omega_RW sqrt(dt))^2 + (omega_b dt)^2, with omega_b multiplied by k for kappa.
/// Errors: dt <= 0, dt beyond the model's validity, negative parameters.
inline core::Result<std::array<double, 3>> relative_attitude_sigma(const GyroRelativeModel& m, double dt_s) {
  if (!(m.angle_random_walk_rad_per_sqrt_s >= 0) || !(m.residual_drift_rad_per_s >= 0) || !(m.kappa_factor > 0))
    return core::Status::invalid_argument("relative attitude model: parameters must be >= 0 (ARW " +
                                          core::to_text(m.angle_random_walk_rad_per_sqrt_s) + ", drift " +
                                          core::to_text(m.residual_drift_rad_per_s) + ")");
  if (!(dt_s > 0) || dt_s > m.max_separation_s)
    return core::Status::out_of_domain("relative attitude time separation " + core::to_text(dt_s) +
                                       " s outside (0, " + core::to_text(m.max_separation_s) + "] s (eq 4.9.2)");
  const double rw = m.angle_random_walk_rad_per_sqrt_s * std::sqrt(dt_s);
  const double b = m.residual_drift_rad_per_s * dt_s;
  const double bk = b * m.kappa_factor;
  return std::array<double, 3>{std::hypot(rw, b), std::hypot(rw, b), std::hypot(rw, bk)};
}

/// Eq 4.9.3: sigma of a calibrated angular-rate observation (rad/s) from the remaining gyro errors:
/// sigma^2 = sigma_WN^2 + sigma_corr^2 + sigma_RC^2 + sigma_SG^2 (white noise, correlated noise,
/// random constant, residual scale factor times the rate). Components default to 0.
struct AngularRateNoise {
  double white_noise_radps = 0.0;          ///< sigma_WN
  double correlated_radps = 0.0;           ///< sigma_corr (Gauss-Markov part)
  double random_constant_radps = 0.0;      ///< sigma_RC (residual bias)
  double scale_factor_residual_radps = 0.0;  ///< sigma_SG (residual scale factor x typical rate)
};

inline double angular_rate_sigma(const AngularRateNoise& n) {
  return std::sqrt(n.white_noise_radps * n.white_noise_radps + n.correlated_radps * n.correlated_radps +
                   n.random_constant_radps * n.random_constant_radps +
                   n.scale_factor_residual_radps * n.scale_factor_residual_radps);
}

}  // namespace iso::observation
