#pragma once
/// \file
/// `Transform<To, From, T>`: rigid motion x_in_to = R_From^To x_in_from + t, where t is the origin of
/// `From` expressed in `To` (e.g. `Transform<Mapping, Camera>` is an exterior orientation: R_c^m and
/// the projection centre X0). Composition right to left with compile-time frame checks:
/// Transform<A, B> * Transform<B, C> -> Transform<A, C>. Acting on a Point applies R and t, acting on a
/// Vector applies R only.

#include <Eigen/Core>

#include "iso/frames/frame.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/vector.hpp"

namespace iso::frames {

template <class To, class From, class T = double>
class Transform {
  static_assert(kIsFrame3<To> && kIsFrame3<From>, "iso::frames::Transform needs 3D frame tags");

 public:
  using ToFrame = To;
  using FromFrame = From;

  /// Identity.
  Transform() = default;
  /// From the rotation R_From^To and the origin of `From` in `To`.
  Transform(const Rotation<To, From, T>& rotation, const Point<To, T>& origin_of_from)
      : rotation_(rotation), translation_(origin_of_from.xyz) {}
  /// Pure rotation (origins coincide).
  explicit Transform(const Rotation<To, From, T>& rotation) : rotation_(rotation) {}
  static Transform identity() { return Transform(); }

  const Rotation<To, From, T>& rotation() const { return rotation_; }
  /// t: the origin of `From` in `To` coordinates.
  const Eigen::Matrix<T, 3, 1>& translation() const { return translation_; }
  Point<To, T> origin_of_from() const { return Point<To, T>(translation_); }

  /// Inverse: R' = Rᵀ, t' = -Rᵀ t.
  Transform<From, To, T> inverse() const {
    const Rotation<From, To, T> ri = rotation_.inverse();
    return Transform<From, To, T>(ri, Point<From, T>(Eigen::Matrix<T, 3, 1>(-(ri.matrix() * translation_))));
  }

  Point<To, T> operator*(const Point<From, T>& p) const {
    return Point<To, T>(Eigen::Matrix<T, 3, 1>(rotation_.matrix() * p.xyz + translation_));
  }
  Vector<To, T> operator*(const Vector<From, T>& v) const { return rotation_ * v; }

 private:
  Rotation<To, From, T> rotation_;
  Eigen::Matrix<T, 3, 1> translation_ = Eigen::Matrix<T, 3, 1>::Zero();
};

/// a_from_c = a_from_b * b_from_c: R = R_ab R_bc, t = R_ab t_bc + t_ab.
template <class A, class B, class C, class T>
Transform<A, C, T> operator*(const Transform<A, B, T>& a_from_b, const Transform<B, C, T>& b_from_c) {
  return Transform<A, C, T>(a_from_b.rotation() * b_from_c.rotation(), a_from_b * b_from_c.origin_of_from());
}

}  // namespace iso::frames
