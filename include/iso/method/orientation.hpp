#pragma once
/// \file
/// The orientation methods of the thesis (§2.6, ch. 4, §7.3-7.5) as configurations of one bundle
/// adjustment of an `ImageBlock`, solved by any `solve` backend chosen at compile time:
///   auto result = orient(block, OrientationConfig::iso_full_aerial_control(),
///                        solve::LevenbergMarquardt<solve::linear::SchurDense>{});
///
/// | preset                        | image obs        | GCP | position control | attitude control |
/// |-------------------------------|------------------|-----|------------------|------------------|
/// | indirect_so                   | ties + GCP       | yes | -                | -                |
/// | iso_absolute_position         | ties + GCP       | yes | absolute 4.5.1   | -                |
/// | iso_relative_position         | ties + GCP       | yes | relative 4.6.1   | -                |
/// | iso_full_aerial_control       | ties + GCP       | yes | absolute         | absolute 4.5.2   |
/// | iso_relative_attitude         | ties + GCP       | yes | absolute         | relative 4.6.2   |
/// | fast_at (boresight known)     | GCP (+ ChP)      | yes | absolute         | absolute         |
/// | spatio_temporal               | ties + GCP       | yes | abs. + V, dt 4.7.1 | abs. + rates 4.7.2-4 |
/// Direct georeferencing (DiSO, no adjustment) is `direct_georeferencing` in `direct.hpp`.
///
/// Unknowns: EO per image (X0, w), tie and control points, and, as configured, the camera IO subset,
/// lever-arm, boresight misalignment delta (R_b^c = exp(delta) M; one per navigation set with
/// attitude, redundant IMUs Tab. 7.14, unless `shared_boresight`), a GNSS shift per strip,
/// velocities and body rates per event (spatio-temporal) and the delay dt. Lever-arm, shifts and dt
/// are common to all navigation sets. The surveyed coordinates of check points never enter the
/// adjustment (with `check_points_as_ties` their image observations do, as tie points, TopoBun §4.1):
/// they are intersected afterwards from the adjusted orientation and compared with their surveyed
/// coordinates (thesis tables 7.2-7.19).
///
/// Every camera model of the block (`camera_model.hpp`) enters through its own image-point
/// observation (the fused thesis kernel for the thesis camera, `observation::ImagePoint<Model>` for
/// the others), in the model's image unit. Control is chosen per event (`AerialObservation::
/// position_control` / `attitude_control`; default: the config's), so one block may carry absolute
/// positions on some images and relative ones on the others (CR1 B2/C2). User-defined groups
/// (`config.user_groups`) add any observation solve accepts and are reported by name;
/// `config.before_solve` sees the complete problem. The datum is whatever the normal equations say:
/// with fewer than 3 GCPs and 3 absolute positions it is checked before solving
/// (`solve::datum_report`), and a defect names the unknowns that are free. Settings that would be
/// ignored in a combination are errors naming both (`detail::check_combinations`).
///
/// Stochastic output (§4.10, `orientation_result.hpp`): sigma0 and r = n - u; residual RMS per
/// observation type; redundancy numbers; with `config.data_snooping`, Baarda's data snooping (eq
/// 4.10.15, the rejected observations are listed with w_i); with `config.covariance`, a-posteriori
/// sigmas of the named calibration parameters (IO, lever-arm, boresight(s), dt, GNSS shifts, and the
/// EO of `config.correlated_images`) and their correlations above `config.correlation_threshold`, and
/// the EO and object-point precision (marginal covariances through the Schur complement).
///
/// Stochastic model: image sigma per measurement, GCP sigmas, GNSS/IMU sigmas per event (attitude
/// residuals in the camera-aligned body axes), eq 4.9.1 for relative positions, eq 4.9.2 for relative
/// attitude when a gyro model is given (otherwise the root sum square of the two absolute sigmas).

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/intersection.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/observation/absolute_attitude.hpp"
#include "iso/observation/absolute_position.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/observation/prior.hpp"
#include "iso/observation/relative_position.hpp"
#include "iso/observation/rolling_shutter_image_point.hpp"
#include "iso/observation/spatio_temporal.hpp"
#include "iso/observation/stochastic.hpp"
#include "iso/solve/covariance.hpp"
#include "iso/solve/data_snooping.hpp"
#include "iso/solve/memory.hpp"
#include "iso/solve/problem.hpp"
#include "iso/solve/statistics.hpp"
#include "iso/solve/solve.hpp"
#include "iso/solve/whitened.hpp"

namespace iso::method {

enum class ControlMode { kNone, kAbsolute, kRelative };

class UserGroupContext;

/// A user-defined observation group: any observation the solve module accepts (a taped distance
/// between two points, a rolling-shutter image point, a height constraint), added by `add` through
/// the context (which gives the parameter blocks of the block's unknowns and whitens and tags the
/// residuals) and reported under `name` like the built-in groups: residual RMS, redundancy, data
/// snooping.
struct UserGroup {
  std::string name;
  std::function<core::Status(UserGroupContext&)> add;
};

struct OrientationConfig {
  std::string name = "custom";
  bool use_tie_points = true;
  bool use_control_points = true;
  /// The check points' image observations enter the adjustment as tie points (TopoBun §4.1; the
  /// thesis' Fast AT, §7.4, uses the image observations of GCPs and check points). They are still
  /// reported as check points: intersected from the final orientation and compared with their
  /// surveyed coordinates, which never enter.
  bool check_points_as_ties = false;
  /// User-defined observation groups (see UserGroup), added after the built-in ones.
  std::vector<UserGroup> user_groups;
  /// Called with the complete problem before it is solved (the escape hatch of Ceres' Problem and
  /// COLMAP's BundleAdjuster::Problem()): set blocks constant, add a loss, inspect it. An error
  /// stops the orientation with that error.
  std::function<core::Status(solve::Problem&, const UserGroupContext&)> before_solve;
  ControlMode position = ControlMode::kNone;
  ControlMode attitude = ControlMode::kNone;
  bool gnss_shift_per_strip = false;  ///< S^m per strip (eq 4.5.1)
  /// S^m + D^m (t - t_ref) per strip (eq 4.5.1; implies the shift). t_ref is the time of the strip's
  /// first image with a GNSS position; D^m in m/s. Not combined with the spatio-temporal position
  /// model (dt), which keeps the shift only.
  bool gnss_drift_per_strip = false;
  bool estimate_delay = false;        ///< spatio-temporal models with dt (eqs 4.7.1-4.7.4)
  bool use_velocity = true;           ///< with estimate_delay: position model with V (methods II, IV)
  bool use_angular_rate = true;       ///< with estimate_delay: attitude model with rates (III, IV)
  bool free_lever_arm = false;
  double lever_arm_prior_sigma_m = 0.0;  ///< > 0: weighted prior at the block's value
  bool free_boresight = false;
  double boresight_prior_sigma_rad = 0.0;  ///< > 0 (with free_boresight): weighted prior at the block's value
  /// Redundant navigation systems (`AerialObservation::set`, Tab. 7.14). false (default): every set
  /// with attitude observations has its own boresight delta block (thesis §7.4.3: each IMU needs its
  /// own boresight), started at `SystemCalibration::boresight_delta_of(set)`, free with
  /// `free_boresight`, each with the prior, written back per set. true: one boresight for all sets
  /// (`boresight_delta`; the per-set values are ignored and left unchanged), e.g. IMUs whose mutual
  /// misalignment was removed beforehand. The lever-arm, GNSS shifts/drifts and dt are common to all
  /// sets either way.
  bool shared_boresight = false;
  double delay_prior_sigma_s = 0.0;        ///< > 0 (with estimate_delay): weighted prior at the block's dt
  // Camera IO priors: CameraIo::prior_sigma > 0 on a free IO parameter (weighted, at the block's value).
  double max_pair_separation_s = 10.0;  ///< relative control pairs: same strip, |t_j - t_i| <= this
  observation::GyroRelativeModel gyro{};  ///< eq 4.9.2; zero ARW and drift: RSS of absolute sigmas

  // Stochastic output (§4.10).
  bool covariance = true;            ///< sigmas of parameters, EO and points (cofactors via Schur; on the backend's solver threads)
  bool redundancy_numbers = true;    ///< r_i per observation (needed by data snooping)
  double correlation_threshold = 0.8;  ///< report |rho| >= this among the named parameters
  /// Ids of images whose EO joins the joint covariance of the named parameters (Tab. 7.7: lever-arm
  /// vs X0, Y0, Z0 of an image). Each adds `<id>/X0_m`, `<id>/Y0_m`, `<id>/Z0_m` (projection centre,
  /// mapping frame) and `<id>/omega_rad`, `<id>/phi_rad`, `<id>/kappa_rad` to `parameters`: the
  /// omega-phi-kappa angles of R_c^m (eq 4.2.2), with sigmas and correlations propagated from the
  /// tangent of the adjustment (the right perturbation d, R_c^m = R(w) exp([d]x)) by
  /// J = ∂(ω, φ, κ)/∂d (`lie::opk_from_right_tangent_jacobian`), as `EoPrecision::sigma_opk_rad`.
  /// An id not in the block is an error, and so are a non-empty list with `covariance = false` and
  /// a named image at the gimbal lock (φ = ±90°, where ω and κ are not separable).
  std::vector<std::string> correlated_images;
  /// Scale the cofactors by the a-priori sigma0 = 1 instead of the a-posteriori one (accuracy
  /// prediction on noise-free blocks, where the a-posteriori sigma0 is ~0).
  bool sigmas_from_a_priori = false;
  bool data_snooping = false;        ///< Baarda data snooping (eq 4.10.15)
  double snooping_critical_value = 3.29;  ///< |w| above this is rejected (alpha 0.001, two-sided)
  bool snooping_multiple = false;    ///< reject all above the critical value per cycle (else the largest)

  // The presets of Tab. 4.1 and ch. 7: the compositions of adjustment.hpp flattened
  // (`presets::X().to_config()`; defined there).
  static OrientationConfig indirect_so();
  static OrientationConfig iso_absolute_position();
  static OrientationConfig iso_relative_position();
  static OrientationConfig iso_full_aerial_control();
  static OrientationConfig iso_relative_attitude();
  /// Fast AT (§7.4): no tie points; the image observations of the GCPs (and, with
  /// check_points_as_ties, of the check points) with absolute GNSS/IMU control; the boresight is
  /// known (calibrated beforehand, fixed at the block's value).
  static OrientationConfig fast_at();
  static OrientationConfig spatio_temporal();
};

/// Check-point statistics of a block whose EO/IO are final: each check point measured in >= 2 images
/// is intersected and compared with its reference coordinates. Points that fail to intersect are
/// listed in `notes` (when given).
template <class Lazy = void>
CheckPointStats check_point_stats(const ImageBlock& block, std::vector<std::string>* notes = nullptr,
                                         std::vector<CheckPointResidual>* residuals = nullptr) {
  std::vector<std::vector<int>> rays(block.points.size());
  for (std::size_t k = 0; k < block.measurements.size(); ++k)
    rays[static_cast<std::size_t>(block.measurements[k].point)].push_back(static_cast<int>(k));
  CheckPointStats s;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < block.points.size(); ++p) {
    if (block.points[p].role != PointRole::kCheck) continue;
    auto r = intersect_point(block, rays[p]);
    if (!r.ok()) {
      if (notes != nullptr) notes->push_back("check point '" + block.points[p].id + "' not intersected: " + r.status().message());
      continue;
    }
    const Eigen::Vector3d d = r->x_in_m - block.points[p].reference_in_m;
    if (residuals != nullptr) residuals->push_back({static_cast<int>(p), d, static_cast<int>(rays[p].size())});
    sum += d;
    sum2 += d.cwiseProduct(d);
    s.max_abs_m = s.max_abs_m.cwiseMax(d.cwiseAbs());
    ++s.count;
  }
  if (s.count > 0) {
    s.mean_m = sum / s.count;
    s.rms_m = (sum2 / s.count).cwiseSqrt();
  }
  return s;
}

namespace detail {
using V3 = std::array<double, 3>;
inline V3 to_arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d to_vec(const V3& a) { return {a[0], a[1], a[2]}; }
inline std::array<double, 9> row_major(const Eigen::Matrix3d& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}
template <class O, class... P>
core::Result<solve::ResidualId> add_whitened(solve::Problem& problem, O obs,
                                             const Eigen::Matrix<double, O::kNumResiduals, 1>& sigma, P*... blocks) {
  static_assert(sizeof...(P) == static_cast<std::size_t>(solve::kNumBlocks<O>), "one pointer per parameter block");
  auto w = solve::Whitened<O>::from_sigmas(std::move(obs), sigma);
  if (!w.ok()) return w.status();
  return problem.add_residual_block(std::move(*w), blocks...);
}

/// What a residual block of the orientation problem observes (for the report), and its sigmas.
struct ResidualTag {
  ObservationType type = ObservationType::kImagePoint;
  int index = -1;  ///< measurement, point or aerial index
  int image = -1;
  int point = -1;
  std::array<double, 8> sigma{};  ///< per residual component (at most 8: ComponentPrior<8>)
  int user_group = -1;  ///< index in config.user_groups (type kUser)
};

template <class O, class... P>
core::Status add_tagged(solve::Problem& problem, solve::LargeVector<ResidualTag>& tags, ResidualTag tag, O obs,
                        const Eigen::Matrix<double, O::kNumResiduals, 1>& sigma, P*... blocks) {
  auto id = add_whitened(problem, std::move(obs), sigma, blocks...);
  if (!id.ok()) return id.status();
  static_assert(O::kNumResiduals <= static_cast<int>(std::tuple_size<decltype(tag.sigma)>::value), "ResidualTag::sigma too short");
  for (int c = 0; c < O::kNumResiduals; ++c) tag.sigma[static_cast<std::size_t>(c)] = sigma[c];
  const auto r = static_cast<std::size_t>(*id);
  if (r >= tags.size()) tags.resize(r + 1);
  tags[r] = std::move(tag);
  return {};
}

/// Residual RMS per observation group in the group's units (built-in types; image points once per
/// image unit; each user-defined group by its name), the image and GNSS position residuals per
/// observation, and the redundancy-number sums (when statistics are given).
template <class Lazy = void>
void residual_groups(const solve::Problem& problem, const solve::LargeVector<ResidualTag>& tags,
                     const solve::Statistics* stats, const ImageBlock& block, const OrientationConfig& config,
                     OrientationResult& res) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  res.image_residuals.assign(block.measurements.size(), Eigen::Vector2d::Constant(nan));
  res.position_residuals_m.assign(block.aerial.size(), Eigen::Vector3d::Constant(nan));
  std::vector<double> r_sum(tags.size(), 0.0);
  if (stats != nullptr)
    for (const auto& r : stats->residuals) r_sum[static_cast<std::size_t>(r.residual)] += r.redundancy;
  // key: 2 type + (px ? 1 : 0) for the built-in types, 2 (kUser + 1) + g for user group g
  constexpr int kUserBase = 2 * (static_cast<int>(ObservationType::kUser) + 1);
  struct Acc {
    Eigen::VectorXd sum_sq;
    double sum_w2 = 0, redundancy = 0;
    int count = 0;
  };
  std::map<int, Acc> acc;
  std::vector<double> v;
  for (std::size_t id = 0; id < tags.size(); ++id) {
    const auto rid = static_cast<solve::ResidualId>(id);
    const auto& rb = problem.residual_block(rid);
    if (!rb.active) continue;
    v.assign(static_cast<std::size_t>(rb.num_residuals), 0.0);
    if (!problem.evaluate_residual_block(rid, v.data())) continue;
    const ResidualTag& t = tags[id];
    const bool px = t.type == ObservationType::kImagePoint &&
                    block.cameras[static_cast<std::size_t>(block.images[static_cast<std::size_t>(t.image)].camera)].info().pixels();
    const int key = t.type == ObservationType::kUser ? kUserBase + t.user_group : 2 * static_cast<int>(t.type) + (px ? 1 : 0);
    Acc& a = acc[key];
    if (a.sum_sq.size() == 0) a.sum_sq = Eigen::VectorXd::Zero(rb.num_residuals);
    Eigen::VectorXd native(rb.num_residuals);
    for (int c = 0; c < rb.num_residuals; ++c) {
      const double sc = c < static_cast<int>(t.sigma.size()) ? t.sigma[static_cast<std::size_t>(c)] : 1.0;
      native[c] = v[static_cast<std::size_t>(c)] * sc;
      a.sum_w2 += v[static_cast<std::size_t>(c)] * v[static_cast<std::size_t>(c)];
    }
    if (a.sum_sq.size() == native.size()) a.sum_sq += native.cwiseProduct(native);
    ++a.count;
    a.redundancy += r_sum[id];
    if (t.type == ObservationType::kImagePoint) res.image_residuals[static_cast<std::size_t>(t.index)] = native.head<2>();
    if (t.type == ObservationType::kAbsolutePosition || t.type == ObservationType::kSpatioTemporalPosition)
      res.position_residuals_m[static_cast<std::size_t>(t.index)] = native.head<3>();
  }
  for (const auto& [key, a] : acc) {
    if (a.count == 0) continue;
    ObservationGroup g;
    if (key >= kUserBase) {
      g.type = ObservationType::kUser;
      g.name = config.user_groups[static_cast<std::size_t>(key - kUserBase)].name;
      g.unit = "";
    } else {
      g.type = static_cast<ObservationType>(key / 2);
      g.name = to_string(g.type);
      g.unit = key % 2 == 1 ? "px" : unit_of(g.type);
    }
    g.count = a.count;
    g.rms = (a.sum_sq / a.count).cwiseSqrt();
    g.rms_normalised = std::sqrt(a.sum_w2 / (static_cast<double>(a.count) * static_cast<double>(a.sum_sq.size())));
    g.redundancy_sum = a.redundancy;
    res.groups.push_back(std::move(g));
  }
}

/// The solver threads of a backend: `options.num_threads` (iso's GaussNewton / LevenbergMarquardt),
/// `options().solver.num_threads` (the Ceres backend), else 1. The covariances use as many.
template <class B, class = void>
struct HasOptionsField : std::false_type {};
template <class B>
struct HasOptionsField<B, std::void_t<decltype(std::declval<const B&>().options.num_threads)>> : std::true_type {};
template <class B, class = void>
struct HasSolverOptions : std::false_type {};
template <class B>
struct HasSolverOptions<B, std::void_t<decltype(std::declval<const B&>().options().solver.num_threads)>> : std::true_type {};
template <class B>
int backend_threads(const B& backend) {
  if constexpr (HasOptionsField<B>::value) return std::max(1, backend.options.num_threads);
  else if constexpr (HasSolverOptions<B>::value) return std::max(1, backend.options().solver.num_threads);
  else return 1;
}

/// Named parameters with a-posteriori sigmas and significant correlations (joint covariance of the
/// small calibration blocks), and EO / object-point precision (marginal covariances).
template <class Lazy = void>
core::Status precision(const solve::Problem& problem, const ImageBlock& block, const std::vector<V3>& x0,
                              const std::vector<V3>& w, const std::vector<V3>& X,
                              const std::vector<std::vector<double>>& io, const V3& lever, const std::vector<V3>& bore,
                              const std::vector<std::string>& bore_prefix, const std::array<double, 1>& dt,
                              const std::vector<V3>& shift, bool use_shift, const std::vector<V3>& drift,
                              const std::vector<std::array<double, 1>>& readout,
                              const std::vector<std::size_t>& eo_named, const OrientationConfig& config,
                              OrientationResult& res, int threads = 1, solve::Statistics* stats = nullptr) {
  const double s0 = (res.redundancy > 0 && !config.sigmas_from_a_priori) ? res.sigma0 : 1.0;
  struct Named {
    const double* block;
    int coord;
  };
  std::vector<Named> where;
  auto in_problem = [&](const double* b) { return problem.block_id(b) >= 0; };
  auto add = [&](std::string name, const double* b, int coord, bool free, ParameterUnit unit) {
    ParameterEstimate e;
    e.name = std::move(name);
    e.value = b[coord];
    e.free = free && in_problem(b);
    e.unit = unit;
    res.parameters.push_back(std::move(e));
    where.push_back({b, coord});
  };
  const bool multi = block.cameras.size() > 1;
  for (std::size_t c = 0; c < block.cameras.size(); ++c)
    for (int k = 0; k < block.cameras[c].num_params(); ++k)
      add((multi ? block.cameras[c].id + "/" : std::string()) + std::string(block.cameras[c].param_name(k)), io[c].data(), k,
          block.cameras[c].free[static_cast<std::size_t>(k)], block.cameras[c].param_unit(k));
  const char* xyz[3] = {"x", "y", "z"};
  const char* opk[3] = {"omega", "phi", "kappa"};
  for (int k = 0; k < 3; ++k)
    add(std::string("lever_arm_") + xyz[k] + "_m", lever.data(), k, config.free_lever_arm, ParameterUnit::kMetre);
  const char* dxyz[3] = {"dx", "dy", "dz"};  // components of the angle-axis delta in c (not omega-phi-kappa)
  for (std::size_t j = 0; j < bore.size(); ++j)
    for (int k = 0; k < 3; ++k)
      add(bore_prefix[j] + "boresight_" + dxyz[k] + "_rad", bore[j].data(), k, config.free_boresight, ParameterUnit::kRadian);
  add("delay_s", dt.data(), 0, config.estimate_delay, ParameterUnit::kSecond);
  for (std::size_t c = 0; c < block.cameras.size() && c < readout.size(); ++c)
    if (block.cameras[c].rolling_shutter())
      add((multi ? block.cameras[c].id + "/" : std::string()) + "readout_s", readout[c].data(), 0,
          block.cameras[c].free_readout, ParameterUnit::kSecond);
  if (use_shift)
    for (std::size_t st = 0; st < shift.size(); ++st)
      if (in_problem(shift[st].data()))
        for (int k = 0; k < 3; ++k)
          add("gnss_shift_strip" + core::to_text(st) + "_" + xyz[k] + "_m", shift[st].data(), k, true, ParameterUnit::kMetre);
  for (std::size_t st = 0; st < drift.size(); ++st)
    if (in_problem(drift[st].data()))
      for (int k = 0; k < 3; ++k)
        add("gnss_drift_strip" + core::to_text(st) + "_" + xyz[k] + "_m_per_s", drift[st].data(), k, true,
            ParameterUnit::kMetrePerSecond);
  const char* x0_names[3] = {"X0_m", "Y0_m", "Z0_m"};
  auto opk_of = [](const V3& wv, lie::Opk<double>* a) {  // omega-phi-kappa of R_c^m = exp([w]x)
    double r[9];
    lie::so3_exp(wv.data(), r);
    return lie::to_opk(r, a, lie::GimbalLock::kReportError, 1e-9);
  };
  struct OpkRows {
    std::size_t first;  // index in res.parameters of <id>/omega_rad
    Eigen::Matrix3d J;  // ∂(ω, φ, κ)/∂d
  };
  std::vector<OpkRows> opk_rows;
  for (std::size_t i : eo_named) {
    for (int k = 0; k < 3; ++k) add(block.images[i].id + "/" + x0_names[k], x0[i].data(), k, true, ParameterUnit::kMetre);
    lie::Opk<double> a{};
    if (core::Status st = opk_of(w[i], &a); !st.ok())
      return st.with_context("orient(" + config.name + "): correlated image '" + block.images[i].id + "'");
    const std::size_t first = res.parameters.size();
    for (int k = 0; k < 3; ++k) add(block.images[i].id + "/" + opk[k] + "_rad", w[i].data(), k, true, ParameterUnit::kRadian);
    res.parameters[first].value = a.omega;
    res.parameters[first + 1].value = a.phi;
    res.parameters[first + 2].value = a.kappa;
    opk_rows.push_back({first, lie::opk_from_right_tangent_jacobian(a)});
  }
  std::vector<const double*> blocks;
  for (std::size_t q = 0; q < where.size(); ++q)
    if (res.parameters[q].free && std::find(blocks.begin(), blocks.end(), where[q].block) == blocks.end())
      blocks.push_back(where[q].block);
  // EO and object points: marginal cofactors; one linearisation and factorisation for both parts.
  std::vector<const double*> mb;
  for (std::size_t i = 0; i < x0.size(); ++i)
    if (in_problem(x0[i].data())) {
      mb.push_back(x0[i].data());
      mb.push_back(w[i].data());
    }
  for (const auto& p : X)
    if (in_problem(p.data())) mb.push_back(p.data());
  // with `stats`: the redundancy numbers from the same factorisation and selected inversion
  solve::StochasticOptions so;
  so.num_threads = std::max(1, threads);
  so.redundancy_numbers = stats != nullptr;
  auto sto = solve::stochastic(problem, blocks, mb, so);
  if (!sto.ok()) return sto.status();
  if (stats != nullptr) *stats = std::move(sto->statistics);
  solve::Covariances* cov = &sto->covariances;
  if (!blocks.empty()) {
    solve::Covariance joint = std::move(cov->joint);
    std::vector<int> qi(where.size(), -1);
    for (std::size_t q = 0; q < where.size(); ++q) {
      if (!res.parameters[q].free) continue;
      const auto b = static_cast<std::size_t>(std::find(blocks.begin(), blocks.end(), where[q].block) - blocks.begin());
      qi[q] = joint.offsets[b] + where[q].coord;
    }
    // tangent d -> omega-phi-kappa rows: Q <- T Q Tᵀ, T = I but J on each named attitude (the
    // attitude blocks are disjoint, so one block at a time composes to the whole T)
    for (const OpkRows& o : opk_rows) {
      const int r0 = qi[o.first];
      if (r0 < 0) continue;
      joint.q.middleRows(r0, 3) = (o.J * joint.q.middleRows(r0, 3)).eval();
      joint.q.middleCols(r0, 3) = (joint.q.middleCols(r0, 3) * o.J.transpose()).eval();
    }
    for (std::size_t q = 0; q < where.size(); ++q)
      if (qi[q] >= 0) res.parameters[q].sigma = s0 * std::sqrt(std::max(0.0, joint.q(qi[q], qi[q])));
    const Eigen::MatrixXd rho = joint.correlation();
    for (std::size_t a = 0; a < where.size(); ++a)
      for (std::size_t b = a + 1; b < where.size(); ++b)
        if (qi[a] >= 0 && qi[b] >= 0 && std::abs(rho(qi[a], qi[b])) >= config.correlation_threshold)
          res.correlations.push_back({res.parameters[a].name, res.parameters[b].name, rho(qi[a], qi[b])});
  }
  const std::vector<Eigen::MatrixXd>* marg = &cov->marginal;
  res.eo_precision.assign(x0.size(), EoPrecision{});
  res.point_precision.assign(X.size(), PointPrecision{});
  std::size_t q = 0;
  for (std::size_t i = 0; i < x0.size(); ++i)
    if (in_problem(x0[i].data())) {
      EoPrecision& e = res.eo_precision[i];
      e.sigma_x0_m = s0 * (*marg)[q++].diagonal().cwiseMax(0.0).cwiseSqrt();
      e.covariance_w_rad2 = s0 * s0 * (*marg)[q++];
      e.sigma_w_rad = e.covariance_w_rad2.diagonal().cwiseMax(0.0).cwiseSqrt();
      lie::Opk<double> a{};
      if (opk_of(w[i], &a).ok()) {
        const Eigen::Matrix3d J = lie::opk_from_right_tangent_jacobian(a);
        e.sigma_opk_rad = (J * e.covariance_w_rad2 * J.transpose()).diagonal().cwiseMax(0.0).cwiseSqrt();
      } else {
        e.sigma_opk_rad.setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    }
  for (std::size_t p = 0; p < X.size(); ++p)
    if (in_problem(X[p].data())) res.point_precision[p].covariance_m2 = s0 * s0 * (*marg)[q++];
  res.has_covariance = true;
  return {};
}
}  // namespace detail

/// Any solve backend behind one type: the method layer's type erasure. `orient`, the builder
/// (`Adjustment`, adjustment.hpp) and the calibration methods run their adjustment engine against
/// it, so the engine (every observation type of every camera model, the reports) is compiled once
/// per program whatever the number of backends, and once per *installation* with the instance
/// library (method/instantiate.hpp). Built implicitly from any backend (a type with
/// `solve::Summary run(solve::Problem&) const`, `solve::kIsBackend`), which it copies; the solver
/// threads (`options.num_threads` of iso's backends, `options().solver.num_threads` of the Ceres
/// backend, else 1) are also used for the covariances.
class AnyBackend {
 public:
  template <class B, class = std::enable_if_t<solve::kIsBackend<B> && !std::is_same<B, AnyBackend>::value>>
  AnyBackend(B backend)  // NOLINT(google-explicit-constructor): any backend converts, on purpose
      : threads_(detail::backend_threads(backend)),
        run_([b = std::move(backend)](solve::Problem& problem) { return b.run(problem); }) {}
  /// Adjusts `problem` with the wrapped backend.
  solve::Summary run(solve::Problem& problem) const { return run_(problem); }
  /// The backend's solver threads (>= 1).
  int num_threads() const { return threads_; }

 private:
  int threads_ = 1;
  std::function<solve::Summary(solve::Problem&)> run_;
};

/// What a user-defined group (`UserGroup`) and the `before_solve` hook see: the problem, the block
/// (its indices), and the parameter blocks of the unknowns (nullptr when that unknown is not part
/// of this adjustment, e.g. a check point, or the boresight of a set without attitude). `add`
/// whitens an observation by its sigmas (in the observation's units, at most 8 residuals) and tags
/// it for the reports of the current group; a null parameter block is an error naming the group.
/// Blocks: x0(i) (3, m), w(i) (angle-axis of R_c^m), point(p) (3, m), camera(c) (the model's
/// parameters), lever_arm() (A^c, m), boresight(set) (angle-axis delta), delay() (s).
class UserGroupContext {
 public:
  UserGroupContext(solve::Problem& problem, solve::LargeVector<detail::ResidualTag>& tags, const ImageBlock& block,
                   std::vector<double*> x0, std::vector<double*> w, std::vector<double*> points,
                   std::vector<double*> cameras, double* lever, std::vector<std::pair<int, double*>> bore, double* dt)
      : problem_(&problem), tags_(&tags), block_(&block), x0_(std::move(x0)), w_(std::move(w)), points_(std::move(points)),
        cameras_(std::move(cameras)), lever_(lever), bore_(std::move(bore)), dt_(dt) {
    for (const double* x : points_)
      if (x != nullptr) point_set_.insert(x);
  }

  solve::Problem& problem() const { return *problem_; }
  const ImageBlock& block() const { return *block_; }
  double* x0(int image) const { return at(x0_, image); }
  double* w(int image) const { return at(w_, image); }
  double* point(int point) const { return at(points_, point); }
  double* camera(int camera) const { return at(cameras_, camera); }
  double* lever_arm() const { return lever_; }
  double* boresight(int set) const {
    for (const auto& [s, b] : bore_)
      if (s == set) return b;
    return bore_.size() == 1 ? bore_[0].second : nullptr;
  }
  double* delay() const { return dt_; }
  /// Index of a point by id, -1 when there is none.
  int point_index(const std::string& id) const {
    for (std::size_t p = 0; p < block_->points.size(); ++p)
      if (block_->points[p].id == id) return static_cast<int>(p);
    return -1;
  }
  /// Adds `obs` whitened by `sigma`, tagged with the current group (for RMS, redundancy, snooping).
  template <class O, class... P>
  core::Status add(O obs, const Eigen::Matrix<double, O::kNumResiduals, 1>& sigma, P*... blocks) {
    const double* ptrs[] = {blocks...};
    for (std::size_t k = 0; k < sizeof...(P); ++k)
      if (ptrs[k] == nullptr)
        return core::Status::invalid_argument("user group '" + group_name_ + "': parameter block " + core::to_text(k) +
                                              " is not an unknown of this adjustment (nullptr)");
    detail::ResidualTag tag;
    tag.type = ObservationType::kUser;
    tag.user_group = group_;
    if (core::Status s = detail::add_tagged(*problem_, *tags_, tag, std::move(obs), sigma, blocks...); !s.ok())
      return s.with_context("user group '" + group_name_ + "'");
    // points that share a residual with another point are kept in the reduced system (the Schur
    // elimination takes one eliminated block per residual)
    int npts = 0;
    for (std::size_t k = 0; k < sizeof...(P); ++k) npts += is_point(ptrs[k]) ? 1 : 0;
    if (npts >= 2)
      for (std::size_t k = 0; k < sizeof...(P); ++k)
        if (is_point(ptrs[k])) kept_points_.insert(ptrs[k]);
    ++added_;
    return {};
  }
  /// (internal) true when a user residual joins this point with another point.
  bool keeps_point(const double* x) const { return kept_points_.count(x) > 0; }
  /// (internal) the group whose residuals `add` tags.
  void begin_group(int g, std::string name) {
    group_ = g;
    group_name_ = std::move(name);
    added_ = 0;
  }
  int added() const { return added_; }

 private:
  static double* at(const std::vector<double*>& v, int k) {
    return k >= 0 && k < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(k)] : nullptr;
  }
  bool is_point(const double* x) const { return x != nullptr && point_set_.count(x) > 0; }
  std::unordered_set<const double*> point_set_;    // the point blocks of this adjustment (O(1) look-up per residual)
  std::unordered_set<const double*> kept_points_;  // joined with another point by a user residual
  solve::Problem* problem_;
  solve::LargeVector<detail::ResidualTag>* tags_;
  const ImageBlock* block_;
  std::vector<double*> x0_, w_, points_, cameras_;
  double* lever_;
  std::vector<std::pair<int, double*>> bore_;
  double* dt_;
  int group_ = -1;
  std::string group_name_;
  int added_ = 0;
};

namespace detail {
/// Settings that would be ignored in this combination are errors naming both (issue: never a silent
/// fallback).
inline ControlMode effective_control(EventControl e, ControlMode config) {
  switch (e) {
    case EventControl::kNone: return ControlMode::kNone;
    case EventControl::kAbsolute: return ControlMode::kAbsolute;
    case EventControl::kRelative: return ControlMode::kRelative;
    case EventControl::kFromConfig: break;
  }
  return config;
}
template <class Lazy = void>
core::Status check_combinations(const ImageBlock& block, const OrientationConfig& c) {
  auto both = [&](const char* a, const char* b, const std::string& why) {
    return core::Status::invalid_argument("orient(" + c.name + "): config." + a + " with config." + b + ": " + why);
  };
  // the control the events actually get (config, or their own per-event choice)
  bool pos_abs = false, pos_any = false, att_any = false;
  for (const auto& a : block.aerial) {
    const ControlMode pm = effective_control(a.position_control, c.position);
    const ControlMode am = effective_control(a.attitude_control, c.attitude);
    pos_abs = pos_abs || (a.has_position && pm == ControlMode::kAbsolute);
    pos_any = pos_any || (a.has_position && pm != ControlMode::kNone);
    att_any = att_any || (a.has_attitude && am != ControlMode::kNone);
  }
  const bool pos_config = c.position != ControlMode::kNone || pos_any;
  const bool att_config = c.attitude != ControlMode::kNone || att_any;
  if (c.gnss_drift_per_strip && c.estimate_delay && c.use_velocity)
    return both("gnss_drift_per_strip", "estimate_delay",
                "the spatio-temporal position model (eq 4.7.1 with V and dt) has a shift per strip but no drift; "
                "set use_velocity = false or drop the drift");
  if ((c.gnss_shift_per_strip || c.gnss_drift_per_strip) && c.position != ControlMode::kAbsolute && !pos_abs)
    return both(c.gnss_drift_per_strip ? "gnss_drift_per_strip" : "gnss_shift_per_strip", "position",
                "a GNSS shift/drift needs absolute position control (relative positions cancel it, eq 4.6.1)");
  if (c.boresight_prior_sigma_rad > 0 && !c.free_boresight)
    return both("boresight_prior_sigma_rad", "free_boresight = false", "a prior on a fixed boresight has no effect");
  if (c.lever_arm_prior_sigma_m > 0 && !c.free_lever_arm)
    return both("lever_arm_prior_sigma_m", "free_lever_arm = false", "a prior on a fixed lever-arm has no effect");
  if (c.delay_prior_sigma_s > 0 && !c.estimate_delay)
    return both("delay_prior_sigma_s", "estimate_delay = false", "a prior on a fixed delay has no effect");
  if (c.estimate_delay && !pos_config && !att_config)
    return both("estimate_delay", "position = none and attitude = none", "dt is observed only through aerial control");
  if (c.free_boresight && !att_config)
    return both("free_boresight", "attitude = none", "no attitude observation reaches the boresight");
  if (c.free_lever_arm && !pos_config)
    return both("free_lever_arm", "position = none", "no position observation reaches the lever-arm");
  // an event whose model would silently fall back to the one without dt
  if (c.estimate_delay)
    for (std::size_t k = 0; k < block.aerial.size(); ++k) {
      const AerialObservation& a = block.aerial[k];
      const bool pos = a.has_position && effective_control(a.position_control, c.position) != ControlMode::kNone &&
                       c.use_velocity;
      const bool att = a.has_attitude && effective_control(a.attitude_control, c.attitude) != ControlMode::kNone &&
                       c.use_angular_rate;
      const std::string img = a.image >= 0 && a.image < static_cast<int>(block.images.size())
                                  ? block.images[static_cast<std::size_t>(a.image)].id
                                  : core::to_text(a.image);
      if (pos && !a.has_velocity)
        return core::Status::invalid_argument("orient(" + c.name + "): config.estimate_delay with use_velocity: aerial "
                                              "observation " + core::to_text(k) + " (image '" + img +
                                              "') has a position but no velocity, its model would silently drop dt "
                                              "(give the velocity, or set use_velocity = false)");
      if (att && !a.has_angular_rate)
        return core::Status::invalid_argument("orient(" + c.name + "): config.estimate_delay with use_angular_rate: aerial "
                                              "observation " + core::to_text(k) + " (image '" + img +
                                              "') has an attitude but no body rates, its model would silently drop dt "
                                              "(give the rates, or set use_angular_rate = false)");
    }
  return {};
}
}  // namespace detail

namespace detail {

/// True when an image-point observation type holds its camera model as member `model`
/// (`observation::ImagePoint<Model>`), false for the fused mm kernels.
template <class O, class = void>
struct HasCameraModelMember : std::false_type {};
template <class O>
struct HasCameraModelMember<O, std::void_t<decltype(std::declval<const O&>().model)>> : std::true_type {};

/// The adjustment engine behind `orient` and `Adjustment` (adjustment.hpp): `build` composes the
/// problem from the block and the configuration's groups, `solve` runs the datum check, the
/// backend, the stochastic output and the write-back. Not templated on the backend (AnyBackend),
/// so one instantiation serves every backend; `Lazy` only defers the instantiation to the TUs
/// that use it (method/instantiate.hpp compiles it once). The problem holds pointers into the
/// engine's members: the engine is neither copied nor moved.
template <class Lazy = void>
class OrientationEngineT {
 public:
  OrientationEngineT() = default;
  OrientationEngineT(const OrientationEngineT&) = delete;
  OrientationEngineT& operator=(const OrientationEngineT&) = delete;

  /// Validation, the data checks (§4.11.1), approximate points, the unknowns, every group's
  /// observations (image points, GCPs, absolute and relative aerial control, spatio-temporal
  /// models, priors, user groups), fixed parameters and the elimination order.
  core::Status build(const ImageBlock& input, const OrientationConfig& config);

  solve::Problem& problem() { return problem_; }
  const solve::Problem& problem() const { return problem_; }
  UserGroupContext& context() { return *context_; }
  const OrientationConfig& config() const { return config_; }
  const ImageBlock& block() const { return block_; }
  bool built() const { return built_; }

  /// The before_solve hook, the datum check (by the rank of the normal equations when the control
  /// does not fix it for sure), the solve (with data snooping when configured), the stochastic
  /// output and the write-back. `problem_touched`: the caller changed the problem after `build`
  /// (it may have added the datum itself). Runs once.
  core::Result<OrientationResult> solve(const AnyBackend& backend, bool problem_touched = false);

 private:
  using Sig2 = Eigen::Matrix<double, 2, 1>;
  using Sig3 = Eigen::Matrix<double, 3, 1>;

  std::string where() const { return "orient(" + config_.name + ")"; }
  ControlMode pos_mode(const AerialObservation& a) const { return effective_control(a.position_control, config_.position); }
  ControlMode att_mode(const AerialObservation& a) const { return effective_control(a.attitude_control, config_.attitude); }
  // Which measurements enter: ties (optional) and control points; check points only as ties.
  bool used_point(const ObjectPoint& p) const {
    if (p.role == PointRole::kCheck) return config_.check_points_as_ties;  // then estimated like a tie point
    if (p.role == PointRole::kTie) return config_.use_tie_points;
    return config_.use_control_points;
  }

  core::Status validate(const ImageBlock& input) {
    if (core::Status s = input.validate(); !s.ok()) return s.with_context(where());
    const std::pair<const char*, double> sigmas[] = {{"lever_arm_prior_sigma_m", config_.lever_arm_prior_sigma_m},
                                                     {"boresight_prior_sigma_rad", config_.boresight_prior_sigma_rad},
                                                     {"delay_prior_sigma_s", config_.delay_prior_sigma_s},
                                                     {"max_pair_separation_s", config_.max_pair_separation_s},
                                                     {"correlation_threshold", config_.correlation_threshold},
                                                     {"snooping_critical_value", config_.snooping_critical_value}};
    for (const auto& [name, v] : sigmas)
      if (!(v >= 0) || !std::isfinite(v))
        return core::Status::invalid_argument(where() + ": config." + name + " = " + core::to_text(v) +
                                              " must be finite and >= 0");
    if (core::Status s = check_combinations(input, config_); !s.ok()) return s;
    if (!config_.correlated_images.empty() && !config_.covariance)
      return core::Status::invalid_argument(where() + ": config.correlated_images (" +
                                            core::to_text(config_.correlated_images.size()) +
                                            " images) needs config.covariance = true");
    for (const std::string& id : config_.correlated_images) {
      std::size_t i = 0;
      while (i < input.images.size() && input.images[i].id != id) ++i;
      if (i == input.images.size())
        return core::Status::invalid_argument(where() + ": config.correlated_images: no image with id '" + id +
                                              "' among the block's " + core::to_text(input.images.size()) + " images");
      if (std::find(eo_named_.begin(), eo_named_.end(), i) == eo_named_.end()) eo_named_.push_back(i);
    }
    for (const auto& im : input.images)
      if (!im.has_eo)
        return core::Status::invalid_argument(where() + ": image '" + im.id +
                                              "' has no approximate EO (run a resection or give GNSS/IMU)");
    for (std::size_t g = 0; g < config_.user_groups.size(); ++g)
      if (config_.user_groups[g].name.empty() || !config_.user_groups[g].add)
        return core::Status::invalid_argument(where() + ": user group " + core::to_text(g) +
                                              " needs a name and an add function");
    return {};
  }

  // Data checks (§4.11.1): a point needs >= 2 rays; iterate with images needing >= 3 points.
  void select_measurements() {
    std::vector<int> rays(np_, 0), per_image(ni_, 0);
    meas_on_.assign(block_.measurements.size(), false);
    for (std::size_t k = 0; k < block_.measurements.size(); ++k)
      meas_on_[k] = used_point(block_.points[static_cast<std::size_t>(block_.measurements[k].point)]);
    for (int pass = 0; pass < 5; ++pass) {
      std::fill(rays.begin(), rays.end(), 0);
      std::fill(per_image.begin(), per_image.end(), 0);
      for (std::size_t k = 0; k < block_.measurements.size(); ++k)
        if (meas_on_[k]) {
          ++rays[static_cast<std::size_t>(block_.measurements[k].point)];
          ++per_image[static_cast<std::size_t>(block_.measurements[k].image)];
        }
      bool changed = false;
      for (std::size_t k = 0; k < block_.measurements.size(); ++k) {
        if (!meas_on_[k]) continue;
        const auto& m = block_.measurements[k];
        const bool weak_point = rays[static_cast<std::size_t>(m.point)] < 2 &&
                                block_.points[static_cast<std::size_t>(m.point)].role != PointRole::kControl;
        const bool weak_image = per_image[static_cast<std::size_t>(m.image)] < 3 && config_.use_tie_points;
        if (weak_point || weak_image) {
          meas_on_[k] = false;
          changed = true;
        }
      }
      if (!changed) break;
    }
    int removed_points = 0, weak_images = 0;
    for (std::size_t p = 0; p < np_; ++p)
      if (used_point(block_.points[p]) && block_.points[p].role != PointRole::kControl && rays[p] < 2) ++removed_points;
    for (std::size_t i = 0; i < ni_; ++i)
      if (per_image[i] < 3 && config_.use_tie_points) ++weak_images;
    if (removed_points > 0)
      res_.notes.push_back(core::to_text(removed_points) + " tie points with fewer than 2 rays excluded (§4.11.1)");
    if (weak_images > 0)
      res_.notes.push_back(core::to_text(weak_images) + " images with fewer than 3 points: their image observations excluded");
  }

  // The datum: >= 3 GCPs or >= 3 absolute GNSS positions define it in every practical geometry; any
  // other configuration (relative position control with 1 GCP, Tab. 7.8; user groups) is decided by
  // the rank of the normal equations before solving (solve::datum_report), which names what is free.
  void count_datum() {
    gcp_usable_ = 0;
    for (std::size_t p = 0; p < np_; ++p)
      if (block_.points[p].role == PointRole::kControl && config_.use_control_points) ++gcp_usable_;
    abs_pos_ = 0;
    for (const auto& a : block_.aerial) abs_pos_ += a.has_position && pos_mode(a) == ControlMode::kAbsolute ? 1 : 0;
    datum_sure_ = gcp_usable_ >= 3 || abs_pos_ >= 3;
  }

  // Parameter storage (stable addresses) and approximate points: control from reference, ties by
  // forward intersection with the approximate EO.
  core::Status approximate_points() {
    x0_.resize(ni_);
    w_.resize(ni_);
    X_.resize(np_);
    io_.resize(block_.cameras.size());
    for (std::size_t i = 0; i < ni_; ++i) {
      x0_[i] = to_arr(block_.images[i].x0_in_m);
      w_[i] = to_arr(block_.images[i].w_m_from_c);
    }
    for (std::size_t k = 0; k < block_.cameras.size(); ++k) io_[k] = block_.cameras[k].io;
    std::vector<std::vector<int>> point_meas(np_);
    for (std::size_t k = 0; k < block_.measurements.size(); ++k)
      if (meas_on_[k]) point_meas[static_cast<std::size_t>(block_.measurements[k].point)].push_back(static_cast<int>(k));
    point_on_.assign(np_, false);
    for (std::size_t p = 0; p < np_; ++p) {
      const ObjectPoint& pt = block_.points[p];
      if (!used_point(pt)) continue;
      if (pt.role == PointRole::kControl) {
        X_[p] = to_arr(pt.has_estimate ? pt.x_in_m : pt.reference_in_m);
        point_on_[p] = true;
        continue;
      }
      if (point_meas[p].size() < 2) continue;
      if (pt.has_estimate) {
        X_[p] = to_arr(pt.x_in_m);
      } else {
        auto r = intersect_point(block_, point_meas[p]);
        if (!r.ok()) {
          for (int k : point_meas[p]) meas_on_[static_cast<std::size_t>(k)] = false;
          res_.notes.push_back("tie point '" + pt.id + "' excluded: " + r.status().message());
          continue;
        }
        X_[p] = to_arr(r->x_in_m);
      }
      point_on_[p] = true;
    }
    return {};
  }

  // The system unknowns: lever-arm, boresight blocks (one per navigation set with attitude
  // observations, or one shared), dt, GNSS shift and drift per strip, velocities and rates.
  void make_unknowns() {
    lever_ = to_arr(block_.system.lever_arm_in_c);
    bore_sets_.clear();
    if (!config_.shared_boresight)
      for (const auto& a : block_.aerial)
        if (a.has_attitude && std::find(bore_sets_.begin(), bore_sets_.end(), a.set) == bore_sets_.end())
          bore_sets_.push_back(a.set);
    std::sort(bore_sets_.begin(), bore_sets_.end());
    shared_bore_ = bore_sets_.empty() || (bore_sets_.size() == 1 && bore_sets_[0] == 0);
    if (shared_bore_) bore_sets_.assign(1, 0);
    bore_.resize(bore_sets_.size());
    bore_prefix_.assign(bore_sets_.size(), std::string());
    for (std::size_t j = 0; j < bore_sets_.size(); ++j) {
      bore_[j] = to_arr(block_.system.boresight_delta_of(bore_sets_[j]));
      if (!shared_bore_) bore_prefix_[j] = "imu" + core::to_text(bore_sets_[j]) + "/";
    }
    dt_[0] = block_.system.delay_s;
    int num_strips = 0;
    for (const auto& im : block_.images) num_strips = std::max(num_strips, im.strip + 1);
    shift_.assign(static_cast<std::size_t>(std::max(1, num_strips)), V3{0, 0, 0});
    drift_.assign(shift_.size(), V3{0, 0, 0});
    // Drift reference time per strip: its first image with a GNSS position.
    drift_t0_.assign(shift_.size(), std::numeric_limits<double>::infinity());
    for (const auto& a : block_.aerial)
      if (a.has_position) {
        const auto& im = block_.images[static_cast<std::size_t>(a.image)];
        auto& t0 = drift_t0_[static_cast<std::size_t>(std::max(0, im.strip))];
        t0 = std::min(t0, im.time_s);
      }
    vel_.resize(block_.aerial.size());
    rate_.resize(block_.aerial.size());
    vel_on_.assign(block_.aerial.size(), 0);
    rate_on_.assign(block_.aerial.size(), 0);
    M_ = block_.system.nominal_c_from_b;
    readout_.assign(block_.cameras.size(), std::array<double, 1>{0.0});
    for (std::size_t c = 0; c < block_.cameras.size(); ++c) readout_[c][0] = block_.cameras[c].readout_s;
    aerial_of_image_.assign(ni_, -1);  // the first aerial observation with velocity and body rates
    for (std::size_t k = 0; k < block_.aerial.size(); ++k) {
      const AerialObservation& a = block_.aerial[k];
      if (a.has_velocity && a.has_angular_rate && aerial_of_image_[static_cast<std::size_t>(a.image)] < 0)
        aerial_of_image_[static_cast<std::size_t>(a.image)] = static_cast<int>(k);
    }
    use_drift_ = config_.gnss_drift_per_strip;
    use_shift_ = config_.gnss_shift_per_strip || use_drift_;
  }
  // the boresight block of navigation set s
  double* bore_of(int s) {
    if (config_.shared_boresight || bore_.size() == 1) return bore_[0].data();
    return bore_[static_cast<std::size_t>(std::find(bore_sets_.begin(), bore_sets_.end(), s) - bore_sets_.begin())].data();
  }

  // Group: image points (the camera's model picks the observation type, camera_model.hpp).
  core::Status add_image_points() {
    for (std::size_t k = 0; k < block_.measurements.size(); ++k) {
      if (!meas_on_[k]) continue;
      const auto& m = block_.measurements[k];
      if (!point_on_[static_cast<std::size_t>(m.point)]) continue;
      const auto i = static_cast<std::size_t>(m.image);
      const auto cam = static_cast<std::size_t>(block_.images[i].camera);
      if (block_.cameras[cam].rolling_shutter()) {
        if (core::Status s = add_rolling_shutter_point(k, i, cam); !s.ok()) return s;
        continue;
      }
      core::Status s = visit_camera_model(block_.cameras[cam].model, [&](auto traits) {
        return add_tagged(problem_, tags_, {ObservationType::kImagePoint, static_cast<int>(k), m.image, m.point, {}},
                          decltype(traits)::make(m.xy), Sig2::Constant(m.sigma), x0_[i].data(), w_[i].data(),
                          X_[static_cast<std::size_t>(m.point)].data(), io_[cam].data());
      });
      if (!s.ok()) return s;
    }
    return {};
  }

  // Group: image points of a rolling-shutter camera (observation/rolling_shutter_image_point.hpp):
  // the row of the measurement exposed tau s after the image's time, the pose moved by the velocity
  // and the body rates of the image's aerial observation (their pseudo-observations, as in the
  // spatio-temporal models; the rates in the camera-aligned axes M omega_b, the boresight's small
  // rotation of them neglected), tau one block per camera.
  core::Status add_rolling_shutter_point(std::size_t k, std::size_t i, std::size_t cam) {
    const ImageMeasurement& m = block_.measurements[k];
    const CameraIo& c = block_.cameras[cam];
    if (!c.info().pixels())
      return core::Status::invalid_argument(where() + ": camera '" + c.id + "' has a rolling shutter (readout_s " +
                                            core::to_text(c.readout_s) + " s" + (c.free_readout ? ", free" : "") +
                                            ") but its model " + std::string(c.info().name) +
                                            " measures in mm: the rolling-shutter image point is modelled for the px "
                                            "models (opencv, pinhole, kannala_brandt, bal)");
    if (c.height_px <= 0)
      return core::Status::invalid_argument(where() + ": camera '" + c.id + "' has a rolling shutter but no image "
                                            "height (height_px = " + core::to_text(c.height_px) +
                                            "): the row fraction of a measurement needs it");
    const int a = aerial_of_image_[i];
    if (a < 0)
      return core::Status::invalid_argument(where() + ": image '" + block_.images[i].id + "' of the rolling-shutter camera '" +
                                            c.id + "' has no aerial observation with velocity and body rates: the motion "
                                            "during the readout comes from them (give them, or readout_s = 0)");
    const auto ka = static_cast<std::size_t>(a);
    if (core::Status s = add_velocity(ka); !s.ok()) return s;
    if (core::Status s = add_rate(ka); !s.ok()) return s;
    const double rows = static_cast<double>(c.height_px);
    const double v_ref = c.readout_from_first_row ? 0.0 : 0.5 * (rows - 1.0);  // integer pixel centres
    const double s = (m.xy.y() - v_ref) / rows;
    return visit_camera_model(c.model, [&](auto traits) -> core::Status {
      using Obs = typename decltype(traits)::Observation;
      if constexpr (!HasCameraModelMember<Obs>::value) {  // the fused mm kernels (thesis, Australis)
        return core::Status::unsupported(where() + ": rolling shutter of a photogrammetric (mm) camera");
      } else {
        using Model = std::decay_t<decltype(std::declval<const Obs&>().model)>;
        observation::RollingShutterImagePoint<Model> o;
        o.measured = {m.xy.x(), m.xy.y()};
        o.row_fraction = s;
        return add_tagged(problem_, tags_, {ObservationType::kImagePoint, static_cast<int>(k), m.image, m.point, {}}, o,
                          Sig2::Constant(m.sigma), x0_[i].data(), w_[i].data(), X_[static_cast<std::size_t>(m.point)].data(),
                          io_[cam].data(), vel_[ka].data(), rate_[ka].data(), readout_[cam].data());
      }
    });
  }

  // Group: ground control points (their surveyed coordinates with their sigmas).
  core::Status add_control_points() {
    for (std::size_t p = 0; p < np_; ++p) {
      if (!point_on_[p] || block_.points[p].role != PointRole::kControl) continue;
      observation::GroundControlPoint g;
      g.observed = to_arr(block_.points[p].reference_in_m);
      if (auto s = add_tagged(problem_, tags_, {ObservationType::kControlPoint, static_cast<int>(p), -1, static_cast<int>(p), {}},
                              g, Sig3(block_.points[p].sigma_m), X_[p].data());
          !s.ok())
        return s;
    }
    return {};
  }

  // Velocity and body-rate pseudo-observations (their own sigmas), added once per aerial
  // observation by the first model that needs them (absolute or relative spatio-temporal).
  core::Status add_velocity(std::size_t k) {
    if (vel_on_[k]) return {};
    vel_on_[k] = 1;
    const AerialObservation& a = block_.aerial[k];
    vel_[k] = to_arr(a.velocity_in_m);
    observation::VelocityObservation v;
    v.observed = vel_[k];
    return add_tagged(problem_, tags_, {ObservationType::kVelocity, static_cast<int>(k), a.image, -1, {}}, v,
                      Sig3(a.sigma_velocity_mps), vel_[k].data());
  }
  core::Status add_rate(std::size_t k) {
    if (rate_on_[k]) return {};
    rate_on_[k] = 1;
    const AerialObservation& a = block_.aerial[k];
    rate_[k] = to_arr(M_ * a.angular_rate_in_b);  // rates in the camera-aligned axes
    observation::AngularRateObservation r;
    r.observed = rate_[k];
    return add_tagged(problem_, tags_, {ObservationType::kAngularRate, static_cast<int>(k), a.image, -1, {}}, r,
                      Sig3(a.sigma_angular_rate_radps), rate_[k].data());
  }

  // Groups: absolute GNSS position (eq 4.5.1; shift/drift per strip; eq 4.7.1 with V and dt) and
  // absolute IMU attitude (eq 4.5.2 with the boresight of its navigation set; eqs 4.7.2-4.7.4).
  core::Status add_absolute_aerial() {
    for (std::size_t k = 0; k < block_.aerial.size(); ++k) {
      const AerialObservation& a = block_.aerial[k];
      const int ik = static_cast<int>(k);
      const auto i = static_cast<std::size_t>(a.image);
      const std::size_t strip = static_cast<std::size_t>(std::max(0, block_.images[i].strip));
      if (pos_mode(a) == ControlMode::kAbsolute && a.has_position) {
        const ResidualTag tag{ObservationType::kAbsolutePosition, ik, a.image, -1, {}};
        if (config_.estimate_delay && config_.use_velocity && a.has_velocity) {
          observation::SpatioTemporalPosition o;
          o.observed_in_m = to_arr(a.position_in_m);
          if (auto s = add_velocity(k); !s.ok()) return s;
          if (auto s = add_tagged(problem_, tags_, {ObservationType::kSpatioTemporalPosition, ik, a.image, -1, {}}, o,
                                  Sig3(a.sigma_position_m), x0_[i].data(), w_[i].data(), lever_.data(),
                                  shift_[strip].data(), vel_[k].data(), dt_.data());
              !s.ok())
            return s;
        } else if (use_drift_) {
          observation::AbsolutePosition<observation::GnssBias::kShiftDrift> o;
          o.observed_in_m = to_arr(a.position_in_m);
          o.time_since_reference_s = block_.images[i].time_s - drift_t0_[strip];
          if (auto s = add_tagged(problem_, tags_, tag, o, Sig3(a.sigma_position_m), x0_[i].data(), w_[i].data(), lever_.data(),
                                  shift_[strip].data(), drift_[strip].data());
              !s.ok())
            return s;
        } else if (use_shift_) {
          observation::AbsolutePosition<observation::GnssBias::kShift> o;
          o.observed_in_m = to_arr(a.position_in_m);
          if (auto s = add_tagged(problem_, tags_, tag, o, Sig3(a.sigma_position_m), x0_[i].data(), w_[i].data(), lever_.data(),
                                  shift_[strip].data());
              !s.ok())
            return s;
        } else {
          observation::AbsolutePosition<> o;
          o.observed_in_m = to_arr(a.position_in_m);
          if (auto s = add_tagged(problem_, tags_, tag, o, Sig3(a.sigma_position_m), x0_[i].data(), w_[i].data(), lever_.data());
              !s.ok())
            return s;
        }
      }
      if (att_mode(a) == ControlMode::kAbsolute && a.has_attitude) {
        const Eigen::Matrix3d obs_aligned = a.m_from_b * M_.transpose();  // R_b^m M^T = R_c^m exp(delta)
        if (config_.estimate_delay && config_.use_angular_rate && a.has_angular_rate) {
          observation::SpatioTemporalAttitude o;
          o.observed_m_from_b = row_major(obs_aligned);
          if (auto s = add_rate(k); !s.ok()) return s;
          if (auto s = add_tagged(problem_, tags_, {ObservationType::kSpatioTemporalAttitude, ik, a.image, -1, {}}, o,
                                  Sig3(a.sigma_attitude_rad), w_[i].data(), bore_of(a.set), rate_[k].data(), dt_.data());
              !s.ok())
            return s;
        } else {
          observation::AbsoluteAttitude o;
          o.observed_m_from_b = row_major(obs_aligned);
          if (auto s = add_tagged(problem_, tags_, {ObservationType::kAbsoluteAttitude, ik, a.image, -1, {}}, o,
                                  Sig3(a.sigma_attitude_rad), w_[i].data(), bore_of(a.set));
              !s.ok())
            return s;
        }
      }
    }
    return {};
  }

  // Groups: relative GNSS position (eq 4.6.1, eq 4.8.1 with V and dt) and relative attitude (eq
  // 4.6.2 with eq 4.9.2 sigmas, eq 4.8.2 with rates and dt) between consecutive events of a strip.
  core::Status add_relative_aerial() {
    bool any_relative = false;
    for (const auto& a : block_.aerial)
      any_relative = any_relative || pos_mode(a) == ControlMode::kRelative || att_mode(a) == ControlMode::kRelative;
    if (!any_relative) return {};
    std::vector<std::size_t> order(block_.aerial.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    auto time_of = [&](std::size_t k) { return block_.images[static_cast<std::size_t>(block_.aerial[k].image)].time_s; };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto& ia = block_.images[static_cast<std::size_t>(block_.aerial[a].image)];
      const auto& ib = block_.images[static_cast<std::size_t>(block_.aerial[b].image)];
      if (block_.aerial[a].set != block_.aerial[b].set) return block_.aerial[a].set < block_.aerial[b].set;
      if (ia.strip != ib.strip) return ia.strip < ib.strip;
      return ia.time_s < ib.time_s;
    });
    int pairs = 0;
    for (std::size_t q = 1; q < order.size(); ++q) {
      const auto& a = block_.aerial[order[q - 1]];
      const auto& b = block_.aerial[order[q]];
      const auto ia = static_cast<std::size_t>(a.image), ib = static_cast<std::size_t>(b.image);
      if (a.set != b.set || block_.images[ia].strip < 0 || block_.images[ia].strip != block_.images[ib].strip) continue;
      const double sep = time_of(order[q]) - time_of(order[q - 1]);
      if (!(sep > 0) || sep > config_.max_pair_separation_s) continue;
      const std::size_t ka = order[q - 1], kb = order[q];
      const bool rel_pos = pos_mode(a) == ControlMode::kRelative && pos_mode(b) == ControlMode::kRelative;
      const bool rel_att = att_mode(a) == ControlMode::kRelative && att_mode(b) == ControlMode::kRelative;
      if (rel_pos && a.has_position && b.has_position) {
        const auto sg = observation::relative_position_sigma(to_arr(a.sigma_position_m), to_arr(b.sigma_position_m));
        if (config_.estimate_delay && config_.use_velocity && a.has_velocity && b.has_velocity) {
          // eq 4.8.1: dt is observed through the change of velocity between the two events
          if (auto s = add_velocity(ka); !s.ok()) return s;
          if (auto s = add_velocity(kb); !s.ok()) return s;
          observation::RelativeSpatioTemporalPosition o;
          o.observed_delta_in_m = to_arr(b.position_in_m - a.position_in_m);
          if (auto s = add_tagged(problem_, tags_, {ObservationType::kRelativeSpatioTemporalPosition, static_cast<int>(kb), b.image, -1, {}},
                                  o, Sig3(sg[0], sg[1], sg[2]), x0_[ia].data(), w_[ia].data(), x0_[ib].data(), w_[ib].data(),
                                  lever_.data(), vel_[ka].data(), vel_[kb].data(), dt_.data());
              !s.ok())
            return s;
        } else {
          observation::RelativePosition o;
          o.observed_delta_in_m = to_arr(b.position_in_m - a.position_in_m);
          if (auto s = add_tagged(problem_, tags_, {ObservationType::kRelativePosition, static_cast<int>(order[q]), b.image, -1, {}}, o,
                                  Sig3(sg[0], sg[1], sg[2]), x0_[ia].data(), w_[ia].data(), x0_[ib].data(), w_[ib].data(),
                                  lever_.data());
              !s.ok())
            return s;
        }
        ++pairs;
      }
      if (rel_att && a.has_attitude && b.has_attitude) {
        const bool with_rates = config_.estimate_delay && config_.use_angular_rate && a.has_angular_rate && b.has_angular_rate;
        const auto o = observation::RelativeAttitude::from_imu(row_major(a.m_from_b), row_major(b.m_from_b));
        Sig3 sg;
        if (config_.gyro.angle_random_walk_rad_per_sqrt_s > 0 || config_.gyro.residual_drift_rad_per_s > 0) {
          auto g = observation::relative_attitude_sigma(config_.gyro, sep);
          if (!g.ok()) return g.status();
          sg = Sig3((*g)[0], (*g)[1], (*g)[2]);
        } else {
          sg = (a.sigma_attitude_rad.cwiseProduct(a.sigma_attitude_rad) + b.sigma_attitude_rad.cwiseProduct(b.sigma_attitude_rad)).cwiseSqrt();
        }
        if (with_rates) {
          // eq 4.8.2: the boresight no longer cancels (it rotates the body rates), dt enters through the rates
          if (auto s = add_rate(ka); !s.ok()) return s;
          if (auto s = add_rate(kb); !s.ok()) return s;
          observation::RelativeSpatioTemporalAttitude ro;
          const Eigen::Matrix3d rel = b.m_from_b * a.m_from_b.transpose();
          ro.observed_rel_in_m = row_major(rel);
          if (auto s = add_tagged(problem_, tags_, {ObservationType::kRelativeSpatioTemporalAttitude, static_cast<int>(kb), b.image, -1, {}},
                                  ro, sg, w_[ia].data(), w_[ib].data(), bore_of(a.set), rate_[ka].data(), rate_[kb].data(), dt_.data());
              !s.ok())
            return s;
        } else if (auto s = add_tagged(problem_, tags_, {ObservationType::kRelativeAttitude, static_cast<int>(order[q]), b.image, -1, {}}, o,
                                       sg, w_[ia].data(), w_[ib].data());
                   !s.ok()) {
          return s;
        }
        ++pairs;
      }
    }
    res_.notes.push_back(core::to_text(pairs) + " relative control observations (pairs within " +
                         core::to_text(config_.max_pair_separation_s) + " s of one strip)");
    return {};
  }

  // Group: priors (lever-arm, IO per free parameter with CameraIo::prior_sigma > 0, boresight, dt).
  core::Status add_priors() {
    if (config_.free_lever_arm && config_.lever_arm_prior_sigma_m > 0) {
      observation::EuclideanPrior<3> pr;
      pr.observed = lever_;
      if (auto s = add_tagged(problem_, tags_, {ObservationType::kPrior, -1, -1, -1, {}}, pr,
                              Sig3::Constant(config_.lever_arm_prior_sigma_m), lever_.data());
          !s.ok())
        return s;
    }
    for (std::size_t c = 0; c < block_.cameras.size(); ++c) {
      if (problem_.block_id(io_[c].data()) < 0) continue;
      for (int k = 0; k < block_.cameras[c].num_params(); ++k) {
        const double sg = block_.cameras[c].prior_sigma[static_cast<std::size_t>(k)];
        if (!block_.cameras[c].free[static_cast<std::size_t>(k)] || !(sg > 0)) continue;
        core::Status s = visit_camera_model(block_.cameras[c].model, [&](auto traits) {
          observation::ComponentPrior<decltype(traits)::kNumParams> pr;
          pr.index = k;
          pr.observed = io_[c][static_cast<std::size_t>(k)];
          return add_tagged(problem_, tags_, {ObservationType::kPrior, static_cast<int>(c), -1, -1, {}}, pr,
                            Eigen::Matrix<double, 1, 1>::Constant(sg), io_[c].data());
        });
        if (!s.ok()) return s;
      }
    }
    for (auto& bj : bore_) {
      if (!config_.free_boresight || !(config_.boresight_prior_sigma_rad > 0) || problem_.block_id(bj.data()) < 0) continue;
      observation::RotationPrior pr;
      pr.observed_angle_axis = bj;
      if (auto s = add_tagged(problem_, tags_, {ObservationType::kPrior, -1, -1, -1, {}}, pr,
                              Sig3::Constant(config_.boresight_prior_sigma_rad), bj.data());
          !s.ok())
        return s;
    }
    if (config_.estimate_delay && config_.delay_prior_sigma_s > 0 && problem_.block_id(dt_.data()) >= 0) {
      observation::DelayPrior pr;
      pr.observed = dt_;
      if (auto s = add_tagged(problem_, tags_, {ObservationType::kPrior, -1, -1, -1, {}}, pr,
                              Eigen::Matrix<double, 1, 1>::Constant(config_.delay_prior_sigma_s), dt_.data());
          !s.ok())
        return s;
    }
    return {};
  }

  // The context of user groups and the before_solve hook: the unknowns' blocks (nullptr for those
  // not in this adjustment).
  void make_context() {
    std::vector<double*> x0(ni_), w(ni_), points(np_, nullptr), cams(block_.cameras.size());
    for (std::size_t i = 0; i < ni_; ++i) {
      x0[i] = x0_[i].data();
      w[i] = w_[i].data();
    }
    for (std::size_t p = 0; p < np_; ++p)
      if (point_on_[p]) points[p] = X_[p].data();
    for (std::size_t c = 0; c < block_.cameras.size(); ++c) cams[c] = io_[c].data();
    std::vector<std::pair<int, double*>> bore;
    for (std::size_t j = 0; j < bore_.size(); ++j) bore.emplace_back(bore_sets_[j], bore_[j].data());
    context_ = std::make_unique<UserGroupContext>(problem_, tags_, block_, x0, w, points, cams, lever_.data(), bore, dt_.data());
  }

  // Groups: user-defined (tagged with the group, reported by name).
  core::Status add_user_groups() {
    for (std::size_t g = 0; g < config_.user_groups.size(); ++g) {
      const UserGroup& ug = config_.user_groups[g];
      context_->begin_group(static_cast<int>(g), ug.name);
      if (core::Status s = ug.add(*context_); !s.ok()) return s.with_context(where());
      res_.notes.push_back("user group '" + ug.name + "': " + core::to_text(context_->added()) + " observations");
    }
    return {};
  }

  // A free parameter that no observation reaches would be silently ignored: an error instead.
  core::Status check_reached() const {
    if (config_.free_lever_arm && problem_.block_id(lever_.data()) < 0)
      return core::Status::invalid_argument(where() + ": config.free_lever_arm = true but no GNSS position observation "
                                            "enters (position control none, or no image has a position)");
    bool any_bore = false;
    for (const auto& bj : bore_) any_bore = any_bore || problem_.block_id(bj.data()) >= 0;
    if (config_.free_boresight && !any_bore)
      return core::Status::invalid_argument(where() + ": config.free_boresight = true but no observation "
                                            "reaches the boresight (absolute attitude control, or relative attitude with "
                                            "body rates and estimate_delay)");
    for (std::size_t c = 0; c < block_.cameras.size(); ++c)
      if (block_.cameras[c].free_readout && problem_.block_id(readout_[c].data()) < 0)
        return core::Status::invalid_argument(where() + ": camera '" + block_.cameras[c].id + "': free_readout = true but "
                                              "no image point of it enters the adjustment");
    if (config_.estimate_delay && problem_.block_id(dt_.data()) < 0)
      return core::Status::invalid_argument(where() + ": config.estimate_delay = true but no spatio-temporal observation "
                                            "enters (no velocity / body rate at the events)");
    return {};
  }

  // Fixed parameters, and the elimination: only object points are eliminated. The solver's greedy
  // choice would also eliminate a block whose residuals have no point, such as the boresight of the
  // attitude observations, and its Schur complement couples every image with every other (a dense
  // reduced camera system: at 1000 images the sparse factorisation took 3 s instead of 0.3 s, and
  // the joint covariance of the boresight needed a solve per camera coordinate).
  void fix_and_order() {
    for (std::size_t c = 0; c < block_.cameras.size(); ++c) {
      if (problem_.block_id(io_[c].data()) < 0) continue;
      std::vector<int> fixed;
      for (int k = 0; k < block_.cameras[c].num_params(); ++k)
        if (!block_.cameras[c].free[static_cast<std::size_t>(k)]) fixed.push_back(k);
      if (fixed.size() == static_cast<std::size_t>(block_.cameras[c].num_params())) {
        (void)problem_.set_constant(io_[c].data());
      } else {
        (void)problem_.set_fixed_subset(io_[c].data(), fixed);
      }
    }
    if (problem_.block_id(lever_.data()) >= 0 && !config_.free_lever_arm) (void)problem_.set_constant(lever_.data());
    for (auto& bj : bore_)
      if (problem_.block_id(bj.data()) >= 0 && !config_.free_boresight) (void)problem_.set_constant(bj.data());
    if (problem_.block_id(dt_.data()) >= 0 && !config_.estimate_delay) (void)problem_.set_constant(dt_.data());
    for (std::size_t c = 0; c < readout_.size(); ++c)
      if (problem_.block_id(readout_[c].data()) >= 0 && !block_.cameras[c].free_readout)
        (void)problem_.set_constant(readout_[c].data());
    for (auto& s : shift_)
      if (problem_.block_id(s.data()) >= 0 && !use_shift_) (void)problem_.set_constant(s.data());
    for (std::size_t p = 0; p < np_; ++p)
      if (problem_.block_id(X_[p].data()) >= 0)
        (void)problem_.set_elimination(X_[p].data(), context_->keeps_point(X_[p].data()) ? solve::Elimination::kKeep
                                                                                        : solve::Elimination::kEliminate);
    auto keep = [&](const double* b) {
      if (problem_.block_id(b) >= 0) (void)problem_.set_elimination(b, solve::Elimination::kKeep);
    };
    for (std::size_t i = 0; i < ni_; ++i) {
      keep(x0_[i].data());
      keep(w_[i].data());
    }
    for (const auto& c : io_) keep(c.data());
    keep(lever_.data());
    for (const auto& bj : bore_) keep(bj.data());
    keep(dt_.data());
    for (const auto& r : readout_) keep(r.data());
    for (const auto& v : shift_) keep(v.data());
    for (const auto& v : drift_) keep(v.data());
  }

  // The name of a parameter block for messages (image, point, system parameter).
  std::string block_name(const double* d) const {
    for (std::size_t i = 0; i < ni_; ++i) {
      if (d == x0_[i].data()) return "projection centre of image '" + block_.images[i].id + "'";
      if (d == w_[i].data()) return "attitude of image '" + block_.images[i].id + "'";
    }
    for (std::size_t p = 0; p < np_; ++p)
      if (d == X_[p].data()) return "point '" + block_.points[p].id + "'";
    if (d == lever_.data()) return "lever-arm";
    if (d == dt_.data()) return "delay dt";
    for (std::size_t c = 0; c < readout_.size(); ++c)
      if (d == readout_[c].data()) return "readout time of camera '" + block_.cameras[c].id + "'";
    for (std::size_t c = 0; c < io_.size(); ++c)
      if (d == io_[c].data()) return "camera '" + block_.cameras[c].id + "'";
    for (std::size_t j = 0; j < bore_.size(); ++j)
      if (d == bore_[j].data()) return "boresight of navigation set " + core::to_text(bore_sets_[j]);
    for (std::size_t s = 0; s < shift_.size(); ++s) {
      if (d == shift_[s].data()) return "GNSS shift of strip " + core::to_text(s);
      if (d == drift_[s].data()) return "GNSS drift of strip " + core::to_text(s);
    }
    for (std::size_t k = 0; k < vel_.size(); ++k) {
      if (d == vel_[k].data()) return "velocity of aerial observation " + core::to_text(k);
      if (d == rate_[k].data()) return "body rates of aerial observation " + core::to_text(k);
    }
    return "parameter block at " + core::to_text(problem_.block_id(d));
  }

  // The datum decided by the rank of the normal equations, naming what is free.
  core::Status check_datum(int threads) {
    solve::DatumReport dr = solve::datum_report(problem_, threads);
    if (dr.status.ok()) return {};
    if (dr.status.code() != core::StatusCode::kRankDeficient) return dr.status.with_context(where());
    std::string names;
    for (std::size_t q = 0; q < dr.free_blocks.size() && q < 6; ++q)
      names += (q ? ", " : "") + block_name(problem_.parameter_block(dr.free_blocks[q]).data);
    return core::Status::rank_deficient(where() + ": no datum — " + core::to_text(gcp_usable_) + " control points, " +
                                        core::to_text(abs_pos_) +
                                        " absolute GNSS positions and the other observations leave unknowns free "
                                        "(the datum: 3 translations, 3 rotations, scale); free mainly: " + names +
                                        ". Solver: " + dr.status.message());
  }

  void write_back() {
    for (std::size_t i = 0; i < ni_; ++i) {
      block_.images[i].x0_in_m = to_vec(x0_[i]);
      block_.images[i].w_m_from_c = to_vec(w_[i]);
    }
    for (std::size_t p = 0; p < np_; ++p)
      if (point_on_[p]) {
        block_.points[p].x_in_m = to_vec(X_[p]);
        block_.points[p].has_estimate = true;
      }
    for (std::size_t c = 0; c < block_.cameras.size(); ++c) {
      block_.cameras[c].io = io_[c];
      block_.cameras[c].readout_s = readout_[c][0];
    }
    block_.system.lever_arm_in_c = to_vec(lever_);
    if (config_.shared_boresight)
      block_.system.boresight_delta = to_vec(bore_[0]);
    else
      for (std::size_t j = 0; j < bore_.size(); ++j) block_.system.set_boresight_delta(bore_sets_[j], to_vec(bore_[j]));
    block_.system.delay_s = dt_[0];
  }

  OrientationConfig config_;
  OrientationResult res_;
  ImageBlock block_;
  std::size_t ni_ = 0, np_ = 0;
  std::vector<std::size_t> eo_named_;  // config.correlated_images as image indices (first occurrence)
  std::vector<bool> meas_on_, point_on_;
  int gcp_usable_ = 0, abs_pos_ = 0;
  bool datum_sure_ = false;
  std::vector<V3> x0_, w_, X_;
  std::vector<std::vector<double>> io_;
  V3 lever_{};
  std::vector<int> bore_sets_;  // bore_sets_[j]: the navigation set of bore_[j]
  bool shared_bore_ = true;
  std::vector<V3> bore_;
  std::vector<std::string> bore_prefix_;
  std::array<double, 1> dt_{};
  std::vector<V3> shift_, drift_;
  std::vector<double> drift_t0_;
  std::vector<V3> vel_, rate_;
  std::vector<char> vel_on_, rate_on_;
  std::vector<std::array<double, 1>> readout_;  // per camera (s)
  std::vector<int> aerial_of_image_;            // per image: its aerial observation with V and rates, -1
  Eigen::Matrix3d M_ = Eigen::Matrix3d::Identity();
  bool use_shift_ = false, use_drift_ = false;
  solve::Problem problem_;
  solve::LargeVector<ResidualTag> tags_;  // huge pages, as the problem's residual storage
  std::unique_ptr<UserGroupContext> context_;
  std::chrono::steady_clock::time_point t_start_{};
  bool built_ = false, solved_ = false;
};

// Defined out of class (not implicitly inline), so that `extern template class
// OrientationEngineT<void>;` (ISO_METHOD_EXTERN_TEMPLATES) keeps them out of the other TUs.
template <class Lazy>
core::Status OrientationEngineT<Lazy>::build(const ImageBlock& input, const OrientationConfig& config) {
  if (built_) return core::Status::invalid_argument("orient: the adjustment is already built");
  t_start_ = std::chrono::steady_clock::now();
  config_ = config;
  if (core::Status s = validate(input); !s.ok()) return s;
  res_.method = config_.name;
  block_ = input;
  ni_ = block_.images.size();
  np_ = block_.points.size();
  select_measurements();
  count_datum();
  if (core::Status s = approximate_points(); !s.ok()) return s;
  make_unknowns();
  tags_.reserve(block_.measurements.size() + block_.points.size() + 6 * block_.aerial.size() + 16);
  if (core::Status s = add_image_points(); !s.ok()) return s;
  if (core::Status s = add_control_points(); !s.ok()) return s;
  if (core::Status s = add_absolute_aerial(); !s.ok()) return s;
  if (core::Status s = add_relative_aerial(); !s.ok()) return s;
  if (core::Status s = add_priors(); !s.ok()) return s;
  make_context();
  if (core::Status s = add_user_groups(); !s.ok()) return s;
  if (core::Status s = check_reached(); !s.ok()) return s;
  fix_and_order();
  built_ = true;
  return {};
}

template <class Lazy>
core::Result<OrientationResult> OrientationEngineT<Lazy>::solve(const AnyBackend& backend, bool problem_touched) {
  const std::string where = "orient(" + config_.name + ")";
  if (!built_) return core::Status::invalid_argument(where + ": solve() before a successful build()");
  if (solved_) return core::Status::invalid_argument(where + ": solve() runs once per built adjustment");
  solved_ = true;
  if (gcp_usable_ == 0 && abs_pos_ == 0 && config_.user_groups.empty() && !config_.before_solve && !problem_touched)
    return core::Status::rank_deficient(where + ": no datum — no control points and no absolute "
                                        "position control: the 3 translations are free; add GCPs or absolute GNSS "
                                        "positions (datum: 3 translations, 3 rotations, scale)");
  if (config_.before_solve)
    if (core::Status s = config_.before_solve(problem_, *context_); !s.ok()) return s.with_context(where + ": before_solve");
  const int threads = backend.num_threads();
  if (!datum_sure_)
    if (core::Status s = check_datum(threads); !s.ok()) return s;
  solve::Statistics stats;
  bool have_stats = false;
  if (config_.data_snooping) {
    solve::SnoopingOptions so;
    so.critical_value = config_.snooping_critical_value;
    so.multiple_rejection = config_.snooping_multiple;
    auto sn = solve::data_snooping(problem_, backend, so);
    if (!sn.ok()) return sn.status().with_context(where);
    res_.summary = sn->last_summary;
    stats = std::move(sn->statistics);
    have_stats = true;
    for (const auto& rj : sn->rejected) {
      const ResidualTag& t = tags_[static_cast<std::size_t>(rj.residual)];
      RejectedObservation r;
      r.type = t.type;
      r.group = t.type == ObservationType::kUser ? config_.user_groups[static_cast<std::size_t>(t.user_group)].name
                                                 : std::string(to_string(t.type));
      r.index = t.index;
      if (t.image >= 0) r.image = block_.images[static_cast<std::size_t>(t.image)].id;
      if (t.point >= 0) r.point = block_.points[static_cast<std::size_t>(t.point)].id;
      r.component = rj.component;
      r.w = rj.w;
      r.cycle = rj.cycle;
      res_.rejected.push_back(std::move(r));
    }
    res_.notes.push_back("data snooping: " + core::to_text(res_.rejected.size()) + " observations rejected (|w| > " +
                         core::to_text(config_.snooping_critical_value) + "), " + core::to_text(sn->cycles) + " cycles");
  } else {
    res_.summary = solve::solve(problem_, backend);
  }
  if (!res_.summary.usable()) {
    auto st = res_.summary.status.ok() ? core::Status::numerical_failure(res_.summary.message) : res_.summary.status;
    return st.with_context(where);
  }
  res_.num_observations = res_.summary.num_residuals;
  res_.num_unknowns = res_.summary.num_parameters;
  res_.redundancy = res_.summary.num_residuals - res_.summary.num_parameters;
  res_.sigma0 = res_.redundancy > 0 ? std::sqrt(2.0 * res_.summary.final_cost / res_.redundancy) : 0.0;
  res_.seconds_solve = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count();
  // the stochastic output: redundancy numbers and covariances from one factorisation and selected
  // inversion (solve::stochastic) when both are asked for
  const auto t_cov = std::chrono::steady_clock::now();
  const bool joint_stats = !have_stats && config_.redundancy_numbers && config_.covariance;
  if (config_.covariance) {
    core::Status cs = precision(problem_, block_, x0_, w_, X_, io_, lever_, bore_, bore_prefix_, dt_, shift_, use_shift_,
                                drift_, readout_, eo_named_, config_, res_, threads, joint_stats ? &stats : nullptr);
    if (!cs.ok()) res_.notes.push_back("covariances not computed: " + cs.message());
    else if (joint_stats) have_stats = true;
    res_.seconds_covariance = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cov).count();
  }
  if (!have_stats && config_.redundancy_numbers) {
    solve::StatisticsOptions sto;
    sto.num_threads = threads;
    auto st = solve::statistics(problem_, sto);
    if (st.ok()) {
      stats = std::move(*st);
      have_stats = true;
    } else {
      res_.notes.push_back("redundancy numbers not computed: " + st.status().message());
    }
  }
  res_.seconds_stochastic = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cov).count();
  residual_groups(problem_, tags_, have_stats ? &stats : nullptr, block_, config_, res_);
  write_back();
  res_.checkpoints = check_point_stats(block_, &res_.notes, &res_.checkpoint_residuals);
  res_.adjusted = std::move(block_);
  res_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count();
  return std::move(res_);
}

}  // namespace detail

/// Runs the configured adjustment with any backend (converted to `AnyBackend`, so the engine is
/// compiled once for all backends). Errors (never a silent result): invalid block, a combination of
/// settings that would be ignored, no datum (the free unknowns named), images without approximate
/// EO, a free parameter no observation reaches, solver failure. The builder (`Adjustment`,
/// adjustment.hpp) is the same engine with the groups listed and the problem reachable before the
/// solve.
template <class Backend>
core::Result<OrientationResult> orient(const ImageBlock& block, const OrientationConfig& config, const Backend& backend) {
  static_assert(solve::kIsBackend<Backend>, "orient: the backend needs `solve::Summary run(solve::Problem&) const`");
  detail::OrientationEngineT<> engine;
  if (core::Status s = engine.build(block, config); !s.ok()) return s;
  return engine.solve(AnyBackend(backend));
}

#ifdef ISO_METHOD_EXTERN_TEMPLATES
// compiled once in method/instantiate.hpp (see there)
extern template class detail::OrientationEngineT<void>;
#endif

}  // namespace iso::method

// The builder, the groups and the presets (which define OrientationConfig's preset functions).
#include "iso/method/adjustment.hpp"  // IWYU pragma: export
