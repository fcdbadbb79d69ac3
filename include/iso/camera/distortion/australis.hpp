#pragma once
/// \file
/// `Australis`: the photogrammetric Brown model in Fraser's ordering and sign (Fraser 1997;
/// Australis, PhotoModeler-style), on reduced image coordinates xb = x - x0, yb = y - y0 [mm, y up]:
///   dx = xb (K1 r^2 + K2 r^4 + K3 r^6) + P1 (r^2 + 2 xb^2) + 2 P2 xb yb  [+ B1 xb + B2 yb]
///   dy = yb (K1 r^2 + K2 r^4 + K3 r^6) + P2 (r^2 + 2 yb^2) + 2 P1 xb yb
///   ideal = measured + delta(measured)   (x - x0 + dx = -c X/Z)
/// Compared with the thesis' `Brown` (ideal = measured - delta, P1 and P2 swapped), the same
/// lens has Australis (K, P1, P2) = -(thesis K, P2, P1).
/// Direction: CORRECTS THE MEASUREMENT (`unproject` closed form, `project` by Newton).

#include <array>
#include <string_view>

#include "iso/camera/detail/brown_family.hpp"
#include "iso/camera/detail/distortion_2d.hpp"
#include "iso/camera/stage.hpp"

namespace iso::camera::distortion {

template <bool kAffinity = false>
struct Australis : detail::Distortion2D<Australis<kAffinity>, kAffinity ? 7 : 5> {
  static constexpr std::string_view kName = kAffinity ? "australis_affine" : "australis";
  static constexpr int kIn = 2, kOut = 2, kNumParams = kAffinity ? 7 : 5;
  static constexpr std::array<std::string_view, kNumParams> kParamNames =
      detail::brown_names<kAffinity, kNumParams>();
  static constexpr Direction kDirection = Direction::kCorrectsMeasurement;

  /// measured reduced (2) -> ideal reduced (2) = in + delta(in).
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status closed_form(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) {
    return detail::brown_family<true, 1, kAffinity>(in, p, out, d_out_d_in, d_out_d_params);
  }
};

}  // namespace iso::camera::distortion
