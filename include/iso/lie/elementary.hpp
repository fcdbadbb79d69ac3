#pragma once
/// \file
/// Elementary (single-axis) rotation matrices, active convention as in eq 4.2.2 (row-major):
///
///     rot_x(a) = [1 0 0; 0 c -s; 0 s c],  rot_y(a) = [c 0 s; 0 1 0; -s 0 c],  rot_z(a) = [c -s 0; s c 0; 0 0 1]
///
/// rot_k(a) p rotates p by +a about axis k (counter-clockwise seen from the positive axis). The passive
/// matrices of the aerospace convention (eq 2.6.2) are their transposes: R_x(r) = rot_x(-r), etc.

#include <cmath>

namespace iso::lie {

/// Active rotation by `angle` (rad) about x.
template <class T>
void rot_x(const T& angle, T* R) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  R[0] = T(1), R[1] = T(0), R[2] = T(0);
  R[3] = T(0), R[4] = c, R[5] = -s;
  R[6] = T(0), R[7] = s, R[8] = c;
}

/// Active rotation by `angle` (rad) about y.
template <class T>
void rot_y(const T& angle, T* R) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  R[0] = c, R[1] = T(0), R[2] = s;
  R[3] = T(0), R[4] = T(1), R[5] = T(0);
  R[6] = -s, R[7] = T(0), R[8] = c;
}

/// Active rotation by `angle` (rad) about z.
template <class T>
void rot_z(const T& angle, T* R) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  R[0] = c, R[1] = -s, R[2] = T(0);
  R[3] = s, R[4] = c, R[5] = T(0);
  R[6] = T(0), R[7] = T(0), R[8] = T(1);
}

}  // namespace iso::lie
