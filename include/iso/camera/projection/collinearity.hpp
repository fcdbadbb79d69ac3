#pragma once
/// \file
/// `Collinearity`: the photogrammetric collinearity equations (thesis eq 4.2.1, Delta = 0) for a
/// point N = (N_x, N_y, N_z) already in the camera frame c (N = R_c^m^T (X - X0), THESIS-NOTES 3):
///   x = x0 - c N_x / N_z,   y = y0 - c N_y / N_z      [mm, image frame c': x right, y up]
/// Parameters: c [mm] principal distance, x0, y0 [mm] principal point. The camera looks along -z,
/// so the domain is N_z < 0 (out_of_domain otherwise; values still written when N_z != 0).
/// unproject: (x, y) -> ray r^c = (x - x0, y - y0, -c) (eq 2.6.3, not normalised).
/// With lens distortion use the split form PrincipalDistance -> distortion -> PrincipalPoint
/// (`iso/camera/models.hpp`), because the thesis' Brown acts on reduced coordinates x - x0.

#include <array>
#include <limits>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::projection {

struct Collinearity {
  static constexpr std::string_view kName = "collinearity";
  static constexpr CameraAxes kAxes = CameraAxes::kPhotogrammetric;
  static constexpr int kIn = 3, kOut = 2, kNumParams = 3;
  static constexpr std::array<std::string_view, 3> kParamNames{"c", "x0", "y0"};
  static constexpr Direction kDirection = Direction::kExact;

  /// point_in_cam (3) + (c, x0, y0) -> image mm (2).
  /// d_xy_d_point: 2x3 = (c / N_z^2) [[-N_z, 0, N_x], [0, -N_z, N_y]]; d_xy_d_params: 2x3
  /// [[-N_x/N_z, 1, 0], [-N_y/N_z, 0, 1]] (eqs B.3, B.4).
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* n, const T* params, T* xy, JIn d_xy_d_point = {}, JPar d_xy_d_params = {}) {
    if (core::value_of(n[2]) == 0) {
      xy[0] = xy[1] = T(std::numeric_limits<core::RealOf<T>>::quiet_NaN());
      return detail::domain_error("collinearity", "point on the camera plane, N_z", 0.0, "N_z < 0 (camera looks along -z)");
    }
    const T iz = T(1) / n[2];
    const T qx = n[0] * iz, qy = n[1] * iz;
    const T& c = params[0];
    xy[0] = params[1] - c * qx;
    xy[1] = params[2] - c * qy;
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
        d_xy_d_params[1] = T(1);
        d_xy_d_params[2] = T(0);
        d_xy_d_params[3] = -qy;
        d_xy_d_params[4] = T(0);
        d_xy_d_params[5] = T(1);
      }
    }
    if (!(core::value_of(n[2]) < 0))
      return detail::domain_error("collinearity", "point behind the camera, N_z", core::value_of(n[2]),
                                  "N_z < 0 (camera looks along -z)");
    return {};
  }

  /// image mm (2) -> ray (x - x0, y - y0, -c) in the camera frame.
  template <class T>
  static core::Status unproject(const T* xy, const T* params, T* ray) {
    ray[0] = xy[0] - params[1];
    ray[1] = xy[1] - params[2];
    ray[2] = -params[0];
    if (!(core::value_of(params[0]) > 0))
      return detail::domain_error("collinearity", "principal distance c", core::value_of(params[0]), "c > 0");
    return {};
  }
};

}  // namespace iso::camera::projection
