#pragma once
/// \file
/// `Fov`: the field-of-view model of Devernay and Faugeras (2001, "Straight lines have to be
/// straight"), COLMAP's FOV camera, on the normalised plane (x, y) = (X/Z, Y/Z) of a camera
/// looking along +z:
///   r = |(x, y)|,  r_d = atan(2 r tan(omega / 2)) / omega,  (x', y') = (r_d / r) (x, y)
/// and its closed-form inverse r = tan(omega r_d) / (2 tan(omega / 2)). omega [rad] is the field
/// of view of the ideal fisheye lens the model describes; omega -> 0 is the identity (pinhole).
/// Written with T(v) = tan(sqrt v) / sqrt v and A(s) = atan(sqrt s) / sqrt s (both even, analytic
/// at 0, evaluated by their Taylor series near 0 so that values and Jacobians stay exact and
/// Jet-differentiable at r = 0 and omega = 0):
///   distort:   (x', y') = T(omega^2 / 4) A(4 tan^2(omega / 2) r^2) (x, y)
///   undistort: (x, y)   = T(omega^2 r_d^2) / T(omega^2 / 4) (x', y')
/// Parameter omega [rad]. Direction: kExact (both directions closed form; the model distorts the
/// prediction). Domain: |omega| < pi (project); |omega| r_d < pi / 2 (unproject).
///
/// COLMAP (3.8 and later, `FOVCameraModel::Distortion`) evaluates, for omega^2 < 1e-4, the series
/// 1 - omega^2/12 + omega^2 r^2/3, which is the series of the undistortion factor; the distortion
/// factor's series is 1 + omega^2/12 - omega^2 r^2/3. For |omega| < 0.01 COLMAP's projection
/// therefore differs from this (exact) formula by up to 2 omega^2 |1/12 - r^2/3| relative.

#include <array>
#include <cmath>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::distortion {

struct Fov {
  static constexpr std::string_view kName = "fov";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 1;
  static constexpr std::array<std::string_view, 1> kParamNames{"omega"};
  static constexpr Direction kDirection = Direction::kExact;

  /// T(v) = tan(sqrt v) / sqrt v and dT/dv, v >= 0 (series for v < 1e-3, truncation < 1e-19).
  template <class T>
  static void tan_ratio(const T& v, T* f, T* df) {
    using std::sqrt;
    using std::tan;
    if (core::value_of(v) < 1e-3) {
      *f = T(1) + v * (T(1.0 / 3) + v * (T(2.0 / 15) + v * (T(17.0 / 315) + v * (T(62.0 / 2835) + v * T(1382.0 / 155925)))));
      *df = T(1.0 / 3) + v * (T(4.0 / 15) + v * (T(51.0 / 315) + v * (T(248.0 / 2835) + v * (T(6910.0 / 155925) +
                                                                                                 v * T(131064.0 / 6081075)))));
      return;
    }
    const T t = sqrt(v);
    const T tn = tan(t);
    *f = tn / t;
    *df = ((T(1) + tn * tn) * t - tn) / (T(2) * t * v);
  }
  /// A(s) = atan(sqrt s) / sqrt s and dA/ds, s >= 0 (series for s < 1e-3).
  template <class T>
  static void atan_ratio(const T& s, T* f, T* df) {
    using std::atan;
    using std::sqrt;
    if (core::value_of(s) < 1e-3) {
      *f = T(1) + s * (T(-1.0 / 3) + s * (T(1.0 / 5) + s * (T(-1.0 / 7) + s * (T(1.0 / 9) + s * T(-1.0 / 11)))));
      *df = T(-1.0 / 3) + s * (T(2.0 / 5) + s * (T(-3.0 / 7) + s * (T(4.0 / 9) + s * (T(-5.0 / 11) + s * T(6.0 / 13)))));
      return;
    }
    const T q = sqrt(s);
    *f = atan(q) / q;
    *df = (T(1) / (T(1) + s) - *f) / (T(2) * s);
  }

  /// ideal normalised (2) -> distorted normalised (2). d_out_d_in 2x2, d_out_d_params 2x1.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  core::Status project(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) const {
    using std::abs;
    using std::tan;
    const T& w = p[0];
    if (!(abs(core::value_of(w)) < core::kPi<double>)) {
      out[0] = in[0];
      out[1] = in[1];
      return detail::domain_error("fov", "field of view omega", core::value_of(w), "|omega| < pi");
    }
    const T r2 = in[0] * in[0] + in[1] * in[1];
    const T h = tan(w / T(2));
    const T u = w * w / T(4);
    T tu, dtu, as, das;
    tan_ratio(u, &tu, &dtu);
    const T s = T(4) * h * h * r2;
    atan_ratio(s, &as, &das);
    const T f = tu * as;
    out[0] = f * in[0];
    out[1] = f * in[1];
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_out_d_in != nullptr) {
        const T df_dr2 = tu * das * T(4) * h * h;
        d_out_d_in[0] = f + T(2) * df_dr2 * in[0] * in[0];
        d_out_d_in[1] = T(2) * df_dr2 * in[0] * in[1];
        d_out_d_in[2] = d_out_d_in[1];
        d_out_d_in[3] = f + T(2) * df_dr2 * in[1] * in[1];
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_out_d_params != nullptr) {
        const T df_dw = dtu * w / T(2) * as + tu * das * T(4) * h * (T(1) + h * h) * r2;
        d_out_d_params[0] = df_dw * in[0];
        d_out_d_params[1] = df_dw * in[1];
      }
    }
    return {};
  }

  /// distorted normalised (2) -> ideal normalised (2). d_in_d_out 2x2, d_in_d_params 2x1.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  core::Status unproject(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) const {
    using std::abs;
    using std::sqrt;
    const T& w = p[0];
    if (!(abs(core::value_of(w)) < core::kPi<double>)) {
      out[0] = in[0];
      out[1] = in[1];
      return detail::domain_error("fov", "field of view omega", core::value_of(w), "|omega| < pi");
    }
    const T q = in[0] * in[0] + in[1] * in[1];  // r_d^2
    const T v = w * w * q;
    if (!(core::value_of(v) < 0.25 * core::kPi<double> * core::kPi<double>)) {
      out[0] = in[0];
      out[1] = in[1];
      return detail::domain_error("fov", "omega times the distorted radius, |omega| r_d", std::sqrt(core::value_of(v)),
                                  "< pi/2");
    }
    const T u = w * w / T(4);
    T tu, dtu, tv, dtv;
    tan_ratio(u, &tu, &dtu);
    tan_ratio(v, &tv, &dtv);
    const T g = tv / tu;
    out[0] = g * in[0];
    out[1] = g * in[1];
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_out_d_in != nullptr) {
        const T dg_dq = w * w * dtv / tu;
        d_out_d_in[0] = g + T(2) * dg_dq * in[0] * in[0];
        d_out_d_in[1] = T(2) * dg_dq * in[0] * in[1];
        d_out_d_in[2] = d_out_d_in[1];
        d_out_d_in[3] = g + T(2) * dg_dq * in[1] * in[1];
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_out_d_params != nullptr) {
        const T dg_dw = (dtv * T(2) * w * q * tu - tv * dtu * w / T(2)) / (tu * tu);
        d_out_d_params[0] = dg_dw * in[0];
        d_out_d_params[1] = dg_dw * in[1];
      }
    }
    return {};
  }
};

}  // namespace iso::camera::distortion
