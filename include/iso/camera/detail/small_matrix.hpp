#pragma once
// Private helpers of module camera: tiny row-major matrix products, 2x2 solves, cold error builders.
#include <cmath>
#include <cstddef>
#include <utility>
#include <sstream>
#include <string>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::detail {

/// c (M x N) = a (M x K) * b (K x N), all row-major.
template <int M, int K, int N, class T>
inline void mat_mul(const T* a, const T* b, T* c) {
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < N; ++j) {
      T s = T(0);
      for (int k = 0; k < K; ++k) s = s + a[i * K + k] * b[k * N + j];
      c[i * N + j] = s;
    }
}

// Fully unrolled (index_sequence) versions: every index is a constant, so compilers keep the tiny
// Jacobians in registers at -O2 instead of round-tripping them through the stack.
template <int K, int Ldb, class T, std::size_t... k>
inline T dot_fixed(const T* a_row, const T* b, int col, std::index_sequence<k...>) {
  return (... + (a_row[k] * b[static_cast<int>(k) * Ldb + col]));
}
template <int M, int K, int N, int Ldb, int Ldc, class T, std::size_t... e>
inline void mat_mul_fixed_impl(const T* a, const T* b, T* c, std::index_sequence<e...>) {
  ((c[static_cast<int>(e) / N * Ldc + static_cast<int>(e) % N] =
        dot_fixed<K, Ldb>(a + static_cast<int>(e) / N * K, b, static_cast<int>(e) % N, std::make_index_sequence<K>{})),
   ...);
}
/// c(i, j) = sum_k a(i, k) b(k, j) for i < M, j < N; a is M x K dense, b has row stride Ldb, c row stride Ldc.
template <int M, int K, int N, int Ldb = N, int Ldc = N, class T>
inline void mat_mul_fixed(const T* a, const T* b, T* c) {
  static_assert(K > 0, "inner dimension must be positive");
  if constexpr (M * N > 0) mat_mul_fixed_impl<M, K, N, Ldb, Ldc>(a, b, c, std::make_index_sequence<M * N>{});
}
template <int M, int N, int Lds, int Ldd, class T, std::size_t... e>
inline void copy_block_impl(const T* src, T* dst, std::index_sequence<e...>) {
  ((dst[static_cast<int>(e) / N * Ldd + static_cast<int>(e) % N] = src[static_cast<int>(e) / N * Lds + static_cast<int>(e) % N]), ...);
}
/// dst(i, j) = src(i, j) for an M x N block with row strides Lds, Ldd.
template <int M, int N, int Lds = N, int Ldd = N, class T>
inline void copy_block(const T* src, T* dst) {
  if constexpr (M * N > 0) copy_block_impl<M, N, Lds, Ldd>(src, dst, std::make_index_sequence<M * N>{});
}

/// Inverse of a row-major 2x2 matrix; false when |det| <= tiny * (norm^2).
template <class T>
inline bool inverse_2x2(const T* a, T* inv) {
  using std::abs;
  const T det = a[0] * a[3] - a[1] * a[2];
  const auto scale = abs(core::value_of(a[0])) + abs(core::value_of(a[1])) + abs(core::value_of(a[2])) +
                     abs(core::value_of(a[3]));
  if (!(abs(core::value_of(det)) > 1e-14 * scale * scale)) return false;
  const T idet = T(1) / det;
  inv[0] = a[3] * idet;
  inv[1] = -a[1] * idet;
  inv[2] = -a[2] * idet;
  inv[3] = a[0] * idet;
  return true;
}

/// "<stage>: <what> (value <v>; valid: <domain>)" as an out_of_domain Status. Cold path.
[[gnu::cold]] inline core::Status domain_error(const char* stage, const char* what, double value, const char* domain) {
  std::ostringstream os;
  os.precision(17);
  os << stage << ": " << what << " (value " << value << "; valid: " << domain << ")";
  return core::Status::out_of_domain(os.str());
}

/// Cold builder for iterative-inverse failures.
[[gnu::cold]] inline core::Status inverse_error(const char* stage, bool singular, int iterations, double x, double y,
                                                 double step) {
  std::ostringstream os;
  os.precision(17);
  os << stage << ": iterative inverse at (" << x << ", " << y << ") ";
  if (singular) {
    os << "hit a singular Jacobian after " << iterations
       << " iterations (the point lies beyond the fold of the distortion profile)";
    return core::Status::out_of_domain(os.str());
  }
  os << "did not converge in " << iterations << " iterations (last step " << step << ")";
  return core::Status::not_converged(os.str());
}

}  // namespace iso::camera::detail
