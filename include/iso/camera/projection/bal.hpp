#pragma once
/// \file
/// `Bal`: the Bundler / BAL camera model (Snavely et al. 2006; Agarwal et al. 2010) as a stage from a
/// camera-frame point to pixels. The pose part of a BAL camera (angle-axis + translation) belongs to
/// the observation; `iso/camera/bal_snavely.hpp` offers the complete 9-parameter BAL camera.
///
/// Convention (BAL, "negative z"): the camera looks along -z, x right, y up, pixel origin at the
/// image centre. For a camera-frame point P = (X, Y, Z):
///   p = -(X / Z, Y / Z),  r2 = |p|^2,  d = 1 + k1 r2 + k2 r2^2,  pixel = f d p.
/// Parameters: f [px], k1 [-], k2 [-] (distortion on the normalised plane, distorts the prediction).
/// Domain: Z < 0 (point in front of the camera). For Z > 0 the pixels are still written and the
/// status is out_of_domain; for Z == 0 the pixels are NaN.

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::projection {

struct Bal {
  static constexpr std::string_view kName = "bal";
  static constexpr CameraAxes kAxes = CameraAxes::kPhotogrammetric;
  static constexpr int kIn = 3, kOut = 2, kNumParams = 3;
  static constexpr std::array<std::string_view, 3> kParamNames{"f", "k1", "k2"};
  static constexpr Direction kDirection = Direction::kDistortsPrediction;

  InverseOptions inverse_options_{};

  /// point_in_cam (3) + params (f, k1, k2) -> pixels (2).
  /// d_px_d_point: 2x3 row-major; d_px_d_params: 2x3 row-major (columns f, k1, k2).
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* point_in_cam, const T* params, T* px, JIn d_px_d_point = {},
                              JPar d_px_d_params = {}) {
    const T& z = point_in_cam[2];
    if (core::value_of(z) == 0) {
      px[0] = px[1] = T(std::numeric_limits<core::RealOf<T>>::quiet_NaN());
      return detail::domain_error("bal", "point on the camera plane, z", 0.0, "z < 0");
    }
    const T iz = T(1) / z;
    const T px_n = -point_in_cam[0] * iz;
    const T py_n = -point_in_cam[1] * iz;
    const T& f = params[0];
    const T& k1 = params[1];
    const T& k2 = params[2];
    const T r2 = px_n * px_n + py_n * py_n;
    const T d = T(1) + r2 * (k1 + k2 * r2);
    const T fd = f * d;
    px[0] = fd * px_n;
    px[1] = fd * py_n;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_px_d_point != nullptr) {
        // M = f (d I + 2 (k1 + 2 k2 r2) p p^T); dp/dP = [[-1/z, 0, x/z^2], [0, -1/z, y/z^2]] = iz [[-1,0,-px],[0,-1,-py]]
        const T g = T(2) * f * (k1 + T(2) * k2 * r2);
        const T m00 = fd + g * px_n * px_n, m01 = g * px_n * py_n, m11 = fd + g * py_n * py_n;
        d_px_d_point[0] = -m00 * iz;
        d_px_d_point[1] = -m01 * iz;
        d_px_d_point[2] = -(m00 * px_n + m01 * py_n) * iz;
        d_px_d_point[3] = -m01 * iz;
        d_px_d_point[4] = -m11 * iz;
        d_px_d_point[5] = -(m01 * px_n + m11 * py_n) * iz;
      }
    }
    if constexpr (core::kWantsJacobian<JPar>) {
      if (d_px_d_params != nullptr) {
        d_px_d_params[0] = d * px_n;
        d_px_d_params[1] = f * r2 * px_n;
        d_px_d_params[2] = f * r2 * r2 * px_n;
        d_px_d_params[3] = d * py_n;
        d_px_d_params[4] = f * r2 * py_n;
        d_px_d_params[5] = f * r2 * r2 * py_n;
      }
    }
    if (!(core::value_of(z) < 0)) return detail::domain_error("bal", "point behind the camera, z", core::value_of(z), "z < 0");
    return {};
  }

  /// pixels -> ray direction in the camera frame, scaled to z = -1: (p_x, p_y, -1) with
  /// |p| (1 + k1 |p|^2 + k2 |p|^4) = |pixel| / f solved by Newton on the radius. Domain: radii inside
  /// the monotonic part of the radial profile; otherwise out_of_domain / not_converged.
  template <class T>
  core::Status unproject(const T* px, const T* params, T* ray) const {
    using std::abs;
    using std::sqrt;
    using R = core::RealOf<T>;
    const T& f = params[0];
    if (core::value_of(f) == 0) return detail::domain_error("bal", "focal length f", 0.0, "f != 0");
    const T ux = px[0] / f, uy = px[1] / f;
    const T rd = sqrt(ux * ux + uy * uy);
    const R k1 = core::value_of(params[1]), k2 = core::value_of(params[2]);
    const R rdv = core::value_of(rd);
    R r = rdv;
    bool converged = rdv == 0;
    int it = 0;
    R step = 0;
    for (; it < inverse_options_.max_iterations && !converged; ++it) {
      const R r2 = r * r;
      const R g = r * (1 + r2 * (k1 + k2 * r2)) - rdv;
      const R dg = 1 + r2 * (3 * k1 + 5 * k2 * r2);
      if (!(dg > 0)) return detail::inverse_error("bal", true, it, core::value_of(px[0]), core::value_of(px[1]), 0.0);
      step = g / dg;
      r -= step;
      converged = abs(step) <= inverse_options_.tolerance * (1 + abs(r));
    }
    if (!converged) return detail::inverse_error("bal", false, it, core::value_of(px[0]), core::value_of(px[1]), step);
    // One Newton step in T from the converged value carries derivatives (implicit function theorem).
    const T rt = T(r);
    const T r2 = rt * rt;
    const T rr = rdv == 0 ? T(0)
                          : rt - (rt * (T(1) + r2 * (params[1] + params[2] * r2)) - rd) /
                                     (T(1) + r2 * (T(3) * params[1] + T(5) * params[2] * r2));
    const T s = rdv == 0 ? T(1) : rr / rd;
    ray[0] = ux * s;
    ray[1] = uy * s;
    ray[2] = T(-1);
    return {};
  }
};

}  // namespace iso::camera::projection
