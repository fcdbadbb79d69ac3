#pragma once
// Private to module camera: angle-axis rotation of a point with its Jacobians, only for the BAL
// camera (module camera may not include lie). R(w) = exp([w]x), Rodrigues form
//   R X = X + a (w x X) + b (w x (w x X)),  a = sin(t)/t, b = (1 - cos(t))/t^2, t = |w|,
// with Taylor series of a, b below t^2 = 1e-8 (exact to double precision, Jet-safe at w = 0).
#include <cmath>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/core/scalar_traits.hpp"

namespace iso::camera::detail {

template <class T>
inline void cross3(const T* a, const T* b, T* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/// y = R(w) x. Optional: d_y_d_w (3x3) = -[R x]x J_l(w), d_y_d_x (3x3) = R(w) (row-major).
template <class T>
inline void angle_axis_rotate(const T* w, const T* x, T* y, T* d_y_d_w = nullptr, T* d_y_d_x = nullptr) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  T a, b, c;  // c = (t - sin t) / t^3 for J_l
  if (core::value_of(t2) > 1e-8) {
    const T t = sqrt(t2);
    const T s = sin(t), co = cos(t);
    a = s / t;
    b = (T(1) - co) / t2;
    c = (t - s) / (t2 * t);
  } else {
    a = T(1) - t2 / T(6);
    b = T(0.5) - t2 / T(24);
    c = T(1.0 / 6.0) - t2 / T(120);
  }
  T wx[3], wwx[3];
  cross3(w, x, wx);
  cross3(w, wx, wwx);
  for (int i = 0; i < 3; ++i) y[i] = x[i] + a * wx[i] + b * wwx[i];
  if (d_y_d_x != nullptr) {
    // R = I + a [w]x + b [w]x^2, [w]x^2 = w w^T - t2 I
    const T d = T(1) - b * t2;
    d_y_d_x[0] = d + b * w[0] * w[0];
    d_y_d_x[1] = -a * w[2] + b * w[0] * w[1];
    d_y_d_x[2] = a * w[1] + b * w[0] * w[2];
    d_y_d_x[3] = a * w[2] + b * w[1] * w[0];
    d_y_d_x[4] = d + b * w[1] * w[1];
    d_y_d_x[5] = -a * w[0] + b * w[1] * w[2];
    d_y_d_x[6] = -a * w[1] + b * w[2] * w[0];
    d_y_d_x[7] = a * w[0] + b * w[2] * w[1];
    d_y_d_x[8] = d + b * w[2] * w[2];
  }
  if (d_y_d_w != nullptr) {
    // J_l = I + b [w]x + c [w]x^2 ;  d_y_d_w = -[y]x J_l
    const T e = T(1) - c * t2;
    const T jl[9] = {e + c * w[0] * w[0], -b * w[2] + c * w[0] * w[1], b * w[1] + c * w[0] * w[2],
                     b * w[2] + c * w[1] * w[0], e + c * w[1] * w[1], -b * w[0] + c * w[1] * w[2],
                     -b * w[1] + c * w[2] * w[0], b * w[0] + c * w[2] * w[1], e + c * w[2] * w[2]};
    const T ny[9] = {T(0), y[2], -y[1], -y[2], T(0), y[0], y[1], -y[0], T(0)};  // -[y]x
    mat_mul_fixed<3, 3, 3>(ny, jl, d_y_d_w);
  }
}

}  // namespace iso::camera::detail
