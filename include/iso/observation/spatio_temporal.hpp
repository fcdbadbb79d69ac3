#pragma once
/// \file
/// Spatio-temporal aerial control (thesis §4.7-4.8): position and attitude observations registered at
/// the time mark t_mark, while the camera exposed at t_exposure = t_mark + dt (iso's delay convention,
/// `trajectory.hpp`: dt = t_exposure - t_mark, one definition for every model).
///
/// Position (eq 4.7.1): the antenna moves with velocity V^m, so at the mark it was where it will be
/// dt earlier: X_gnss^m(t_mark) + v = X0^m + R_c^m A^c + S^m - V^m dt.
/// Attitude (eqs 4.7.2-4.7.4, rotation form): with body rates omega (R_dot = R [omega]x),
/// R_b^m(t_mark) = R_c^m R_b^c exp(-[omega] dt). The thesis' first-order form R + R_dot dt is the
/// linearisation of this; the rotation form stays exact for any |omega dt|.
/// V^m and omega are parameter blocks with their own observations (`VelocityObservation`,
/// `AngularRateObservation` in prior.hpp), the Gauss-Markov form of the thesis' (V + v_V) dt.
/// Relative versions (eqs 4.8.1-4.8.2) difference two events of a strip.

#include <array>
#include <tuple>

#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"
#include "iso/observation/detail/rot.hpp"

namespace iso::observation {

/// Eq 4.7.1. Blocks: X0 (3), w = m_from_c (SO3), A^c (3), S^m (3), V^m (3), dt (1).
/// Residual (3, m) = X0 + R A + S - V dt - X_gnss(t_mark).
struct SpatioTemporalPosition {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<3>, core::Block<3>,
                            core::Block<1>>;
  std::array<double, 3> observed_in_m{};  ///< X_gnss^m interpolated at the registered time mark

  template <class T>
  bool operator()(const T* x0, const T* w, const T* lever, const T* shift, const T* velocity, const T* dt,
                  T* r) const {
    T ra[3];
    lie::so3_rotate(w, lever, ra);
    for (int i = 0; i < 3; ++i) r[i] = x0[i] + ra[i] + shift[i] - velocity[i] * dt[0] - T(observed_in_m[i]);
    return true;
  }
};

/// Eqs 4.7.2-4.7.4. Blocks: w = m_from_c (SO3), boresight c_from_b (SO3), omega_b (3, rad/s), dt (1).
/// Residual (3, rad) = log(R_obs^T R_c^m R_b^c exp(-[omega] dt)), in the body frame.
struct SpatioTemporalAttitude {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::RotationBlock, core::RotationBlock, core::Block<3>, core::Block<1>>;
  std::array<double, 9> observed_m_from_b{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R_b^m at the time mark

  template <class T>
  bool operator()(const T* w, const T* boresight, const T* omega, const T* dt, T* r) const {
    T Rc[9], Rb[9], Rd[9], Ro[9], P[9], E[9];
    const T back[3] = {-omega[0] * dt[0], -omega[1] * dt[0], -omega[2] * dt[0]};
    lie::so3_exp(w, Rc);
    lie::so3_exp(boresight, Rb);
    lie::so3_exp(back, Rd);
    detail::cast9(observed_m_from_b.data(), Ro);
    detail::mul(Rc, Rb, P);
    detail::mul(P, Rd, P);
    detail::mul_tn(Ro, P, E);
    lie::so3_log(E, r);
    return true;
  }
};

/// Eq 4.8.1 (relative spatio-temporal position). Blocks: X0_i, w_i, X0_j, w_j, A^c, V_i, V_j, dt.
/// Residual = [X0_j + R_j A - V_j dt] - [X0_i + R_i A - V_i dt] - (X_gnss(t_j) - X_gnss(t_i)).
struct RelativeSpatioTemporalPosition {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::RotationBlock, core::Block<3>,
                            core::Block<3>, core::Block<3>, core::Block<1>>;
  std::array<double, 3> observed_delta_in_m{};

  template <class T>
  bool operator()(const T* x0_i, const T* w_i, const T* x0_j, const T* w_j, const T* lever, const T* v_i,
                  const T* v_j, const T* dt, T* r) const {
    T ai[3], aj[3];
    lie::so3_rotate(w_i, lever, ai);
    lie::so3_rotate(w_j, lever, aj);
    for (int k = 0; k < 3; ++k)
      r[k] = (x0_j[k] + aj[k] - v_j[k] * dt[0]) - (x0_i[k] + ai[k] - v_i[k] * dt[0]) - T(observed_delta_in_m[k]);
    return true;
  }
};

/// Eq 4.8.2 (relative spatio-temporal attitude). Blocks: w_i, w_j, boresight, omega_i, omega_j, dt.
/// Observed R_rel = R_b^m(t_mark,j) R_b^m(t_mark,i)^T; predicted
/// R_c^m(j) B exp(-[omega_j] dt) exp([omega_i] dt) B^T R_c^m(i)^T (B = R_b^c: it cancels only for dt = 0).
/// Residual (3, rad) = log(R_obs^T R_pred), mapping frame.
struct RelativeSpatioTemporalAttitude {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::RotationBlock, core::RotationBlock, core::RotationBlock, core::Block<3>,
                            core::Block<3>, core::Block<1>>;
  std::array<double, 9> observed_rel_in_m{1, 0, 0, 0, 1, 0, 0, 0, 1};

  template <class T>
  bool operator()(const T* w_i, const T* w_j, const T* boresight, const T* omega_i, const T* omega_j, const T* dt,
                  T* r) const {
    T Ri[9], Rj[9], B[9], Di[9], Dj[9], Ro[9], P[9], E[9];
    const T bj[3] = {-omega_j[0] * dt[0], -omega_j[1] * dt[0], -omega_j[2] * dt[0]};
    const T bi[3] = {-omega_i[0] * dt[0], -omega_i[1] * dt[0], -omega_i[2] * dt[0]};
    lie::so3_exp(w_i, Ri);
    lie::so3_exp(w_j, Rj);
    lie::so3_exp(boresight, B);
    lie::so3_exp(bj, Dj);
    lie::so3_exp(bi, Di);
    detail::cast9(observed_rel_in_m.data(), Ro);
    // mapping_from_body at the marks: j: Rj B Dj ; i: Ri B Di
    T Mj[9], Mi[9];
    detail::mul(Rj, B, Mj);
    detail::mul(Mj, Dj, Mj);
    detail::mul(Ri, B, Mi);
    detail::mul(Mi, Di, Mi);
    detail::mul_nt(Mj, Mi, P);
    detail::mul_tn(Ro, P, E);
    lie::so3_log(E, r);
    return true;
  }
};

}  // namespace iso::observation
