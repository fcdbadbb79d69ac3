#pragma once
/// \file
/// `Perspective`: the computer-vision pinhole projection onto the normalised plane, camera looking
/// along +z (x right, y down in the image when the camera frame is x right, y down).
///   (u, v) = (X / Z, Y / Z),  no parameters (focal length and centre: intrinsics::FocalCentre).
/// Domain: Z > 0; for Z <= 0 the values are still written when Z != 0 and the status is
/// out_of_domain; Z == 0 gives NaN. unproject: (u, v) -> ray (u, v, 1).

#include <array>
#include <limits>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::projection {

struct Perspective {
  static constexpr std::string_view kName = "perspective";
  static constexpr CameraAxes kAxes = CameraAxes::kComputerVision;
  static constexpr int kIn = 3, kOut = 2, kNumParams = 0;
  static constexpr std::array<std::string_view, 0> kParamNames{};
  static constexpr Direction kDirection = Direction::kExact;

  /// point_in_cam (3) -> normalised (2). d_uv_d_point: 2x3 row-major.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* p, const T* /*params*/, T* uv, JIn d_uv_d_point = {}, JPar = {}) {
    if (core::value_of(p[2]) == 0) {
      uv[0] = uv[1] = T(std::numeric_limits<core::RealOf<T>>::quiet_NaN());
      return detail::domain_error("perspective", "point on the camera plane, z", 0.0, "z > 0");
    }
    const T iz = T(1) / p[2];
    uv[0] = p[0] * iz;
    uv[1] = p[1] * iz;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_uv_d_point != nullptr) {
        d_uv_d_point[0] = iz;
        d_uv_d_point[1] = T(0);
        d_uv_d_point[2] = -uv[0] * iz;
        d_uv_d_point[3] = T(0);
        d_uv_d_point[4] = iz;
        d_uv_d_point[5] = -uv[1] * iz;
      }
    }
    if (!(core::value_of(p[2]) > 0))
      return detail::domain_error("perspective", "point behind the camera, z", core::value_of(p[2]), "z > 0");
    return {};
  }

  /// normalised (2) -> ray (u, v, 1) in the camera frame.
  template <class T>
  static core::Status unproject(const T* uv, const T* /*params*/, T* ray) {
    ray[0] = uv[0];
    ray[1] = uv[1];
    ray[2] = T(1);
    return {};
  }
};

}  // namespace iso::camera::projection
