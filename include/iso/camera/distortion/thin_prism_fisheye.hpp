#pragma once
/// \file
/// `ThinPrismFisheye`: COLMAP's THIN_PRISM_FISHEYE distortion (radial, tangential and thin prism
/// terms after Weng et al., TPAMI 1992) acting on the equidistant plane (a, b) = theta (X, Y)/rho of
/// projection::Equidistant (theta = incidence angle, rad):
///   t = a^2 + b^2 (= theta^2),  g = 1 + k1 t + k2 t^2 + k3 t^3 + k4 t^4
///   a' = g a + 2 p1 a b + p2 (t + 2 a^2) + sx1 t
///   b' = g b + 2 p2 a b + p1 (t + 2 b^2) + sy1 t
/// Parameters in COLMAP's order (k1, k2, p1, p2, k3, k4, sx1, sy1), all dimensionless (angles in
/// radians). With p1 = p2 = sx1 = sy1 = 0 it is distortion::KannalaBrandt. Direction: DISTORTS THE
/// PREDICTION (`project` closed form, `unproject` by Newton). Inverse domain: inside the fold of
/// the map (det of its Jacobian > 0).

#include <array>
#include <string_view>

#include "iso/camera/detail/distortion_2d.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::distortion {

struct ThinPrismFisheye : detail::Distortion2D<ThinPrismFisheye, 8> {
  static constexpr std::string_view kName = "thin_prism_fisheye";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 8;
  static constexpr std::array<std::string_view, 8> kParamNames{"k1", "k2", "p1", "p2", "k3", "k4", "sx1", "sy1"};
  static constexpr Direction kDirection = Direction::kDistortsPrediction;

  /// equidistant plane (2) -> distorted (2). d_out_d_in 2x2, d_out_d_params 2x8.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status closed_form(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) {
    const T& a = in[0];
    const T& b = in[1];
    const T &k1 = p[0], &k2 = p[1], &p1 = p[2], &p2 = p[3], &k3 = p[4], &k4 = p[5], &sx = p[6], &sy = p[7];
    const T t = a * a + b * b;
    const T g = T(1) + t * (k1 + t * (k2 + t * (k3 + t * k4)));
    const T ab = a * b;
    out[0] = g * a + T(2) * p1 * ab + p2 * (t + T(2) * a * a) + sx * t;
    out[1] = g * b + T(2) * p2 * ab + p1 * (t + T(2) * b * b) + sy * t;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_out_d_in != nullptr) {
        const T dg2 = T(2) * (k1 + t * (T(2) * k2 + t * (T(3) * k3 + T(4) * t * k4)));  // 2 dg/dt
        d_out_d_in[0] = g + dg2 * a * a + T(2) * p1 * b + T(6) * p2 * a + T(2) * sx * a;
        d_out_d_in[1] = dg2 * ab + T(2) * p1 * a + T(2) * p2 * b + T(2) * sx * b;
        d_out_d_in[2] = dg2 * ab + T(2) * p2 * b + T(2) * p1 * a + T(2) * sy * a;
        d_out_d_in[3] = g + dg2 * b * b + T(2) * p2 * a + T(6) * p1 * b + T(2) * sy * b;
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_out_d_params != nullptr) {
        T* jx = d_out_d_params;
        T* jy = d_out_d_params + 8;
        const T t2 = t * t, t3 = t2 * t, t4 = t2 * t2;
        jx[0] = a * t; jx[1] = a * t2; jx[2] = T(2) * ab; jx[3] = t + T(2) * a * a;
        jx[4] = a * t3; jx[5] = a * t4; jx[6] = t; jx[7] = T(0);
        jy[0] = b * t; jy[1] = b * t2; jy[2] = t + T(2) * b * b; jy[3] = T(2) * ab;
        jy[4] = b * t3; jy[5] = b * t4; jy[6] = T(0); jy[7] = t;
      }
    }
    return {};
  }
};

}  // namespace iso::camera::distortion
