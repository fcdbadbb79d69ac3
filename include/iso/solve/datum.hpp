#pragma once
/// \file
/// Free networks: the datum of inner constraints by Baarda's S-transformation.
///
/// A network observed only by image points (and distances) fixes its shape but not its position,
/// orientation and (without a distance) scale: the normal matrix N has a datum defect d (3
/// translations, 3 rotations, 1 scale) with the null space G, N G = 0. An adjustment under any
/// minimal constraints (d fixed coordinates, see `Problem::set_fixed_subset`) gives a solution
/// x_m and a cofactor matrix Q_m that depend on the chosen constraints. The inner constraints on a
/// set of datum points (weights E = diag(e), e = 1 for the coordinates of a datum point, 0 else)
///   Gᵀ E δx = 0          (no mean shift, no mean rotation, no mean scale of the datum points)
/// define the datum that AICON, Australis and most close-range packages report for a "free
/// network"; for E = I the cofactor matrix is the pseudo-inverse N⁺, the minimal-trace solution.
/// Any Q_m is taken to that datum by the S-transformation (Baarda 1973):
///   S_E = I - G (Gᵀ E G)⁻¹ Gᵀ E,      Q_E = S_E Q_m S_Eᵀ,      δx_E = S_E δx_m.
/// For object points X_i (3 coordinates each, centroid X̄) the rows of G are
///   [ I₃ | -[X_i - X̄]ₓ | X_i - X̄ ]   (translation | rotation | scale),
/// columns scaled to unit RMS for conditioning (S_E does not depend on the scaling). When Q holds
/// object points only, Q_E is exact: the rows of S_E for the points involve only the points.
/// The coordinates in the inner datum are those of the similarity transformation of the datum
/// points onto their reference (approximate) coordinates in least squares (`fit_to_datum`),
/// the non-linear form of δx_E = S_E δx_m.
///
/// Example (object-point precision of a free network, as the AICON report gives it):
/// \code
///   auto q = iso::solve::covariance(problem, point_blocks);            // minimal datum
///   auto g = iso::solve::similarity_null_space(points_m, {true, true, false});
///   auto qe = iso::solve::s_transform(q->q, *g, Eigen::VectorXd::Ones(q->q.rows()));
///   // sigma_X_i = s0 sqrt(qe(3 i, 3 i)), ...
/// \endcode

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>
#include <cmath>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::solve {

/// Which similarity parameters a network leaves free (its datum defect).
struct DatumDefect {
  bool translation = true;  ///< 3 translations
  bool rotation = true;     ///< 3 rotations
  bool scale = false;       ///< 1 scale (true when no distance or scale bar is observed)
  int size() const { return (translation ? 3 : 0) + (rotation ? 3 : 0) + (scale ? 1 : 0); }
};

/// G (3n x d): the datum null space at the object points `points_m` (n >= 1, finite), columns in
/// the order translation X Y Z, rotation about X Y Z, scale (those `defect` selects), each scaled to
/// unit RMS. invalid_argument for no points, a non-finite coordinate or an empty defect.
template <class Lazy = void>
core::Result<Eigen::MatrixXd> similarity_null_space(const std::vector<Eigen::Vector3d>& points_m, DatumDefect defect) {
  const int n = static_cast<int>(points_m.size()), d = defect.size();
  if (n == 0) return core::Status::invalid_argument("datum null space: no object points");
  if (d == 0) return core::Status::invalid_argument("datum null space: the defect selects no parameter");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    if (!points_m[static_cast<std::size_t>(i)].allFinite())
      return core::Status::invalid_argument("datum null space: point " + core::to_text(i) + " is not finite");
    c += points_m[static_cast<std::size_t>(i)];
  }
  c /= n;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3 * n, d);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = points_m[static_cast<std::size_t>(i)] - c;
    int k = 0;
    if (defect.translation) {
      G.block<3, 3>(3 * i, 0).setIdentity();
      k = 3;
    }
    if (defect.rotation) {  // δX = δθ × x = -[x]ₓ δθ
      G(3 * i + 0, k + 1) = x.z(), G(3 * i + 0, k + 2) = -x.y();
      G(3 * i + 1, k + 0) = -x.z(), G(3 * i + 1, k + 2) = x.x();
      G(3 * i + 2, k + 0) = x.y(), G(3 * i + 2, k + 1) = -x.x();
      k += 3;
    }
    if (defect.scale) G.block<3, 1>(3 * i, k) = x;
  }
  for (int k = 0; k < d; ++k) {
    const double rms = G.col(k).norm() / std::sqrt(static_cast<double>(n));
    if (rms > 0) G.col(k) /= rms;
  }
  return G;
}

/// Q_E = S_E Q S_Eᵀ with S_E = I - G (Gᵀ E G)⁻¹ Gᵀ E, E = diag(datum_weights) (1 for the coordinates
/// of the datum points, 0 for the others; any weights >= 0). Q: cofactor matrix of the parameters of
/// G's rows under any minimal constraints (symmetric, zero rows/columns for the fixed coordinates).
/// invalid_argument for mismatched sizes, negative or non-finite weights, a non-finite Q;
/// rank_deficient when the datum points do not fix the defect (Gᵀ E G singular: too few points or
/// all on a line).
template <class Lazy = void>
core::Result<Eigen::MatrixXd> s_transform(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& G,
                                          const Eigen::VectorXd& datum_weights) {
  const Eigen::Index n = Q.rows();
  if (Q.cols() != n || G.rows() != n || datum_weights.size() != n)
    return core::Status::invalid_argument("s_transform: Q is " + core::to_text(Q.rows()) + " x " +
                                          core::to_text(Q.cols()) + ", G has " + core::to_text(G.rows()) +
                                          " rows, " + core::to_text(datum_weights.size()) +
                                          " datum weights (all must be the number of parameters)");
  if (!Q.allFinite() || !G.allFinite()) return core::Status::invalid_argument("s_transform: Q or G is not finite");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(datum_weights[i] >= 0) || !std::isfinite(datum_weights[i]))
      return core::Status::invalid_argument("s_transform: datum weight " + core::to_text(i) + " = " +
                                            core::to_text(datum_weights[i]) + " (must be finite and >= 0)");
  const Eigen::MatrixXd GtE = G.transpose() * datum_weights.asDiagonal();
  const Eigen::MatrixXd M = GtE * G;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  const double mmax = M.diagonal().cwiseAbs().maxCoeff();
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-10 * mmax))
    return core::Status::rank_deficient("s_transform: the datum points do not define the datum (G^T E G of the " +
                                        core::to_text(G.cols()) +
                                        " datum parameters is singular: too few datum points, or all on a line)");
  const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n) - G * ldlt.solve(GtE);
  Eigen::MatrixXd QE = S * Q * S.transpose();
  return Eigen::MatrixXd(0.5 * (QE + QE.transpose()));
}

/// A similarity transformation x' = scale R x + t.
struct SimilarityTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return scale * (rotation * x) + translation; }
};

/// The similarity (restricted to `defect`: translation only, rigid, or with scale) that maps the datum
/// points of `points_m` onto `reference_m` in least squares, min Σ_datum |T(x_i) - x_ref_i|²: the
/// coordinates of the inner datum are T(x_i) for all points. `is_datum[i]` selects the datum
/// points (empty: all). Closed form (centroids, SVD of the cross-covariance with the reflection
/// excluded). invalid_argument for mismatched sizes or non-finite points; rank_deficient for fewer
/// than 3 non-collinear datum points when rotation is free (1 point for translation only).
template <class Lazy = void>
core::Result<SimilarityTransform> fit_to_datum(const std::vector<Eigen::Vector3d>& points_m,
                                               const std::vector<Eigen::Vector3d>& reference_m, DatumDefect defect,
                                               const std::vector<bool>& is_datum = {}) {
  const std::size_t n = points_m.size();
  if (reference_m.size() != n || (!is_datum.empty() && is_datum.size() != n))
    return core::Status::invalid_argument("fit_to_datum: " + core::to_text(n) + " points, " +
                                          core::to_text(reference_m.size()) + " reference points, " +
                                          core::to_text(is_datum.size()) + " datum flags");
  Eigen::Vector3d cx = Eigen::Vector3d::Zero(), cr = Eigen::Vector3d::Zero();
  int m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!points_m[i].allFinite() || !reference_m[i].allFinite())
      return core::Status::invalid_argument("fit_to_datum: point " + core::to_text(i) + " is not finite");
    if (!is_datum.empty() && !is_datum[i]) continue;
    cx += points_m[i], cr += reference_m[i], ++m;
  }
  if (m == 0 || (defect.rotation && m < 3))
    return core::Status::rank_deficient("fit_to_datum: " + core::to_text(m) + " datum points (need " +
                                        (defect.rotation ? "3 not on a line" : "1") + ")");
  cx /= m, cr /= m;
  SimilarityTransform T;
  if (defect.rotation || defect.scale) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    double sxx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_datum.empty() && !is_datum[i]) continue;
      const Eigen::Vector3d a = points_m[i] - cx, b = reference_m[i] - cr;
      H += b * a.transpose();
      sxx += a.squaredNorm();
    }
    if (defect.rotation) {
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Eigen::Vector3d sv = svd.singularValues();
      if (!(sv[1] > 1e-12 * sv[0]))
        return core::Status::rank_deficient("fit_to_datum: the datum points lie on a line");
      Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
      if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
      T.rotation = svd.matrixU() * D * svd.matrixV().transpose();
    }
    if (defect.scale) {
      if (!(sxx > 0)) return core::Status::rank_deficient("fit_to_datum: all datum points coincide");
      T.scale = (T.rotation.transpose() * H).trace() / sxx;  // tr(Rᵀ H) / Σ|a|²
    }
  }
  T.translation = cr - T.scale * (T.rotation * cx);
  return T;
}

#ifdef ISO_SOLVE_EXTERN_TEMPLATES
// Compiled once in the TU that includes iso/solve/instantiate.hpp.
extern template core::Result<Eigen::MatrixXd> similarity_null_space<void>(const std::vector<Eigen::Vector3d>&, DatumDefect);
extern template core::Result<Eigen::MatrixXd> s_transform<void>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                                const Eigen::VectorXd&);
extern template core::Result<SimilarityTransform> fit_to_datum<void>(const std::vector<Eigen::Vector3d>&,
                                                                     const std::vector<Eigen::Vector3d>&, DatumDefect,
                                                                     const std::vector<bool>&);
#endif

}  // namespace iso::solve
