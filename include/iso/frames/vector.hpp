#pragma once
/// \file
/// `Vector<F, T>` (a free vector: an offset or a direction, e.g. a lever-arm a^b) and `Point<F, T>`
/// (a position) expressed in frame F. A rotation acts on both; a translation only on points.
/// Algebra: Vector ± Vector, s * Vector, Point + Vector -> Point, Point - Point -> Vector — all within
/// one frame (mixing frames does not compile).

#include <Eigen/Core>

#include "iso/frames/frame.hpp"

namespace iso::frames {

/// A free vector in frame F [m] (lever-arms, ray directions, offsets).
template <class F, class T = double>
struct Vector {
  static_assert(kIsFrame3<F>, "iso::frames::Vector needs a 3D frame tag");
  Eigen::Matrix<T, 3, 1> xyz = Eigen::Matrix<T, 3, 1>::Zero();

  Vector() = default;
  explicit Vector(const Eigen::Matrix<T, 3, 1>& v) : xyz(v) {}
  Vector(const T& x, const T& y, const T& z) : xyz(x, y, z) {}
  T norm() const { return xyz.norm(); }
};

/// A position in frame F [m].
template <class F, class T = double>
struct Point {
  static_assert(kIsFrame3<F>, "iso::frames::Point needs a 3D frame tag");
  Eigen::Matrix<T, 3, 1> xyz = Eigen::Matrix<T, 3, 1>::Zero();

  Point() = default;
  explicit Point(const Eigen::Matrix<T, 3, 1>& p) : xyz(p) {}
  Point(const T& x, const T& y, const T& z) : xyz(x, y, z) {}
};

template <class F, class T>
Vector<F, T> operator+(const Vector<F, T>& a, const Vector<F, T>& b) {
  return Vector<F, T>(Eigen::Matrix<T, 3, 1>(a.xyz + b.xyz));
}
template <class F, class T>
Vector<F, T> operator-(const Vector<F, T>& a, const Vector<F, T>& b) {
  return Vector<F, T>(Eigen::Matrix<T, 3, 1>(a.xyz - b.xyz));
}
template <class F, class T>
Vector<F, T> operator-(const Vector<F, T>& a) {
  return Vector<F, T>(Eigen::Matrix<T, 3, 1>(-a.xyz));
}
template <class F, class T>
Vector<F, T> operator*(const T& s, const Vector<F, T>& a) {
  return Vector<F, T>(Eigen::Matrix<T, 3, 1>(s * a.xyz));
}
template <class F, class T>
Point<F, T> operator+(const Point<F, T>& p, const Vector<F, T>& v) {
  return Point<F, T>(Eigen::Matrix<T, 3, 1>(p.xyz + v.xyz));
}
template <class F, class T>
Point<F, T> operator-(const Point<F, T>& p, const Vector<F, T>& v) {
  return Point<F, T>(Eigen::Matrix<T, 3, 1>(p.xyz - v.xyz));
}
/// b - a: the vector from a to b.
template <class F, class T>
Vector<F, T> operator-(const Point<F, T>& b, const Point<F, T>& a) {
  return Vector<F, T>(Eigen::Matrix<T, 3, 1>(b.xyz - a.xyz));
}

}  // namespace iso::frames
