#pragma once
/// \file
/// Absolute aerial attitude control with boresight, thesis eq 4.5.2:
///   R_b^m(chi + v) = R_c^m R_b^c
/// R_b^m observed IMU attitude (body -> mapping frame, from roll/pitch/yaw and, for map projections,
/// meridian convergence: see frames), R_c^m = R(w) camera attitude block (m_from_c), R_b^c = R(b) the
/// boresight block (c_from_b).
/// Residual (3, rad) = log(R_obs^T R_c^m R_b^c): the rotation error in the body frame b (small-angle
/// components about body x, y, z, close to roll/pitch/yaw errors in near-level flight; the attitude
/// sigmas of a GNSS/IMU solution are given in that sense).

#include <array>
#include <tuple>

#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"
#include "iso/observation/detail/rot.hpp"

namespace iso::observation {

/// Blocks: w = m_from_c (SO3), boresight c_from_b (SO3).
struct AbsoluteAttitude {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::RotationBlock, core::RotationBlock>;

  std::array<double, 9> observed_m_from_b{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R_b^m, row-major

  template <class T>
  bool operator()(const T* w, const T* boresight, T* r) const {
    T Rc[9], Rb[9], Ro[9], P[9], E[9];
    lie::so3_exp(w, Rc);
    lie::so3_exp(boresight, Rb);
    detail::cast9(observed_m_from_b.data(), Ro);
    detail::mul(Rc, Rb, P);      // predicted R_b^m
    detail::mul_tn(Ro, P, E);    // R_obs^T R_pred
    lie::so3_log(E, r);
    return true;
  }
};

/// Relative aerial attitude control, thesis eq 4.6.2: the IMU relative rotation between epochs i and
/// j expressed in m, R_b^m(t_j) R_m^b(t_i), equals R_c^m(t_j) R_m^c(t_i) — the boresight cancels.
/// Residual (3, rad) = log(R_obs_rel^T R_c^m(t_j) R_c^m(t_i)^T), in the mapping frame.
/// Blocks: w_i = m_from_c(t_i) (SO3), w_j = m_from_c(t_j) (SO3). Sigma: eq 4.9.2 (`stochastic.hpp`).
struct RelativeAttitude {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::RotationBlock, core::RotationBlock>;

  std::array<double, 9> observed_rel_in_m{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R_b^m(t_j) R_b^m(t_i)^T

  /// The observation from two IMU attitudes R_b^m(t_i), R_b^m(t_j) (row-major).
  static RelativeAttitude from_imu(const std::array<double, 9>& m_from_b_i, const std::array<double, 9>& m_from_b_j) {
    RelativeAttitude o;
    detail::mul_nt(m_from_b_j.data(), m_from_b_i.data(), o.observed_rel_in_m.data());
    return o;
  }

  template <class T>
  bool operator()(const T* w_i, const T* w_j, T* r) const {
    T Ri[9], Rj[9], Ro[9], P[9], E[9];
    lie::so3_exp(w_i, Ri);
    lie::so3_exp(w_j, Rj);
    detail::cast9(observed_rel_in_m.data(), Ro);
    detail::mul_nt(Rj, Ri, P);
    detail::mul_tn(Ro, P, E);
    lie::so3_log(E, r);
    return true;
  }
};

}  // namespace iso::observation
