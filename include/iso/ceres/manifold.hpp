#pragma once
/// \file
/// `iso::ceres::Manifold`: a `::ceres::Manifold` for every iso parameter-block kind (the plus /
/// minus of `iso::solve`, so both backends move along the same tangent coordinates), with an
/// optional set of fixed tangent coordinates removed from the tangent space (subset-fixed blocks).

#include <ceres/manifold.h>

#include <algorithm>
#include <vector>

#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"
#include "iso/solve/manifold.hpp"

namespace iso::ceres {

class Manifold final : public ::ceres::Manifold {
 public:
  /// `fixed`: tangent coordinates held fixed (sorted, unique, each in [0, info.tangent_size)).
  explicit Manifold(const core::BlockInfo& info, std::vector<int> fixed = {}) : info_(info), fixed_(std::move(fixed)) {
    for (int i = 0; i < info.tangent_size; ++i)
      if (!std::binary_search(fixed_.begin(), fixed_.end(), i)) free_.push_back(i);
  }
  int AmbientSize() const override { return info_.size; }
  int TangentSize() const override { return static_cast<int>(free_.size()); }

  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    std::vector<double> full(static_cast<std::size_t>(info_.tangent_size), 0.0);
    for (std::size_t k = 0; k < free_.size(); ++k) full[static_cast<std::size_t>(free_[k])] = delta[k];
    solve::manifold_plus(info_, x, full.data(), x_plus_delta);
    return true;
  }
  bool PlusJacobian(const double* x, double* jacobian) const override {
    std::vector<double> J(static_cast<std::size_t>(info_.size * info_.tangent_size));
    solve::manifold_plus_jacobian(info_, x, J.data());
    const int t = TangentSize();
    for (int r = 0; r < info_.size; ++r)
      for (int k = 0; k < t; ++k) jacobian[r * t + k] = J[static_cast<std::size_t>(r * info_.tangent_size + free_[static_cast<std::size_t>(k)])];
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    std::vector<double> full(static_cast<std::size_t>(info_.tangent_size));
    solve::manifold_minus(info_, y, x, full.data());
    for (std::size_t k = 0; k < free_.size(); ++k) y_minus_x[k] = full[static_cast<std::size_t>(free_[k])];
    return true;
  }
  bool MinusJacobian(const double* x, double* jacobian) const override {
    // d(y ⊟ x)/dy at y = x: the left inverse of the plus Jacobian.
    const int n = info_.size, tt = info_.tangent_size;
    std::vector<double> M(static_cast<std::size_t>(tt * n), 0.0);
    using core::ManifoldKind;
    if (info_.kind == ManifoldKind::kSO3 || info_.kind == ManifoldKind::kSE3AngleAxis) {
      double Jr[9];
      lie::so3_minus_jacobian(x, Jr);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M[static_cast<std::size_t>(r * n + c)] = Jr[3 * r + c];
      for (int r = 3; r < tt; ++r) M[static_cast<std::size_t>(r * n + r)] = 1.0;
    } else if (info_.kind == ManifoldKind::kUnitQuaternion) {
      double P[12];
      solve::manifold_plus_jacobian(info_, x, P);  // 4x3 = ½ Q, Qᵀ Q = I for unit q
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) M[static_cast<std::size_t>(r * 4 + c)] = 4.0 * P[c * 3 + r];
    } else {
      for (int r = 0; r < tt; ++r) M[static_cast<std::size_t>(r * n + r)] = 1.0;
    }
    for (std::size_t k = 0; k < free_.size(); ++k)
      for (int c = 0; c < n; ++c) jacobian[static_cast<int>(k) * n + c] = M[static_cast<std::size_t>(free_[k] * n + c)];
    return true;
  }

 private:
  core::BlockInfo info_;
  std::vector<int> fixed_, free_;
};

}  // namespace iso::ceres
