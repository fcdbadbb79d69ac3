#pragma once
/// \file
/// What an orientation returns (thesis §4.10, §4.11.3, the tables of ch. 6-7): the adjusted block,
/// the global test quantities (sigma0 eq 4.10.8, redundancy r = n - u), residual RMS per observation
/// type in the type's own units, named parameters with a-posteriori sigmas (eq 4.10.10), significant
/// correlations (eq 4.10.11, as Tabs. 6.8 and 7.7), data-snooping rejections with their normalised
/// residuals w_i (eq 4.10.15), object-point and EO precision, and check-point statistics.
///
/// Sigmas are a-posteriori: sigma = s0_hat sqrt(q_ii) with the whitened cofactors q_ii (the a-priori
/// sigma0 is 1 because every observation is whitened by its own sigma).

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/text.hpp"
#include "iso/method/image_block.hpp"
#include "iso/solve/options.hpp"

namespace iso::method {

/// Check-point differences (intersected - surveyed), per axis X, Y, Z in m.
struct CheckPointStats {
  int count = 0;
  Eigen::Vector3d mean_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rms_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_abs_m = Eigen::Vector3d::Zero();
};

/// "n=12 mean X/Y/Z 5/-3/2 mm, RMS 14/16/17 mm, max 31/29/40 mm" (millimetres, as the thesis tables).
inline std::string to_string(const CheckPointStats& s) {
  auto mm = [](const Eigen::Vector3d& v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f/%.0f/%.0f", 1e3 * v.x(), 1e3 * v.y(), 1e3 * v.z());
    return std::string(buf);
  };
  return "n=" + core::to_text(s.count) + " mean X/Y/Z " + mm(s.mean_m) + " mm, RMS " + mm(s.rms_m) + " mm, max " +
         mm(s.max_abs_m) + " mm";
}

/// One check point: intersected from the adjusted orientation minus surveyed (m, mapping frame).
struct CheckPointResidual {
  int point = -1;  ///< index in block.points
  Eigen::Vector3d d_m = Eigen::Vector3d::Zero();
  int rays = 0;
};

/// Observation types of an orientation (one residual block each).
enum class ObservationType {
  kImagePoint,            ///< collinearity, 2 components x, y (the camera model's image unit: mm or px)
  kControlPoint,          ///< GCP coordinates, 3 components X, Y, Z (m)
  kAbsolutePosition,      ///< GNSS antenna position, eq 4.5.1 (m)
  kAbsoluteAttitude,      ///< IMU attitude, eq 4.5.2 (rad, camera-aligned body axes)
  kRelativePosition,      ///< eq 4.6.1 (m)
  kRelativeAttitude,      ///< eq 4.6.2 (rad)
  kSpatioTemporalPosition,  ///< eq 4.7.1 with velocity and dt (m)
  kSpatioTemporalAttitude,  ///< eq 4.7.2-4.7.4 with body rates and dt (rad)
  kRelativeSpatioTemporalPosition,  ///< eq 4.8.1: relative position with velocities and dt (m)
  kRelativeSpatioTemporalAttitude,  ///< eq 4.8.2: relative attitude with body rates and dt (rad)
  kVelocity,              ///< velocity pseudo-observation (m/s)
  kAngularRate,           ///< body-rate pseudo-observation (rad/s)
  kPrior,                 ///< parameter priors (lever-arm, IO): units of the parameter
  kUser,                  ///< a user-defined group (`OrientationConfig::user_groups`), reported by its name
};

inline const char* to_string(ObservationType t) {
  switch (t) {
    case ObservationType::kImagePoint: return "image_point";
    case ObservationType::kControlPoint: return "control_point";
    case ObservationType::kAbsolutePosition: return "absolute_position";
    case ObservationType::kAbsoluteAttitude: return "absolute_attitude";
    case ObservationType::kRelativePosition: return "relative_position";
    case ObservationType::kRelativeAttitude: return "relative_attitude";
    case ObservationType::kSpatioTemporalPosition: return "spatio_temporal_position";
    case ObservationType::kSpatioTemporalAttitude: return "spatio_temporal_attitude";
    case ObservationType::kRelativeSpatioTemporalPosition: return "relative_spatio_temporal_position";
    case ObservationType::kRelativeSpatioTemporalAttitude: return "relative_spatio_temporal_attitude";
    case ObservationType::kVelocity: return "velocity";
    case ObservationType::kAngularRate: return "angular_rate";
    case ObservationType::kPrior: return "prior";
    case ObservationType::kUser: return "user";
  }
  return "unknown";
}

/// Unit of the residual components of a type ("mm", "m", "rad", "m/s", "rad/s", "" for priors).
inline const char* unit_of(ObservationType t) {
  switch (t) {
    case ObservationType::kImagePoint: return "mm";  // or px: ObservationGroup::unit
    case ObservationType::kControlPoint:
    case ObservationType::kAbsolutePosition:
    case ObservationType::kRelativePosition:
    case ObservationType::kSpatioTemporalPosition:
    case ObservationType::kRelativeSpatioTemporalPosition: return "m";
    case ObservationType::kAbsoluteAttitude:
    case ObservationType::kRelativeAttitude:
    case ObservationType::kSpatioTemporalAttitude:
    case ObservationType::kRelativeSpatioTemporalAttitude: return "rad";
    case ObservationType::kVelocity: return "m/s";
    case ObservationType::kAngularRate: return "rad/s";
    case ObservationType::kPrior:
    case ObservationType::kUser: return "";
  }
  return "";
}

/// Residual statistics of one observation type over the observations that entered the final
/// adjustment (rejected ones excluded). Residual v = model - observation, in the type's unit.
struct ObservationGroup {
  ObservationType type = ObservationType::kImagePoint;
  /// The group's name in reports: `to_string(type)`, or the user-defined group's own name.
  std::string name;
  /// Unit of `rms`: `unit_of(type)`, but image points have one group per image unit ("mm" for the
  /// thesis camera model, "px" for the computer-vision models).
  std::string unit;
  int count = 0;                  ///< residual blocks (observations) of this type
  Eigen::VectorXd rms;            ///< per component, in `unit` (x, y for images; X, Y, Z otherwise)
  double rms_normalised = 0.0;    ///< RMS of the whitened residuals v_i / sigma_i (unitless)
  double redundancy_sum = 0.0;    ///< sum of the redundancy numbers r_i (0 when not computed)
};

/// One estimated (or fixed) scalar parameter. `name` follows the report convention: SI units unless
/// the suffix says otherwise, e.g. `c_mm`, `x0_mm`, `K1`, `fx` (px), `lever_arm_x_m`, `boresight_dx_rad`
/// (component x of the angle-axis misalignment delta in c, R_b^c = exp([delta]x) M; not omega)
/// (small rotation about the camera x axis, ~ the omega misalignment), `delay_s`,
/// `gnss_shift_strip3_z_m`. With several cameras the IO names are prefixed by the camera id and '/'.
/// With several navigation sets (redundant IMUs, not `shared_boresight`) the boresight names are
/// prefixed by `imu<set>/` (e.g. `imu1/boresight_dz_rad`; a lone set 0 keeps the plain names).
/// The EO of `OrientationConfig::correlated_images` adds `<image id>/X0_m`, `/Y0_m`, `/Z0_m`,
/// `/omega_rad`, `/phi_rad`, `/kappa_rad`: the omega-phi-kappa angles of R_c^m (eq 4.2.2), whose
/// sigmas and correlations are propagated from the tangent covariance through
/// `lie::opk_from_right_tangent_jacobian` (as `EoPrecision::sigma_opk_rad`).
struct ParameterEstimate {
  std::string name;
  double value = 0.0;
  double sigma = 0.0;  ///< a-posteriori; 0 for fixed parameters or when covariances were not computed
  bool free = false;
  /// Unit of `value` and `sigma` (SI or the camera model's own): reports convert by it, never by
  /// the name.
  ParameterUnit unit = ParameterUnit::kNone;
};

/// A correlation |rho| above the configured threshold between two named parameters.
struct Correlation {
  std::string a, b;
  double rho = 0.0;
};

/// An observation rejected by data snooping (Baarda, eq 4.10.15).
struct RejectedObservation {
  ObservationType type = ObservationType::kImagePoint;
  int index = -1;     ///< index in block.measurements (image points), block.points (GCP) or block.aerial
  std::string image;  ///< image id, when the observation belongs to one
  std::string point;  ///< point id, when it belongs to one
  int component = 0;  ///< component with the largest |w|
  double w = 0.0;     ///< normalised residual when rejected
  int cycle = 0;      ///< adjustment cycle (1-based)
  std::string group = {};  ///< the group's report name (`ObservationGroup::name`)
};

/// A-posteriori precision of the adjusted EO of one image (zero when the EO was not estimated).
/// The adjustment's attitude tangent is the right perturbation d, R_c^m = R(w) exp([d]x): small
/// rotations about the camera axes x, y, z.
struct EoPrecision {
  Eigen::Vector3d sigma_x0_m = Eigen::Vector3d::Zero();   ///< projection centre, mapping frame
  Eigen::Vector3d sigma_w_rad = Eigen::Vector3d::Zero();  ///< of d (about the camera axes)
  Eigen::Matrix3d covariance_w_rad2 = Eigen::Matrix3d::Zero();  ///< of d (full 3x3, rad^2)
  /// Of the omega, phi, kappa angles of R_c^m (eq 4.2.2): sqrt diag(J Σ_d Jᵀ) with
  /// J = lie::opk_from_right_tangent_jacobian; NaN at the gimbal lock (|cos φ| < 1e-9).
  Eigen::Vector3d sigma_opk_rad = Eigen::Vector3d::Zero();
};

/// A-posteriori covariance of an adjusted object point (mapping frame, m^2); zero when not estimated.
struct PointPrecision {
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sigma_m() const { return covariance_m2.diagonal().cwiseMax(0.0).cwiseSqrt(); }
};

struct OrientationResult {
  std::string method;
  solve::Summary summary;
  double sigma0 = 0.0;  ///< a-posteriori, eq 4.10.8 (unitless: observations are whitened)
  int redundancy = 0;   ///< r = n - u
  int num_observations = 0;  ///< n (scalar residuals)
  int num_unknowns = 0;      ///< u (free scalar parameters)
  CheckPointStats checkpoints;
  std::vector<CheckPointResidual> checkpoint_residuals;  ///< per check point (the map of the report)
  ImageBlock adjusted;  ///< the block with adjusted EO, points, IO and system calibration
  std::vector<std::string> notes;  ///< what was excluded and why (data checks, §4.11.1)

  std::vector<ObservationGroup> groups;        ///< residual RMS per observation type (types present)
  std::vector<ParameterEstimate> parameters;   ///< IO, lever-arm, boresight(s), delay, GNSS shifts, named EO
  std::vector<Correlation> correlations;       ///< |rho| >= threshold among `parameters`
  std::vector<RejectedObservation> rejected;   ///< data snooping
  /// Image residuals (model - measured, in the image unit of the measurement's camera: mm or px)
  /// aligned with `adjusted.measurements`; NaN when the measurement did not enter (check point,
  /// excluded, rejected).
  std::vector<Eigen::Vector2d> image_residuals;
  /// GNSS position residuals (m) aligned with `adjusted.aerial`; NaN when not used.
  std::vector<Eigen::Vector3d> position_residuals_m;
  /// Precision aligned with `adjusted.images` / `adjusted.points` (empty without covariances).
  std::vector<EoPrecision> eo_precision;
  std::vector<PointPrecision> point_precision;
  bool has_covariance = false;
  double seconds = 0.0;  ///< wall time of orient() (the whole adjustment)
  /// of which building the problem, the datum check and the solve (with data snooping: all its
  /// cycles, whose redundancy numbers are part of the snooping)
  double seconds_solve = 0.0;
  /// of which the stochastic output after the solve: redundancy numbers and covariances
  double seconds_stochastic = 0.0;
  double seconds_covariance = 0.0;  ///< of seconds_stochastic: the a-posteriori sigmas (config.covariance)
};

}  // namespace iso::method
