#pragma once
/// \file
/// `FocalCentre`: normalised-plane coordinates -> pixels, u = fx x + cx, v = fy y + cy
/// (computer-vision convention, OpenCV's camera matrix without skew). Parameters fx, fy, cx, cy [px].
/// unproject: x = (u - cx) / fx, y = (v - cy) / fy; domain fx, fy != 0.

#include <array>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::intrinsics {

struct FocalCentre {
  static constexpr std::string_view kName = "focal_centre";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 4;
  static constexpr std::array<std::string_view, 4> kParamNames{"fx", "fy", "cx", "cy"};
  static constexpr Direction kDirection = Direction::kExact;

  /// d_uv_d_xy 2x2 = diag(fx, fy); d_uv_d_params 2x4 = [[x, 0, 1, 0], [0, y, 0, 1]].
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* xy, const T* p, T* uv, JIn d_uv_d_xy = {}, JPar d_uv_d_params = {}) {
    uv[0] = p[0] * xy[0] + p[2];
    uv[1] = p[1] * xy[1] + p[3];
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_uv_d_xy != nullptr) {
        d_uv_d_xy[0] = p[0];
        d_uv_d_xy[1] = T(0);
        d_uv_d_xy[2] = T(0);
        d_uv_d_xy[3] = p[1];
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_uv_d_params != nullptr) {
        T* j = d_uv_d_params;
        j[0] = xy[0]; j[1] = T(0); j[2] = T(1); j[3] = T(0);
        j[4] = T(0); j[5] = xy[1]; j[6] = T(0); j[7] = T(1);
      }
    }
    return {};
  }

  template <class T>
  static core::Status unproject(const T* uv, const T* p, T* xy) {
    if (core::value_of(p[0]) == 0 || core::value_of(p[1]) == 0)
      return detail::domain_error("focal_centre", "focal length fx * fy", core::value_of(p[0] * p[1]), "fx, fy != 0");
    xy[0] = (uv[0] - p[2]) / p[0];
    xy[1] = (uv[1] - p[3]) / p[1];
    return {};
  }
};

}  // namespace iso::camera::intrinsics
