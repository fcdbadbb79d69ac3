#pragma once
/// \file
/// Synchronisation delay calibration (thesis §7.5, Tab. 7.18, Fig. 7.23). Delay convention of the
/// whole library: dt = t_exposure - t_mark (the camera exposed dt after the registered time mark).
///
/// Four methods (§7.5.2):
///   I   residual trend: indirect SO on the GCPs only, then per image the camera-derived antenna
///       position minus the GNSS position at the mark, expressed in the camera frame,
///         r_i^c = R_m^c,i (X0_i + R_c^m,i A^c - X_gnss(t_mark,i)) = V_i^c dt + a1,
///       fitted by least squares (eq 7.5.1 generalised to 3D: slope a0 = dt on the velocity in the
///       camera frame, offset a1 a constant vector in c that absorbs lever-arm and IO errors). The sign
///       comes from the camera frame (x forward): a positive dt puts the camera ahead of the GNSS mark
///       along track, r_x^c = +|V| dt. In the mapping frame the sign flips with the flight direction.
///   II  absolute spatio-temporal position with velocities (eq 4.7.1) + absolute attitude (P, A, V)
///   III absolute positions + spatio-temporal attitude with angular rates (eqs 4.7.2-4.7.4) (P, A, Ar)
///   IV  both spatio-temporal models (P, V, A, Ar)
/// all with the GCPs. With a trajectory, every method runs the loop of Fig. 7.23
/// (`trajectory::iterate_delay`): interpolate the navigation states at t_mark + dt, estimate the
/// correction of dt (methods II-IV: an adjustment whose dt starts at 0; method I: the trend of the
/// re-extracted positions against one indirect SO), re-extract, until the correction is below the
/// tolerance. Without a trajectory one pass on the block's observations at the marks.
///
/// Observability report (§6.2, §7.5): dt is separable from a constant offset only through the
/// variation of the velocity in the camera frame. Warnings (ids in `DelayWarning::id`):
///   ground_speed_variation_small  std of the ground speed < `min_speed_std_mps`
///   lever_arm_free, principal_point_free, gnss_shift_free
///                                 parameters dt correlates with are estimated (II-IV); the thesis
///                                 fixes them from another project when dt is wanted precisely
///   delay_correlated              |rho(dt, p)| >= `correlation_warning` (named)
///   delay_not_observable          small speed variation and a free correlated parameter (method I:
///                                 always its offset a1), or |rho| >= `max_correlation`
///   not_converged                 the Fig. 7.23 loop reached max_iterations
///
/// The adjustment is passed in as a callable `orient(const ImageBlock&, const OrientationConfig&)
/// -> core::Result<OrientationResult>`; this header never instantiates `method::orient`.
///
/// Example:
/// \code
///   DelayCalibrationOptions o;
///   o.method = DelayMethod::kPositionVelocityAttitudeRate;  // IV
///   auto d = calibrate_delay(block, trajectory, o, my_orient);
///   if (d.ok()) std::printf("%s", format_delay_table({*d}).c_str());
/// \endcode

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/trajectory/delay_iteration.hpp"
#include "iso/trajectory/nav_sample.hpp"
#include "iso/trajectory/trajectory.hpp"

namespace iso::method {

enum class DelayMethod {
  kResidualTrend,                ///< I   (GCPs)
  kPositionVelocity,             ///< II  (P, A, V + GCPs)
  kAttitudeRate,                 ///< III (P, A, Ar + GCPs)
  kPositionVelocityAttitudeRate  ///< IV  (P, V, A, Ar + GCPs)
};

inline const char* roman(DelayMethod m) {
  switch (m) {
    case DelayMethod::kResidualTrend: return "I";
    case DelayMethod::kPositionVelocity: return "II";
    case DelayMethod::kAttitudeRate: return "III";
    case DelayMethod::kPositionVelocityAttitudeRate: return "IV";
  }
  return "?";
}

/// The observations of a method as in Tab. 7.18.
inline const char* observations_of(DelayMethod m) {
  switch (m) {
    case DelayMethod::kResidualTrend: return "GCPs";
    case DelayMethod::kPositionVelocity: return "PAV + GCPs";
    case DelayMethod::kAttitudeRate: return "PAAr + GCPs";
    case DelayMethod::kPositionVelocityAttitudeRate: return "PVAAr + GCPs";
  }
  return "?";
}

struct DelayCalibrationOptions {
  DelayMethod method = DelayMethod::kPositionVelocityAttitudeRate;
  /// The adjustment. Method I switches its aerial control off (indirect SO on the GCPs, lever-arm
  /// fixed at the block's value); II-IV switch absolute position and attitude control and the
  /// delay on, with velocities (II, IV) and angular rates (III, IV). IO, lever-arm, boresight and
  /// GNSS-shift settings are taken as given (the thesis: IO and lever-arm known, boresight free).
  OrientationConfig base = OrientationConfig::spatio_temporal();
  /// The Fig. 7.23 loop (with a trajectory): initial dt, tolerance on the correction, passes.
  trajectory::DelayIterationOptions iteration{0.0, 1e-5, 6, 1.0};
  int set = 0;                     ///< the IMU set whose observations come from the trajectory
  double min_speed_std_mps = 0.5;  ///< ground-speed variation below this: warning
  double correlation_warning = 0.9;  ///< |rho(dt, p)| above this: delay_correlated
  double max_correlation = 0.99;     ///< |rho(dt, p)| above this: delay_not_observable
};

/// A named warning of the observability report (ids in the file comment).
struct DelayWarning {
  std::string id;
  std::string message;
};

/// Method I: one image of the residual trend (the plot of Fig. 7.24).
struct DelayTrendPoint {
  int image = -1;
  std::string image_id;
  Eigen::Vector3d velocity_in_c_mps = Eigen::Vector3d::Zero();  ///< V^c (x: along track)
  Eigen::Vector3d residual_in_c_m = Eigen::Vector3d::Zero();    ///< r^c (camera-derived - GNSS)
};

struct DelayCalibrationResult {
  DelayMethod method = DelayMethod::kPositionVelocityAttitudeRate;
  double delay_s = 0.0;  ///< dt = t_exposure - t_mark
  double sigma_s = 0.0;  ///< a-posteriori (method I: of the trend fit)
  int iterations = 0;    ///< passes of the Fig. 7.23 loop (1 without a trajectory)
  bool converged = false;
  bool re_extracted = false;  ///< the states came from the trajectory at t_mark + dt
  std::vector<double> delay_history_s;  ///< dt after each pass (first: the initial value)
  // ground speed |V_horizontal| over the events
  double speed_mean_mps = 0.0, speed_std_mps = 0.0, speed_min_mps = 0.0, speed_max_mps = 0.0;
  // method I
  Eigen::Vector3d trend_offset_in_c_m = Eigen::Vector3d::Zero();  ///< a1 of the last fit
  /// The residuals of the first pass (states at t_mark + initial dt): the plot of Fig. 7.24, slope dt.
  std::vector<DelayTrendPoint> trend;
  std::vector<Correlation> delay_correlations;  ///< |rho(dt, p)| >= correlation_warning
  std::vector<DelayWarning> warnings;
  std::vector<std::string> notes;
  OrientationResult adjustment;  ///< the last adjustment (method I: the indirect SO)

  bool has_warning(const std::string& id) const {
    return std::any_of(warnings.begin(), warnings.end(), [&](const DelayWarning& w) { return w.id == id; });
  }
  bool observable() const { return !has_warning("delay_not_observable"); }
};

namespace detail {

/// Method I fit: r_i^c = V_i^c a0 + a1 over the images of the block with GNSS position and a
/// velocity (aerial velocity; else a central difference of the GNSS positions of the neighbours in
/// the strip). Unknowns (a0, a1) by least squares on all three components.
struct TrendFit {
  double a0 = 0.0, sigma_a0 = 0.0, rho_a0_a1x = 0.0;
  Eigen::Vector3d a1 = Eigen::Vector3d::Zero();
  std::vector<DelayTrendPoint> points;
};

template <class Lazy = void>
core::Result<TrendFit> fit_residual_trend(const ImageBlock& adjusted, const std::vector<AerialObservation>& aerial, int set) {
  // velocity fallback: neighbours of the same strip in time
  std::vector<int> idx;
  for (std::size_t k = 0; k < aerial.size(); ++k)
    if (aerial[k].set == set && aerial[k].has_position) idx.push_back(static_cast<int>(k));
  auto time_of = [&](int k) { return adjusted.images[static_cast<std::size_t>(aerial[static_cast<std::size_t>(k)].image)].time_s; };
  auto strip_of = [&](int k) { return adjusted.images[static_cast<std::size_t>(aerial[static_cast<std::size_t>(k)].image)].strip; };
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return strip_of(a) != strip_of(b) ? strip_of(a) < strip_of(b) : time_of(a) < time_of(b);
  });
  TrendFit f;
  Eigen::Matrix4d N = Eigen::Matrix4d::Zero();
  Eigen::Vector4d n = Eigen::Vector4d::Zero();
  for (std::size_t q = 0; q < idx.size(); ++q) {
    const AerialObservation& a = aerial[static_cast<std::size_t>(idx[q])];
    const Image& im = adjusted.images[static_cast<std::size_t>(a.image)];
    if (!im.has_eo) continue;
    Eigen::Vector3d v;
    if (a.has_velocity) {
      v = a.velocity_in_m;
    } else {
      const bool prev = q > 0 && strip_of(idx[q - 1]) == im.strip && im.strip >= 0;
      const bool next = q + 1 < idx.size() && strip_of(idx[q + 1]) == im.strip && im.strip >= 0;
      if (!prev && !next) continue;
      const AerialObservation& p = aerial[static_cast<std::size_t>(idx[prev ? q - 1 : q])];
      const AerialObservation& x = aerial[static_cast<std::size_t>(idx[next ? q + 1 : q])];
      const double dtm = time_of(idx[next ? q + 1 : q]) - time_of(idx[prev ? q - 1 : q]);
      if (!(dtm > 0)) continue;
      v = (x.position_in_m - p.position_in_m) / dtm;
    }
    const Eigen::Matrix3d m_from_c = lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    DelayTrendPoint pt;
    pt.image = a.image;
    pt.image_id = im.id;
    pt.velocity_in_c_mps = m_from_c.transpose() * v;
    pt.residual_in_c_m = m_from_c.transpose() * (im.x0_in_m + m_from_c * adjusted.system.lever_arm_in_c - a.position_in_m);
    Eigen::Matrix<double, 3, 4> A;
    A.col(0) = pt.velocity_in_c_mps;
    A.rightCols<3>().setIdentity();
    N += A.transpose() * A;
    n += A.transpose() * pt.residual_in_c_m;
    f.points.push_back(std::move(pt));
  }
  const int m = static_cast<int>(f.points.size());
  if (m < 4)
    return core::Status::invalid_argument("delay method I (residual trend): " + core::to_text(m) +
                                          " images with an adjusted EO, a GNSS position and a velocity, need at least 4 "
                                          "(unknowns: dt and a 3D offset)");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(N);
  if (!(es.eigenvalues().minCoeff() > 1e-12 * es.eigenvalues().maxCoeff()))
    return core::Status::rank_deficient("delay method I (residual trend): the velocities in the camera frame do not vary "
                                        "(normal matrix singular, eigenvalues " + core::to_text(es.eigenvalues().minCoeff()) +
                                        " .. " + core::to_text(es.eigenvalues().maxCoeff()) +
                                        "): dt cannot be separated from a constant offset");
  const Eigen::Matrix4d Q = N.inverse();
  const Eigen::Vector4d u = Q * n;
  double vtv = 0;
  for (const auto& p : f.points) {
    const Eigen::Vector3d e = p.velocity_in_c_mps * u[0] + u.tail<3>() - p.residual_in_c_m;
    vtv += e.squaredNorm();
  }
  const double s0 = std::sqrt(vtv / std::max(1, 3 * m - 4));
  f.a0 = u[0];
  f.a1 = u.tail<3>();
  f.sigma_a0 = s0 * std::sqrt(Q(0, 0));
  f.rho_a0_a1x = Q(0, 1) / std::sqrt(Q(0, 0) * Q(1, 1));
  return f;
}

/// Replaces the set's aerial observations of `block` by the states at t_mark + dt.
inline void apply_states(ImageBlock& block, const std::vector<int>& which, const std::vector<trajectory::NavSample>& states) {
  for (std::size_t q = 0; q < which.size(); ++q) {
    AerialObservation& a = block.aerial[static_cast<std::size_t>(which[q])];
    const trajectory::NavSample& s = states[q];
    auto take = [](Eigen::Vector3d& dst, const Eigen::Vector3d& src) {
      if (src.allFinite() && src.minCoeff() > 0) dst = src;
    };
    a.position_in_m = s.position_in_n;
    take(a.sigma_position_m, s.sigma_position_m);
    a.has_velocity = s.has_velocity;
    if (s.has_velocity) {
      a.velocity_in_m = s.velocity_in_n;
      take(a.sigma_velocity_mps, s.sigma_velocity_mps);
    }
    a.has_attitude = a.has_attitude && s.has_attitude;
    if (a.has_attitude) {
      a.m_from_b = s.n_from_b;
      take(a.sigma_attitude_rad, s.sigma_attitude_rad);
    }
    a.has_angular_rate = s.has_angular_rate;
    if (s.has_angular_rate) {
      a.angular_rate_in_b = s.angular_rate_in_b;
      take(a.sigma_angular_rate_radps, s.sigma_angular_rate_radps);
    }
  }
}

template <class OrientFn>
core::Result<DelayCalibrationResult> calibrate_delay_impl(const ImageBlock& block, const trajectory::Trajectory* traj,
                                                          const DelayCalibrationOptions& options, OrientFn&& orient) {
  const std::string who = std::string("delay calibration, method ") + roman(options.method);
  const DelayMethod method = options.method;
  if (!(options.min_speed_std_mps >= 0) || !(options.correlation_warning > 0 && options.correlation_warning <= 1) ||
      !(options.max_correlation > 0 && options.max_correlation <= 1) || !std::isfinite(options.iteration.initial_delay_s))
    return core::Status::invalid_argument(who + ": options need min_speed_std_mps >= 0, correlation thresholds in (0, 1], "
                                          "a finite initial delay");
  if (core::Status s = block.validate(); !s.ok()) return s.with_context(who);
  // the events of the set
  std::vector<int> which;
  std::vector<double> t_mark;
  int with_velocity = 0, with_rate = 0, with_attitude = 0;
  for (std::size_t k = 0; k < block.aerial.size(); ++k) {
    const AerialObservation& a = block.aerial[k];
    if (a.set != options.set || !a.has_position) continue;
    which.push_back(static_cast<int>(k));
    t_mark.push_back(block.images[static_cast<std::size_t>(a.image)].time_s);
    with_velocity += a.has_velocity ? 1 : 0;
    with_rate += a.has_angular_rate ? 1 : 0;
    with_attitude += a.has_attitude ? 1 : 0;
  }
  if (which.empty())
    return core::Status::invalid_argument(who + ": no aerial observation of IMU set " + core::to_text(options.set) +
                                          " with a GNSS position (" + core::to_text(block.aerial.size()) + " aerial observations)");
  if (traj != nullptr && !traj->samples().empty()) {
    // the trajectory decides what is available after re-extraction
    const auto& s0 = traj->samples().front();
    with_velocity = s0.has_velocity ? static_cast<int>(which.size()) : 0;
    with_rate = s0.has_angular_rate ? static_cast<int>(which.size()) : 0;
    with_attitude = s0.has_attitude ? with_attitude : 0;
  }
  const bool need_v = method == DelayMethod::kPositionVelocity || method == DelayMethod::kPositionVelocityAttitudeRate;
  const bool need_r = method == DelayMethod::kAttitudeRate || method == DelayMethod::kPositionVelocityAttitudeRate;
  if (need_v && with_velocity == 0)
    return core::Status::invalid_argument(who + " (" + observations_of(method) + "): no velocity observations "
                                          "(AerialObservation::has_velocity / NavSample::has_velocity)");
  if (need_r && (with_rate == 0 || with_attitude == 0))
    return core::Status::invalid_argument(who + " (" + observations_of(method) + "): needs images with attitude and angular rates (" +
                                          core::to_text(with_attitude) + " with attitude, " + core::to_text(with_rate) +
                                          " with angular rates)");

  DelayCalibrationResult res;
  res.method = method;
  OrientationConfig cfg = options.base;
  cfg.covariance = true;
  cfg.correlation_threshold = std::min(cfg.correlation_threshold, options.correlation_warning);
  if (method == DelayMethod::kResidualTrend) {
    cfg.position = ControlMode::kNone;
    cfg.attitude = ControlMode::kNone;
    cfg.estimate_delay = false;
    cfg.free_lever_arm = false;
    cfg.free_boresight = false;
    cfg.gnss_shift_per_strip = false;
    cfg.name = options.base.name + " / delay I (indirect SO)";
  } else {
    cfg.position = ControlMode::kAbsolute;
    cfg.attitude = ControlMode::kAbsolute;
    cfg.estimate_delay = true;
    cfg.use_velocity = need_v;
    cfg.use_angular_rate = need_r;
    cfg.name = options.base.name + " / delay " + roman(method);
  }

  // Method I: one indirect SO, then the trend of the (re-extracted) positions.
  OrientationResult so;
  if (method == DelayMethod::kResidualTrend) {
    auto r = orient(block, cfg);
    if (!r.ok()) {
      core::Status st = r.status();
      return st.with_context(who + ": indirect SO on the GCPs");
    }
    so = std::move(*r);
  }
  ImageBlock current = block;
  double last_sigma = 0.0;
  TrendFit last_fit;
  std::vector<DelayTrendPoint> first_trend;
  OrientationResult last;
  auto estimate = [&](ImageBlock b) -> core::Result<double> {
    if (method == DelayMethod::kResidualTrend) {
      auto f = fit_residual_trend(so.adjusted, b.aerial, options.set);
      if (!f.ok()) return f.status();
      last_sigma = f->sigma_a0;
      if (first_trend.empty()) first_trend = f->points;
      last_fit = std::move(*f);
      return last_fit.a0;
    }
    b.system.delay_s = 0.0;
    auto r = orient(b, cfg);
    if (!r.ok()) return r.status();
    double corr = r->adjusted.system.delay_s;
    last_sigma = 0.0;
    for (const auto& p : r->parameters)
      if (p.name == "delay_s") last_sigma = p.sigma;
    // next pass starts from this adjustment
    current.images = r->adjusted.images;
    current.points = r->adjusted.points;
    current.cameras = r->adjusted.cameras;
    current.system.lever_arm_in_c = r->adjusted.system.lever_arm_in_c;
    current.system.boresight_delta = r->adjusted.system.boresight_delta;
    current.system.boresight_delta_per_set = r->adjusted.system.boresight_delta_per_set;
    last = std::move(*r);
    return corr;
  };

  if (traj != nullptr) {
    auto states_estimate = [&](const std::vector<trajectory::NavSample>& states, double) -> core::Result<double> {
      ImageBlock b = current;
      apply_states(b, which, states);
      return estimate(std::move(b));
    };
    auto it = trajectory::iterate_delay(*traj, t_mark, states_estimate, options.iteration);
    if (!it.ok()) {
      core::Status st = it.status();
      return st.with_context(who);
    }
    res.delay_s = it->delay_s;
    res.iterations = it->iterations;
    res.converged = it->converged;
    res.delay_history_s = it->delay_history_s;
    res.re_extracted = true;
  } else {
    // one pass at the marks: the estimate is dt itself (the models are in dt, not in a correction)
    ImageBlock b = current;
    if (method == DelayMethod::kResidualTrend) {
      auto c = estimate(b);
      if (!c.ok()) return c.status().with_context(who);
      res.delay_s = *c;
    } else {
      b.system.delay_s = options.iteration.initial_delay_s;
      auto r = orient(b, cfg);
      if (!r.ok()) {
        core::Status st = r.status();
        return st.with_context(who);
      }
      res.delay_s = r->adjusted.system.delay_s;
      for (const auto& p : r->parameters)
        if (p.name == "delay_s") last_sigma = p.sigma;
      last = std::move(*r);
    }
    res.iterations = 1;
    res.converged = true;
    res.delay_history_s = {options.iteration.initial_delay_s, res.delay_s};
    res.notes.push_back("no trajectory: one pass on the observations at the time marks (no re-extraction, Fig. 7.23)");
  }
  res.sigma_s = last_sigma;
  if (method == DelayMethod::kResidualTrend) {
    res.trend_offset_in_c_m = last_fit.a1;
    res.trend = std::move(first_trend);
    res.adjustment = std::move(so);
  } else {
    res.adjustment = std::move(last);
  }

  // ---- observability report
  std::vector<double> speeds;
  {
    const ImageBlock& ab = res.adjustment.adjusted;
    if (method == DelayMethod::kResidualTrend) {
      for (const auto& p : res.trend) {
        const Eigen::Matrix3d m_from_c = lie::rotation_from_angle_axis<double>(ab.images[static_cast<std::size_t>(p.image)].w_m_from_c);
        speeds.push_back((m_from_c * p.velocity_in_c_mps).head<2>().norm());
      }
    } else {
      for (const auto& a : ab.aerial)
        if (a.set == options.set && a.has_velocity) speeds.push_back(a.velocity_in_m.head<2>().norm());
    }
  }
  if (!speeds.empty()) {
    double s = 0, s2 = 0;
    for (double v : speeds) s += v;
    res.speed_mean_mps = s / speeds.size();
    for (double v : speeds) s2 += (v - res.speed_mean_mps) * (v - res.speed_mean_mps);
    res.speed_std_mps = speeds.size() > 1 ? std::sqrt(s2 / (speeds.size() - 1)) : 0.0;
    res.speed_min_mps = *std::min_element(speeds.begin(), speeds.end());
    res.speed_max_mps = *std::max_element(speeds.begin(), speeds.end());
  } else {
    res.notes.push_back("no velocities: ground-speed variation not assessed");
  }
  auto warn = [&](std::string id, std::string msg) { res.warnings.push_back({std::move(id), std::move(msg)}); };
  std::string buf;
  const bool slow_variation = !speeds.empty() && res.speed_std_mps < options.min_speed_std_mps;
  if (slow_variation) {
    buf = core::format(
        "ground speed %.2f +- %.2f m/s (%.2f .. %.2f): variation below %.2f m/s; a delay acts like a constant "
        "along-track offset (fly with and against the wind, vary the speed)",
        res.speed_mean_mps, res.speed_std_mps, res.speed_min_mps, res.speed_max_mps, options.min_speed_std_mps);
    warn("ground_speed_variation_small", buf);
  }
  std::vector<std::string> free_correlated;
  if (method != DelayMethod::kResidualTrend) {
    if (cfg.free_lever_arm) {
      free_correlated.push_back("lever-arm");
      warn("lever_arm_free", "the lever-arm is estimated: at constant speed it absorbs V dt (fix it from a static calibration, §6.2.2)");
    }
    bool pp = false;
    for (const auto& c : block.cameras) {  // x0 y0 (thesis) or cx cy (the last two of the pixel models)
      const std::size_t n = c.free.size();
      if (is_photogrammetric(c.model)) pp = pp || c.free[1] || c.free[2];
      else if (c.model != CameraModel::kBal && n >= 2) pp = pp || c.free[n - 2] || c.free[n - 1];
    }
    if (pp) {
      free_correlated.push_back("principal point");
      warn("principal_point_free", "the principal point is estimated: it correlates with dt through the EO (§7.5; "
                                   "calibrate it in another block, Tab. 7.16)");
    }
    if (cfg.gnss_shift_per_strip) {
      free_correlated.push_back("GNSS shift per strip");
      warn("gnss_shift_free", "a GNSS shift per strip is estimated: at constant speed per strip it absorbs V dt");
    }
  } else {
    free_correlated.push_back("the trend offset a1");
  }
  double max_rho = 0.0;
  std::string max_with;
  if (method == DelayMethod::kResidualTrend) {
    if (std::abs(last_fit.rho_a0_a1x) >= options.correlation_warning)
      res.delay_correlations.push_back({"delay_s", "trend_offset_x_m", last_fit.rho_a0_a1x});
  } else {
    for (const auto& c : res.adjustment.correlations)
      if ((c.a == "delay_s" || c.b == "delay_s") && std::abs(c.rho) >= options.correlation_warning)
        res.delay_correlations.push_back(c);
  }
  for (const auto& c : res.delay_correlations) {
    buf = core::format("rho(%s, %s) = %.3f", c.a.c_str(), c.b.c_str(), c.rho);
    warn("delay_correlated", buf);
    if (std::abs(c.rho) > max_rho) {
      max_rho = std::abs(c.rho);
      max_with = c.a == "delay_s" ? c.b : c.a;
    }
  }
  if ((slow_variation && !free_correlated.empty()) || max_rho >= options.max_correlation) {
    std::string msg = "dt is not observable: ";
    if (slow_variation) {
      msg += "the ground speed hardly varies and ";
      for (std::size_t k = 0; k < free_correlated.size(); ++k) msg += (k ? ", " : "") + free_correlated[k];
      msg += free_correlated.size() > 1 ? " are free" : " is free";
    }
    if (max_rho >= options.max_correlation) {
      buf = core::format("%s|rho(dt, %s)| = %.3f >= %.3f", slow_variation ? "; " : "", max_with.c_str(), max_rho,
                         options.max_correlation);
      msg += buf;
    }
    warn("delay_not_observable", msg);
  }
  if (!res.converged) {
    warn("not_converged", "the re-extraction loop (Fig. 7.23) stopped after " + core::to_text(res.iterations) +
                              " passes with the last correction above " + core::to_text(options.iteration.tolerance_s) + " s");
  }
  return res;
}

}  // namespace detail

/// With the trajectory: the Fig. 7.23 loop (states re-extracted at t_mark + dt for the aerial
/// observations of `options.set`; the trajectory is in the mapping frame, positions of the antenna).
/// Errors: no aerial positions of the set, the method's observations missing (velocities for
/// II/IV, attitude and rates for III/IV), fewer than 4 usable images (I), events outside the
/// trajectory, an adjustment's error; all named.
template <class OrientFn>
core::Result<DelayCalibrationResult> calibrate_delay(const ImageBlock& block, const trajectory::Trajectory& trajectory,
                                                     const DelayCalibrationOptions& options, OrientFn&& orient) {
  return detail::calibrate_delay_impl(block, &trajectory, options, orient);
}

/// Without a trajectory: one pass on the block's observations at the marks.
template <class OrientFn>
core::Result<DelayCalibrationResult> calibrate_delay(const ImageBlock& block, const DelayCalibrationOptions& options,
                                                     OrientFn&& orient) {
  return detail::calibrate_delay_impl(block, nullptr, options, orient);
}

/// Tab. 7.18: method, observations, dt and sigma (ms), passes, warnings.
inline std::string format_delay_table(const std::vector<DelayCalibrationResult>& rows) {
  std::string s = "Method  Observations    Time delay [ms]   sigma [ms]  passes  warnings\n";
  std::string buf;
  for (const auto& r : rows) {
    buf = core::format("%-6s  %-14s  %15.2f   %10.2f  %6d  ", roman(r.method), observations_of(r.method), 1e3 * r.delay_s,
                       1e3 * r.sigma_s, r.iterations);
    s += buf;
    for (std::size_t k = 0; k < r.warnings.size(); ++k) s += (k ? ", " : "") + r.warnings[k].id;
    if (r.warnings.empty()) s += "-";
    s += "\n";
  }
  return s;
}

}  // namespace iso::method
