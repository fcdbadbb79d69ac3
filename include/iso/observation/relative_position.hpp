#pragma once
/// \file
/// Relative aerial position control, thesis eq 4.6.1, between two camera events i, j of one strip:
///   dX^m(t_ij) + v = X0(t_j) - X0(t_i) + (R_c^m(t_j) - R_c^m(t_i)) A^c
/// The GNSS bias S^m cancels for short separations (same strip, |t_j - t_i| <= 10 s by default: see
/// `method` for the pair selection); the stochastic model is eq 4.9.1 (`stochastic.hpp`).
/// Residual (3, m) = prediction - dX_obs with dX_obs = X_gnss(t_j) - X_gnss(t_i).
/// Blocks: X0_i (3), w_i (SO3), X0_j (3), w_j (SO3), A^c (3).

#include <array>
#include <tuple>

#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"

namespace iso::observation {

struct RelativePosition {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::RotationBlock, core::Block<3>>;

  std::array<double, 3> observed_delta_in_m{};  ///< X_gnss(t_j) - X_gnss(t_i) (m)

  template <class T>
  bool operator()(const T* x0_i, const T* w_i, const T* x0_j, const T* w_j, const T* lever, T* r) const {
    T ai[3], aj[3];
    lie::so3_rotate(w_i, lever, ai);
    lie::so3_rotate(w_j, lever, aj);
    for (int k = 0; k < 3; ++k) r[k] = (x0_j[k] + aj[k]) - (x0_i[k] + ai[k]) - T(observed_delta_in_m[k]);
    return true;
  }

  /// Analytic Jacobians (3x3 each): d/dX0_i = -I, d/dX0_j = I, d/dw_i = R_i [A]x Jr(w_i),
  /// d/dw_j = -R_j [A]x Jr(w_j), d/dA = R_j - R_i.
  bool evaluate(const double* x0_i, const double* w_i, const double* x0_j, const double* w_j, const double* lever,
                double* r, double* j_x0i, double* j_wi, double* j_x0j, double* j_wj, double* j_lever) const {
    double ai[3], aj[3], Ji[9], Jj[9], Ri[9], Rj[9];
    lie::so3_rotate(w_i, lever, ai, Ji, Ri);
    lie::so3_rotate(w_j, lever, aj, Jj, Rj);
    for (int k = 0; k < 3; ++k) r[k] = (x0_j[k] + aj[k]) - (x0_i[k] + ai[k]) - observed_delta_in_m[k];
    for (int k = 0; k < 9; ++k) {
      const double id = (k % 4 == 0) ? 1.0 : 0.0;
      if (j_x0i != nullptr) j_x0i[k] = -id;
      if (j_x0j != nullptr) j_x0j[k] = id;
      if (j_wi != nullptr) j_wi[k] = -Ji[k];
      if (j_wj != nullptr) j_wj[k] = Jj[k];
      if (j_lever != nullptr) j_lever[k] = Rj[k] - Ri[k];
    }
    return true;
  }
};

}  // namespace iso::observation
