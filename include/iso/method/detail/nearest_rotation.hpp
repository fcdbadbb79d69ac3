#pragma once
// Nearest rotation in the Frobenius norm (orthogonal Procrustes), shared by resection and the
// target calibrations. Private to module method.
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace iso::method::detail {

/// Nearest rotation to A: U diag(1, 1, det(U Vᵀ)) Vᵀ with A = U S Vᵀ.
template <class Lazy = void>
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& A) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace iso::method::detail
