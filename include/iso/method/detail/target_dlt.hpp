#pragma once
// Closed-form pieces of the target calibration (planar_calibration.hpp): normalised DLT of a plane
// homography and of a 3x4 projection matrix (Hartley normalisation), Zhang's intrinsics from the
// constraints h1ᵀ B h2 = 0, h1ᵀ B h1 = h2ᵀ B h2 on B = K⁻ᵀ K⁻¹ (zero skew), pose from H or P, and
// rotation orthonormalisation. Templates on `Lazy` only so that a TU pays for what it calls.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/method/detail/nearest_rotation.hpp"

namespace iso::method::detail {

/// Similarity N (3x3 for 2D, 4x4 for 3D) moving the centroid to 0 and the mean distance to sqrt(dim).
template <int kDim, class Lazy = void>
Eigen::Matrix<double, kDim + 1, kDim + 1> normalising_similarity(const std::vector<Eigen::Matrix<double, kDim, 1>>& x) {
  Eigen::Matrix<double, kDim, 1> c = Eigen::Matrix<double, kDim, 1>::Zero();
  for (const auto& p : x) c += p;
  c /= static_cast<double>(x.size());
  double d = 0;
  for (const auto& p : x) d += (p - c).norm();
  d /= static_cast<double>(x.size());
  const double s = d > 0 ? std::sqrt(static_cast<double>(kDim)) / d : 1.0;
  Eigen::Matrix<double, kDim + 1, kDim + 1> n = Eigen::Matrix<double, kDim + 1, kDim + 1>::Identity();
  n.template topLeftCorner<kDim, kDim>() *= s;
  n.template topRightCorner<kDim, 1>() = -s * c;
  return n;
}

/// Homography H (image ~ H [x; y; 1]) from >= 4 point pairs, normalised DLT; H scaled to |H|_F = 1.
template <class Lazy = void>
core::Result<Eigen::Matrix3d> homography_dlt(const std::vector<Eigen::Vector2d>& plane,
                                             const std::vector<Eigen::Vector2d>& image) {
  const int n = static_cast<int>(plane.size());
  if (n < 4 || image.size() != plane.size())
    return core::Status::invalid_argument("homography: " + core::to_text(n) + " point pairs, at least 4 needed");
  const Eigen::Matrix3d ts = normalising_similarity<2>(plane), td = normalising_similarity<2>(image);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 9);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = ts * plane[static_cast<std::size_t>(i)].homogeneous();
    const Eigen::Vector3d u = td * image[static_cast<std::size_t>(i)].homogeneous();
    a.block<1, 3>(2 * i, 0) = x.transpose();
    a.block<1, 3>(2 * i, 6) = -u.x() * x.transpose();
    a.block<1, 3>(2 * i + 1, 3) = x.transpose();
    a.block<1, 3>(2 * i + 1, 6) = -u.y() * x.transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s(7) > 1e-10 * s(0)))
    return core::Status::rank_deficient("homography: the point configuration does not determine H (collinear points?)");
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d hn;
  hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  Eigen::Matrix3d hm = td.inverse() * hn * ts;
  return Eigen::Matrix3d(hm / hm.norm());
}

/// Projection matrix P (image ~ P [X; 1]) from >= 6 non-coplanar points, normalised DLT; scaled so
/// that the mean depth (third row times the points) is positive and |P|_F = 1.
template <class Lazy = void>
core::Result<Eigen::Matrix<double, 3, 4>> projection_dlt(const std::vector<Eigen::Vector3d>& object,
                                                         const std::vector<Eigen::Vector2d>& image) {
  const int n = static_cast<int>(object.size());
  if (n < 6 || image.size() != object.size())
    return core::Status::invalid_argument("projection DLT: " + core::to_text(n) + " points, at least 6 needed");
  const Eigen::Matrix4d ts = normalising_similarity<3>(object);
  const Eigen::Matrix3d td = normalising_similarity<2>(image);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 12);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d x = ts * object[static_cast<std::size_t>(i)].homogeneous();
    const Eigen::Vector3d u = td * image[static_cast<std::size_t>(i)].homogeneous();
    a.block<1, 4>(2 * i, 0) = x.transpose();
    a.block<1, 4>(2 * i, 8) = -u.x() * x.transpose();
    a.block<1, 4>(2 * i + 1, 4) = x.transpose();
    a.block<1, 4>(2 * i + 1, 8) = -u.y() * x.transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s(10) > 1e-10 * s(0)))
    return core::Status::rank_deficient("projection DLT: the points do not determine P (coplanar points?)");
  const Eigen::VectorXd p = svd.matrixV().col(11);
  Eigen::Matrix<double, 3, 4> pn;
  pn << p(0), p(1), p(2), p(3), p(4), p(5), p(6), p(7), p(8), p(9), p(10), p(11);
  Eigen::Matrix<double, 3, 4> pm = td.inverse() * pn * ts;
  double depth = 0;
  for (const auto& x : object) depth += pm.row(2).dot(x.homogeneous());
  if (depth < 0) pm = -pm;
  return Eigen::Matrix<double, 3, 4>(pm / pm.norm());
}

/// K (zero skew) and rotation R from the left 3x3 M = s K R of a projection matrix with positive
/// depth: (M Mᵀ)⁻¹ = s⁻² K⁻ᵀ K⁻¹ = L Lᵀ (Cholesky), K⁻¹ ∝ Lᵀ.
template <class Lazy = void>
core::Result<Eigen::Matrix3d> intrinsics_from_projection(const Eigen::Matrix<double, 3, 4>& p) {
  const Eigen::Matrix3d m = p.leftCols<3>();
  if (!(m.determinant() > 0))
    return core::Status::numerical_failure("projection DLT: det(M) = " + core::to_text(m.determinant()) +
                                           " <= 0 (mirrored or degenerate configuration)");
  Eigen::LLT<Eigen::Matrix3d> llt((m * m.transpose()).inverse());
  if (llt.info() != Eigen::Success) return core::Status::numerical_failure("projection DLT: M Mᵀ not positive definite");
  Eigen::Matrix3d kinv = llt.matrixL().transpose();
  Eigen::Matrix3d k = kinv.inverse();
  k /= k(2, 2);
  k(0, 1) = 0.0;
  return k;
}

}  // namespace iso::method::detail
