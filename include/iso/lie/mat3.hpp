#pragma once
/// \file
/// Small helpers on row-major 3x3 matrices stored as `T[9]` (R[3*row+col]) and 3-vectors `T[3]`.

namespace iso::lie {

/// C = A B for row-major 3x3 matrices (C may not alias A or B).
template <class T>
void mat3_mul(const T* A, const T* B, T* C) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

/// C = Aᵀ B for row-major 3x3 matrices (C may not alias A or B).
template <class T>
void mat3_mul_tn(const T* A, const T* B, T* C) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[3 * i + j] = A[i] * B[j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
}

/// C = A Bᵀ for row-major 3x3 matrices (C may not alias A or B).
template <class T>
void mat3_mul_nt(const T* A, const T* B, T* C) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C[3 * i + j] = A[3 * i] * B[3 * j] + A[3 * i + 1] * B[3 * j + 1] + A[3 * i + 2] * B[3 * j + 2];
}

/// out = A p (out may not alias p).
template <class T>
void mat3_apply(const T* A, const T* p, T* out) {
  for (int i = 0; i < 3; ++i) out[i] = A[3 * i] * p[0] + A[3 * i + 1] * p[1] + A[3 * i + 2] * p[2];
}

/// out = Aᵀ p (out may not alias p).
template <class T>
void mat3_apply_t(const T* A, const T* p, T* out) {
  for (int i = 0; i < 3; ++i) out[i] = A[i] * p[0] + A[3 + i] * p[1] + A[6 + i] * p[2];
}

/// B = Aᵀ (B may not alias A).
template <class T>
void mat3_transpose(const T* A, T* B) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) B[3 * i + j] = A[3 * j + i];
}

}  // namespace iso::lie
