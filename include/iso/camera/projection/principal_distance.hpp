#pragma once
/// \file
/// `PrincipalDistance`: collinearity (eq 4.2.1) up to the principal point, i.e. the reduced image
/// coordinates xb = x - x0 = -c N_x / N_z, yb = y - y0 = -c N_y / N_z [mm], camera looking along -z.
/// The first stage of the photogrammetric chain PrincipalDistance -> Brown -> PrincipalPoint, so that
/// distortion acts on reduced coordinates (eq 4.3.2). Parameter: c [mm]. Domain N_z < 0.
/// unproject: (xb, yb) -> ray (xb, yb, -c).

#include <array>
#include <limits>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::projection {

struct PrincipalDistance {
  static constexpr std::string_view kName = "principal_distance";
  static constexpr CameraAxes kAxes = CameraAxes::kPhotogrammetric;
  static constexpr int kIn = 3, kOut = 2, kNumParams = 1;
  static constexpr std::array<std::string_view, 1> kParamNames{"c"};
  static constexpr Direction kDirection = Direction::kExact;

  /// point_in_cam (3) + (c) -> reduced image mm (2). d_xy_d_point 2x3, d_xy_d_params 2x1 (-N_x/N_z, -N_y/N_z).
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* n, const T* params, T* xy, JIn d_xy_d_point = {}, JPar d_xy_d_params = {}) {
    if (core::value_of(n[2]) == 0) {
      xy[0] = xy[1] = T(std::numeric_limits<core::RealOf<T>>::quiet_NaN());
      return detail::domain_error("principal_distance", "point on the camera plane, N_z", 0.0, "N_z < 0");
    }
    const T iz = T(1) / n[2];
    const T qx = n[0] * iz, qy = n[1] * iz;
    const T& c = params[0];
    xy[0] = -c * qx;
    xy[1] = -c * qy;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_xy_d_point != nullptr) {
        const T ciz = c * iz;
        d_xy_d_point[0] = -ciz;
        d_xy_d_point[1] = T(0);
        d_xy_d_point[2] = ciz * qx;
        d_xy_d_point[3] = T(0);
        d_xy_d_point[4] = -ciz;
        d_xy_d_point[5] = ciz * qy;
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_xy_d_params != nullptr) {
        d_xy_d_params[0] = -qx;
        d_xy_d_params[1] = -qy;
      }
    }
    if (!(core::value_of(n[2]) < 0))
      return detail::domain_error("principal_distance", "point behind the camera, N_z", core::value_of(n[2]),
                                  "N_z < 0 (camera looks along -z)");
    return {};
  }

  /// reduced image mm (2) -> ray (xb, yb, -c).
  template <class T>
  static core::Status unproject(const T* xy, const T* params, T* ray) {
    ray[0] = xy[0];
    ray[1] = xy[1];
    ray[2] = -params[0];
    if (!(core::value_of(params[0]) > 0))
      return detail::domain_error("principal_distance", "principal distance c", core::value_of(params[0]), "c > 0");
    return {};
  }
};

}  // namespace iso::camera::projection
