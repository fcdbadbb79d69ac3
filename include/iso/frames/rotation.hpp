#pragma once
/// \file
/// `Rotation<To, From, T>`: the rotation matrix R_From^To (thesis notation; `to_from_from` in iso's
/// naming), x_in_to = R x_in_from. Composition checks the frames at compile time:
/// Rotation<A, B> * Rotation<B, C> -> Rotation<A, C>; any other pairing does not compile
/// (`kComposable` detects it without a failing build).

#include <Eigen/Core>
#include <type_traits>
#include <utility>

#include "iso/frames/frame.hpp"
#include "iso/frames/vector.hpp"
#include "iso/lie/so3.hpp"

namespace iso::frames {

template <class To, class From, class T = double>
class Rotation {
  static_assert(kIsFrame3<To> && kIsFrame3<From>, "iso::frames::Rotation needs 3D frame tags");

 public:
  using Matrix = Eigen::Matrix<T, 3, 3>;
  using ToFrame = To;
  using FromFrame = From;

  /// Identity.
  Rotation() : r_(Matrix::Identity()) {}
  /// From the matrix R_From^To (must be a rotation matrix; not checked).
  explicit Rotation(const Matrix& to_from_from) : r_(to_from_from) {}
  /// From a rotation vector (angle-axis, lie convention): R = exp([w]x).
  static Rotation from_angle_axis(const Eigen::Matrix<T, 3, 1>& w) {
    return Rotation(lie::rotation_from_angle_axis<T>(w));
  }
  static Rotation identity() { return Rotation(); }

  const Matrix& matrix() const { return r_; }
  /// Rotation vector w with |w| in [0, pi].
  Eigen::Matrix<T, 3, 1> angle_axis() const { return lie::angle_axis_from_rotation<T>(r_); }
  /// R_To^From = Rᵀ.
  Rotation<From, To, T> inverse() const {
    Matrix t;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t(i, j) = r_(j, i);
    return Rotation<From, To, T>(t);
  }
  /// Rotate a free vector from `From` into `To`.
  Vector<To, T> operator*(const Vector<From, T>& v) const { return Vector<To, T>(Eigen::Matrix<T, 3, 1>(r_ * v.xyz)); }

 private:
  Matrix r_;
};

/// R_C^A = R_B^A R_C^B.
template <class A, class B, class C, class T>
Rotation<A, C, T> operator*(const Rotation<A, B, T>& a_from_b, const Rotation<B, C, T>& b_from_c) {
  return Rotation<A, C, T>(a_from_b.matrix() * b_from_c.matrix());
}

namespace detail {
template <class L, class R, class = void>
struct Composable : std::false_type {};
template <class L, class R>
struct Composable<L, R, std::void_t<decltype(std::declval<const L&>() * std::declval<const R&>())>>
    : std::true_type {};
}  // namespace detail

/// Compile-time detection: true when `L{} * R{}` is well-formed (matching inner frames for
/// Rotation/Transform composition, matching frame for application to a Vector/Point).
template <class L, class R>
inline constexpr bool kComposable = detail::Composable<L, R>::value;

}  // namespace iso::frames
