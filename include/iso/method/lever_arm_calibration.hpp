#pragma once
/// \file
/// Lever-arm calibration (thesis §6.2, §7.3.2): the camera -> antenna offset a_CAM-ARP^c (= A^c of
/// eq 4.5.1, `SystemCalibration::lever_arm_in_c`) and, per IMU, the IMU -> antenna offset
/// a_IMU-ARP^b.
///
/// 1. Static pseudo-measurements (§6.2.2, Fig. 6.5): the platform stands still at a few stations in
///    front of a target field; the antenna reference point is surveyed (theodolite) and the camera EO
///    comes from an adjustment of the target-field images. Per station (eqs 6.2.2-6.2.3)
///        a_i^c = R_m^c,i (X_ARP,i^m - X_CAM,i^m),
///    with covariance (first order; right perturbation R_c^m exp([d]x) of the attitude)
///        C_i = R_m^c (C_ARP + C_X0) R_c^m + [a_i]x C_w [a_i]x^T.
///    The stations are combined by the weighted mean a = (sum W_i)^-1 sum W_i a_i, W_i = C_i^-1,
///    formal covariance (sum W_i)^-1, a-posteriori sigma0^2 = sum r_i^T W_i r_i / (3 (n - 1)) with
///    r_i = a_i - a, and a-posteriori sigmas = formal * sigma0. Per IMU (eq 6.2.4, calliper
///    offset a_CAM-IMU^c): a_IMU-ARP^b = R_c^b (a^c - a_CAM-IMU^c).
///    `lever_arm_from_pseudo_observations` is the closed form; `calibrate_lever_arm_static` runs the
///    target-field adjustment (any orient function) and feeds it.
/// 2. In flight (§7.3.2, Tab. 7.6): the lever-arm as an unknown of an ISO adjustment with absolute
///    GNSS positions and no GCPs, in the three cases of the thesis:
///      I   known lever-arm (static calibration) introduced as a weighted observation,
///      II  unknown: initial value 0, prior sigma 0.5 m, estimated,
///      III not considered (fixed at 0),
///    and the correlations of the case-I adjustment that explain why the in-flight estimate is weak
///    (Tab. 7.7: a_z with c and Z0, a_x with x0, a_y with y0; the EO rows are those of one image,
///    `LeverArmInFlightOptions::correlation_image`). `lever_arm_in_flight_cases` runs the
///    three adjustments and returns the table (`format_lever_arm_table` prints it).
///
/// The adjustment is passed in as a callable `orient(const ImageBlock&, const OrientationConfig&)
/// -> core::Result<OrientationResult>` (a `method::orient` instantiated once elsewhere, e.g.
/// `[&](auto& b, auto& c) { return orient(b, c, backend); }`), so this header never instantiates it.
///
/// Example:
/// \code
///   std::vector<LeverArmStation> st = {{3, arp_3}, {17, arp_17}, {29, arp_29}};
///   auto cal = calibrate_lever_arm_static(target_field_block, st, my_orient);
///   if (cal.ok()) block.system.lever_arm_in_c = cal->lever_arm.lever_arm_in_c_m;
/// \endcode

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/frames/lever_arm.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/method/orientation_result.hpp"

namespace iso::method {

// ---- 1. Static pseudo-measurements (eqs 6.2.2-6.2.4) --------------------------------------------

/// One station's pseudo-measurement input: the adjusted EO of the station image and the surveyed
/// antenna reference point, with their covariances (zero matrices: unknown; then all stations must
/// have none and get equal weights).
struct LeverArmPseudoObservation {
  std::string id;                                      ///< station / image id (for the report)
  Eigen::Vector3d camera_in_m = Eigen::Vector3d::Zero();  ///< X_CAM^m, projection centre (m)
  Eigen::Matrix3d m_from_c = Eigen::Matrix3d::Identity();  ///< R_c^m (eq 4.2.2)
  Eigen::Vector3d antenna_in_m = Eigen::Vector3d::Zero();  ///< X_ARP^m (m)
  Eigen::Matrix3d covariance_camera_m2 = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance_attitude_rad2 = Eigen::Matrix3d::Zero();  ///< of the right perturbation, in c
  Eigen::Matrix3d covariance_antenna_m2 = Eigen::Matrix3d::Zero();
};

/// The camera -> IMU offset of one IMU (measured by a calliper, §6.2.2) and its boresight R_b^c,
/// for eq 6.2.4. Without `c_from_b` the block's boresight exp(delta) M is used.
struct ImuMounting {
  std::string name = "imu0";
  Eigen::Vector3d camera_to_imu_in_c_m = Eigen::Vector3d::Zero();  ///< a_CAM-IMU^c (m)
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Constant(0.001);      ///< of the calliper measurement
  std::optional<Eigen::Matrix3d> c_from_b;                         ///< R_b^c
};

struct LeverArmStationResidual {
  std::string id;
  Eigen::Vector3d lever_arm_in_c_m = Eigen::Vector3d::Zero();  ///< a_i^c of this station (eq 6.2.2)
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Zero();           ///< propagated, sqrt(diag C_i)
  Eigen::Vector3d residual_m = Eigen::Vector3d::Zero();        ///< a_i^c - mean
};

/// a_IMU-ARP^b of one IMU (eq 6.2.4), sigma from C_b = R_c^b (C_a + C_calliper) R_b^c.
struct ImuLeverArm {
  std::string name;
  Eigen::Vector3d imu_to_antenna_in_b_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Zero();
};

struct StaticLeverArm {
  Eigen::Vector3d lever_arm_in_c_m = Eigen::Vector3d::Zero();  ///< a_CAM-ARP^c, weighted mean (m)
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Zero();  ///< a-posteriori (formal * sigma0; formal for 1 station)
  Eigen::Vector3d formal_sigma_m = Eigen::Vector3d::Zero();  ///< from the propagated covariances alone
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();   ///< a-posteriori
  double sigma0 = 1.0;     ///< a-posteriori, 1 with a single station
  int redundancy = 0;      ///< 3 (n - 1)
  bool equal_weights = false;  ///< no covariances were given
  std::vector<LeverArmStationResidual> stations;
  std::vector<ImuLeverArm> imus;
};

/// Closed form of eqs 6.2.2-6.2.4 (see the file comment). Errors (invalid_argument, naming the
/// station): fewer than `min_stations` (>= 1) stations, non-finite values, an R_c^m that is not a
/// rotation, covariances given for some stations only or not positive definite.
/// (Template only so that a translation unit pays for it when it calls it.)
template <class Lazy = void>
core::Result<StaticLeverArm> lever_arm_from_pseudo_observations(const std::vector<LeverArmPseudoObservation>& obs,
                                                                const std::vector<ImuMounting>& imus = {},
                                                                int min_stations = 1,
                                                                const Eigen::Matrix3d& block_c_from_b = Eigen::Matrix3d::Identity()) {
  const std::string who = "static lever-arm calibration (eqs 6.2.2-6.2.4)";
  const int n = static_cast<int>(obs.size());
  if (n < std::max(1, min_stations))
    return core::Status::invalid_argument(who + ": " + core::to_text(n) + " static stations given, need at least " +
                                          core::to_text(std::max(1, min_stations)) +
                                          " (each station: an adjusted camera EO and a surveyed antenna reference point)");
  auto skew = [](const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
  };
  std::vector<Eigen::Vector3d> a(obs.size());
  std::vector<Eigen::Matrix3d> C(obs.size());
  int with_cov = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const auto& o = obs[i];
    const std::string where = who + ": station " + core::to_text(i) + " '" + o.id + "'";
    if (!o.camera_in_m.allFinite() || !o.antenna_in_m.allFinite() || !o.m_from_c.allFinite() ||
        !o.covariance_camera_m2.allFinite() || !o.covariance_attitude_rad2.allFinite() || !o.covariance_antenna_m2.allFinite())
      return core::Status::invalid_argument(where + ": non-finite position, attitude or covariance");
    const double ortho = (o.m_from_c.transpose() * o.m_from_c - Eigen::Matrix3d::Identity()).norm();
    if (!(ortho < 1e-6) || !(o.m_from_c.determinant() > 0))
      return core::Status::invalid_argument(where + ": R_c^m is not a proper rotation (|R^T R - I| = " + core::to_text(ortho) + ")");
    // eqs 6.2.2-6.2.3 through the typed frames algebra
    const frames::Transform<frames::Mapping, frames::Camera> m_from_c(
        frames::Rotation<frames::Mapping, frames::Camera>(o.m_from_c), frames::Point<frames::Mapping>(o.camera_in_m));
    a[i] = frames::camera_to_antenna_from_positions(m_from_c, frames::Point<frames::Mapping>(o.antenna_in_m)).xyz;
    const Eigen::Matrix3d S = skew(a[i]);
    C[i] = o.m_from_c.transpose() * (o.covariance_antenna_m2 + o.covariance_camera_m2) * o.m_from_c +
           S * o.covariance_attitude_rad2 * S.transpose();
    C[i] = 0.5 * (C[i] + C[i].transpose());
    if (C[i].norm() > 0) ++with_cov;
  }
  StaticLeverArm r;
  r.equal_weights = with_cov == 0;
  if (with_cov != 0 && with_cov != n)
    return core::Status::invalid_argument(who + ": covariances given for " + core::to_text(with_cov) + " of " +
                                          core::to_text(n) + " stations (give them for all or none)");
  Eigen::Matrix3d Wsum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d wa = Eigen::Vector3d::Zero();
  std::vector<Eigen::Matrix3d> W(obs.size(), Eigen::Matrix3d::Identity());
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (!r.equal_weights) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C[i]);
      if (!(es.eigenvalues().minCoeff() > 1e-12 * std::max(1e-30, es.eigenvalues().maxCoeff())))
        return core::Status::invalid_argument(who + ": station " + core::to_text(i) + " '" + obs[i].id +
                                              "': propagated covariance not positive definite (smallest eigenvalue " +
                                              core::to_text(es.eigenvalues().minCoeff()) + " m^2)");
      W[i] = C[i].inverse();
    }
    Wsum += W[i];
    wa += W[i] * a[i];
  }
  const Eigen::Matrix3d Q = Wsum.inverse();
  r.lever_arm_in_c_m = Q * wa;
  double vtpv = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    LeverArmStationResidual s;
    s.id = obs[i].id;
    s.lever_arm_in_c_m = a[i];
    s.sigma_m = C[i].diagonal().cwiseMax(0.0).cwiseSqrt();
    s.residual_m = a[i] - r.lever_arm_in_c_m;
    vtpv += s.residual_m.dot(W[i] * s.residual_m);
    r.stations.push_back(std::move(s));
  }
  r.redundancy = 3 * (n - 1);
  r.sigma0 = r.redundancy > 0 ? std::sqrt(vtpv / r.redundancy) : 1.0;
  // equal weights: Q = I / n is a cofactor matrix, only sigma0 gives it a scale
  r.formal_sigma_m = r.equal_weights ? Eigen::Vector3d::Zero() : Eigen::Vector3d(Q.diagonal().cwiseSqrt());
  r.covariance_m2 = r.sigma0 * r.sigma0 * Q;
  if (r.equal_weights && r.redundancy == 0) r.covariance_m2.setZero();
  r.sigma_m = r.covariance_m2.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (const auto& m : imus) {
    if (!m.camera_to_imu_in_c_m.allFinite() || !m.sigma_m.allFinite() || !(m.sigma_m.minCoeff() >= 0))
      return core::Status::invalid_argument(who + ": IMU '" + m.name + "': non-finite offset or negative sigma");
    const Eigen::Matrix3d cb = m.c_from_b ? *m.c_from_b : block_c_from_b;
    const double ortho = (cb.transpose() * cb - Eigen::Matrix3d::Identity()).norm();
    if (!(ortho < 1e-6) || !(cb.determinant() > 0))
      return core::Status::invalid_argument(who + ": IMU '" + m.name + "': boresight R_b^c is not a proper rotation");
    ImuLeverArm out;
    out.name = m.name;
    out.imu_to_antenna_in_b_m = frames::imu_to_antenna_in_body(frames::Rotation<frames::Camera, frames::Body>(cb),
                                                               frames::Vector<frames::Camera>(r.lever_arm_in_c_m),
                                                               frames::Vector<frames::Camera>(m.camera_to_imu_in_c_m))
                                    .xyz;
    const Eigen::Matrix3d Cb =
        cb.transpose() * (r.covariance_m2 + Eigen::Matrix3d(m.sigma_m.cwiseProduct(m.sigma_m).asDiagonal())) * cb;
    out.sigma_m = Cb.diagonal().cwiseMax(0.0).cwiseSqrt();
    r.imus.push_back(std::move(out));
  }
  return r;
}

/// One static station of `calibrate_lever_arm_static`: the image taken there and the surveyed ARP.
struct LeverArmStation {
  int image = -1;                                             ///< index in block.images
  Eigen::Vector3d antenna_in_m = Eigen::Vector3d::Zero();     ///< X_ARP^m (m)
  Eigen::Vector3d sigma_antenna_m = Eigen::Vector3d::Constant(0.003);  ///< of the survey (> 0)
};

struct StaticLeverArmOptions {
  /// The thesis used 3 stations (Fig. 6.5); 2 are the least that give an a-posteriori sigma0.
  int min_stations = 3;
  /// The target-field adjustment (GCPs, ties, self-calibration as set in the block's cameras).
  OrientationConfig config = OrientationConfig::indirect_so();
  std::vector<ImuMounting> imus;  ///< eq 6.2.4 for each IMU
};

struct StaticLeverArmCalibration {
  StaticLeverArm lever_arm;
  OrientationResult adjustment;  ///< the target-field adjustment that gave the station EO
};

/// Runs `orient(block, options.config)` (covariances on) and the closed form on the station images'
/// adjusted EO and EO sigmas (diagonal: orient reports no X0/attitude cross-covariances).
/// Errors: too few stations (names the count and the minimum), station image out of range or used
/// twice, non-positive survey sigmas, the adjustment's error (with context).
template <class OrientFn>
core::Result<StaticLeverArmCalibration> calibrate_lever_arm_static(const ImageBlock& block,
                                                                   const std::vector<LeverArmStation>& stations,
                                                                   OrientFn&& orient, const StaticLeverArmOptions& options = {}) {
  const std::string who = "static lever-arm calibration";
  if (static_cast<int>(stations.size()) < std::max(1, options.min_stations))
    return core::Status::invalid_argument(who + ": too few static stations: " + core::to_text(stations.size()) +
                                          " given, need at least " + core::to_text(std::max(1, options.min_stations)) +
                                          " (StaticLeverArmOptions::min_stations; the thesis used 3, Fig. 6.5)");
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const auto& s = stations[k];
    if (s.image < 0 || s.image >= static_cast<int>(block.images.size()))
      return core::Status::invalid_argument(who + ": station " + core::to_text(k) + ": image index " +
                                            core::to_text(s.image) + " out of range [0, " +
                                            core::to_text(block.images.size()) + ")");
    for (std::size_t j = 0; j < k; ++j)
      if (stations[j].image == s.image)
        return core::Status::invalid_argument(who + ": stations " + core::to_text(j) + " and " + core::to_text(k) +
                                              " use the same image '" + block.images[static_cast<std::size_t>(s.image)].id + "'");
    if (!s.antenna_in_m.allFinite() || !(s.sigma_antenna_m.minCoeff() > 0))
      return core::Status::invalid_argument(who + ": station " + core::to_text(k) + " (image '" +
                                            block.images[static_cast<std::size_t>(s.image)].id +
                                            "'): antenna position not finite or sigma <= 0");
  }
  OrientationConfig cfg = options.config;
  cfg.covariance = true;
  core::Result<OrientationResult> adj = orient(block, cfg);
  if (!adj.ok()) {
    core::Status st = adj.status();
    return st.with_context(who + ": target-field adjustment");
  }
  std::vector<LeverArmPseudoObservation> obs;
  for (const auto& s : stations) {
    const auto i = static_cast<std::size_t>(s.image);
    const Image& im = adj->adjusted.images[i];
    LeverArmPseudoObservation o;
    o.id = im.id;
    o.camera_in_m = im.x0_in_m;
    o.m_from_c = lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    o.antenna_in_m = s.antenna_in_m;
    o.covariance_antenna_m2 = s.sigma_antenna_m.cwiseProduct(s.sigma_antenna_m).asDiagonal();
    if (adj->has_covariance && i < adj->eo_precision.size()) {
      const EoPrecision& p = adj->eo_precision[i];
      o.covariance_camera_m2 = p.sigma_x0_m.cwiseProduct(p.sigma_x0_m).asDiagonal();
      o.covariance_attitude_rad2 = p.sigma_w_rad.cwiseProduct(p.sigma_w_rad).asDiagonal();
    }
    obs.push_back(std::move(o));
  }
  const Eigen::Matrix3d c_from_b =
      lie::rotation_from_angle_axis<double>(block.system.boresight_delta) * block.system.nominal_c_from_b;
  auto la = lever_arm_from_pseudo_observations(obs, options.imus, options.min_stations, c_from_b);
  if (!la.ok()) return la.status();
  StaticLeverArmCalibration out;
  out.lever_arm = std::move(*la);
  out.adjustment = std::move(*adj);
  return out;
}

// ---- 2. In flight: the cases I-III of Tab. 7.6 and the correlations of Tab. 7.7 -----------------

struct LeverArmInFlightOptions {
  /// ISO with absolute GNSS positions and no GCPs (Tab. 7.6); the IO subset estimated is the
  /// block's (`CameraIo::free`, the thesis: c, x0, y0).
  OrientationConfig base = [] {
    OrientationConfig c = OrientationConfig::iso_absolute_position();
    c.use_control_points = false;
    return c;
  }();
  Eigen::Vector3d known_lever_arm_m = Eigen::Vector3d::Zero();  ///< case I: from the static calibration
  double known_sigma_m = 0.01;     ///< case I prior sigma (Tab. 6.3: 1-1.5 cm)
  double unknown_sigma_m = 0.5;    ///< case II: prior at 0 with this sigma (the thesis' 0.5 m)
  double correlation_threshold = 0.3;  ///< Tab. 7.7 lists correlations from 35 %
  /// Image whose EO (X0, Y0, Z0, attitude) joins the Tab. 7.7 correlations ("a randomly selected
  /// image"); empty: the middle image of the block (`OrientationConfig::correlated_images`).
  std::string correlation_image;
};

/// One row of Tab. 7.6.
struct LeverArmCaseRow {
  std::string id;           ///< "I", "II", "III"
  std::string description;  ///< "known lever-arm (prior ...)", ...
  CheckPointStats checkpoints;
  std::vector<ParameterEstimate> io;  ///< the free IO parameters of the first camera
  bool lever_arm_estimated = false;
  Eigen::Vector3d lever_arm_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Zero();
  double sigma0 = 0.0;
};

struct LeverArmInFlightReport {
  std::vector<LeverArmCaseRow> rows;  ///< I, II, III
  /// Tab. 7.7: correlations |rho| >= threshold of the case-I adjustment between a lever-arm component
  /// and another named parameter (IO, other lever-arm components, boresight, delay, the EO of the
  /// correlation image: `<id>/X0_m` ...).
  std::vector<Correlation> correlations;
  std::vector<std::string> notes;
};

/// Runs the three adjustments of Tab. 7.6 on `block` (its own lever-arm value is ignored).
/// Errors: the options' sigmas not > 0, or an adjustment's error naming the case.
template <class OrientFn>
core::Result<LeverArmInFlightReport> lever_arm_in_flight_cases(const ImageBlock& block, OrientFn&& orient,
                                                               const LeverArmInFlightOptions& options = {}) {
  const std::string who = "in-flight lever-arm (Tab. 7.6)";
  if (!(options.known_sigma_m > 0) || !(options.unknown_sigma_m > 0) || !options.known_lever_arm_m.allFinite())
    return core::Status::invalid_argument(who + ": known_sigma_m = " + core::to_text(options.known_sigma_m) +
                                          " and unknown_sigma_m = " + core::to_text(options.unknown_sigma_m) +
                                          " must be > 0, the known lever-arm finite");
  if (options.base.position != ControlMode::kAbsolute && options.base.position != ControlMode::kRelative)
    return core::Status::invalid_argument(who + ": the base configuration '" + options.base.name +
                                          "' has no aerial position control, so the lever-arm is not observed");
  LeverArmInFlightReport rep;
  struct Case {
    const char* id;
    std::string description;
    Eigen::Vector3d value;
    bool free;
    double sigma;
  };
  const Case cases[3] = {{"I", core::format("known lever-arm, weighted (sigma %.0f mm)", 1e3 * options.known_sigma_m),
                          options.known_lever_arm_m, true, options.known_sigma_m},
                         {"II", core::format("unknown lever-arm, estimated (prior 0 +- %.2f m)", options.unknown_sigma_m),
                          Eigen::Vector3d::Zero(), true, options.unknown_sigma_m},
                         {"III", "lever-arm not considered (0, fixed)", Eigen::Vector3d::Zero(), false, 0.0}};
  for (const Case& c : cases) {
    ImageBlock b = block;
    b.system.lever_arm_in_c = c.value;
    OrientationConfig cfg = options.base;
    cfg.name = options.base.name + " / lever-arm case " + c.id;
    cfg.free_lever_arm = c.free;
    cfg.lever_arm_prior_sigma_m = c.sigma;
    cfg.covariance = true;
    if (std::string(c.id) == "I") {
      cfg.correlation_threshold = std::min(cfg.correlation_threshold, options.correlation_threshold);
      if (!options.correlation_image.empty())
        cfg.correlated_images.push_back(options.correlation_image);
      else if (!block.images.empty())
        cfg.correlated_images.push_back(block.images[block.images.size() / 2].id);
    }
    core::Result<OrientationResult> r = orient(b, cfg);
    if (!r.ok()) {
      core::Status st = r.status();
      return st.with_context(who + ", case " + c.id);
    }
    LeverArmCaseRow row;
    row.id = c.id;
    row.description = c.description;
    row.checkpoints = r->checkpoints;
    row.sigma0 = r->sigma0;
    row.lever_arm_estimated = c.free;
    row.lever_arm_m = r->adjusted.system.lever_arm_in_c;
    const std::string cam_prefix = block.cameras.size() > 1 ? block.cameras[0].id + "/" : std::string();
    for (const auto& p : r->parameters) {
      for (int k = 0; k < 3; ++k)
        if (p.name == std::string("lever_arm_") + "xyz"[k] + "_m") row.sigma_m[k] = p.sigma;
      for (int k = 0; !block.cameras.empty() && k < block.cameras[0].num_params(); ++k)
        if (p.free && p.name == cam_prefix + std::string(block.cameras[0].param_name(k))) row.io.push_back(p);
    }
    if (std::string(c.id) == "I")
      for (const auto& cr : r->correlations)
        if ((cr.a.rfind("lever_arm_", 0) == 0 || cr.b.rfind("lever_arm_", 0) == 0) &&
            std::abs(cr.rho) >= options.correlation_threshold)
          rep.correlations.push_back(cr);
    rep.rows.push_back(std::move(row));
  }
  std::sort(rep.correlations.begin(), rep.correlations.end(),
            [](const Correlation& x, const Correlation& y) { return std::abs(x.rho) > std::abs(y.rho); });
  return rep;
}

/// Tab. 7.6 as text: per case the check-point mean/RMS (mm), the free IO parameters and the
/// lever-arm (mm) with sigmas, then the Tab. 7.7 correlations (%).
inline std::string format_lever_arm_table(const LeverArmInFlightReport& rep) {
  std::string s;
  s += "case  description                                     ChP mean X/Y/Z [mm]   ChP RMS X/Y/Z [mm]    lever-arm x/y/z [mm] (sigma)\n";
  for (const auto& r : rep.rows) {
    s += core::format("%-5s %-47s %5.0f %5.0f %5.0f     %5.0f %5.0f %5.0f     ", r.id.c_str(), r.description.c_str(),
                  1e3 * r.checkpoints.mean_m.x(), 1e3 * r.checkpoints.mean_m.y(), 1e3 * r.checkpoints.mean_m.z(),
                  1e3 * r.checkpoints.rms_m.x(), 1e3 * r.checkpoints.rms_m.y(), 1e3 * r.checkpoints.rms_m.z());
    if (r.lever_arm_estimated) {
      s += core::format("%5.0f %5.0f %5.0f (%.0f %.0f %.0f)", 1e3 * r.lever_arm_m.x(), 1e3 * r.lever_arm_m.y(),
                        1e3 * r.lever_arm_m.z(), 1e3 * r.sigma_m.x(), 1e3 * r.sigma_m.y(), 1e3 * r.sigma_m.z());
    } else {
      s += "    -     -     -";
    }
    s += "\n      IO:";
    for (const auto& p : r.io) {
      s += core::format(" %s %.4f (%.4f)", p.name.c_str(), p.value, p.sigma);
    }
    s += "\n";
  }
  s += "correlations of case I (Tab. 7.7):\n";
  for (const auto& c : rep.correlations) {
    s += core::format("  %-16s - %-16s %4.0f %%\n", c.a.c_str(), c.b.c_str(), 100 * c.rho);
  }
  return s;
}

}  // namespace iso::method
