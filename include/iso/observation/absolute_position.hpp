#pragma once
/// \file
/// Absolute aerial position control, thesis eq 4.5.1, with lever-arm and optional GNSS bias:
///   X_gnss^m + v = X0^m + R_c^m A^c + S^m [+ D^m (t - t_ref)]
/// X0^m projection centre (m), R_c^m = R(w) camera attitude (angle-axis block, m_from_c), A^c the
/// lever-arm from the projection centre to the antenna phase centre (or IMU centre when the GNSS/IMU
/// solution is given there) in the camera frame (m), S^m a GNSS shift and D^m a drift (m/s) per strip,
/// t - t_ref the time since the strip's reference epoch (s).
/// Residual (3, m) = prediction - X_gnss. Analytic Jacobians (row-major 3 x block size):
///   d/dX0 = I, d/dw = -R [A]x Jr(w), d/dA = R, d/dS = I, d/dD = (t - t_ref) I.

#include <array>
#include <tuple>

#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"

namespace iso::observation {

/// GNSS bias model of the absolute position observation.
enum class GnssBias { kNone, kShift, kShiftDrift };

template <GnssBias kBias>
struct AbsolutePositionBlocks;
template <>
struct AbsolutePositionBlocks<GnssBias::kNone> {
  using type = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>>;
};
template <>
struct AbsolutePositionBlocks<GnssBias::kShift> {
  using type = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<3>>;
};
template <>
struct AbsolutePositionBlocks<GnssBias::kShiftDrift> {
  using type = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<3>, core::Block<3>>;
};

/// Blocks, in order: X0 (3), w = m_from_c (SO3), A^c (3) [, S^m (3) [, D^m (3)]].
template <GnssBias kBias = GnssBias::kNone>
struct AbsolutePosition {
  static constexpr int kNumResiduals = 3;
  using Blocks = typename AbsolutePositionBlocks<kBias>::type;

  std::array<double, 3> observed_in_m{};  ///< X_gnss^m (m), GNSS/IMU position at the camera event
  double time_since_reference_s = 0.0;     ///< t - t_ref for the drift (kShiftDrift only)

  template <class T>
  bool predict(const T* x0, const T* w, const T* lever, const T* shift, const T* drift, T* r) const {
    T ra[3];
    lie::so3_rotate(w, lever, ra);
    for (int i = 0; i < 3; ++i) {
      r[i] = x0[i] + ra[i] - T(observed_in_m[i]);
      if (shift != nullptr) r[i] += shift[i];
      if (drift != nullptr) r[i] += drift[i] * T(time_since_reference_s);
    }
    return true;
  }

  template <class T, GnssBias B = kBias, std::enable_if_t<B == GnssBias::kNone, int> = 0>
  bool operator()(const T* x0, const T* w, const T* lever, T* r) const {
    return predict<T>(x0, w, lever, nullptr, nullptr, r);
  }
  template <class T, GnssBias B = kBias, std::enable_if_t<B == GnssBias::kShift, int> = 0>
  bool operator()(const T* x0, const T* w, const T* lever, const T* shift, T* r) const {
    return predict<T>(x0, w, lever, shift, nullptr, r);
  }
  template <class T, GnssBias B = kBias, std::enable_if_t<B == GnssBias::kShiftDrift, int> = 0>
  bool operator()(const T* x0, const T* w, const T* lever, const T* shift, const T* drift, T* r) const {
    return predict<T>(x0, w, lever, shift, drift, r);
  }

  /// Analytic residual and Jacobians (any pointer may be nullptr).
  bool evaluate_all(const double* x0, const double* w, const double* lever, const double* shift, const double* drift,
                    double* r, double* d_r_d_x0, double* d_r_d_w, double* d_r_d_lever, double* d_r_d_shift,
                    double* d_r_d_drift) const {
    double ra[3];
    lie::so3_rotate(w, lever, ra, d_r_d_w, d_r_d_lever);
    for (int i = 0; i < 3; ++i) {
      r[i] = x0[i] + ra[i] - observed_in_m[i];
      if (shift != nullptr) r[i] += shift[i];
      if (drift != nullptr) r[i] += drift[i] * time_since_reference_s;
    }
    for (int k = 0; k < 9; ++k) {
      const double id = (k % 4 == 0) ? 1.0 : 0.0;
      if (d_r_d_x0 != nullptr) d_r_d_x0[k] = id;
      if (d_r_d_shift != nullptr) d_r_d_shift[k] = id;
      if (d_r_d_drift != nullptr) d_r_d_drift[k] = id * time_since_reference_s;
    }
    return true;
  }
  template <GnssBias B = kBias, std::enable_if_t<B == GnssBias::kNone, int> = 0>
  bool evaluate(const double* x0, const double* w, const double* lever, double* r, double* j0, double* j1,
                double* j2) const {
    return evaluate_all(x0, w, lever, nullptr, nullptr, r, j0, j1, j2, nullptr, nullptr);
  }
  template <GnssBias B = kBias, std::enable_if_t<B == GnssBias::kShift, int> = 0>
  bool evaluate(const double* x0, const double* w, const double* lever, const double* s, double* r, double* j0,
                double* j1, double* j2, double* j3) const {
    return evaluate_all(x0, w, lever, s, nullptr, r, j0, j1, j2, j3, nullptr);
  }
  template <GnssBias B = kBias, std::enable_if_t<B == GnssBias::kShiftDrift, int> = 0>
  bool evaluate(const double* x0, const double* w, const double* lever, const double* s, const double* d, double* r,
                double* j0, double* j1, double* j2, double* j3, double* j4) const {
    return evaluate_all(x0, w, lever, s, d, r, j0, j1, j2, j3, j4);
  }
};

}  // namespace iso::observation
