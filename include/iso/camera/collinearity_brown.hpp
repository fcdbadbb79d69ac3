#pragma once
/// \file
/// `CollinearityBrown`: the hand-fused thesis image observation, eq 4.2.1 with the Brown correction
/// eq 4.3.1 evaluated at the measured reduced coordinates (exactly the thesis' functional model):
///   N = R^T (X - X0)                                   (R = R_c^m, camera -> mapping, eq 4.2.2)
///   v_x = x0 - c N_x / N_z + dx(x_m - x0, y_m - y0) - x_m
///   v_y = y0 - c N_y / N_z + dy(x_m - x0, y_m - y0) - y_m       [mm]
/// Module camera knows nothing of poses: the pose enters as a plain row-major rotation matrix R and
/// the projection centre X0 (same units as X). The rotation Jacobian is w.r.t. a right (camera-frame)
/// perturbation R <- R exp([d]x): d v / d d = (d v / d N) [N]x. Other Jacobians (all row-major, 2 x k):
///   d_v_d_rot 2x3, d_v_d_centre 2x3 (= -d_v_d_point), d_v_d_point 2x3 (eqs B.9, B.10),
///   d_v_d_io 2x8 with io = (c, x0, y0, K1, K2, K3, P1, P2) (eqs B.3, B.4, B.11, B.12; the x0, y0
///   columns include the dependence of the reduced coordinates, I - d delta / d xb).
/// Domain: N_z < 0 (out_of_domain otherwise, values still written when N_z != 0).
/// Equivalent generic form: PrincipalDistance + PrincipalPoint on the prediction side and
/// Brown<>::unproject on the measurement side (see tests); this kernel is the fast path.

#include <array>
#include <limits>
#include <string_view>

#include "iso/camera/detail/brown_family.hpp"
#include "iso/camera/detail/small_matrix.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera {

struct CollinearityBrown {
  static constexpr int kNumResiduals = 2;
  static constexpr int kNumIo = 8;
  static constexpr std::array<std::string_view, 8> kIoNames{"c", "x0", "y0", "K1", "K2", "K3", "P1", "P2"};

  template <class T, class JRot = core::NoJac, class JCen = core::NoJac, class JPt = core::NoJac, class JIo = core::NoJac>
  static core::Status residual(const T* cam_to_map, const T* centre, const T* point, const T* io, const T* measured_mm,
                               T* v, JRot d_v_d_rot = {}, JCen d_v_d_centre = {}, JPt d_v_d_point = {},
                               JIo d_v_d_io = {}) {
    const T* r = cam_to_map;
    const T d0 = point[0] - centre[0], d1 = point[1] - centre[1], d2 = point[2] - centre[2];
    const T nx = r[0] * d0 + r[3] * d1 + r[6] * d2;
    const T ny = r[1] * d0 + r[4] * d1 + r[7] * d2;
    const T nz = r[2] * d0 + r[5] * d1 + r[8] * d2;
    if (core::value_of(nz) == 0) {
      v[0] = v[1] = T(std::numeric_limits<core::RealOf<T>>::quiet_NaN());
      return detail::domain_error("collinearity_brown", "point on the camera plane, N_z", 0.0, "N_z < 0");
    }
    const T iz = T(1) / nz;
    const T qx = nx * iz, qy = ny * iz;
    const T& c = io[0];
    const T red[2] = {measured_mm[0] - io[1], measured_mm[1] - io[2]};
    T corr[2];
    constexpr bool kWantIo = core::kWantsJacobian<JIo>;
    T jd_in[4], jd_p[10];
    if constexpr (kWantIo) {
      detail::brown_family<false, 1, false>(red, io + 3, corr, jd_in, jd_p).ignore();
    } else {
      detail::brown_family<false, 1, false>(red, io + 3, corr, core::NoJac{}, core::NoJac{}).ignore();
    }
    // corr = red + delta, x0 - x_m = -red  =>  v = -c q + delta - red
    v[0] = -c * qx + (corr[0] - red[0]) - red[0];
    v[1] = -c * qy + (corr[1] - red[1]) - red[1];
    constexpr bool kWantGeo = core::kWantsJacobian<JRot> || core::kWantsJacobian<JCen> || core::kWantsJacobian<JPt>;
    if constexpr (kWantGeo) {
      // d v / d N = -c iz [[1, 0, -qx], [0, 1, -qy]]
      const T ciz = c * iz;
      const T a0 = -ciz, a2 = ciz * qx, b1 = -ciz, b2 = ciz * qy;
      // d v / d X = (d v / d N) R^T : element (i, j) = sum_k dvdN(i,k) R(j,k)
      const T dx[6] = {a0 * r[0] + a2 * r[2], a0 * r[3] + a2 * r[5], a0 * r[6] + a2 * r[8],
                       b1 * r[1] + b2 * r[2], b1 * r[4] + b2 * r[5], b1 * r[7] + b2 * r[8]};
      if constexpr (core::kWantsJacobian<JPt>) {
        if (d_v_d_point != nullptr) detail::copy_block<1, 6>(dx, d_v_d_point);
      }
      if constexpr (core::kWantsJacobian<JCen>) {
        if (d_v_d_centre != nullptr) {
          d_v_d_centre[0] = -dx[0]; d_v_d_centre[1] = -dx[1]; d_v_d_centre[2] = -dx[2];
          d_v_d_centre[3] = -dx[3]; d_v_d_centre[4] = -dx[4]; d_v_d_centre[5] = -dx[5];
        }
      }
      if constexpr (core::kWantsJacobian<JRot>) {
        if (d_v_d_rot != nullptr) {
          // [N]x = [[0, -nz, ny], [nz, 0, -nx], [-ny, nx, 0]]
          d_v_d_rot[0] = -a2 * ny;
          d_v_d_rot[1] = -a0 * nz + a2 * nx;
          d_v_d_rot[2] = a0 * ny;
          d_v_d_rot[3] = b1 * nz - b2 * ny;
          d_v_d_rot[4] = b2 * nx;
          d_v_d_rot[5] = -b1 * nx;
        }
      }
    }
    if constexpr (kWantIo) {
      if (d_v_d_io != nullptr) {
        T* j = d_v_d_io;
        // d delta / d red = jd_in - I ; d v / d x0 = I - d delta / d red = 2 I - jd_in
        j[0] = -qx;
        j[1] = T(2) - jd_in[0];
        j[2] = -jd_in[1];
        j[8] = -qy;
        j[9] = -jd_in[2];
        j[10] = T(2) - jd_in[3];
        detail::copy_block<2, 5, 5, 8>(jd_p, j + 3);
      }
    }
    if (!(core::value_of(nz) < 0))
      return detail::domain_error("collinearity_brown", "point behind the camera, N_z", core::value_of(nz), "N_z < 0");
    return {};
  }
};

}  // namespace iso::camera
