#pragma once
/// \file
/// Weighted direct observations of parameters ("priors", pseudo-observations): ground control point
/// coordinates (§4.4), a-priori camera IO, lever-arm, GNSS shift, delay dt, velocity and angular rate
/// (the observed V and omega of eqs 4.7.1-4.7.4 enter as parameters with these observations, the
/// Gauss-Markov form of the errors-in-variables model), and rotations (boresight prior).
///
/// Residuals are unweighted (SI units, radians); the caller whitens them with the observation's
/// covariance (e.g. `solve::Whitened`). Sign convention everywhere in this module:
/// residual = prediction - observation (= -v of the thesis' l + v = f(x)).

#include <array>
#include <tuple>

#include "iso/core/parameter_block.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"

namespace iso::observation {

/// x_obs + v = x for an N-vector block: residual r = x - x_obs (N). Jacobian dr/dx = I.
template <int N>
struct EuclideanPrior {
  static constexpr int kNumResiduals = N;
  using Blocks = std::tuple<core::Block<N>>;
  std::array<double, N> observed{};

  template <class T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < N; ++i) r[i] = x[i] - T(observed[i]);
    return true;
  }
  bool evaluate(const double* x, double* r, double* d_r_d_x) const {
    for (int i = 0; i < N; ++i) r[i] = x[i] - observed[i];
    if (d_r_d_x != nullptr)
      for (int i = 0; i < N * N; ++i) d_r_d_x[i] = (i % (N + 1) == 0) ? 1.0 : 0.0;
    return true;
  }
};

/// One coordinate of an N-vector block observed: r = x[index] - observed (1), e.g. the a-priori value
/// of a single IO parameter (c, x0, y0, K1, ... of the thesis camera, §6.3) in self-calibration.
/// Jacobian dr/dx = e_index^T. An index outside [0, N) is not evaluable (returns false; its
/// why_not_evaluable names the index).
template <int N>
struct ComponentPrior {
  static constexpr int kNumResiduals = 1;
  using Blocks = std::tuple<core::Block<N>>;
  int index = 0;
  double observed = 0.0;

  template <class T>
  bool operator()(const T* x, T* r) const {
    if (index < 0 || index >= N) return false;
    r[0] = x[index] - T(observed);
    return true;
  }
  bool evaluate(const double* x, double* r, double* d_r_d_x) const {
    if (index < 0 || index >= N) return false;
    r[0] = x[index] - observed;
    if (d_r_d_x != nullptr)
      for (int i = 0; i < N; ++i) d_r_d_x[i] = i == index ? 1.0 : 0.0;
    return true;
  }
  /// invalid_argument for an index outside [0, N); ok otherwise (solve/observation.hpp). Cold.
  core::Status why_not_evaluable(const double* const* /*parameters*/) const {
    if (index < 0 || index >= N)
      return core::Status::invalid_argument("ComponentPrior: component index " + core::to_text(index) +
                                            " outside [0, " + core::to_text(N) + ") of its block");
    return {};
  }
};

/// Ground control point: observed object-point coordinates X^m (m); residual = X - X_obs (3).
using GroundControlPoint = EuclideanPrior<3>;
/// Observed velocity V^m (m/s) of a camera event; residual = V - V_obs.
using VelocityObservation = EuclideanPrior<3>;
/// Observed body angular rate omega_mb^b (rad/s); residual = omega - omega_obs.
using AngularRateObservation = EuclideanPrior<3>;
/// Observed (a-priori) synchronisation delay dt (s).
using DelayPrior = EuclideanPrior<1>;

/// Observed rotation R_obs (angle-axis w_obs) of an SO(3) block w: residual = log(R_obs^T R(w)) (3,
/// rad, in the block's local frame: a right perturbation, consistent with the kSO3 manifold).
struct RotationPrior {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<core::RotationBlock>;
  std::array<double, 3> observed_angle_axis{};

  template <class T>
  bool operator()(const T* w, T* r) const {
    const T wo[3] = {T(observed_angle_axis[0]), T(observed_angle_axis[1]), T(observed_angle_axis[2])};
    lie::so3_minus(w, wo, r);
    return true;
  }
};

}  // namespace iso::observation
