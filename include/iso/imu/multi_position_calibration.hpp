#pragma once
/// \file
/// Multi-position IMU calibration without a rotation table (thesis §6.5.2, eqs 6.5.1-6.5.2; the
/// method of Tedaldi, Pretto and Menegatti, ICRA 2014):
///
/// 1. Static intervals are detected automatically (`detect_static_intervals`); with
///    `scan_threshold_factors` the threshold factors 1..10 are tried and the one with the smallest
///    accelerometer residual s0 is kept (the IMU-TK procedure).
/// 2. Accelerometers: eq (6.5.2), |f| = |g| at rest. The 9 parameters of eq (6.5.1)
///    (S, th, b) minimise sum_k (|T m_k + b| - g)^2 over the static-interval means m_k
///    (Levenberg-Marquardt, analytic Jacobian); the start is a sphere fit |m - c| = r
///    (T0 = g/r I, b0 = -g/r c) unless an initial model is given. Needs >= 10 intervals (9 parameters + redundancy) in
///    well-spread orientations (IMU-TK recommends 36-50).
/// 3. Gyroscopes: the bias is the mean raw rate of the first static interval (the initial rest;
///    Earth rotation, 7.3e-5 rad/s, is absorbed there), b_g = -T_g mu_0. Scale factors,
///    non-orthogonality and the gyro-to-accelerometer rotation (`GyroModel`, 9 parameters) minimise
///    the differences between the gravity direction at static pose k+1 predicted by integrating the
///    calibrated rates from pose k, C^T u_k (C = prod exp([omega_mid dt]x), u_k the unit calibrated
///    specific force), and the measured direction u_{k+1} (3 residuals per motion; central-difference
///    Jacobian). This is the |omega| condition of eq (6.5.2) without a reference rate.
///
/// All statistics are on static-interval means; covariances are s0^2 (J^T J)^-1.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/imu/detail/levenberg_marquardt.hpp"
#include "iso/imu/gyro_model.hpp"
#include "iso/imu/imu_samples.hpp"
#include "iso/imu/sensor_model.hpp"
#include "iso/imu/static_detector.hpp"
#include "iso/lie/so3.hpp"

namespace iso::imu {

/// Spread of the calibrated specific-force norm over the static intervals (Fig. 6.19).
struct NormSpread {
  std::size_t count = 0;
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;  ///< [m/s^2]
  double range() const noexcept { return max - min; }
};

/// |accel.apply(m_k)| over the static-interval means: mean, standard deviation (n - 1), min, max.
template <class Lazy = void>
NormSpread norm_spread(const std::vector<StaticInterval>& intervals, const SensorModel<double>& accel) {
  NormSpread s;
  s.count = intervals.size();
  if (intervals.empty()) return s;
  std::vector<double> v;
  for (const auto& iv : intervals) v.push_back(accel.apply(iv.mean_accel).norm());
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(s.std / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

/// An estimated model with its covariance (parameter order of `SensorModel::to_vector`, or for
/// the gyro [S(3), th(3), w(3)]) and the a-posteriori sigma of unit weight s0 (RMS residual
/// normalised by the redundancy: m/s^2 for accelerometers, rad of gravity direction for gyros).
template <class Model>
struct Estimate {
  Model model;
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  double s0 = 0.0;
  int iterations = 0;
  int num_residuals = 0;
  Eigen::Matrix<double, 9, 1> sigmas() const { return covariance.diagonal().cwiseSqrt(); }
};

struct MultiPositionOptions {
  StaticDetectorOptions detector;
  double gravity_mps2 = 9.80665;          ///< local |g| [m/s^2]
  std::size_t min_static_intervals = 10;  ///< 9 accelerometer parameters + 1 redundancy (minimum 10)
  bool scan_threshold_factors = true;     ///< try factors 1..10 and keep the smallest accel s0
  bool calibrate_gyro = true;             ///< also estimate the gyro model (needs samples.gyro)
  std::optional<SensorModel<double>> initial_accel;  ///< default: sphere fit
  SensorModel<double> initial_gyro = SensorModel<double>::identity();  ///< e.g. S = 1/6258 - 1 for counts
  int max_iterations = 100;
};

struct MultiPositionCalibration {
  Estimate<SensorModel<double>> accel;
  Estimate<GyroModel<double>> gyro;
  bool gyro_calibrated = false;
  StaticDetection detection;          ///< intervals used
  double threshold_factor = 0.0;      ///< factor used
  SensorModel<double> initial_accel;  ///< starting model (sphere fit or given)
  NormSpread norm_initial;            ///< with `initial_accel`
  NormSpread norm_calibrated;         ///< with the estimated model
};

namespace detail {
template <class Lazy = void>
core::Status too_few_intervals(std::size_t found, std::size_t need, double factor, double threshold) {
  std::ostringstream os;
  os << "found " << found << " static intervals";
  if (factor > 0.0) os << " (threshold factor " << factor << ", variance threshold " << threshold << ")";
  os << ", need at least " << need << ": record more distinct static orientations, lengthen them beyond "
     << "min_interval_s, or raise threshold_factor";
  return core::Status::not_found(os.str());
}

// Sphere fit |m - c| = r on centred means; returns false when the means are (nearly) coplanar.
template <class Lazy = void>
bool sphere_fit(const std::vector<StaticInterval>& iv, Eigen::Vector3d& c, double& r) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& s : iv) mean += s.mean_accel;
  mean /= static_cast<double>(iv.size());
  Eigen::MatrixXd A(iv.size(), 4);
  Eigen::VectorXd b(iv.size());
  for (std::size_t i = 0; i < iv.size(); ++i) {
    const Eigen::Vector3d m = iv[i].mean_accel - mean;
    A.row(i) << 2.0 * m.transpose(), 1.0;
    b(i) = m.squaredNorm();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-10);
  if (qr.rank() < 4) return false;
  const Eigen::Vector4d x = qr.solve(b);
  c = x.head<3>() + mean;
  const double r2 = x(3) + x.head<3>().squaredNorm();
  if (!(r2 > 0.0)) return false;
  r = std::sqrt(r2);
  return true;
}
}  // namespace detail

/// Accelerometer calibration from static-interval means (step 2). Errors: fewer than
/// `min_intervals` intervals, coplanar orientations (sphere fit impossible), g <= 0, or a singular
/// normal matrix at the solution (orientations do not constrain all 9 parameters).
template <class Lazy = void>
core::Result<Estimate<SensorModel<double>>> calibrate_accelerometer(
    const std::vector<StaticInterval>& intervals, double gravity_mps2,
    const std::optional<SensorModel<double>>& initial = std::nullopt, std::size_t min_intervals = 10,
    int max_iterations = 100) {
  if (!(gravity_mps2 > 0.0) || !std::isfinite(gravity_mps2)) {
    std::ostringstream os;
    os << "calibrate_accelerometer: gravity must be positive (value " << gravity_mps2 << " m/s^2)";
    return core::Status::invalid_argument(os.str());
  }
  if (intervals.size() < std::max<std::size_t>(min_intervals, 10))
    return detail::too_few_intervals(intervals.size(), std::max<std::size_t>(min_intervals, 10), 0.0, 0.0)
        .with_context("calibrate_accelerometer");
  SensorModel<double> m0;
  if (initial) {
    if (auto st = initial->validate(); !st.ok()) return st.with_context("calibrate_accelerometer: initial model");
    m0 = *initial;
  } else {
    Eigen::Vector3d c;
    double r = 0.0;
    if (!detail::sphere_fit(intervals, c, r))
      return core::Status::rank_deficient(
          "calibrate_accelerometer: the static orientations are coplanar (sphere fit impossible); rotate the IMU "
          "about all three axes");
    const double s = gravity_mps2 / r;
    m0.scale_error = Eigen::Vector3d::Constant(s - 1.0);
    m0.bias = -s * c;
  }
  const double g = gravity_mps2;
  detail::LmFunctor f = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    const SensorModel<double> m = SensorModel<double>::from_vector(p);
    const Eigen::Matrix3d T = m.matrix();
    r.resize(static_cast<Eigen::Index>(intervals.size()));
    if (J) J->resize(r.size(), 9);
    for (std::size_t k = 0; k < intervals.size(); ++k) {
      const Eigen::Vector3d& x = intervals[k].mean_accel;
      const Eigen::Vector3d u = T * x + m.bias;
      const double nu = u.norm();
      if (!(nu > 0.0)) return false;
      r(static_cast<Eigen::Index>(k)) = nu - g;
      if (J) {
        const Eigen::Vector3d n = u / nu;
        auto row = J->row(static_cast<Eigen::Index>(k));
        row << n.x() * x.x(), n.y() * x.y(), n.z() * x.z(), -n.y() * x.x(), n.z() * x.x(), -n.z() * x.y(), n.x(), n.y(),
            n.z();
      }
    }
    return true;
  };
  detail::LmOptions lo;
  lo.max_iterations = max_iterations;
  auto res = detail::levenberg_marquardt(f, m0.to_vector(), lo, "calibrate_accelerometer");
  if (!res.ok()) return res.status();
  Estimate<SensorModel<double>> out;
  out.model = SensorModel<double>::from_vector(res->params.head<9>());
  out.covariance = res->covariance;
  out.s0 = res->s0;
  out.iterations = res->iterations;
  out.num_residuals = res->num_residuals;
  return out;
}

/// Gyroscope calibration (step 3) with a calibrated accelerometer model. `intervals[0]` must be the
/// initial rest (bias). Errors: no gyro samples, fewer than 5 intervals, or an unobservable model
/// (motions about too few axes).
template <class Lazy = void>
core::Result<Estimate<GyroModel<double>>> calibrate_gyroscope(
    const ImuSamples& s, const std::vector<StaticInterval>& intervals, const SensorModel<double>& accel,
    const SensorModel<double>& initial = SensorModel<double>::identity(), int max_iterations = 100) {
  if (auto st = validate_samples(s, 3, false); !st.ok()) return st.with_context("calibrate_gyroscope");
  if (intervals.size() < 5)
    return detail::too_few_intervals(intervals.size(), 5, 0.0, 0.0).with_context("calibrate_gyroscope");
  const Eigen::Vector3d mu0 = intervals.front().mean_gyro;
  std::vector<Eigen::Vector3d> u(intervals.size());
  for (std::size_t k = 0; k < intervals.size(); ++k) u[k] = accel.apply(intervals[k].mean_accel).normalized();
  auto model_of = [&](const Eigen::VectorXd& p) {
    GyroModel<double> g;
    g.triad.scale_error = p.segment<3>(0);
    g.triad.th_xy = p(3);
    g.triad.th_xz = p(4);
    g.triad.th_yz = p(5);
    g.triad.bias = -g.triad.matrix() * mu0;
    g.accel_from_gyro_rotvec = p.segment<3>(6);
    return g;
  };
  detail::LmFunctor f = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd*) {
    const GyroModel<double> g = model_of(p);
    const Eigen::Matrix3d G = g.matrix();
    r.resize(static_cast<Eigen::Index>(3 * (intervals.size() - 1)));
    for (std::size_t k = 0; k + 1 < intervals.size(); ++k) {
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> C = Eigen::Matrix3d::Identity();
      const std::size_t a = intervals[k].end - 1, b = intervals[k + 1].begin;
      for (std::size_t i = a; i < b; ++i) {
        const Eigen::Vector3d w = G * (0.5 * (s.gyro[i] + s.gyro[i + 1]) - mu0);
        const Eigen::Vector3d dw = w * (s.time_s[i + 1] - s.time_s[i]);
        Eigen::Matrix<double, 3, 3, Eigen::RowMajor> E;
        lie::so3_exp(dw.data(), E.data());
        C = C * E;
      }
      r.segment<3>(static_cast<Eigen::Index>(3 * k)) = C.transpose() * u[k] - u[k + 1];
    }
    return r.allFinite();
  };
  Eigen::VectorXd p0(9);
  p0 << initial.scale_error, initial.th_xy, initial.th_xz, initial.th_yz, Eigen::Vector3d::Zero();
  detail::LmOptions lo;
  lo.max_iterations = max_iterations;
  lo.numeric_jacobian = true;
  auto res = detail::levenberg_marquardt(f, p0, lo, "calibrate_gyroscope");
  if (!res.ok()) return res.status();
  Estimate<GyroModel<double>> out;
  out.model = model_of(res->params);
  out.covariance = res->covariance;
  out.s0 = res->s0;
  out.iterations = res->iterations;
  out.num_residuals = res->num_residuals;
  return out;
}

/// The whole procedure (steps 1-3). Errors name the cause: invalid samples, too few static
/// intervals for every tried threshold factor, degenerate orientations, missing gyro samples when
/// `calibrate_gyro` is set.
template <class Lazy = void>
core::Result<MultiPositionCalibration> calibrate_multi_position(const ImuSamples& s,
                                                                       const MultiPositionOptions& opt = {}) {
  if (auto st = validate_samples(s, 3, !opt.calibrate_gyro); !st.ok()) return st.with_context("calibrate_multi_position");
  std::vector<double> factors;
  if (opt.scan_threshold_factors) {
    for (int k = 1; k <= 10; ++k) factors.push_back(k);
  } else {
    factors.push_back(opt.detector.threshold_factor);
  }
  std::optional<MultiPositionCalibration> best;
  core::Status last = core::Status::not_found("calibrate_multi_position: no threshold factor tried");
  std::size_t most_found = 0;
  for (double fct : factors) {
    StaticDetectorOptions d = opt.detector;
    d.threshold_factor = fct;
    auto det = detect_static_intervals(s, d);
    if (!det.ok()) return det.status().with_context("calibrate_multi_position");
    most_found = std::max(most_found, det->intervals.size());
    if (det->intervals.size() < opt.min_static_intervals) {
      last = detail::too_few_intervals(det->intervals.size(), opt.min_static_intervals, fct, det->threshold)
                 .with_context("calibrate_multi_position");
      continue;
    }
    auto acc = calibrate_accelerometer(det->intervals, opt.gravity_mps2, opt.initial_accel, opt.min_static_intervals,
                                       opt.max_iterations);
    if (!acc.ok()) {
      last = acc.status().with_context("calibrate_multi_position (threshold factor " + core::to_text(fct) + ")");
      continue;
    }
    if (!best || acc->s0 < best->accel.s0) {
      MultiPositionCalibration c;
      c.accel = *acc;
      c.detection = *det;
      c.threshold_factor = fct;
      best = c;
    }
  }
  if (!best) return last;
  MultiPositionCalibration& c = *best;
  if (opt.initial_accel) {
    c.initial_accel = *opt.initial_accel;
  } else {
    Eigen::Vector3d ctr;
    double r = 1.0;
    detail::sphere_fit(c.detection.intervals, ctr, r);
    const double sc = opt.gravity_mps2 / r;
    c.initial_accel.scale_error = Eigen::Vector3d::Constant(sc - 1.0);
    c.initial_accel.bias = -sc * ctr;
  }
  c.norm_initial = norm_spread(c.detection.intervals, c.initial_accel);
  c.norm_calibrated = norm_spread(c.detection.intervals, c.accel.model);
  if (opt.calibrate_gyro) {
    auto gy = calibrate_gyroscope(s, c.detection.intervals, c.accel.model, opt.initial_gyro, opt.max_iterations);
    if (!gy.ok()) return gy.status().with_context("calibrate_multi_position");
    c.gyro = *gy;
    c.gyro_calibrated = true;
  }
  return c;
}

}  // namespace iso::imu
