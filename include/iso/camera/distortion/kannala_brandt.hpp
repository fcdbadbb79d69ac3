#pragma once
/// \file
/// `KannalaBrandt`: the Kannala-Brandt (2006) radial fisheye polynomial, as in OpenCV's cv::fisheye,
/// acting on the equidistant plane (a, b) = theta (X, Y)/rho of projection::Equidistant:
///   theta = |(a, b)|,  theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8)
///   (a', b') = (theta_d / theta) (a, b)
/// Parameters k1..k4 [-] (angles in radians). Direction: DISTORTS THE PREDICTION (`project` closed
/// form, `unproject` by Newton). Inverse domain: theta inside the monotonic part of theta_d(theta).

#include <array>
#include <string_view>

#include "iso/camera/detail/distortion_2d.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::distortion {

struct KannalaBrandt : detail::Distortion2D<KannalaBrandt, 4> {
  static constexpr std::string_view kName = "kannala_brandt";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 4;
  static constexpr std::array<std::string_view, 4> kParamNames{"k1", "k2", "k3", "k4"};
  static constexpr Direction kDirection = Direction::kDistortsPrediction;

  /// equidistant plane (2) -> distorted (2). d_out_d_in 2x2, d_out_d_params 2x4.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status closed_form(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) {
    const T& a = in[0];
    const T& b = in[1];
    const T t = a * a + b * b;  // theta^2
    const T t2 = t * t;
    const T g = T(1) + t * (p[0] + t * (p[1] + t * (p[2] + t * p[3])));
    out[0] = g * a;
    out[1] = g * b;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_out_d_in != nullptr) {
        const T dg2 = T(2) * (p[0] + t * (T(2) * p[1] + t * (T(3) * p[2] + T(4) * t * p[3])));  // 2 dg/dt
        d_out_d_in[0] = g + dg2 * a * a;
        d_out_d_in[1] = dg2 * a * b;
        d_out_d_in[2] = dg2 * a * b;
        d_out_d_in[3] = g + dg2 * b * b;
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_out_d_params != nullptr) {
        const T pw[4] = {t, t2, t2 * t, t2 * t2};
        for (int i = 0; i < 4; ++i) {
          d_out_d_params[i] = a * pw[i];
          d_out_d_params[4 + i] = b * pw[i];
        }
      }
    }
    return {};
  }
};

}  // namespace iso::camera::distortion
