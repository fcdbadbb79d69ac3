#pragma once
// Private to module camera: the common part of 2D -> 2D distortion stages. Derived provides
//   static constexpr Direction kDirection;  static constexpr int kNumParams;  kName
//   template <class T, class JIn, class JPar>
//   static core::Status closed_form(const T* in, const T* p, T* out, JIn d_out_d_in, JPar d_out_d_p);
// and gets project / unproject, one of them the closed form, the other the Newton inverse with
// implicit-function Jacobians (d_x_d_y = J^-1, d_x_d_p = -J^-1 dF/dp).
#include <algorithm>
#include <array>
#include <cmath>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::detail {

template <class D, int kNp>
struct Distortion2D {
  InverseOptions inverse_options_{};

  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  core::Status project(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) const {
    if constexpr (D::kDirection == Direction::kCorrectsMeasurement) {
      return invert(in, p, out, d_out_d_in, d_out_d_params);
    } else {
      return D::closed_form(in, p, out, d_out_d_in, d_out_d_params);
    }
  }

  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  core::Status unproject(const T* in, const T* p, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) const {
    if constexpr (D::kDirection == Direction::kCorrectsMeasurement) {
      return D::closed_form(in, p, out, d_out_d_in, d_out_d_params);
    } else {
      return invert(in, p, out, d_out_d_in, d_out_d_params);
    }
  }

  /// Solve closed_form(x) = y for x by Newton from x = y.
  template <class T, class JIn, class JPar>
  core::Status invert(const T* y, const T* p, T* x, JIn d_x_d_y, JPar d_x_d_p) const {
    using std::abs;
    using std::max;
    using R = core::RealOf<T>;
    const R yv[2] = {core::value_of(y[0]), core::value_of(y[1])};
    std::array<R, (kNp > 0 ? kNp : 1)> pv{};
    for (int i = 0; i < kNp; ++i) pv[i] = core::value_of(p[i]);
    R xv[2] = {yv[0], yv[1]};
    R f[2], j[4], ji[4];
    const R tol = max(R(inverse_options_.tolerance), R(8) * core::epsilon<R>());
    bool converged = false;
    int it = 0;
    R step = 0;
    for (; it < inverse_options_.max_iterations; ++it) {
      D::closed_form(xv, pv.data(), f, j, core::NoJac{}).ignore();
      if (!inverse_2x2(j, ji)) {
        x[0] = T(xv[0]);
        x[1] = T(xv[1]);
        return inverse_error(D::kName.data(), true, it, double(yv[0]), double(yv[1]), 0.0);
      }
      const R e0 = yv[0] - f[0], e1 = yv[1] - f[1];
      const R d0 = ji[0] * e0 + ji[1] * e1, d1 = ji[2] * e0 + ji[3] * e1;
      xv[0] += d0;
      xv[1] += d1;
      step = max(abs(d0), abs(d1));
      if (!(step == step)) break;
      if (step <= tol * (1 + max(abs(xv[0]), abs(xv[1])))) {
        converged = true;
        ++it;
        break;
      }
    }
    if (!converged) {
      x[0] = T(xv[0]);
      x[1] = T(xv[1]);
      return inverse_error(D::kName.data(), false, it, double(yv[0]), double(yv[1]), double(step));
    }
    // Jacobian at the solution (values): must preserve orientation (inside the fold).
    D::closed_form(xv, pv.data(), f, j, core::NoJac{}).ignore();
    const R det = j[0] * j[3] - j[1] * j[2];
    if (!(det > 0) || !inverse_2x2(j, ji)) {
      x[0] = T(xv[0]);
      x[1] = T(xv[1]);
      return inverse_error(D::kName.data(), true, it, double(yv[0]), double(yv[1]), 0.0);
    }
    // Final Newton step in T from the converged value: carries derivatives for Jet scalars.
    const T xt[2] = {T(xv[0]), T(xv[1])};
    T ft[2];
    constexpr bool kWantP = core::kWantsJacobian<JPar> && kNp > 0;
    if constexpr (kWantP) {
      T jp[2 * (kNp > 0 ? kNp : 1)];
      D::closed_form(xt, p, ft, core::NoJac{}, jp).ignore();
      if (d_x_d_p != nullptr)
        for (int c = 0; c < kNp; ++c) {
          d_x_d_p[c] = -(ji[0] * jp[c] + ji[1] * jp[kNp + c]);
          d_x_d_p[kNp + c] = -(ji[2] * jp[c] + ji[3] * jp[kNp + c]);
        }
    } else {
      (void)d_x_d_p;
      D::closed_form(xt, p, ft, core::NoJac{}, core::NoJac{}).ignore();
    }
    const T e0 = y[0] - ft[0], e1 = y[1] - ft[1];
    x[0] = xt[0] + ji[0] * e0 + ji[1] * e1;
    x[1] = xt[1] + ji[2] * e0 + ji[3] * e1;
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_x_d_y != nullptr)
        for (int i = 0; i < 4; ++i) d_x_d_y[i] = T(ji[i]);
    }
    return {};
  }
};

}  // namespace iso::camera::detail
