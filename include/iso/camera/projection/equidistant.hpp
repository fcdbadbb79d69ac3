#pragma once
/// \file
/// `Equidistant`: the equidistant fisheye projection (camera looking along +z, computer-vision axes)
/// onto the "equidistant plane": the image radius equals the incidence angle theta.
///   rho = sqrt(X^2 + Y^2), theta = atan2(rho, Z),  (a, b) = theta (X, Y) / rho   [rad]
/// No parameters; follow with distortion::KannalaBrandt and intrinsics::FocalCentre for the
/// Kannala-Brandt / OpenCV fisheye camera. Domain: every direction except the -z axis
/// (theta < pi); near the +z axis a Taylor series keeps values and Jacobians exact (Jet-safe).
/// unproject: (a, b) -> unit ray (sin(theta) a / theta, sin(theta) b / theta, cos(theta)),
/// theta = |(a, b)| < pi.

#include <array>
#include <cmath>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::projection {

struct Equidistant {
  static constexpr std::string_view kName = "equidistant";
  static constexpr CameraAxes kAxes = CameraAxes::kComputerVision;
  static constexpr int kIn = 3, kOut = 2, kNumParams = 0;
  static constexpr std::array<std::string_view, 0> kParamNames{};
  static constexpr Direction kDirection = Direction::kExact;

  /// point_in_cam (3) -> equidistant plane (2). d_ab_d_point: 2x3 row-major.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* p, const T* /*params*/, T* ab, JIn d_ab_d_point = {}, JPar = {}) {
    using std::atan2;
    using std::sqrt;
    const T& x = p[0];
    const T& y = p[1];
    const T& z = p[2];
    const T rho2 = x * x + y * y;
    const T n2 = rho2 + z * z;
    if (!(core::value_of(n2) > 0)) {
      ab[0] = ab[1] = T(0);
      return detail::domain_error("equidistant", "point at the projection centre, |P|", 0.0, "|P| > 0");
    }
    T s, q;  // s = theta / rho, q = (z rho / n2 - theta) / rho^3 = (ds/drho) / rho
    const bool series = core::value_of(z) > 0 && core::value_of(rho2) < 1e-6 * core::value_of(z * z);
    if (series) {
      const T iz = T(1) / z;
      const T t2 = rho2 * iz * iz;
      s = iz * (T(1) - t2 / T(3) + t2 * t2 / T(5));
      q = iz * iz * iz * (T(-2.0 / 3.0) + t2 * T(4.0 / 5.0));
    } else {
      if (!(core::value_of(rho2) > 0)) {  // on the -z axis
        ab[0] = ab[1] = T(0);
        return detail::domain_error("equidistant", "point on the -z axis (theta = pi), z", core::value_of(z),
                                    "theta < pi");
      }
      const T rho = sqrt(rho2);
      const T theta = atan2(rho, z);
      s = theta / rho;
      q = (z * rho / n2 - theta) / (rho2 * rho);
    }
    ab[0] = s * x;
    ab[1] = s * y;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_ab_d_point != nullptr) {
        const T dsdz = -T(1) / n2;
        d_ab_d_point[0] = s + q * x * x;
        d_ab_d_point[1] = q * x * y;
        d_ab_d_point[2] = dsdz * x;
        d_ab_d_point[3] = q * x * y;
        d_ab_d_point[4] = s + q * y * y;
        d_ab_d_point[5] = dsdz * y;
      }
    }
    return {};
  }

  /// equidistant plane (2) -> unit ray (3).
  template <class T>
  static core::Status unproject(const T* ab, const T* /*params*/, T* ray) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T t2 = ab[0] * ab[0] + ab[1] * ab[1];
    T sinc, cth;
    if (core::value_of(t2) < 1e-8) {
      sinc = T(1) - t2 / T(6) + t2 * t2 / T(120);
      cth = T(1) - t2 / T(2) + t2 * t2 / T(24);
    } else {
      const T th = sqrt(t2);
      if (!(core::value_of(th) < core::kPi<double>))
        return detail::domain_error("equidistant", "incidence angle theta", core::value_of(th), "theta < pi");
      sinc = sin(th) / th;
      cth = cos(th);
    }
    ray[0] = sinc * ab[0];
    ray[1] = sinc * ab[1];
    ray[2] = cth;
    return {};
  }
};

}  // namespace iso::camera::projection
