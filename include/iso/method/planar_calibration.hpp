#pragma once
/// \file
/// Target calibration of a computer-vision camera (OpenCV's calibrateCamera, pixels): observations
/// of known target points (chessboard / ChArUco corners, or a 3D target field) in several views ->
/// intrinsics fx fy cx cy, OpenCV distortion (camera::distortion::OpenCv: k1 k2 p1 p2 k3 [k4 k5 k6])
/// or, with `lens = TargetLensModel::kFisheye`, OpenCV's fisheye model (cv::fisheye::calibrate:
/// camera::projection::Equidistant + camera::distortion::KannalaBrandt k1 k2 k3 k4), and one pose
/// per view, by a bundle adjustment with the target points fixed.
///
/// Model (camera::OpenCvCamera = Perspective -> OpenCv -> FocalCentre, camera looks along +z, pixel
/// coordinates with OpenCV's convention: the centre of the top-left pixel is (0, 0)):
///   x_cam = R(w_j) X_i + t_j,   (x, y) = (x_cam/z_cam, y_cam/z_cam),   (x', y') = OpenCv(x, y; k, p)
///   u = fx x' + cx,   v = fy y' + cy,      residual = ([u v] - [u v]_measured) / sigma_px.
/// Fisheye: theta = atan2(|(x_cam, y_cam)|, z_cam), theta_d = theta (1 + k1 theta² + k2 theta⁴ +
///   k3 theta⁶ + k4 theta⁸), (x', y') = theta_d (x_cam, y_cam) / |(x_cam, y_cam)|, then u, v as above.
///
/// Initialisation, closed form (no approximate values needed):
/// - planar target (all points on one plane, detected by the singular values of the centred target
///   coordinates): per view the homography H_j (normalised DLT, >= 4 non-collinear points), then
///   Zhang's intrinsics from h1ᵀ B h2 = 0 and h1ᵀ B h1 = h2ᵀ B h2 with B = K⁻ᵀ K⁻¹ and zero skew
///   (5 unknowns up to scale, 2 equations per view: >= 3 views with the principal point free; with a
///   fixed aspect ratio b22 = b11 (fx/fy)²; with a known principal point b13 = b23 = 0), the pose from
///   [r1 r2 t] = λ K⁻¹ H (λ = 2 / (|K⁻¹h1| + |K⁻¹h2|), sign for t_z > 0), R orthonormalised by SVD;
/// - non-planar (3D) target: per view the projection matrix P_j (normalised DLT, >= 6 non-coplanar
///   points), K_j from the Cholesky factor of (M Mᵀ)⁻¹, K the mean of the K_j, poses from K⁻¹ P_j;
/// - distortion starts at zero. `initial_intrinsics` replaces the closed-form K (OpenCV's
///   CALIB_USE_INTRINSIC_GUESS); the poses are then still closed form.
/// - fisheye: the pinhole closed form above is applied to the pixels mapped from the equidistant to
///   the perspective image with the current K (r_persp = f tan(r / f), f = sqrt(fx fy)), repeated
///   `fisheye_init_passes` times; the first pass uses the measured pixels.
///
/// Options (OpenCV flags): fix_aspect_ratio (fx/fy = aspect_ratio, fy not a parameter),
/// fix_principal_point (at `initial_intrinsics` when given, else at the closed-form estimate),
/// zero_tangential (p1 = p2 = 0), fix_k3 (k3 = 0), fix_k4 (k4 = 0: rational or fisheye model),
/// rational_model (k4 k5 k6 free). The thin-prism terms s1..s4 are always 0. zero_tangential and
/// rational_model do not exist for the fisheye model and are rejected there.
///
/// Output: rms_px = sqrt(Σ |r_i|² / N) over the N points (what cv::calibrateCamera returns),
/// per-view RMS sqrt(Σ_view |r_i|² / N_view), parameters with a-posteriori sigmas
/// σ = ŝ0 sqrt(q_ii), ŝ0² = Σ |r_i / sigma_px|² / (2N - u) (eqs 4.10.8, 4.10.10; as OpenCV's
/// stdDeviationsIntrinsics), and the correlations |ρ| >= correlation_threshold among the free ones.
///
/// Bad input (returned as statuses naming image and value, nothing is estimated silently): no
/// observations, non-finite numbers, a duplicate (image, point), fewer points per view than the
/// initialisation needs, collinear target points (overall or in a view), coplanar points in a view
/// of a 3D target, too few views, all views (nearly) parallel to the target plane (relative depth
/// variation across every view below `min_depth_variation`: the focal length is then not separable
/// from the distance), B not positive definite, and a singular normal matrix (rank defect).
///
/// Example:
/// \code
///   std::vector<iso::method::TargetObservation> obs = ...;   // image, point, X Y Z, u v
///   iso::method::PlanarCalibrationOptions o;
///   o.zero_tangential = true;
///   auto r = iso::method::calibrate_planar(obs, o,
///       iso::solve::LevenbergMarquardt<iso::solve::linear::DenseLdlt>{});
///   if (r.ok()) std::printf("rms %.3f px, fx %.1f +- %.2f\n", r->rms_px, r->focal_centre[0], r->parameters[0].sigma);
/// \endcode

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "iso/camera/distortion/kannala_brandt.hpp"
#include "iso/camera/distortion/open_cv.hpp"
#include "iso/camera/projection/equidistant.hpp"
#include "iso/camera/intrinsics/focal_centre.hpp"
#include "iso/core/parameter_block.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/detail/target_dlt.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/solve/covariance.hpp"
#include "iso/solve/problem.hpp"
#include "iso/solve/solve.hpp"

namespace iso::method {

/// One measured target point: target coordinates (any unit, e.g. m or board squares) and pixels.
struct TargetObservation {
  std::string image;
  std::string point;
  Eigen::Vector3d x_in_target = Eigen::Vector3d::Zero();
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
};

/// Lens model of the target calibration.
enum class TargetLensModel {
  kOpenCv,   ///< perspective + OpenCV distortion (k1 k2 p1 p2 k3 [k4 k5 k6]); cv::calibrateCamera
  kFisheye,  ///< equidistant + Kannala-Brandt (k1 k2 k3 k4); cv::fisheye::calibrate
};

struct PlanarCalibrationOptions {
  TargetLensModel lens = TargetLensModel::kOpenCv;
  bool fix_aspect_ratio = false;  ///< fx / fy = aspect_ratio (CALIB_FIX_ASPECT_RATIO)
  double aspect_ratio = 1.0;      ///< fx / fy when fixed
  bool fix_principal_point = false;  ///< CALIB_FIX_PRINCIPAL_POINT
  bool zero_tangential = false;   ///< p1 = p2 = 0 (CALIB_ZERO_TANGENT_DIST)
  bool fix_k3 = false;            ///< k3 = 0 (CALIB_FIX_K3)
  bool fix_k4 = false;            ///< k4 = 0 (CALIB_FIX_K4; rational and fisheye models)
  int fisheye_init_passes = 3;    ///< fisheye: closed-form passes on equidistant-to-perspective pixels
  bool rational_model = false;    ///< k4 k5 k6 free (CALIB_RATIONAL_MODEL)
  /// fx fy cx cy [px] replacing the closed-form K (CALIB_USE_INTRINSIC_GUESS).
  std::optional<std::array<double, 4>> initial_intrinsics;
  double sigma_px = 1.0;                 ///< a-priori image sigma (weights only; sigmas are a-posteriori)
  double correlation_threshold = 0.8;    ///< report |rho| >= this among the free parameters
  double planarity_tolerance = 1e-6;     ///< target planar if s_min <= this * s_max (centred coordinates)
  double collinearity_tolerance = 1e-3;  ///< points collinear if s_2 <= this * s_1 (in the plane)
  double min_depth_variation = 5e-3;     ///< planar: some view must have depth range / mean depth above this
};

/// Pose of one view: x_cam = R(w_cam_from_target) x_in_target + t_cam_from_target.
struct TargetView {
  std::string image;
  int num_points = 0;
  Eigen::Vector3d w_cam_from_target = Eigen::Vector3d::Zero();  ///< angle-axis (rad)
  Eigen::Vector3d t_cam_from_target = Eigen::Vector3d::Zero();  ///< target units
  double rms_px = 0.0;  ///< sqrt(Σ |r|² / num_points) after the adjustment
};

/// Closed-form initial values (see the file comment).
struct PlanarInitialisation {
  bool planar_target = true;
  std::array<double, 4> focal_centre{};  ///< fx fy cx cy [px]
  std::vector<TargetView> views;         ///< in order of first appearance of the image id
};

struct PlanarCalibration {
  TargetLensModel lens = TargetLensModel::kOpenCv;
  std::array<double, 4> focal_centre{};  ///< fx fy cx cy [px]
  /// kOpenCv: OpenCV distCoeffs order k1 k2 p1 p2 k3 k4 k5 k6 s1..s4; kFisheye: k1 k2 k3 k4 (rest 0)
  std::array<double, 12> distortion{};
  std::vector<TargetView> views;
  PlanarInitialisation initial;
  double rms_px = 0.0;   ///< sqrt(Σ |r_i|² / N), as cv::calibrateCamera
  int num_points = 0;    ///< N
  double sigma0 = 0.0;   ///< ŝ0 of the whitened residuals (eq 4.10.8)
  int redundancy = 0;    ///< 2N - u
  /// fx fy cx cy k1 k2 p1 p2 k3 (+ k4 k5 k6 with the rational model), fisheye fx fy cx cy k1 k2 k3 k4;
  /// fixed ones have sigma 0.
  std::vector<ParameterEstimate> parameters;
  std::vector<Correlation> correlations;  ///< |rho| >= threshold among the free parameters
  solve::Summary summary;
};

namespace detail {

/// Reprojection of one fixed target point into a view (whitened by sigma_px). Blocks: FocalCentre
/// (fx fy cx cy), distortion (12: OpenCv, or KannalaBrandt in the first 4 when kFisheye), view
/// rotation (SO(3) angle-axis), view translation.
template <bool kFisheye>
struct TargetReprojectionT {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<core::Block<4>, core::Block<12>, core::Block<3, core::ManifoldKind::kSO3>, core::Block<3>>;
  Eigen::Vector3d x_in_target;
  Eigen::Vector2d uv_px;
  double inv_sigma = 1.0;
  double inv_aspect = 0.0;  ///< > 0: fy = fx * inv_aspect (fixed aspect ratio), fc[1] unused

  template <class T>
  bool operator()(const T* fc, const T* dist, const T* w, const T* t, T* r) const {
    const T x[3] = {T(x_in_target.x()), T(x_in_target.y()), T(x_in_target.z())};
    T xc[3];
    lie::so3_rotate(w, x, xc);
    for (int i = 0; i < 3; ++i) xc[i] += t[i];
    if (!(core::value_of(xc[2]) > 0)) return false;
    T d[2];
    if constexpr (kFisheye) {
      T ab[2];
      if (!camera::projection::Equidistant::project(xc, static_cast<const T*>(nullptr), ab).ok()) return false;
      if (!camera::distortion::KannalaBrandt::closed_form(ab, dist, d).ok()) return false;
    } else {
      const T n[2] = {xc[0] / xc[2], xc[1] / xc[2]};
      if (!camera::distortion::OpenCv::closed_form(n, dist, d).ok()) return false;
    }
    const T k[4] = {fc[0], inv_aspect > 0 ? fc[0] * T(inv_aspect) : fc[1], fc[2], fc[3]};
    T uv[2];
    (void)camera::intrinsics::FocalCentre::project(d, k, uv);
    r[0] = (uv[0] - T(uv_px.x())) * T(inv_sigma);
    r[1] = (uv[1] - T(uv_px.y())) * T(inv_sigma);
    return true;
  }
};

using TargetReprojection = TargetReprojectionT<false>;

/// Observations grouped by view (first appearance order), validated.
struct TargetViews {
  std::vector<std::string> images;
  std::vector<std::vector<int>> obs;  ///< indices into the observation list, per view
};

template <class Lazy = void>
core::Result<TargetViews> group_target_views(const std::vector<TargetObservation>& obs) {
  TargetViews v;
  if (obs.empty()) return core::Status::invalid_argument("target calibration: no observations");
  std::map<std::string, int> index;
  std::map<std::pair<int, std::string>, int> seen;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const TargetObservation& o = obs[i];
    if (!o.x_in_target.allFinite() || !o.uv_px.allFinite())
      return core::Status::invalid_argument("target calibration: observation " + core::to_text(i) + " (image '" +
                                            o.image + "', point '" + o.point + "') has a non-finite coordinate");
    auto it = index.find(o.image);
    if (it == index.end()) {
      it = index.emplace(o.image, static_cast<int>(v.images.size())).first;
      v.images.push_back(o.image);
      v.obs.emplace_back();
    }
    if (!seen.emplace(std::make_pair(it->second, o.point), static_cast<int>(i)).second)
      return core::Status::invalid_argument("target calibration: point '" + o.point + "' observed twice in image '" +
                                            o.image + "' (observation " + core::to_text(i) + ")");
    v.obs[static_cast<std::size_t>(it->second)].push_back(static_cast<int>(i));
  }
  return v;
}

/// Singular values (descending) of centred 3D coordinates and the principal axes (columns).
template <class Lazy = void>
void principal_axes(const std::vector<Eigen::Vector3d>& x, Eigen::Vector3d& centroid, Eigen::Vector3d& s,
                    Eigen::Matrix3d& axes) {
  centroid.setZero();
  for (const auto& p : x) centroid += p;
  centroid /= static_cast<double>(x.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const auto& p : x) c += (p - centroid) * (p - centroid).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(c, Eigen::ComputeFullU);
  s = svd.singularValues().cwiseSqrt();
  axes = svd.matrixU();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
}

template <class Lazy = void>
Eigen::Vector3d angle_axis_of(const Eigen::Matrix3d& r) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rm = r;
  Eigen::Vector3d w;
  lie::so3_log(rm.data(), w.data());
  return w;
}

/// Zhang's B system (zero skew) from homographies in normalised image coordinates; returns
/// fx fy cx cy in those coordinates. `pp_known`: coordinates already centred on the principal point.
template <class Lazy = void>
core::Result<std::array<double, 4>> zhang_intrinsics(const std::vector<Eigen::Matrix3d>& hs, bool fix_aspect,
                                                     double aspect, bool pp_known) {
  // columns of the full zero-skew system: b11, b22, b13, b23, b33
  auto v = [](const Eigen::Matrix3d& h, int i, int j) {
    Eigen::Matrix<double, 5, 1> r;
    r << h(0, i) * h(0, j), h(1, i) * h(1, j), h(2, i) * h(0, j) + h(0, i) * h(2, j),
        h(2, i) * h(1, j) + h(1, i) * h(2, j), h(2, i) * h(2, j);
    return r;
  };
  std::vector<int> cols;  // which of the 5 columns are unknowns (b22 folded into b11 with fixed aspect)
  cols.push_back(0);
  if (!fix_aspect) cols.push_back(1);
  if (!pp_known) {
    cols.push_back(2);
    cols.push_back(3);
  }
  cols.push_back(4);
  const int nu = static_cast<int>(cols.size());
  const int m = 2 * static_cast<int>(hs.size());
  if (m < nu - 1)
    return core::Status::invalid_argument("Zhang initialisation: " + core::to_text(hs.size()) + " views give " +
                                          core::to_text(m) + " equations for " + core::to_text(nu - 1) +
                                          " intrinsics");
  Eigen::MatrixXd a(m, nu);
  for (std::size_t k = 0; k < hs.size(); ++k) {
    const Eigen::Matrix<double, 5, 1> r1 = v(hs[k], 0, 1), r2 = v(hs[k], 0, 0) - v(hs[k], 1, 1);
    const Eigen::Matrix<double, 5, 1>* rows[2] = {&r1, &r2};
    for (int q = 0; q < 2; ++q) {
      const auto& row = *rows[q];
      for (int c = 0; c < nu; ++c) {
        const int col = cols[static_cast<std::size_t>(c)];
        double val = row(col);
        if (col == 0 && fix_aspect) val += row(1) * aspect * aspect;  // b22 = b11 (fx/fy)²
        a(2 * static_cast<int>(k) + q, c) = val;
      }
      a.row(2 * static_cast<int>(k) + q).normalize();
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  if (m >= nu && !(s(nu - 2) > 1e-9 * s(0)))
    return core::Status::rank_deficient(
        "Zhang initialisation: the homographies do not determine the intrinsics (views parallel to the target plane or "
        "to each other); tilt the target differently in each view");
  const Eigen::VectorXd b = svd.matrixV().col(nu - 1);
  double bb[5] = {0, 0, 0, 0, 0};
  for (int c = 0; c < nu; ++c) bb[cols[static_cast<std::size_t>(c)]] = b(c);
  if (fix_aspect) bb[1] = bb[0] * aspect * aspect;
  if (bb[0] < 0)
    for (double& e : bb) e = -e;
  if (!(bb[0] > 0) || !(bb[1] > 0))
    return core::Status::numerical_failure("Zhang initialisation: B = K^-T K^-1 is not positive definite (b11 " +
                                           core::to_text(bb[0]) + ", b22 " + core::to_text(bb[1]) +
                                           "); views parallel to the target plane or too noisy");
  const double cx = -bb[2] / bb[0], cy = -bb[3] / bb[1];
  const double mu = bb[4] - bb[2] * bb[2] / bb[0] - bb[3] * bb[3] / bb[1];
  if (!(mu > 0))
    return core::Status::numerical_failure("Zhang initialisation: B = K^-T K^-1 is not positive definite (lambda " +
                                           core::to_text(mu) + "); views parallel to the target plane or too noisy");
  return std::array<double, 4>{std::sqrt(mu / bb[0]), std::sqrt(mu / bb[1]), cx, cy};
}

}  // namespace detail

/// Closed-form initial intrinsics and poses (see the file comment for the method and the checks).
template <class Lazy = void>
core::Result<PlanarInitialisation> initialise_planar_calibration(const std::vector<TargetObservation>& obs,
                                                                 const PlanarCalibrationOptions& o = {}) {
  if (o.lens == TargetLensModel::kFisheye) {
    // Pinhole closed form on the measured pixels, then on the pixels mapped from the equidistant
    // to the perspective image with the current K (x = (u - cx)/fx ... scaled by tan(r)/r).
    if (o.fisheye_init_passes < 1)
      return core::Status::invalid_argument("target calibration: fisheye_init_passes " +
                                            core::to_text(o.fisheye_init_passes) + " must be >= 1");
    PlanarCalibrationOptions p = o;
    p.lens = TargetLensModel::kOpenCv;
    auto init = initialise_planar_calibration<Lazy>(obs, p);
    for (int pass = 1; init.ok() && pass < o.fisheye_init_passes; ++pass) {
      const auto& k = init->focal_centre;
      std::vector<TargetObservation> rectified;
      rectified.reserve(obs.size());
      for (const auto& x : obs) {
        const double a = (x.uv_px.x() - k[2]) / k[0], b = (x.uv_px.y() - k[3]) / k[1];
        const double r = std::hypot(a, b);
        if (!(r < 1.4)) continue;  // beyond ~80 deg the perspective image explodes
        const double f = r > 1e-12 ? std::tan(r) / r : 1.0;
        TargetObservation y = x;
        y.uv_px = Eigen::Vector2d(k[0] * f * a + k[2], k[1] * f * b + k[3]);
        rectified.push_back(std::move(y));
      }
      auto next = initialise_planar_calibration<Lazy>(rectified, p);
      if (!next.ok() || next->views.size() != init->views.size()) break;  // keep the previous pass
      init = std::move(next);
    }
    return init;
  }
  auto grouped = detail::group_target_views(obs);
  if (!grouped.ok()) return grouped.status();
  const detail::TargetViews& tv = *grouped;
  const int nv = static_cast<int>(tv.images.size());
  if (o.fix_aspect_ratio && !(o.aspect_ratio > 0))
    return core::Status::invalid_argument("target calibration: aspect_ratio " + core::to_text(o.aspect_ratio) +
                                          " must be > 0");

  std::vector<Eigen::Vector3d> all;
  all.reserve(obs.size());
  for (const auto& x : obs) all.push_back(x.x_in_target);
  Eigen::Vector3d centroid, s;
  Eigen::Matrix3d axes;
  detail::principal_axes(all, centroid, s, axes);
  if (!(s(1) > o.collinearity_tolerance * s(0)))
    return core::Status::invalid_argument("target calibration: the target points are collinear (singular values " +
                                          core::to_text(s(0)) + ", " + core::to_text(s(1)) + ")");
  PlanarInitialisation init;
  init.planar_target = s(2) <= o.planarity_tolerance * s(0);
  const bool pp_known = o.fix_principal_point && o.initial_intrinsics.has_value();
  const int min_views = init.planar_target && !pp_known && !o.initial_intrinsics ? 3 : 1;
  if (nv < min_views)
    return core::Status::invalid_argument(
        "target calibration: " + core::to_text(nv) + " view(s), at least " + core::to_text(min_views) +
        " needed (Zhang: 2 equations per view for fx fy cx cy and scale; fix the principal point or give "
        "initial_intrinsics for fewer)");
  const int min_points = init.planar_target ? 4 : 6;

  // Per-view checks and DLT.
  const Eigen::Matrix3d plane_from_target = axes.transpose();  // x_p = Aᵀ (x_t - c)
  std::vector<Eigen::Matrix3d> hs;
  std::vector<Eigen::Matrix<double, 3, 4>> ps;
  double max_depth_variation = 0;
  for (int j = 0; j < nv; ++j) {
    const auto& idx = tv.obs[static_cast<std::size_t>(j)];
    const std::string& name = tv.images[static_cast<std::size_t>(j)];
    if (static_cast<int>(idx.size()) < min_points)
      return core::Status::invalid_argument("target calibration: image '" + name + "' has " +
                                            core::to_text(idx.size()) + " points, at least " +
                                            core::to_text(min_points) + " needed for the " +
                                            (init.planar_target ? "homography" : "3D DLT"));
    std::vector<Eigen::Vector3d> xt;
    std::vector<Eigen::Vector2d> uv;
    for (int i : idx) {
      xt.push_back(obs[static_cast<std::size_t>(i)].x_in_target);
      uv.push_back(obs[static_cast<std::size_t>(i)].uv_px);
    }
    Eigen::Vector3d cj, sj;
    Eigen::Matrix3d aj;
    detail::principal_axes(xt, cj, sj, aj);
    if (!(sj(1) > o.collinearity_tolerance * sj(0)))
      return core::Status::invalid_argument("target calibration: the points of image '" + name +
                                            "' are collinear (singular values " + core::to_text(sj(0)) + ", " +
                                            core::to_text(sj(1)) + ")");
    if (init.planar_target) {
      std::vector<Eigen::Vector2d> xp;
      for (const auto& x : xt) xp.push_back((plane_from_target * (x - centroid)).head<2>());
      auto h = detail::homography_dlt(xp, uv);
      if (!h.ok()) return h.status().with_context("image '" + name + "'");
      double wmin = 1e300, wmax = -1e300, wsum = 0;
      for (const auto& x : xp) {
        const double w = h->row(2).dot(x.homogeneous());
        wmin = std::min(wmin, w);
        wmax = std::max(wmax, w);
        wsum += w;
      }
      const double wmean = wsum / static_cast<double>(xp.size());
      if (!(std::abs(wmean) > 0))
        return core::Status::numerical_failure("target calibration: image '" + name + "': target plane through the centre");
      max_depth_variation = std::max(max_depth_variation, (wmax - wmin) / std::abs(wmean));
      hs.push_back(*h);
    } else {
      if (!(sj(2) > o.planarity_tolerance * sj(0)))
        return core::Status::invalid_argument("target calibration: the points of image '" + name +
                                              "' are coplanar, the 3D DLT of a non-planar target needs non-coplanar "
                                              "points in every view");
      auto p = detail::projection_dlt(xt, uv);
      if (!p.ok()) return p.status().with_context("image '" + name + "'");
      ps.push_back(*p);
    }
  }
  if (init.planar_target && !(max_depth_variation > o.min_depth_variation))
    return core::Status::rank_deficient(
        "target calibration: all " + core::to_text(nv) + " views are (nearly) parallel to the target plane: largest "
        "relative depth variation across a view " + core::to_text(max_depth_variation) + " <= " +
        core::to_text(o.min_depth_variation) + "; the focal length is not separable from the distance, tilt the target");

  // Intrinsics.
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  if (o.initial_intrinsics) {
    const auto& g = *o.initial_intrinsics;
    if (!(g[0] > 0) || !(g[1] > 0) || !std::isfinite(g[2]) || !std::isfinite(g[3]))
      return core::Status::invalid_argument("target calibration: initial_intrinsics fx " + core::to_text(g[0]) +
                                            ", fy " + core::to_text(g[1]) + " must be > 0 and cx, cy finite");
    k(0, 0) = g[0];
    k(1, 1) = g[1];
    k(0, 2) = g[2];
    k(1, 2) = g[3];
  } else if (init.planar_target) {
    // common image normalisation (centroid and mean distance of all image points)
    std::vector<Eigen::Vector2d> uv_all;
    for (const auto& x : obs) uv_all.push_back(x.uv_px);
    const Eigen::Matrix3d n = detail::normalising_similarity<2>(uv_all);
    std::vector<Eigen::Matrix3d> hn;
    for (const auto& h : hs) hn.push_back(n * h);
    auto kk = detail::zhang_intrinsics(hn, o.fix_aspect_ratio, o.aspect_ratio, false);
    if (!kk.ok()) return kk.status();
    const double sc = n(0, 0);
    k(0, 0) = (*kk)[0] / sc;
    k(1, 1) = (*kk)[1] / sc;
    k(0, 2) = ((*kk)[2] - n(0, 2)) / sc;
    k(1, 2) = ((*kk)[3] - n(1, 2)) / sc;
  } else {
    Eigen::Vector4d acc = Eigen::Vector4d::Zero();
    for (std::size_t j = 0; j < ps.size(); ++j) {
      auto kj = detail::intrinsics_from_projection(ps[j]);
      if (!kj.ok()) return kj.status().with_context("image '" + tv.images[j] + "'");
      acc += Eigen::Vector4d((*kj)(0, 0), (*kj)(1, 1), (*kj)(0, 2), (*kj)(1, 2));
    }
    acc /= static_cast<double>(ps.size());
    k(0, 0) = acc(0);
    k(1, 1) = acc(1);
    k(0, 2) = acc(2);
    k(1, 2) = acc(3);
  }
  if (o.fix_aspect_ratio) {  // distribute f = sqrt(fx fy) with fx / fy = aspect
    const double f = std::sqrt(k(0, 0) * k(1, 1));
    k(0, 0) = f * std::sqrt(o.aspect_ratio);
    k(1, 1) = f / std::sqrt(o.aspect_ratio);
  }
  init.focal_centre = {k(0, 0), k(1, 1), k(0, 2), k(1, 2)};
  const Eigen::Matrix3d kinv = k.inverse();

  // Poses.
  for (int j = 0; j < nv; ++j) {
    TargetView v;
    v.image = tv.images[static_cast<std::size_t>(j)];
    v.num_points = static_cast<int>(tv.obs[static_cast<std::size_t>(j)].size());
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    if (init.planar_target) {
      const Eigen::Matrix3d m = kinv * hs[static_cast<std::size_t>(j)];
      double lambda = 2.0 / (m.col(0).norm() + m.col(1).norm());
      if (m(2, 2) * lambda < 0) lambda = -lambda;
      Eigen::Matrix3d rp;
      rp.col(0) = lambda * m.col(0);
      rp.col(1) = lambda * m.col(1);
      rp.col(2) = rp.col(0).cross(rp.col(1));
      const Eigen::Matrix3d r_cam_from_plane = detail::nearest_rotation(rp);
      const Eigen::Vector3d t_cam_from_plane = lambda * m.col(2);
      r = r_cam_from_plane * plane_from_target;
      t = t_cam_from_plane - r * centroid;
    } else {
      const Eigen::Matrix<double, 3, 4> q = kinv * ps[static_cast<std::size_t>(j)];
      const double det = q.leftCols<3>().determinant();
      if (!(det > 0))
        return core::Status::numerical_failure("target calibration: image '" + v.image + "': mirrored projection (det " +
                                               core::to_text(det) + ")");
      const double sc = std::cbrt(det);
      r = detail::nearest_rotation(q.leftCols<3>() / sc);
      t = q.col(3) / sc;
    }
    v.w_cam_from_target = detail::angle_axis_of(r);
    v.t_cam_from_target = t;
    init.views.push_back(v);
  }
  return init;
}

/// Bundle adjustment of intrinsics, distortion and all view poses (target points fixed) from the
/// closed-form start, with `backend` (any solve backend, e.g. LevenbergMarquardt<linear::DenseLdlt>).
template <class Backend>
core::Result<PlanarCalibration> calibrate_planar(const std::vector<TargetObservation>& obs,
                                                 const PlanarCalibrationOptions& o, const Backend& backend) {
  auto init = initialise_planar_calibration(obs, o);
  if (!init.ok()) return init.status();
  auto grouped = detail::group_target_views(obs);
  const detail::TargetViews& tv = *grouped;
  const std::size_t nv = tv.images.size();

  PlanarCalibration out;
  out.initial = *init;
  out.focal_centre = init->focal_centre;
  out.distortion.fill(0.0);
  std::vector<Eigen::Vector3d> w(nv), t(nv);
  for (std::size_t j = 0; j < nv; ++j) {
    w[j] = init->views[j].w_cam_from_target;
    t[j] = init->views[j].t_cam_from_target;
  }
  if (!(o.sigma_px > 0)) return core::Status::invalid_argument("target calibration: sigma_px must be > 0");
  const bool fisheye = o.lens == TargetLensModel::kFisheye;
  if (fisheye && o.rational_model)
    return core::Status::invalid_argument("target calibration: rational_model does not apply to the fisheye model "
                                          "(its distortion is k1 k2 k3 k4 of theta)");
  if (fisheye && o.zero_tangential)
    return core::Status::invalid_argument("target calibration: zero_tangential does not apply to the fisheye model "
                                          "(it has no tangential terms)");
  out.lens = o.lens;
  const double inv_aspect = o.fix_aspect_ratio ? 1.0 / o.aspect_ratio : 0.0;

  solve::Problem problem;
  std::vector<solve::ResidualId> rid(obs.size(), -1);
  for (std::size_t j = 0; j < nv; ++j)
    for (int i : tv.obs[j]) {
      const TargetObservation& x = obs[static_cast<std::size_t>(i)];
      auto id = fisheye ? problem.add_residual_block(
                              detail::TargetReprojectionT<true>{x.x_in_target, x.uv_px, 1.0 / o.sigma_px, inv_aspect},
                              out.focal_centre.data(), out.distortion.data(), w[j].data(), t[j].data())
                        : problem.add_residual_block(
                              detail::TargetReprojectionT<false>{x.x_in_target, x.uv_px, 1.0 / o.sigma_px, inv_aspect},
                              out.focal_centre.data(), out.distortion.data(), w[j].data(), t[j].data());
      if (!id.ok()) return id.status();
      rid[static_cast<std::size_t>(i)] = *id;
    }
  std::vector<int> fixed_fc, fixed_d{8, 9, 10, 11};
  if (o.fix_aspect_ratio) fixed_fc.push_back(1);
  if (o.fix_principal_point) {
    fixed_fc.push_back(2);
    fixed_fc.push_back(3);
  }
  if (fisheye) {
    fixed_d = {4, 5, 6, 7, 8, 9, 10, 11};
    if (o.fix_k3) fixed_d.push_back(2);
    if (o.fix_k4) fixed_d.push_back(3);
  } else {
    if (o.zero_tangential) {
      fixed_d.push_back(2);
      fixed_d.push_back(3);
    }
    if (o.fix_k3) fixed_d.push_back(4);
    if (!o.rational_model) {
      fixed_d.push_back(5);
      fixed_d.push_back(6);
      fixed_d.push_back(7);
    } else if (o.fix_k4) {
      fixed_d.push_back(5);
    }
  }
  std::sort(fixed_d.begin(), fixed_d.end());
  if (!fixed_fc.empty()) (void)problem.set_fixed_subset(out.focal_centre.data(), fixed_fc);
  (void)problem.set_fixed_subset(out.distortion.data(), fixed_d);

  out.summary = solve::solve(problem, backend);
  if (!out.summary.usable()) return out.summary.status.with_context("target calibration: bundle adjustment");
  if (o.fix_aspect_ratio) out.focal_centre[1] = out.focal_centre[0] * inv_aspect;

  // Residuals (pixels).
  double sum = 0;
  for (std::size_t j = 0; j < nv; ++j) {
    TargetView v = init->views[j];
    v.w_cam_from_target = w[j];
    v.t_cam_from_target = t[j];
    double sv = 0;
    for (int i : tv.obs[j]) {
      double r[2];
      if (!problem.evaluate_residual_block(rid[static_cast<std::size_t>(i)], r))
        return core::Status::numerical_failure("target calibration: point '" + obs[static_cast<std::size_t>(i)].point +
                                               "' of image '" + v.image + "' behind the camera after the adjustment");
      sv += (r[0] * r[0] + r[1] * r[1]) * o.sigma_px * o.sigma_px;
    }
    v.rms_px = std::sqrt(sv / v.num_points);
    sum += sv;
    out.views.push_back(v);
  }
  out.num_points = static_cast<int>(obs.size());
  out.rms_px = std::sqrt(sum / out.num_points);
  out.redundancy = 2 * out.num_points - out.summary.num_parameters;
  if (out.redundancy <= 0)
    return core::Status::rank_deficient("target calibration: " + core::to_text(2 * out.num_points) +
                                        " observations for " + core::to_text(out.summary.num_parameters) +
                                        " unknowns, no redundancy");
  out.sigma0 = std::sqrt(sum / (o.sigma_px * o.sigma_px) / out.redundancy);

  auto cov = solve::covariance(problem, {out.focal_centre.data(), out.distortion.data()});
  if (!cov.ok()) {
    if (cov.status().code() != core::StatusCode::kRankDeficient) return cov.status().with_context("target calibration");
    std::string m = cov.status().message();  // keep "rank defect k of the normal equations (n unknowns)"
    const std::size_t cut = m.find(": the datum");
    if (cut != std::string::npos) m.resize(cut);
    return core::Status::rank_deficient(
        "target calibration: " + m + ": the free intrinsics and distortion are not separable with these views" +
        (o.rational_model ? " (rational model: k1 k2 k3 and k4 k5 k6 describe nearly the same radial profile of a "
                            "moderate lens; fix some of them or use wide-angle views)"
                          : "; fix parameters or add views tilted in other directions"));
  }
  const Eigen::VectorXd sig = cov->sigmas(out.sigma0);
  const Eigen::MatrixXd rho = cov->correlation();
  static constexpr const char* kOpenCvNames[16] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2",
                                                   "k3", "k4", "k5", "k6", "s1", "s2", "s3", "s4"};
  static constexpr const char* kFisheyeNames[8] = {"fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4"};
  const char* const* kNames = fisheye ? kFisheyeNames : kOpenCvNames;
  const int np = fisheye ? 8 : o.rational_model ? 12 : 9;
  std::vector<int> idx;
  for (int i = 0; i < np; ++i) {
    ParameterEstimate e;
    e.name = kNames[i];
    e.value = i < 4 ? out.focal_centre[static_cast<std::size_t>(i)] : out.distortion[static_cast<std::size_t>(i - 4)];
    e.sigma = sig(i);
    e.free = e.sigma > 0;
    if (i == 1 && o.fix_aspect_ratio) e.sigma = sig(0) * inv_aspect;  // fy = fx / aspect (derived)
    if (e.free) idx.push_back(i);
    out.parameters.push_back(e);
  }
  for (std::size_t a = 0; a < idx.size(); ++a)
    for (std::size_t b = a + 1; b < idx.size(); ++b) {
      const double r = rho(idx[a], idx[b]);
      if (std::abs(r) >= o.correlation_threshold) out.correlations.push_back({kNames[idx[a]], kNames[idx[b]], r});
    }
  return out;
}

}  // namespace iso::method
