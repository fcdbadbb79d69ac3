#pragma once
// Small row-major 3x3 helpers for the observation kernels (templated on T, Jet-safe).
#include "iso/lie/so3.hpp"

namespace iso::observation::detail {

template <class T>
void mul(const T* a, const T* b, T* out) {  // out = a b
  T r[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  for (int k = 0; k < 9; ++k) out[k] = r[k];
}
template <class T>
void mul_tn(const T* a, const T* b, T* out) {  // out = a^T b
  T r[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = a[i] * b[j] + a[3 + i] * b[3 + j] + a[6 + i] * b[6 + j];
  for (int k = 0; k < 9; ++k) out[k] = r[k];
}
template <class T>
void mul_nt(const T* a, const T* b, T* out) {  // out = a b^T
  T r[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = a[3 * i] * b[3 * j] + a[3 * i + 1] * b[3 * j + 1] + a[3 * i + 2] * b[3 * j + 2];
  for (int k = 0; k < 9; ++k) out[k] = r[k];
}
template <class T>
void apply(const T* R, const T* p, T* out) {  // out = R p
  const T o0 = R[0] * p[0] + R[1] * p[1] + R[2] * p[2];
  const T o1 = R[3] * p[0] + R[4] * p[1] + R[5] * p[2];
  const T o2 = R[6] * p[0] + R[7] * p[1] + R[8] * p[2];
  out[0] = o0;
  out[1] = o1;
  out[2] = o2;
}
/// Converts a constant double matrix into T.
template <class T>
void cast9(const double* in, T* out) {
  for (int k = 0; k < 9; ++k) out[k] = T(in[k]);
}

}  // namespace iso::observation::detail
