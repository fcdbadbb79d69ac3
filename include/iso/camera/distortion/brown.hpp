#pragma once
/// \file
/// `Brown`: the thesis' Brown model (Rehak 2017, eqs 4.3.1-4.3.3) on reduced image coordinates
/// xb = x - x0, yb = y - y0 [mm, y up], r^2 = xb^2 + yb^2, exactly as written there:
///   dx = xb (K1 r^2 + K2 r^4 + K3 r^6) + P2 (r^2 + 2 xb^2) + 2 P1 xb yb  [+ B1 xb + B2 yb]
///   dy = yb (K1 r^2 + K2 r^4 + K3 r^6) + P1 (r^2 + 2 yb^2) + 2 P2 xb yb
/// (P1/P2 placed as in OpenCV, here in mm; optional affinity/shear B1, B2 with `Brown<true>`).
///
/// Direction: it CORRECTS THE MEASUREMENT. In eq 4.2.1, x + v = x0 - c N_x/N_z + dx with dx evaluated
/// at the reduced measured coordinates, so the ideal (collinear) reduced coordinates are
///   ideal = measured - delta(measured)                                     (`unproject`, closed form)
/// and the prediction of a measurement needs the inverse (`project`, Newton iteration).
/// An observation of the thesis type should therefore use `unproject` on the measurement:
/// residual = PrincipalDistance(N) - Brown::unproject(x_meas - x0) equals eq 4.2.1's v; its
/// parameter Jacobian is minus B.11/B.12.
/// Parameters: K1 [mm^-2], K2 [mm^-4], K3 [mm^-6], P1, P2 [mm^-1], B1, B2 [-].
/// Inverse domain: inside the fold of the radial profile (det of the correction Jacobian > 0); the
/// Newton iteration reports not_converged / out_of_domain otherwise.

#include <array>
#include <string_view>

#include "iso/camera/detail/brown_family.hpp"
#include "iso/camera/detail/distortion_2d.hpp"
#include "iso/camera/stage.hpp"

namespace iso::camera::distortion {

template <bool kAffinity = false>
struct Brown : detail::Distortion2D<Brown<kAffinity>, kAffinity ? 7 : 5> {
  static constexpr std::string_view kName = kAffinity ? "brown_affine" : "brown";
  static constexpr int kIn = 2, kOut = 2, kNumParams = kAffinity ? 7 : 5;
  static constexpr std::array<std::string_view, kNumParams> kParamNames =
      detail::brown_names<kAffinity, kNumParams>();
  static constexpr Direction kDirection = Direction::kCorrectsMeasurement;

  /// measured reduced (2) -> ideal reduced (2) = in - delta(in). d_out_d_in 2x2, d_out_d_params 2xN.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status closed_form(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) {
    return detail::brown_family<false, -1, kAffinity>(in, p, out, d_out_d_in, d_out_d_params);
  }
};

}  // namespace iso::camera::distortion
