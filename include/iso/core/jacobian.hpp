#pragma once
/// \file
/// Jacobian out-parameters. Kernels take each Jacobian as a template parameter that is either a
/// pointer `T*` to row-major storage (rows = outputs, columns = inputs) or `NoJac`, the default.
/// With `if constexpr (kWantsJacobian<J>)` the value-only call costs nothing extra.
///
/// Convention: `d_out_d_in` has shape kOut x kIn, row-major: element (i, j) at `d_out_d_in[i*kIn + j]`.

#include <cstddef>
#include <type_traits>

namespace iso::core {

/// Tag: "this Jacobian is not requested".
struct NoJac {
  constexpr NoJac() noexcept = default;
  constexpr NoJac(std::nullptr_t) noexcept {}  // NOLINT: allows passing nullptr for "not requested"
};

/// True when J is a real output (a pointer), false for NoJac and for a bare `nullptr` argument.
template <class J>
inline constexpr bool kWantsJacobian =
    !std::is_same_v<std::decay_t<J>, NoJac> && !std::is_same_v<std::decay_t<J>, std::nullptr_t>;

/// True when the Jacobian is requested and non-null at run time.
template <class J>
constexpr bool wants(const J& j) noexcept {
  if constexpr (kWantsJacobian<J>) {
    return j != nullptr;
  } else {
    (void)j;
    return false;
  }
}

/// Row-major element access helper: `at<kCols>(J, row, col)`.
template <int kCols, class T>
constexpr T& at(T* jac, int row, int col) noexcept {
  return jac[row * kCols + col];
}

/// Set a row-major kRows x kCols Jacobian to zero.
template <int kRows, int kCols, class T>
constexpr void set_zero(T* jac) noexcept {
  for (int i = 0; i < kRows * kCols; ++i) jac[i] = T(0);
}

}  // namespace iso::core
