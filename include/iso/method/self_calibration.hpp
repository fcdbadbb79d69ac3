#pragma once
/// \file
/// Step-wise self-calibration of a block camera of any model (`CameraIo`; the thesis Brown model
/// c x0 y0 K1 K2 K3 P1 P2, eq 4.3.1, by default) on a 3D target field or an aerial block, the procedure of the CR2 calibration (thesis §6.5.1, Tabs. 6.7,
/// 6.8, Figs. 6.16-6.17): "several processing cases were considered, each time including a new
/// additional distortion parameter and analysing the observation residuals". Each step adds one
/// group of parameters (e.g. {K3} or {P1, P2}) to the accepted set, re-adjusts the block and reports
///   - every IO estimate with its a-posteriori sigma and t = |estimate| / sigma,
///   - the image residual RMS (x, y and the norm, in the camera's image unit: mm or px) and its relative change against the accepted
///     set, dRMS = (RMS_accepted - RMS_step) / RMS_accepted,
///   - the correlations |rho| >= threshold among the named parameters (as Tab. 6.8),
///   - the residuals against the radial distance from the principal point, binned: per bin the RMS
///     of |v| and the mean radial component v · r/|r| (a trend left there is unmodelled radial
///     distortion, Fig. 6.17).
/// The group is kept when some parameter of it is significant, max t >= `significance`, AND the
/// residuals change, dRMS >= `min_relative_rms_decrease`; otherwise it is dropped (reset to its
/// starting value and fixed), and the reason names the criterion that failed, e.g. K3 "t = 0.6 <
/// 3" (estimated with very low accuracy, as the thesis found) or P1/P2 "significant but dRMS 0.2 %
/// < 1 %: absorbed by x0 (rho 0.91)" (their omission did not change the residuals).
///
/// The adjustment is any callable `orient(const ImageBlock&, const OrientationConfig&)` returning
/// `core::Result<OrientationResult>`, e.g. a lambda around `iso_examples::orient` or the tests'
/// `iso::test::orient_lm`: this header never instantiates `method::orient` itself.
///
/// Example:
/// \code
///   iso::method::SelfCalibrationOptions o;   // base c x0 y0; then K1, K2, K3, {P1 P2}
///   auto rep = iso::method::self_calibrate_stepwise(block, iso::method::OrientationConfig::indirect_so(), o,
///       [](const auto& b, const auto& c) { return iso_examples::orient("lm-schur-dense", b, c); });
///   for (const auto& s : rep->steps) std::printf("%s: %s\n", s.added.c_str(), s.reason.c_str());
/// \endcode

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/method/orientation_result.hpp"

namespace iso::method {

struct SelfCalibrationOptions {
  int camera = 0;                                  ///< index in block.cameras
  /// Indices into the camera's parameters (`CameraIo::param_name`). Empty base and steps: the
  /// model's defaults (`default_self_calibration_groups`): thesis and Australis c x0 y0, then K1, K2,
  /// K3, P1+P2;
  /// opencv fx fy cx cy, then k1, k2, p1+p2, k3; kannala_brandt fx fy cx cy, then k1 .. k4;
  /// pinhole fx fy cx cy; bal f, then k1, k2.
  std::vector<int> base;                           ///< free from the start
  std::vector<std::vector<int>> steps;             ///< groups added in turn
  double significance = 3.0;                       ///< keep only if max |estimate| / sigma >= this
  double min_relative_rms_decrease = 0.01;         ///< ... and the image RMS drops by at least this fraction
  double correlation_threshold = 0.8;              ///< report |rho| >= this
  int radial_bins = 6;                             ///< equal-width bins from 0 to the largest radius
};

/// Residuals of the image points in one ring of radial distance r = |x - x0| from the principal
/// point (x0 y0 of the mm models, cx cy of the px models). Every length is in the image unit of the
/// camera (`SelfCalibrationStep::unit`: mm or px).
struct RadialResidualBin {
  double r_min = 0.0, r_max = 0.0;  ///< ring bounds
  int count = 0;
  double rms = 0.0;          ///< sqrt(mean |v|²)
  double mean_radial = 0.0;  ///< mean of v · r/|r| (systematic radial trend)
};

struct SelfCalibrationStep {
  std::string added;           ///< "c+x0+y0" (base), "K3", "P1+P2"
  std::vector<int> tested;     ///< CameraIo indices added in this step
  bool kept = false;
  std::string reason;          ///< the decision with the numbers
  double max_t = 0.0;          ///< max |estimate| / sigma over `tested`
  std::string unit;            ///< image unit of the camera: of rms_x, rms_y, rms and the radial bins ("mm" or "px")
  double rms_x = 0.0, rms_y = 0.0, rms = 0.0;  ///< image residuals in `unit`, rms = sqrt(mean |v|²)
  double relative_rms_decrease = 0.0;  ///< against the accepted set before this step
  double sigma0 = 0.0;
  std::vector<ParameterEstimate> io;   ///< every parameter of the camera (sigma 0 when fixed)
  std::vector<Correlation> correlations;
  std::vector<RadialResidualBin> radial;
};

struct SelfCalibrationReport {
  std::vector<SelfCalibrationStep> steps;  ///< steps[0] is the base set
  std::vector<int> kept;                   ///< CameraIo indices free in the final model
  CameraIo camera;                         ///< final IO (adjusted with the kept set)
  OrientationResult result;                ///< the final adjustment (kept set)
};

/// The default groups of a model (see `SelfCalibrationOptions`): {base, steps}.
inline std::pair<std::vector<int>, std::vector<std::vector<int>>> default_self_calibration_groups(CameraModel m) {
  const int n = camera_model_info(m).num_params;
  switch (m) {
    case CameraModel::kThesisBrown:
    case CameraModel::kAustralis: return {{0, 1, 2}, {{3}, {4}, {5}, {6, 7}}};
    case CameraModel::kOpenCv: return {{n - 4, n - 3, n - 2, n - 1}, {{0}, {1}, {2, 3}, {4}}};
    case CameraModel::kKannalaBrandt: return {{n - 4, n - 3, n - 2, n - 1}, {{0}, {1}, {2}, {3}}};
    case CameraModel::kPinhole: return {{0, 1, 2, 3}, {}};
    case CameraModel::kBal: return {{0}, {{1}, {2}}};
  }
  return {{}, {}};
}

namespace detail {

template <class Lazy = void>
std::string io_group_name(const CameraIo& cam, const std::vector<int>& idx) {
  std::string s;
  for (int i : idx) {
    std::string n(cam.param_name(i));
    if (n.size() > 3 && n.compare(n.size() - 3, 3, "_mm") == 0) n.resize(n.size() - 3);  // "c_mm" -> "c"
    s += (s.empty() ? "" : "+") + n;
  }
  return s;
}

/// Fill the statistics of one step from an orientation result.
template <class Lazy = void>
core::Status fill_self_calibration_step(const OrientationResult& r, int cam, const SelfCalibrationOptions& o,
                                        SelfCalibrationStep& s) {
  const ImageBlock& b = r.adjusted;
  const CameraIo& io = b.cameras[static_cast<std::size_t>(cam)];
  const bool multi = b.cameras.size() > 1;
  s.sigma0 = r.sigma0;
  s.io.clear();
  for (std::size_t k = 0; k < io.io.size(); ++k) {
    ParameterEstimate e;
    e.name = (multi ? io.id + "/" : std::string()) + std::string(io.param_name(static_cast<int>(k)));
    e.value = io.io[k];
    e.free = io.free[k];
    for (const auto& p : r.parameters)
      if (p.name == e.name) e.sigma = p.sigma;
    s.io.push_back(e);
  }
  s.correlations.clear();
  for (const auto& c : r.correlations)
    if (std::abs(c.rho) >= o.correlation_threshold) s.correlations.push_back(c);
  // residuals of this camera's measurements vs radius
  std::vector<std::pair<double, Eigen::Vector2d>> rv;
  double sx = 0, sy = 0, rmax = 0;
  for (std::size_t i = 0; i < b.measurements.size() && i < r.image_residuals.size(); ++i) {
    const ImageMeasurement& m = b.measurements[i];
    if (b.images[static_cast<std::size_t>(m.image)].camera != cam || !r.image_residuals[i].allFinite()) continue;
    const Eigen::Vector2d d = m.xy - io.principal_point();
    rv.emplace_back(d.norm(), r.image_residuals[i]);
    sx += r.image_residuals[i].x() * r.image_residuals[i].x();
    sy += r.image_residuals[i].y() * r.image_residuals[i].y();
    rmax = std::max(rmax, d.norm());
  }
  if (rv.empty())
    return core::Status::invalid_argument("self-calibration: camera " + core::to_text(cam) +
                                          " has no image residuals in the adjustment");
  const double n = static_cast<double>(rv.size());
  s.unit = std::string(io.image_unit());
  s.rms_x = std::sqrt(sx / n);
  s.rms_y = std::sqrt(sy / n);
  s.rms = std::sqrt((sx + sy) / n);
  const int nb = std::max(1, o.radial_bins);
  s.radial.assign(static_cast<std::size_t>(nb), RadialResidualBin{});
  for (int k = 0; k < nb; ++k) {
    s.radial[static_cast<std::size_t>(k)].r_min = rmax * k / nb;
    s.radial[static_cast<std::size_t>(k)].r_max = rmax * (k + 1) / nb;
  }
  // the points of one view of a target field are measured with their own centre; here: from x0 y0
  for (std::size_t i = 0, j = 0; i < b.measurements.size() && i < r.image_residuals.size(); ++i) {
    const ImageMeasurement& m = b.measurements[i];
    if (b.images[static_cast<std::size_t>(m.image)].camera != cam || !r.image_residuals[i].allFinite()) continue;
    const double rad = rv[j].first;
    const Eigen::Vector2d v = rv[j].second;
    ++j;
    int k = rmax > 0 ? static_cast<int>(rad / rmax * nb) : 0;
    k = std::min(std::max(k, 0), nb - 1);
    RadialResidualBin& bin = s.radial[static_cast<std::size_t>(k)];
    const Eigen::Vector2d d = m.xy - io.principal_point();
    bin.count += 1;
    bin.rms += v.squaredNorm();
    bin.mean_radial += rad > 0 ? v.dot(d) / rad : 0.0;
  }
  for (auto& bin : s.radial)
    if (bin.count > 0) {
      bin.rms = std::sqrt(bin.rms / bin.count);
      bin.mean_radial /= bin.count;
    }
  return {};
}

}  // namespace detail

/// Run the step-wise self-calibration (see the file comment). The camera's `free` mask of the input
/// block is ignored; everything else of `config` (control, priors, stochastic output) is used as
/// given, with covariances switched on (the decision needs sigmas).
template <class Orient>
core::Result<SelfCalibrationReport> self_calibrate_stepwise(const ImageBlock& block, OrientationConfig config,
                                                            const SelfCalibrationOptions& o, Orient&& orient) {
  if (o.camera < 0 || o.camera >= static_cast<int>(block.cameras.size()))
    return core::Status::invalid_argument("self-calibration: camera index " + core::to_text(o.camera) +
                                          " outside [0, " + core::to_text(block.cameras.size()) + ")");
  const CameraIo& cam_in = block.cameras[static_cast<std::size_t>(o.camera)];
  std::vector<int> base_set = o.base;
  std::vector<std::vector<int>> step_sets = o.steps;
  if (base_set.empty() && step_sets.empty()) std::tie(base_set, step_sets) = default_self_calibration_groups(cam_in.model);
  auto check = [&](const std::vector<int>& g, const char* what) -> core::Status {
    for (int i : g)
      if (i < 0 || i >= cam_in.num_params()) {
        std::string names;
        for (int k = 0; k < cam_in.num_params(); ++k) names += (k ? " " : "") + std::string(cam_in.param_name(k));
        return core::Status::invalid_argument(std::string("self-calibration: ") + what + " index " + core::to_text(i) +
                                              " outside [0, " + core::to_text(cam_in.num_params()) + ") (" + names + ")");
      }
    return {};
  };
  if (auto s = check(base_set, "base"); !s.ok()) return s;
  for (const auto& g : step_sets) {
    if (g.empty()) return core::Status::invalid_argument("self-calibration: empty parameter group");
    if (auto s = check(g, "step"); !s.ok()) return s;
  }
  config.covariance = true;
  config.correlation_threshold = std::min(config.correlation_threshold, o.correlation_threshold);
  const std::size_t cam = static_cast<std::size_t>(o.camera);

  SelfCalibrationReport rep;
  std::vector<int> accepted = base_set;
  ImageBlock start = block;
  auto run = [&](const std::vector<int>& free) -> core::Result<OrientationResult> {
    ImageBlock b = start;
    b.cameras[cam].free.assign(b.cameras[cam].io.size(), false);
    for (int i : free) b.cameras[cam].free[static_cast<std::size_t>(i)] = true;
    return orient(static_cast<const ImageBlock&>(b), static_cast<const OrientationConfig&>(config));
  };

  auto base = run(accepted);
  if (!base.ok()) return base.status().with_context("self-calibration, base set " + detail::io_group_name(cam_in, accepted));
  SelfCalibrationStep s0;
  s0.added = detail::io_group_name(cam_in, accepted);
  s0.tested = accepted;
  s0.kept = true;
  s0.reason = "base set";
  if (auto st = detail::fill_self_calibration_step(*base, o.camera, o, s0); !st.ok()) return st;
  rep.steps.push_back(s0);
  OrientationResult current = std::move(*base);
  double current_rms = s0.rms;

  for (const auto& g : step_sets) {
    std::vector<int> trial = accepted;
    for (int i : g)
      if (std::find(trial.begin(), trial.end(), i) == trial.end()) trial.push_back(i);
    start = current.adjusted;  // warm start from the accepted adjustment
    auto r = run(trial);
    if (!r.ok()) return r.status().with_context("self-calibration, step " + detail::io_group_name(cam_in, g));
    SelfCalibrationStep s;
    s.added = detail::io_group_name(cam_in, g);
    s.tested = g;
    if (auto st = detail::fill_self_calibration_step(*r, o.camera, o, s); !st.ok()) return st;
    s.relative_rms_decrease = current_rms > 0 ? (current_rms - s.rms) / current_rms : 0.0;
    int arg = g.front();
    for (int i : g) {
      const auto& e = s.io[static_cast<std::size_t>(i)];
      const double t = e.sigma > 0 ? std::abs(e.value) / e.sigma : 0.0;
      if (t >= s.max_t) {
        s.max_t = t;
        arg = i;
      }
    }
    std::string buf;
    const bool significant = s.max_t >= o.significance;
    const bool changes = s.relative_rms_decrease >= o.min_relative_rms_decrease;
    s.kept = significant && changes;
    // strongest correlation of the tested parameters with another parameter (the likely absorber)
    std::string corr;
    double best = 0;
    for (const auto& c : s.correlations)
      for (int i : g) {
        const std::string& nm = s.io[static_cast<std::size_t>(i)].name;
        if ((c.a == nm || c.b == nm) && std::abs(c.rho) > best) {
          best = std::abs(c.rho);
          corr = (c.a == nm ? c.b : c.a) + core::format(" (rho %.2f)", c.rho);
        }
      }
    const std::string& argname = s.io[static_cast<std::size_t>(arg)].name;
    if (!significant)
      buf = core::format("dropped: not significant, t(%s) = %.2f < %.2f; dRMS %.2f %%", argname.c_str(),
                         s.max_t, o.significance, 100 * s.relative_rms_decrease);
    else if (!changes)
      buf = core::format("dropped: t(%s) = %.1f but the residuals do not change, dRMS %.2f %% < %.2f %%",
                         argname.c_str(), s.max_t, 100 * s.relative_rms_decrease, 100 * o.min_relative_rms_decrease);
    else
      buf = core::format("kept: t(%s) = %.1f >= %.2f, dRMS %.2f %%", argname.c_str(), s.max_t,
                         o.significance, 100 * s.relative_rms_decrease);
    s.reason = buf;
    if (!corr.empty()) s.reason += "; most correlated with " + corr;
    if (s.kept) {
      accepted = trial;
      current = std::move(*r);
      current_rms = s.rms;
    }
    rep.steps.push_back(std::move(s));
  }
  rep.kept = accepted;
  rep.camera = current.adjusted.cameras[cam];
  rep.result = std::move(current);
  return rep;
}

}  // namespace iso::method
