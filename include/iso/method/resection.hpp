#pragma once
/// \file
/// Space resection of one image without exterior orientation (thesis §2.6 / §4.11: approximate EO
/// of images that have no GNSS/IMU record): from >= 4 known object points measured in the image
/// (control points at their surveyed coordinates, or points with an estimate), a closed-form start,
/// then Gauss-Newton on the camera's image model (eq 4.2.1 + Brown 4.3.1 for the thesis camera,
/// `observation::ImagePoint<Model>` for the other models of `camera_model.hpp`) with the measurement
/// sigmas as weights; IO and object points fixed.
///
/// Start (no approximate EO needed). With the ideal image ray q_i = (x_i/c, y_i/c, -1) (reduced,
/// Brown-corrected; for the other models the unprojected ray in c scaled to z = -1,
/// `ideal_ray_in_c`) and n_i = R^T (X_i - X0) = lambda_i q_i, lambda_i > 0:
/// - DLT (11 parameters, H&Z §7.1): q_i x (P X_i) = 0 for P = [M | p] ~ [R^T | -R^T X0] (3x4) on
///   normalised object coordinates; R^T = orthonormal part of M / cbrt(det M) (SVD), X0 = -R p / mu.
///   Needs >= 6 points not on one plane.
/// - Planar (for (nearly) coplanar points, e.g. flat terrain): plane axes E by PCA, plane coordinates
///   (u, v); the homography H ~ [q1 q2 t] from (u, v, 1) to q_i (DLT, >= 4 points) gives the columns
///   of Q = R^T E and t = R^T (m - X0) (Zhang's decomposition, orthonormalised by SVD).
/// `ResectionStart::kAuto` takes the DLT when >= 6 points spread out of their best-fit plane by more
/// than `planarity_threshold` (RMS out-of-plane / RMS in-plane), the planar start otherwise.
///
/// Gauss-Newton: unknowns X0 (3, m) and the right perturbation dw of R_c^m (3, rad):
/// w <- log(exp(w) exp(dw)); Jacobian d v / d dw = (d v / d w) Jr^-1(w) (`lie::so3_plus_jacobian`).
/// Output: EO, a-posteriori s0 = sqrt(v^T P v / (2n - 6)), covariance s0^2 N^-1 (6x6, order X0, dw;
/// dw in the camera frame: R_true = R_est exp([e]x)), residual RMS.
/// Errors name the image and the cause: fewer than 4 known points, (nearly) collinear points, a
/// degenerate DLT (coplanar points with the DLT forced, or fewer than 6 points), a point behind the
/// camera at the start, a singular normal matrix, no convergence.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/method/detail/nearest_rotation.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/camera_model.hpp"
#include "iso/method/image_block.hpp"

namespace iso::method {

enum class ResectionStart { kAuto, kDlt, kPlanar };

struct ResectionOptions {
  ResectionStart start = ResectionStart::kAuto;
  double planarity_threshold = 0.05;  ///< kAuto: DLT when out-of-plane / in-plane RMS spread > this
  double collinearity_threshold = 1e-3;  ///< second / first PCA spread below this: collinear, error
  bool use_check_points = false;      ///< check points with an estimate are used only if set
  int max_iterations = 30;
  double tolerance = 1e-12;           ///< stop when |d X0| / (1 + |X0|) and |dw| are below this
};

struct ResectionResult {
  Eigen::Vector3d x0_in_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_m_from_c = Eigen::Vector3d::Zero();  ///< angle-axis of R_c^m
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();  ///< X0 (m), dw (rad)
  double sigma0 = 0.0;  ///< a-posteriori s0 (unitless, a-priori 1)
  double rms = 0.0;     ///< image residual RMS (per coordinate, the camera's image unit: mm or px)
  int points = 0;
  int redundancy = 0;   ///< 2n - 6
  int iterations = 0;
  bool used_dlt = false;  ///< start from the 11-parameter DLT (else the planar start)
};

namespace detail {

struct ResectionObs {
  Eigen::Vector3d x;      ///< object point (m)
  Eigen::Vector3d q;      ///< ideal ray (x/c, y/c, -1) in c
  const ImageMeasurement* m;
  int point;
};

}  // namespace detail

/// Resection of image `image` (index into block.images); see the file comment.
template <class Lazy = void>
core::Result<ResectionResult> resect_image(const ImageBlock& block, int image, const ResectionOptions& opt = {}) {
  if (image < 0 || image >= static_cast<int>(block.images.size()))
    return core::Status::invalid_argument("resection: image index " + core::to_text(image) + " out of range [0, " +
                                          core::to_text(block.images.size()) + ")");
  const Image& im = block.images[static_cast<std::size_t>(image)];
  const std::string where = "resection of image '" + im.id + "'";
  if (im.camera < 0 || im.camera >= static_cast<int>(block.cameras.size()))
    return core::Status::invalid_argument(where + ": camera index " + core::to_text(im.camera) + " out of range");
  const CameraIo& cam = block.cameras[static_cast<std::size_t>(im.camera)];
  if (is_photogrammetric(cam.model) && !(cam.io[0] > 0))
    return core::Status::invalid_argument(where + ": principal distance c_mm = " + core::to_text(cam.io[0]) + " must be > 0");

  std::vector<detail::ResectionObs> obs;
  for (const ImageMeasurement& m : block.measurements) {
    if (m.image != image || m.point < 0 || m.point >= static_cast<int>(block.points.size())) continue;
    const ObjectPoint& p = block.points[static_cast<std::size_t>(m.point)];
    if (p.role == PointRole::kCheck && !opt.use_check_points) continue;
    Eigen::Vector3d x;
    if (p.role == PointRole::kControl)
      x = p.reference_in_m;
    else if (p.has_estimate)
      x = p.x_in_m;
    else
      continue;
    if (!x.allFinite() || !m.xy.allFinite() || !(m.sigma > 0)) continue;
    Eigen::Vector3d q;
    if (!ideal_ray_in_c(cam.model, cam.io.data(), m.xy, &q).ok()) continue;
    obs.push_back({x, q, &m, m.point});
  }
  const int n = static_cast<int>(obs.size());
  if (n < 4)
    return core::Status::invalid_argument(where + ": " + core::to_text(n) +
                                          " known object points measured (control or estimated), needs >= 4");

  // Geometry of the object points: PCA.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& o : obs) mean += o.x;
  mean /= n;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& o : obs) C += (o.x - mean) * (o.x - mean).transpose();
  C /= n;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);  // ascending eigenvalues
  const Eigen::Vector3d ev = eig.eigenvalues().cwiseMax(0.0);
  const double spread1 = std::sqrt(ev(2)), spread2 = std::sqrt(ev(1)), spread3 = std::sqrt(ev(0));
  if (!(spread1 > 0) || !(spread2 > opt.collinearity_threshold * spread1))
    return core::Status::rank_deficient(where + ": the " + core::to_text(n) +
                                        " known points are (nearly) collinear (spread ratio " +
                                        core::to_text(spread1 > 0 ? spread2 / spread1 : 0.0) + " < " +
                                        core::to_text(opt.collinearity_threshold) + "): the pose is undetermined");
  const double planarity = spread3 / std::sqrt(0.5 * (ev(1) + ev(2)));
  bool use_dlt = opt.start == ResectionStart::kDlt;
  if (opt.start == ResectionStart::kAuto) use_dlt = n >= 6 && planarity > opt.planarity_threshold;
  if (use_dlt && n < 6)
    return core::Status::invalid_argument(where + ": the 11-parameter DLT start needs >= 6 points (got " +
                                          core::to_text(n) + ")");
  if (use_dlt && planarity <= opt.planarity_threshold)
    return core::Status::rank_deficient(where + ": degenerate DLT start: the " + core::to_text(n) +
                                        " points are (nearly) coplanar (out-of-plane / in-plane spread " +
                                        core::to_text(planarity) + " <= " + core::to_text(opt.planarity_threshold) +
                                        "); use the planar start");
  const double scale = std::sqrt(ev.sum());  // RMS distance from the centroid

  Eigen::Matrix3d R;  // R_c^m
  Eigen::Vector3d x0;
  if (use_dlt) {
    // Rows of q x (P Y): P has 12 entries (row-major), Y = ((X - m) / s, 1).
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 12);
    for (int k = 0; k < n; ++k) {
      const auto& o = obs[static_cast<std::size_t>(k)];
      Eigen::Vector4d y;
      y << (o.x - mean) / scale, 1.0;
      const Eigen::Vector3d& q = o.q;
      // (q x P Y)_0 = q1 (P2 Y) - q2 (P1 Y); (q x P Y)_1 = q2 (P0 Y) - q0 (P2 Y)
      A.block<1, 4>(2 * k, 4) = -q(2) * y.transpose();
      A.block<1, 4>(2 * k, 8) = q(1) * y.transpose();
      A.block<1, 4>(2 * k + 1, 0) = q(2) * y.transpose();
      A.block<1, 4>(2 * k + 1, 8) = -q(0) * y.transpose();
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    if (!(s(10) > 1e-10 * s(0)))
      return core::Status::rank_deficient(where + ": degenerate DLT start (s11/s1 = " + core::to_text(s(10) / s(0)) +
                                          "): critical point configuration");
    const Eigen::VectorXd p = svd.matrixV().col(11);
    Eigen::Matrix<double, 3, 4> P;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 4; ++k) P(r, k) = p(4 * r + k);
    const double det = P.leftCols<3>().determinant();
    const double mu = std::cbrt(det);
    if (!(std::abs(mu) > 0)) return core::Status::rank_deficient(where + ": degenerate DLT start (det M = 0)");
    const Eigen::Matrix3d Rt = detail::nearest_rotation(P.leftCols<3>() / mu);  // R^T
    R = Rt.transpose();
    x0 = mean - scale * R * (P.col(3) / mu);
  } else {
    const Eigen::Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
    Eigen::Matrix3d E;
    E << e1, e2, e1.cross(e2);
    const double sp = std::sqrt(ev(1) + ev(2));
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 9);
    for (int k = 0; k < n; ++k) {
      const auto& o = obs[static_cast<std::size_t>(k)];
      const Eigen::Vector3d y(e1.dot(o.x - mean) / sp, e2.dot(o.x - mean) / sp, 1.0);
      const Eigen::Vector3d& q = o.q;
      A.block<1, 3>(2 * k, 3) = -q(2) * y.transpose();
      A.block<1, 3>(2 * k, 6) = q(1) * y.transpose();
      A.block<1, 3>(2 * k + 1, 0) = q(2) * y.transpose();
      A.block<1, 3>(2 * k + 1, 6) = -q(0) * y.transpose();
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    if (!(s(7) > 1e-10 * s(0)))
      return core::Status::rank_deficient(where + ": degenerate planar start (s8/s1 = " + core::to_text(s(7) / s(0)) + ")");
    const Eigen::VectorXd h = svd.matrixV().col(8);
    Eigen::Matrix3d H;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) H(r, k) = h(3 * r + k);
    H.col(0) /= sp;  // back to unnormalised plane coordinates
    H.col(1) /= sp;
    double mu = 0.5 * (H.col(0).norm() + H.col(1).norm());
    // sign: the points must be in front, n_i . q_i > 0
    int front = 0;
    for (const auto& o : obs) {
      const Eigen::Vector3d y(e1.dot(o.x - mean), e2.dot(o.x - mean), 1.0);
      front += (H * y).dot(o.q) > 0 ? 1 : -1;
    }
    if (front < 0) mu = -mu;
    Eigen::Matrix3d Q0;
    Q0 << H.col(0) / mu, H.col(1) / mu, (H.col(0) / mu).cross(H.col(1) / mu);
    const Eigen::Matrix3d Q = detail::nearest_rotation(Q0);  // R^T E
    const Eigen::Vector3d t = H.col(2) / mu;                  // R^T (m - X0)
    R = E * Q.transpose();
    x0 = mean - R * t;
  }

  ResectionResult res;
  res.used_dlt = use_dlt;
  res.points = n;
  res.redundancy = 2 * n - 6;
  res.x0_in_m = x0;
  res.w_m_from_c = lie::angle_axis_from_rotation<double>(R);
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Mat6 N;
  Vec6 g;
  double cost = 0, ss_mm = 0;
  // Normal equations at (x0, w); false if a point is behind the camera (name in *bad).
  auto linearise = [&](const Eigen::Vector3d& px0, const Eigen::Vector3d& pw, bool jac, std::string* bad) {
    N.setZero();
    g.setZero();
    cost = 0;
    ss_mm = 0;
    double jr_inv[9];
    lie::so3_plus_jacobian(pw.data(), jr_inv);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Jri(jr_inv);
    for (const auto& o : obs) {
      double r[2], jx0[6], jw[6];
      if (!image_residual(cam.model, cam.io.data(), o.m->xy, px0.data(), pw.data(), o.x.data(), r, jac ? jx0 : nullptr,
                          jac ? jw : nullptr, nullptr)) {
        *bad = block.points[static_cast<std::size_t>(o.point)].id;
        return false;
      }
      const double wt = 1.0 / (o.m->sigma * o.m->sigma);
      cost += wt * (r[0] * r[0] + r[1] * r[1]);
      ss_mm += r[0] * r[0] + r[1] * r[1];
      if (jac) {
        Eigen::Matrix<double, 2, 6> J;
        J.leftCols<3>() = Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>>(jx0);
        J.rightCols<3>() = Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>>(jw) * Jri;
        N += wt * J.transpose() * J;
        g += wt * J.transpose() * Eigen::Vector2d(r[0], r[1]);
      }
    }
    return true;
  };
  std::string bad;
  if (!linearise(res.x0_in_m, res.w_m_from_c, true, &bad))
    return core::Status::out_of_domain(where + ": point '" + bad + "' is behind the camera at the " +
                                       (use_dlt ? "DLT" : "planar") + " start");
  bool converged = false;
  for (int it = 0; it < opt.max_iterations && !converged; ++it) {
    res.iterations = it + 1;
    Eigen::LDLT<Mat6> ldlt(N);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-14 * ldlt.vectorD().maxCoeff()))
      return core::Status::rank_deficient(where + ": singular normal matrix in Gauss-Newton (iteration " +
                                          core::to_text(it + 1) + ")");
    Vec6 dx = -ldlt.solve(g);
    const double cost0 = cost;
    // step halving if the cost increases (or a point falls behind the camera)
    Eigen::Vector3d nx0, nw;
    bool accepted = false;
    for (int h = 0; h < 20 && !accepted; ++h) {
      nx0 = res.x0_in_m + dx.head<3>();
      const Eigen::Vector3d dw = dx.tail<3>();
      lie::so3_plus(res.w_m_from_c.data(), dw.data(), nw.data());
      if (linearise(nx0, nw, false, &bad) && cost <= cost0 * (1 + 1e-12) + 1e-300) {
        accepted = true;
      } else {
        dx *= 0.5;
      }
    }
    if (!accepted) {
      linearise(res.x0_in_m, res.w_m_from_c, true, &bad);
      converged = true;  // no descent left: at the minimum to rounding
      break;
    }
    res.x0_in_m = nx0;
    res.w_m_from_c = nw;
    converged = dx.head<3>().norm() < opt.tolerance * (1 + res.x0_in_m.norm()) && dx.tail<3>().norm() < opt.tolerance;
    if (!linearise(res.x0_in_m, res.w_m_from_c, true, &bad))
      return core::Status::out_of_domain(where + ": point '" + bad + "' fell behind the camera");
    if (!converged && res.iterations == opt.max_iterations)
      return core::Status::not_converged(where + ": Gauss-Newton did not converge in " + core::to_text(opt.max_iterations) +
                                         " iterations (last step |dX0| = " + core::to_text(dx.head<3>().norm()) +
                                         " m, |dw| = " + core::to_text(dx.tail<3>().norm()) + " rad)");
  }
  if (!converged)
    return core::Status::not_converged(where + ": Gauss-Newton did not converge in " + core::to_text(opt.max_iterations) +
                                       " iterations");
  res.sigma0 = res.redundancy > 0 ? std::sqrt(cost / res.redundancy) : 0.0;
  res.rms = std::sqrt(ss_mm / (2.0 * n));
  Eigen::FullPivLU<Mat6> lu(N);
  if (!lu.isInvertible()) return core::Status::rank_deficient(where + ": singular normal matrix at the solution");
  res.covariance = res.sigma0 * res.sigma0 * lu.inverse();
  return res;
}

}  // namespace iso::method
