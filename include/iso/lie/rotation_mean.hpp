#pragma once
/// \file
/// Weighted means of rotations (e.g. averaging per-image boresight estimates R_b^c).
///
/// - Chordal L2 mean: argmin_R Σ w_i |R - R_i|_F² = the SO(3) projection of M = Σ w_i R_i,
///   R = U diag(1, 1, det(U Vᵀ)) Vᵀ with M = U S Vᵀ (closed form, one SVD).
/// - Geodesic (Karcher / Riemannian L2) mean: argmin_R Σ w_i |log(Rᵀ R_i)|², by the fixed-point
///   iteration R <- R exp(Σ w_i log(Rᵀ R_i) / Σ w_i) started at the chordal mean. Unique when all
///   rotations lie in a geodesic ball of radius < π/2.
/// Both agree to second order for clustered rotations. Rotations are passed as n angle-axis vectors
/// stored contiguously (ws[3*i .. 3*i+2]); weights may be nullptr (all equal) and are normalised by
/// their sum. T = float or double.

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"

namespace iso::lie {

namespace detail {
template <class T>
struct NonDeduced {
  using type = T;
};

template <class T>
core::Status check_mean_input(const T* ws, const T* weights, int n, const char* who, T* weight_sum) {
  if (n <= 0) return core::Status::invalid_argument(std::string(who) + ": need at least one rotation, got n = " + core::to_text(n));
  T sum(0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k)
      if (!core::is_finite(ws[3 * i + k]))
        return core::Status::invalid_argument(std::string(who) + ": rotation " + core::to_text(i) + " is not finite");
    const T wi = weights ? weights[i] : T(1);
    if (!core::is_finite(wi) || core::value_of(wi) < 0)
      return core::Status::invalid_argument(std::string(who) + ": weight " + core::to_text(i) + " = " +
                                            core::to_text(static_cast<double>(core::value_of(wi))) +
                                            " (must be finite and >= 0)");
    sum += wi;
  }
  if (!(core::value_of(sum) > 0)) return core::Status::invalid_argument(std::string(who) + ": the weights sum to 0");
  *weight_sum = sum;
  return core::Status();
}
}  // namespace detail

/// Weighted chordal L2 mean of n rotations (angle-axis, contiguous); result as angle-axis in `mean`.
/// Errors: invalid_argument (n <= 0, non-finite values, negative weights, zero weight sum),
/// numerical_failure when Σ w_i R_i is rank deficient (rotations spread so that no mean is defined).
template <class T>
core::Status chordal_mean(const T* ws, const typename detail::NonDeduced<T>::type* weights, int n, T* mean) {
  T wsum;
  if (core::Status s = detail::check_mean_input(ws, weights, n, "chordal_mean", &wsum); !s.ok()) return s;
  Mat3<T> M = Mat3<T>::Zero();
  for (int i = 0; i < n; ++i) {
    T r[9];
    so3_exp(ws + 3 * i, r);
    const T wi = (weights ? weights[i] : T(1)) / wsum;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) M(a, b) += wi * r[3 * a + b];
  }
  Eigen::JacobiSVD<Mat3<T>> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto sv = svd.singularValues();
  if (!(sv(1) > T(100) * std::numeric_limits<T>::epsilon()))
    return core::Status::numerical_failure("chordal_mean: the weighted sum of the rotations has rank < 2 (singular values " +
                                           core::to_text(static_cast<double>(sv(0))) + ", " +
                                           core::to_text(static_cast<double>(sv(1))) + ", " +
                                           core::to_text(static_cast<double>(sv(2))) + "): the mean is not unique");
  Mat3<T> D = Mat3<T>::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < T(0)) D(2, 2) = T(-1);
  const Mat3<T> R = svd.matrixU() * D * svd.matrixV().transpose();
  const Vec3<T> w = angle_axis_from_rotation(R);
  for (int k = 0; k < 3; ++k) mean[k] = w(k);
  return core::Status();
}

/// Weighted geodesic (Karcher) mean; stops when the update is below `tol` rad (default: 1e-13 for
/// double, 1e-6 for float), at most `max_iter` iterations (not_converged otherwise). Other errors as
/// chordal_mean.
template <class T>
core::Status karcher_mean(const T* ws, const typename detail::NonDeduced<T>::type* weights, int n, T* mean, int max_iter = 100,
                          double tol = -1.0) {
  if (tol < 0) tol = std::is_same_v<core::RealOf<T>, float> ? 1e-6 : 1e-13;
  T wsum;
  if (core::Status s = detail::check_mean_input(ws, weights, n, "karcher_mean", &wsum); !s.ok()) return s;
  if (core::Status s = chordal_mean(ws, weights, n, mean); !s.ok()) return s.with_context("karcher_mean");
  double last = 0;
  for (int it = 0; it < max_iter; ++it) {
    T step[3] = {T(0), T(0), T(0)};
    for (int i = 0; i < n; ++i) {
      T d[3];
      so3_minus(ws + 3 * i, mean, d);
      const T wi = (weights ? weights[i] : T(1)) / wsum;
      for (int k = 0; k < 3; ++k) step[k] += wi * d[k];
    }
    T next[3];
    so3_plus(mean, step, next);
    for (int k = 0; k < 3; ++k) mean[k] = next[k];
    using std::sqrt;
    last = static_cast<double>(sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2]));
    if (last < tol) return core::Status();
  }
  return core::Status::not_converged("karcher_mean: update still " + core::to_text(last) + " rad after " +
                                     core::to_text(max_iter) + " iterations (tolerance " + core::to_text(tol) + ")");
}

}  // namespace iso::lie
