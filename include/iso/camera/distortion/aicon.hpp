#pragma once
/// \file
/// `Aicon`: the distortion model of AICON 3D Studio (radial A1..A3 with a second zero crossing r0,
/// decentering B1 B2, affinity/shear C1 C2), on REDUCED IDEAL image coordinates x, y = -c N_x/N_z,
/// -c N_y/N_z [mm] (the output of projection::PrincipalDistance), r^2 = x^2 + y^2:
///   dr = A1 (r^2 - r0^2) + A2 (r^4 - r0^4) + A3 (r^6 - r0^6)
///   x' = x + x dr + B1 (r^2 + 2 x^2) + 2 B2 x y + C1 x + C2 y
///   y' = y + y dr + B2 (r^2 + 2 y^2) + 2 B1 x y
/// and the measured image coordinate is x' + xh, y' + yh (intrinsics::PrincipalPoint).
/// Direction: DISTORTS THE PREDICTION (`project` closed form; `unproject` by Newton). The direction
/// and the formula were verified on the AICON network of ../shared/data/jaicov_aicon_closerange:
/// at AICON's adjusted values, x' + xh - x_measured reproduces the residuals AICON wrote to the .phc
/// file to 2e-6 mm rms (correcting the measurement instead misses them by 3e-4 mm rms); see docs/aicon.md.
/// Parameters (in order): A1 [mm^-2], A2 [mm^-4], A3 [mm^-6], B1, B2 [mm^-1], C1, C2 [-], R0 [mm].
/// R0 is a constant of the AICON camera file (it only re-parameterises c and A_i): hold it fixed in
/// an adjustment (it is perfectly correlated with c); its Jacobian column is provided for completeness.
/// Domain: any (x, y); the Newton inverse needs det(d out / d in) > 0 (inside the fold).

#include <array>
#include <string_view>

#include "iso/camera/detail/distortion_2d.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::distortion {

struct Aicon : detail::Distortion2D<Aicon, 8> {
  static constexpr std::string_view kName = "aicon";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 8;
  static constexpr std::array<std::string_view, kNumParams> kParamNames{"A1", "A2", "A3", "B1", "B2", "C1", "C2", "R0"};
  static constexpr Direction kDirection = Direction::kDistortsPrediction;

  /// ideal reduced (2) -> distorted reduced (2). d_out_d_in 2x2, d_out_d_params 2x8 (row-major).
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status closed_form(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) {
    const T& x = in[0];
    const T& y = in[1];
    const T& a1 = p[0];
    const T& a2 = p[1];
    const T& a3 = p[2];
    const T& b1 = p[3];
    const T& b2 = p[4];
    const T& c1 = p[5];
    const T& c2 = p[6];
    const T& r0 = p[7];
    const T r2 = x * x + y * y;
    const T r4 = r2 * r2;
    const T r6 = r4 * r2;
    const T s2 = r0 * r0;
    const T s4 = s2 * s2;
    const T s6 = s4 * s2;
    const T dr = a1 * (r2 - s2) + a2 * (r4 - s4) + a3 * (r6 - s6);
    const T xy2 = T(2) * x * y;
    out[0] = x + x * dr + b1 * (r2 + T(2) * x * x) + b2 * xy2 + c1 * x + c2 * y;
    out[1] = y + y * dr + b2 * (r2 + T(2) * y * y) + b1 * xy2;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_out_d_in != nullptr) {
        const T lp2 = T(2) * (a1 + T(2) * a2 * r2 + T(3) * a3 * r4);  // 2 d(dr)/d(r^2)
        d_out_d_in[0] = T(1) + dr + lp2 * x * x + T(6) * b1 * x + T(2) * b2 * y + c1;
        d_out_d_in[1] = lp2 * x * y + T(2) * b1 * y + T(2) * b2 * x + c2;
        d_out_d_in[2] = lp2 * x * y + T(2) * b2 * x + T(2) * b1 * y;
        d_out_d_in[3] = T(1) + dr + lp2 * y * y + T(6) * b2 * y + T(2) * b1 * x;
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_out_d_params != nullptr) {
        T* jx = d_out_d_params;
        T* jy = d_out_d_params + kNumParams;
        const T e1 = r2 - s2, e2 = r4 - s4, e3 = r6 - s6;
        const T ddr_dr0 = -(T(2) * a1 * r0 + T(4) * a2 * s2 * r0 + T(6) * a3 * s4 * r0);
        jx[0] = x * e1; jx[1] = x * e2; jx[2] = x * e3;
        jy[0] = y * e1; jy[1] = y * e2; jy[2] = y * e3;
        jx[3] = r2 + T(2) * x * x; jx[4] = xy2;
        jy[3] = xy2;               jy[4] = r2 + T(2) * y * y;
        jx[5] = x; jx[6] = y;
        jy[5] = T(0); jy[6] = T(0);
        jx[7] = x * ddr_dr0;
        jy[7] = y * ddr_dr0;
      }
    }
    return {};
  }
};

}  // namespace iso::camera::distortion
