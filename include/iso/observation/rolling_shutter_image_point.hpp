#pragma once
/// \file
/// Rolling-shutter image point: the image point of `ImagePoint<Model>` (collinearity of any camera
/// model, in its image unit) seen by a sensor whose rows are exposed one after the other. The row
/// v of the measurement is exposed at t(v) = t_exposure + tau s, with the readout time tau of the
/// camera (s, one block per camera) and the row fraction s = (v - v_ref) / rows of the *measured*
/// row (v_ref: the row exposed at the time mark, the centre or the first row; given by the caller,
/// who knows the camera's rows). Over dt = tau s the pose moves with the linear velocity V^m (m/s,
/// mapping frame) and the angular rate omega^c (rad/s, camera axes c, right-multiplied):
///   X0(dt) = X0 + V dt,   R_c^m(dt) = R_c^m exp([omega dt]x),
///   r = Model.project(F N, params) - measured,   N = R_c^m(dt)^T (X - X0(dt)),
/// the same physics as the spatio-temporal models of the thesis (eqs 4.7.1-4.7.4) applied per row.
/// Using the measured row instead of the row the point is predicted on (an implicit equation) is an
/// error of second order: tau * (v_pred - v_meas) / rows, i.e. the readout time of a residual-sized
/// row offset (a 1 px residual on a 3000-row, 30 ms sensor: 10 us of motion).
///
/// Blocks, in order: X0 (3, m), w (SO3, m_from_c), X (3, m), camera parameters
/// (Block<kNumParams>), V (3, m/s, mapping frame), omega (3, rad/s, camera axes), tau (1, s).
/// Analytic Jacobians (`evaluate`), with J_n = d r / d N (the model's d_out_d_in times F) and
/// R' = R_c^m(dt), R_dt = exp([omega dt]x):
///   d r/d X = J_n R'^T,  d r/d X0 = -J_n R'^T,  d r/d V = -J_n R'^T dt,
///   d r/d w = J_n [N]x R_dt^T Jr(w),  d r/d omega = J_n [N]x Jr(omega dt) dt,
///   d r/d tau = s J_n (-R'^T V + [N]x Jr(omega dt) omega),  d r/d params = J_par.
/// With tau = 0 (or s = 0) the residual is that of `ImagePoint<Model>`. A point behind the camera
/// makes it not evaluable (returns false), as there.

#include <array>
#include <tuple>

#include "iso/camera/stage.hpp"
#include "iso/core/parameter_block.hpp"
#include "iso/lie/so3.hpp"

namespace iso::observation {

template <class Model>
struct RollingShutterImagePoint {
  static_assert(Model::kIn == 3 && Model::kOut == 2, "RollingShutterImagePoint needs a 3D -> 2D camera model");
  static_assert(camera::kHasAxes<Model>, "RollingShutterImagePoint: the camera model must declare its camera axes");
  static constexpr int kNumResiduals = 2;
  static constexpr int kNumParams = Model::kNumParams;
  static constexpr bool kFlip = Model::kAxes == camera::CameraAxes::kComputerVision;
  using Blocks = std::tuple<core::Block<3>, core::RotationBlock, core::Block<3>, core::Block<kNumParams>, core::Block<3>,
                            core::Block<3>, core::Block<1>>;

  Model model{};
  std::array<double, 2> measured{};  ///< in the model's output units
  double row_fraction = 0.0;         ///< s = (v - v_ref) / rows of the measured row (dimensionless)

  template <class T>
  bool operator()(const T* x0, const T* w, const T* point, const T* params, const T* velocity, const T* rate,
                  const T* readout, T* r) const {
    const T dt = readout[0] * T(row_fraction);
    const T d[3] = {point[0] - x0[0] - velocity[0] * dt, point[1] - x0[1] - velocity[1] * dt,
                    point[2] - x0[2] - velocity[2] * dt};
    const T wi[3] = {-w[0], -w[1], -w[2]};  // c(0)_from_m
    T n0[3];
    lie::so3_rotate(wi, d, n0);
    const T wdt[3] = {-rate[0] * dt, -rate[1] * dt, -rate[2] * dt};  // c(dt)_from_c(0)
    T n[3];
    lie::so3_rotate(wdt, n0, n);
    if constexpr (kFlip) {
      n[1] = -n[1];
      n[2] = -n[2];
    }
    T out[2];
    if (!model.project(n, params, out).ok()) return false;
    r[0] = out[0] - T(measured[0]);
    r[1] = out[1] - T(measured[1]);
    return true;
  }

  /// Residual and Jacobians (row-major, 2 x block size; any may be nullptr), see the file comment.
  bool evaluate(const double* x0, const double* w, const double* point, const double* params, const double* velocity,
                const double* rate, const double* readout, double* r, double* d_r_d_x0, double* d_r_d_w,
                double* d_r_d_point, double* d_r_d_params, double* d_r_d_velocity, double* d_r_d_rate,
                double* d_r_d_readout) const {
    const double dt = readout[0] * row_fraction;
    double R[9], Rdt[9];  // R_c^m and exp([omega dt]x), row-major
    lie::so3_exp(w, R);
    const double odt[3] = {rate[0] * dt, rate[1] * dt, rate[2] * dt};
    lie::so3_exp(odt, Rdt);
    double Rp[9];  // R' = R Rdt
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Rp[3 * i + j] = R[3 * i] * Rdt[j] + R[3 * i + 1] * Rdt[3 + j] + R[3 * i + 2] * Rdt[6 + j];
    const double d[3] = {point[0] - x0[0] - velocity[0] * dt, point[1] - x0[1] - velocity[1] * dt,
                         point[2] - x0[2] - velocity[2] * dt};
    double n[3];  // N = R'^T d
    for (int i = 0; i < 3; ++i) n[i] = Rp[i] * d[0] + Rp[3 + i] * d[1] + Rp[6 + i] * d[2];
    const double f1 = kFlip ? -1.0 : 1.0;
    const double nm[3] = {n[0], f1 * n[1], f1 * n[2]};
    double out[2] = {0, 0}, ji[6] = {0, 0, 0, 0, 0, 0};
    const bool want_geo = d_r_d_x0 != nullptr || d_r_d_w != nullptr || d_r_d_point != nullptr ||
                          d_r_d_velocity != nullptr || d_r_d_rate != nullptr || d_r_d_readout != nullptr;
    core::Status st;
    if (d_r_d_params != nullptr) {
      if constexpr (kNumParams > 0) st = model.project(nm, params, out, ji, d_r_d_params);
      else st = model.project(nm, params, out, ji);
    } else if (want_geo) {
      st = model.project(nm, params, out, ji);
    } else {
      st = model.project(nm, params, out);
    }
    if (!st.ok()) return false;
    r[0] = out[0] - measured[0];
    r[1] = out[1] - measured[1];
    if (!want_geo) return true;
    double jn[6];  // d r / d N = J_in F
    for (int i = 0; i < 2; ++i) {
      jn[3 * i] = ji[3 * i];
      jn[3 * i + 1] = f1 * ji[3 * i + 1];
      jn[3 * i + 2] = f1 * ji[3 * i + 2];
    }
    double jp[6];  // J_n R'^T: (R'^T)_{kj} = R'_{jk}
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) jp[3 * i + j] = jn[3 * i] * Rp[3 * j] + jn[3 * i + 1] * Rp[3 * j + 1] + jn[3 * i + 2] * Rp[3 * j + 2];
    for (int k = 0; k < 6; ++k) {
      if (d_r_d_point != nullptr) d_r_d_point[k] = jp[k];
      if (d_r_d_x0 != nullptr) d_r_d_x0[k] = -jp[k];
      if (d_r_d_velocity != nullptr) d_r_d_velocity[k] = -jp[k] * dt;
    }
    // J_n [N]x: the right perturbation of R' (N(e) = N + [N]x e)
    const double sk[9] = {0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0};
    double je[6];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) je[3 * i + j] = jn[3 * i] * sk[j] + jn[3 * i + 1] * sk[3 + j] + jn[3 * i + 2] * sk[6 + j];
    if (d_r_d_w != nullptr) {  // je Rdt^T Jr(w)
      double jr[9], m[9];
      lie::so3_right_jacobian(w, jr);
      for (int i = 0; i < 3; ++i)  // m = Rdt^T Jr(w)
        for (int j = 0; j < 3; ++j) m[3 * i + j] = Rdt[i] * jr[j] + Rdt[3 + i] * jr[3 + j] + Rdt[6 + i] * jr[6 + j];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) d_r_d_w[3 * i + j] = je[3 * i] * m[j] + je[3 * i + 1] * m[3 + j] + je[3 * i + 2] * m[6 + j];
    }
    if (d_r_d_rate != nullptr || d_r_d_readout != nullptr) {
      double jr[9];  // Jr(omega dt)
      lie::so3_right_jacobian(odt, jr);
      double jej[6];  // je Jr(omega dt)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) jej[3 * i + j] = je[3 * i] * jr[j] + je[3 * i + 1] * jr[3 + j] + je[3 * i + 2] * jr[6 + j];
      if (d_r_d_rate != nullptr)
        for (int k = 0; k < 6; ++k) d_r_d_rate[k] = jej[k] * dt;
      if (d_r_d_readout != nullptr)
        for (int i = 0; i < 2; ++i) {
          double v = 0;
          for (int j = 0; j < 3; ++j) v += -jp[3 * i + j] * velocity[j] + jej[3 * i + j] * rate[j];
          d_r_d_readout[i] = row_fraction * v;
        }
    }
    return true;
  }
};

}  // namespace iso::observation
