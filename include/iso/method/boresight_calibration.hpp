#pragma once
/// \file
/// Boresight calibration (thesis §6.3): the misalignment R_b^c between the IMU body frame and the
/// camera frame, parametrised as in `SystemCalibration`: R_b^c = exp([delta]x) M with the nominal
/// mounting M and the small angle-axis delta (rad, about the camera axes; the components are the
/// omega/phi/kappa-like misalignments of Tab. 7.9). Redundant IMUs (`AerialObservation::set`) each
/// get their own boresight.
///
/// 1. Indirect (`boresight_indirect`): compare, per image, the GNSS/IMU attitude R_b^m with the
///    camera attitude R_c^m of an adjustment that did not use that attitude (indirect SO, ISO with
///    positions only):  exp([delta_i]x) = R_m^c,i R_b^m,i M^T,  and average the delta_i on SO(3) by a
///    robust (Huber-weighted, outliers rejected) geodesic mean delta. Residuals per image
///    r_i = log(exp(delta)^T exp(delta_i)) (rad, about the camera axes) are returned for the residual
///    plot; sigmas are empirical (sandwich estimate from the weighted residuals), which also
///    captures temporally correlated IMU errors (Skaloud and Schaer 2003), next to the formal ones
///    propagated from the IMU and EO sigmas.
/// 2. Self-calibrating (`boresight_self_calibration`): delta as an unknown of the ISO adjustment
///    with absolute attitude control (eq 4.5.2, `OrientationConfig::free_boresight`); one joint
///    adjustment of all IMU sets, each with its own boresight block (redundant IMUs, Tab. 7.14:
///    the common EO are estimated once from all attitudes), residuals as above from the adjusted EO.
///
/// The adjustment is passed in as a callable `orient(const ImageBlock&, const OrientationConfig&)
/// -> core::Result<OrientationResult>`; this header never instantiates `method::orient`.
///
/// Example:
/// \code
///   auto so = my_orient(block, OrientationConfig::indirect_so());          // attitude not used
///   auto bs = boresight_indirect(so->adjusted, {}, &so->eo_precision);
///   if (bs.ok()) block.system.boresight_delta = bs->sets[0].delta_rad;
/// \endcode

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/rotation_mean.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/method/orientation_result.hpp"

namespace iso::method {

/// One image's boresight residual r_i (rad, about the camera axes) and its robust weight.
struct BoresightImageResidual {
  int aerial = -1;  ///< index in block.aerial
  int image = -1;   ///< index in block.images
  std::string image_id;
  double time_s = 0.0;
  Eigen::Vector3d residual_rad = Eigen::Vector3d::Zero();
  double weight = 1.0;   ///< final weight in the mean (0: rejected)
  bool outlier = false;  ///< normalised residual above the rejection threshold
};

/// The boresight of one IMU set.
struct BoresightEstimate {
  int set = 0;
  Eigen::Vector3d delta_rad = Eigen::Vector3d::Zero();  ///< R_b^c = exp([delta]x) M
  Eigen::Vector3d sigma_rad = Eigen::Vector3d::Zero();  ///< indirect: empirical; self-calibrating: a-posteriori
  Eigen::Vector3d formal_sigma_rad = Eigen::Vector3d::Zero();  ///< indirect: from the IMU (and EO) sigmas
  Eigen::Matrix3d c_from_b = Eigen::Matrix3d::Identity();      ///< R_b^c
  Eigen::Vector3d residual_rms_rad = Eigen::Vector3d::Zero();  ///< of the non-rejected images
  int num_images = 0;
  int num_outliers = 0;
  std::vector<BoresightImageResidual> residuals;  ///< per image (the residual plot, Fig. 7.19)
};

struct BoresightCalibration {
  std::string method;                    ///< "indirect" or "self-calibrating (eq 4.5.2)"
  std::vector<BoresightEstimate> sets;   ///< ascending set index
  std::vector<OrientationResult> adjustments;  ///< self-calibrating: the one joint adjustment
  std::vector<std::string> notes;
  /// The estimate of IMU set `s`, or nullptr.
  const BoresightEstimate* find(int s) const {
    for (const auto& e : sets)
      if (e.set == s) return &e;
    return nullptr;
  }
};

struct IndirectBoresightOptions {
  double huber_k = 1.5;             ///< Huber weights above this normalised residual
  double rejection_threshold = 4.0;  ///< normalised residual above which an image is rejected (weight 0)
  int max_iterations = 20;
  int min_images = 3;               ///< per set
};

namespace detail {

/// delta_i of one aerial observation: log(R_m^c R_b^m M^T).
inline Eigen::Vector3d image_boresight(const ImageBlock& b, const AerialObservation& a) {
  const Image& im = b.images[static_cast<std::size_t>(a.image)];
  const Eigen::Matrix3d c_from_m = lie::rotation_from_angle_axis<double>(im.w_m_from_c).transpose();
  return lie::angle_axis_from_rotation<double>(Eigen::Matrix3d(c_from_m * a.m_from_b * b.system.nominal_c_from_b.transpose()));
}

/// Fills residuals (log(exp(delta)^T exp(delta_i))) and their RMS over weighted images.
inline void boresight_residuals(const std::vector<Eigen::Vector3d>& deltas, BoresightEstimate& e) {
  Eigen::Vector3d ss = Eigen::Vector3d::Zero();
  int used = 0;
  e.num_outliers = 0;
  for (std::size_t i = 0; i < deltas.size(); ++i) {
    lie::so3_minus(deltas[i].data(), e.delta_rad.data(), e.residuals[i].residual_rad.data());
    if (e.residuals[i].outlier) {
      ++e.num_outliers;
      continue;
    }
    ss += e.residuals[i].residual_rad.cwiseProduct(e.residuals[i].residual_rad);
    ++used;
  }
  if (used > 0) e.residual_rms_rad = (ss / used).cwiseSqrt();
}

/// Groups the aerial observations with attitude of images with EO by set. Errors name the cause.
inline core::Status attitude_sets(const ImageBlock& b, const char* who, std::vector<int>& sets,
                                  std::vector<std::vector<int>>& members, std::vector<std::string>& notes) {
  int with_attitude = 0, without_eo = 0;
  for (std::size_t k = 0; k < b.aerial.size(); ++k) {
    const AerialObservation& a = b.aerial[k];
    if (!a.has_attitude) continue;
    ++with_attitude;
    if (a.image < 0 || a.image >= static_cast<int>(b.images.size()))
      return core::Status::invalid_argument(std::string(who) + ": aerial observation " + core::to_text(k) +
                                            ": image index " + core::to_text(a.image) + " out of range");
    if (!b.images[static_cast<std::size_t>(a.image)].has_eo) {
      ++without_eo;
      continue;
    }
    auto it = std::find(sets.begin(), sets.end(), a.set);
    if (it == sets.end()) {
      sets.push_back(a.set);
      members.emplace_back();
      it = sets.end() - 1;
    }
    members[static_cast<std::size_t>(it - sets.begin())].push_back(static_cast<int>(k));
  }
  if (with_attitude == 0)
    return core::Status::invalid_argument(std::string(who) + ": no images with GNSS/IMU attitude "
                                          "(no AerialObservation with has_attitude among " +
                                          core::to_text(b.aerial.size()) + "): nothing to compare with the camera attitude");
  if (sets.empty())
    return core::Status::invalid_argument(std::string(who) + ": the " + core::to_text(with_attitude) +
                                          " images with GNSS/IMU attitude have no exterior orientation (has_eo = false)");
  if (without_eo > 0) notes.push_back(core::to_text(without_eo) + " attitude observations skipped: their image has no EO");
  // ascending set order
  std::vector<std::size_t> order(sets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return sets[x] < sets[y]; });
  std::vector<int> s2;
  std::vector<std::vector<int>> m2;
  for (std::size_t i : order) {
    s2.push_back(sets[i]);
    m2.push_back(std::move(members[i]));
  }
  sets = std::move(s2);
  members = std::move(m2);
  return {};
}

inline double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  double x = v[m];
  if (v.size() % 2 == 0) x = 0.5 * (x + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
  return x;
}

}  // namespace detail

/// Indirect boresight (see the file comment) from a block whose EO was adjusted without the
/// attitude observations. `eo` (aligned with block.images, e.g. `OrientationResult::eo_precision`)
/// adds the EO sigmas to the formal sigmas. Errors: no images with attitude, none with EO, a set
/// with fewer than `min_images`, a mean that does not converge.
/// (Template only so that a translation unit pays for it when it calls it.)
template <class Lazy = void>
core::Result<BoresightCalibration> boresight_indirect(const ImageBlock& block, const IndirectBoresightOptions& options = {},
                                                      const std::vector<EoPrecision>* eo = nullptr) {
  const char* who = "indirect boresight calibration";
  if (!(options.huber_k > 0) || !(options.rejection_threshold > options.huber_k) || options.max_iterations < 1 ||
      options.min_images < 1)
    return core::Status::invalid_argument(std::string(who) + ": options need huber_k > 0, rejection_threshold > huber_k, "
                                          "max_iterations >= 1, min_images >= 1");
  BoresightCalibration out;
  out.method = "indirect";
  std::vector<int> sets;
  std::vector<std::vector<int>> members;
  if (core::Status s = detail::attitude_sets(block, who, sets, members, out.notes); !s.ok()) return s;
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const std::vector<int>& idx = members[si];
    const int n = static_cast<int>(idx.size());
    if (n < options.min_images)
      return core::Status::invalid_argument(std::string(who) + ": IMU set " + core::to_text(sets[si]) + " has " +
                                            core::to_text(n) + " images with attitude and EO, need at least " +
                                            core::to_text(options.min_images));
    BoresightEstimate e;
    e.set = sets[si];
    e.num_images = n;
    std::vector<Eigen::Vector3d> deltas(idx.size());
    std::vector<double> ws(3 * idx.size()), weights(idx.size(), 1.0);
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const AerialObservation& a = block.aerial[static_cast<std::size_t>(idx[i])];
      deltas[i] = detail::image_boresight(block, a);
      for (int k = 0; k < 3; ++k) ws[3 * i + static_cast<std::size_t>(k)] = deltas[i][k];
      BoresightImageResidual r;
      r.aerial = idx[i];
      r.image = a.image;
      r.image_id = block.images[static_cast<std::size_t>(a.image)].id;
      r.time_s = block.images[static_cast<std::size_t>(a.image)].time_s;
      e.residuals.push_back(r);
    }
    // IRLS: geodesic mean with Huber weights on the normalised residual, robust per-axis scale (MAD).
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    for (int it = 0; it < options.max_iterations; ++it) {
      double mean[3];
      if (core::Status s = lie::karcher_mean(ws.data(), weights.data(), n, mean); !s.ok())
        return s.with_context(std::string(who) + ", IMU set " + core::to_text(e.set));
      const Eigen::Vector3d prev = e.delta_rad;
      e.delta_rad = Eigen::Vector3d(mean[0], mean[1], mean[2]);
      detail::boresight_residuals(deltas, e);
      for (int k = 0; k < 3; ++k) {
        std::vector<double> absr;
        for (const auto& r : e.residuals) absr.push_back(std::abs(r.residual_rad[k]));
        scale[k] = std::max(1.4826 * detail::median_of(absr), 1e-12);
      }
      for (std::size_t i = 0; i < idx.size(); ++i) {
        auto& r = e.residuals[i];
        const double u = std::sqrt(r.residual_rad.cwiseQuotient(scale).squaredNorm() / 3.0);
        r.outlier = u > options.rejection_threshold;
        weights[i] = r.outlier ? 0.0 : (u <= options.huber_k ? 1.0 : options.huber_k / u);
        r.weight = weights[i];
      }
      if (it > 0 && (e.delta_rad - prev).norm() < 1e-12) break;
    }
    detail::boresight_residuals(deltas, e);
    // empirical sigma of the weighted mean (sandwich): sqrt(sum w^2 r^2) / sum w * sqrt(n / (n - 1))
    double sw = 0;
    Eigen::Vector3d sw2r2 = Eigen::Vector3d::Zero(), formal2 = Eigen::Vector3d::Zero();
    int used = 0;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const double w = weights[i];
      if (!(w > 0)) continue;
      ++used;
      sw += w;
      sw2r2 += w * w * e.residuals[i].residual_rad.cwiseProduct(e.residuals[i].residual_rad);
      const AerialObservation& a = block.aerial[static_cast<std::size_t>(idx[i])];
      // IMU sigmas (body axes) rotated into the camera axes, plus the EO attitude sigmas
      const Eigen::Matrix3d cb = block.system.nominal_c_from_b;
      Eigen::Vector3d v = (cb.cwiseAbs2() * a.sigma_attitude_rad.cwiseAbs2());
      const auto im = static_cast<std::size_t>(a.image);
      if (eo != nullptr && im < eo->size()) v += (*eo)[im].sigma_w_rad.cwiseAbs2();
      formal2 += w * w * v;
    }
    if (used < 1 || !(sw > 0))
      return core::Status::numerical_failure(std::string(who) + ": IMU set " + core::to_text(e.set) + ": all images rejected");
    const double corr = used > 1 ? std::sqrt(static_cast<double>(used) / (used - 1)) : 1.0;
    e.sigma_rad = sw2r2.cwiseSqrt() / sw * corr;
    e.formal_sigma_rad = formal2.cwiseSqrt() / sw;
    e.c_from_b = lie::rotation_from_angle_axis<double>(e.delta_rad) * block.system.nominal_c_from_b;
    if (e.num_outliers > 0)
      out.notes.push_back("IMU set " + core::to_text(e.set) + ": " + core::to_text(e.num_outliers) + " of " +
                          core::to_text(n) + " images rejected as outliers");
    out.sets.push_back(std::move(e));
  }
  return out;
}

/// Self-calibrating boresight (eq 4.5.2): one `orient(block, config)` with `free_boresight` on and
/// `shared_boresight` off, so that every IMU set with attitude observations has its own boresight
/// block, all adjusted jointly with the common EO, lever-arm and points. The block's
/// `boresight_delta_of(set)` are the start values; per set the estimate is
/// `adjusted.system.boresight_delta_of(set)` with the a-posteriori sigmas of its named parameters
/// (`imu<set>/boresight_*_rad`, or `boresight_*_rad` for a lone set 0). Errors: no images with
/// attitude, a configuration without absolute attitude control, the adjustment's error.
template <class OrientFn>
core::Result<BoresightCalibration> boresight_self_calibration(const ImageBlock& block, OrientFn&& orient,
                                                              OrientationConfig config = OrientationConfig::iso_full_aerial_control()) {
  const char* who = "self-calibrating boresight (eq 4.5.2)";
  if (config.attitude != ControlMode::kAbsolute)
    return core::Status::invalid_argument(std::string(who) + ": configuration '" + config.name +
                                          "' has no absolute attitude control, which carries the boresight "
                                          "(relative attitude cancels it, eq 4.6.2)");
  BoresightCalibration out;
  out.method = "self-calibrating (eq 4.5.2)";
  std::vector<int> sets;
  std::vector<std::vector<int>> members;
  if (core::Status s = detail::attitude_sets(block, who, sets, members, out.notes); !s.ok()) return s;
  config.free_boresight = true;
  config.shared_boresight = false;
  config.covariance = true;
  if (sets.size() > 1) config.name += " / " + core::to_text(sets.size()) + " IMU sets, one boresight each";
  core::Result<OrientationResult> r = orient(block, config);
  if (!r.ok()) {
    core::Status st = r.status();
    return st.with_context(who);
  }
  const char* axes[3] = {"dx", "dy", "dz"};  // the delta's components (orientation.hpp names)
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const int set = sets[si];
    BoresightEstimate e;
    e.set = set;
    e.delta_rad = r->adjusted.system.boresight_delta_of(set);
    e.c_from_b = lie::rotation_from_angle_axis<double>(e.delta_rad) * r->adjusted.system.nominal_c_from_b;
    const std::string prefix = "imu" + core::to_text(set) + "/";
    for (const auto& p : r->parameters)
      for (int k = 0; k < 3; ++k) {
        const std::string name = std::string("boresight_") + axes[k] + "_rad";
        if (p.name == prefix + name || (sets.size() == 1 && set == 0 && p.name == name)) e.sigma_rad[k] = p.sigma;
      }
    std::vector<Eigen::Vector3d> deltas;
    for (int k : members[si]) {
      const AerialObservation& a = r->adjusted.aerial[static_cast<std::size_t>(k)];
      deltas.push_back(detail::image_boresight(r->adjusted, a));
      BoresightImageResidual ir;
      ir.aerial = k;
      ir.image = a.image;
      ir.image_id = r->adjusted.images[static_cast<std::size_t>(a.image)].id;
      ir.time_s = r->adjusted.images[static_cast<std::size_t>(a.image)].time_s;
      e.residuals.push_back(ir);
    }
    e.num_images = static_cast<int>(deltas.size());
    detail::boresight_residuals(deltas, e);
    out.sets.push_back(std::move(e));
  }
  out.adjustments.push_back(std::move(*r));
  return out;
}

/// Per set: delta (deg) with sigma, the residual RMS (deg), images and outliers; one line per set.
inline std::string format_boresight(const BoresightCalibration& c) {
  std::string s = "boresight (" + c.method + "), delta about the camera axes [deg]:\n";
  const double d = 57.29577951308232;
  for (const auto& e : c.sets) {
    s += core::format("  set %d: %8.4f %8.4f %8.4f  sigma %.4f %.4f %.4f  residual RMS %.4f %.4f %.4f  (%d images, %d rejected)\n",
                  e.set, d * e.delta_rad.x(), d * e.delta_rad.y(), d * e.delta_rad.z(), d * e.sigma_rad.x(),
                  d * e.sigma_rad.y(), d * e.sigma_rad.z(), d * e.residual_rms_rad.x(), d * e.residual_rms_rad.y(),
                  d * e.residual_rms_rad.z(), e.num_images, e.num_outliers);
  }
  return s;
}

}  // namespace iso::method
