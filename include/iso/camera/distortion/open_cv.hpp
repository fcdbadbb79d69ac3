#pragma once
/// \file
/// `OpenCv`: OpenCV's radial-tangential model with the rational radial terms and the thin prism
/// (cv::projectPoints / cv::undistortPoints without the tilt tauX, tauY), on the normalised plane
/// (x, y) = (X/Z, Y/Z), camera looking along +z:
///   r^2 = x^2 + y^2,  rad = (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6)
///   x' = x rad + 2 p1 x y + p2 (r^2 + 2 x^2) + s1 r^2 + s2 r^4
///   y' = y rad + p1 (r^2 + 2 y^2) + 2 p2 x y + s3 r^2 + s4 r^4
/// Parameters in OpenCV's distCoeffs order: (k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4); the
/// coefficients mean exactly what they mean in OpenCV (checked against cv::projectPoints).
/// Direction: DISTORTS THE PREDICTION (`project` closed form, `unproject` by Newton).
/// Domain: denominator > 0; inverse inside the fold of the profile (det of the Jacobian > 0).

#include <array>
#include <string_view>

#include "iso/camera/detail/distortion_2d.hpp"
#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::distortion {

struct OpenCv : detail::Distortion2D<OpenCv, 12> {
  static constexpr std::string_view kName = "opencv";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 12;
  static constexpr std::array<std::string_view, 12> kParamNames{"k1", "k2", "p1", "p2", "k3", "k4",
                                                                "k5", "k6", "s1", "s2", "s3", "s4"};
  static constexpr Direction kDirection = Direction::kDistortsPrediction;

  /// ideal normalised (2) -> distorted normalised (2). d_out_d_in 2x2, d_out_d_params 2x12.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status closed_form(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) {
    const T& x = in[0];
    const T& y = in[1];
    const T &k1 = p[0], &k2 = p[1], &p1 = p[2], &p2 = p[3], &k3 = p[4], &k4 = p[5], &k5 = p[6], &k6 = p[7];
    const T &s1 = p[8], &s2 = p[9], &s3 = p[10], &s4 = p[11];
    const T r2 = x * x + y * y;
    const T r4 = r2 * r2, r6 = r4 * r2;
    const T num = T(1) + r2 * (k1 + r2 * (k2 + r2 * k3));
    const T den = T(1) + r2 * (k4 + r2 * (k5 + r2 * k6));
    const T iden = T(1) / den;
    const T rad = num * iden;
    const T xy = x * y;
    out[0] = x * rad + T(2) * p1 * xy + p2 * (r2 + T(2) * x * x) + r2 * (s1 + s2 * r2);
    out[1] = y * rad + p1 * (r2 + T(2) * y * y) + T(2) * p2 * xy + r2 * (s3 + s4 * r2);
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_out_d_in != nullptr) {
        const T dnum = k1 + r2 * (T(2) * k2 + T(3) * k3 * r2);
        const T dden = k4 + r2 * (T(2) * k5 + T(3) * k6 * r2);
        const T drad = T(2) * (dnum - rad * dden) * iden;  // 2 d rad / d r2
        const T tx = T(2) * (s1 + T(2) * s2 * r2), ty = T(2) * (s3 + T(2) * s4 * r2);
        d_out_d_in[0] = rad + drad * x * x + T(2) * p1 * y + T(6) * p2 * x + tx * x;
        d_out_d_in[1] = drad * xy + T(2) * p1 * x + T(2) * p2 * y + tx * y;
        d_out_d_in[2] = drad * xy + T(2) * p1 * x + T(2) * p2 * y + ty * x;
        d_out_d_in[3] = rad + drad * y * y + T(6) * p1 * y + T(2) * p2 * x + ty * y;
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_out_d_params != nullptr) {
        T* jx = d_out_d_params;
        T* jy = d_out_d_params + 12;
        const T xi = x * iden, yi = y * iden, xr = x * rad * iden, yr = y * rad * iden;
        jx[0] = xi * r2; jx[1] = xi * r4; jx[2] = T(2) * xy; jx[3] = r2 + T(2) * x * x; jx[4] = xi * r6;
        jx[5] = -xr * r2; jx[6] = -xr * r4; jx[7] = -xr * r6; jx[8] = r2; jx[9] = r4; jx[10] = T(0); jx[11] = T(0);
        jy[0] = yi * r2; jy[1] = yi * r4; jy[2] = r2 + T(2) * y * y; jy[3] = T(2) * xy; jy[4] = yi * r6;
        jy[5] = -yr * r2; jy[6] = -yr * r4; jy[7] = -yr * r6; jy[8] = T(0); jy[9] = T(0); jy[10] = r2; jy[11] = r4;
      }
    }
    if (!(core::value_of(den) > 0))
      return detail::domain_error("opencv", "rational denominator 1 + k4 r^2 + k5 r^4 + k6 r^6", core::value_of(den), "> 0");
    return {};
  }
};

}  // namespace iso::camera::distortion
