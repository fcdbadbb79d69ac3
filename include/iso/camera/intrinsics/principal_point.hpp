#pragma once
/// \file
/// `PrincipalPoint`: reduced image coordinates -> image coordinates, x = xb + x0, y = yb + y0 [mm]
/// (eq 4.3.2 read backwards). Parameters x0, y0 [mm] in the image frame c' (x right, y up).

#include <array>
#include <string_view>

#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::intrinsics {

struct PrincipalPoint {
  static constexpr std::string_view kName = "principal_point";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 2;
  static constexpr std::array<std::string_view, 2> kParamNames{"x0", "y0"};
  static constexpr Direction kDirection = Direction::kExact;

  /// d_xy_d_in = I (2x2); d_xy_d_params = I (2x2).
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* in, const T* p, T* xy, JIn d_xy_d_in = {}, JPar d_xy_d_params = {}) {
    xy[0] = in[0] + p[0];
    xy[1] = in[1] + p[1];
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_xy_d_in != nullptr) {
        d_xy_d_in[0] = T(1); d_xy_d_in[1] = T(0); d_xy_d_in[2] = T(0); d_xy_d_in[3] = T(1);
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_xy_d_params != nullptr) {
        d_xy_d_params[0] = T(1); d_xy_d_params[1] = T(0); d_xy_d_params[2] = T(0); d_xy_d_params[3] = T(1);
      }
    }
    return {};
  }

  template <class T>
  static core::Status unproject(const T* xy, const T* p, T* in) {
    in[0] = xy[0] - p[0];
    in[1] = xy[1] - p[1];
    return {};
  }
};

}  // namespace iso::camera::intrinsics
