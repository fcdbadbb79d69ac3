#pragma once
/// \file
/// Small forward-mode dual number used by `solve` to differentiate observation functors that have
/// no analytic `evaluate` (solve does not depend on Ceres). Members `a` (value) and `v` (N partial
/// derivatives) make it a Jet for `iso::core::kIsJet`, so kernels branch on `core::value_of`.

#include <Eigen/Core>
#include <cmath>

namespace iso::solve::detail {

template <int N>
struct Dual {
  double a = 0.0;
  Eigen::Matrix<double, N, 1> v = Eigen::Matrix<double, N, 1>::Zero();

  Dual() = default;
  Dual(double value) : a(value) {}  // NOLINT(google-explicit-constructor): constants
  Dual(double value, int k) : a(value) { v[k] = 1.0; }
  template <class D>
  Dual(double value, const Eigen::MatrixBase<D>& d) : a(value), v(d) {}

  Dual& operator+=(const Dual& o) { a += o.a; v += o.v; return *this; }
  Dual& operator-=(const Dual& o) { a -= o.a; v -= o.v; return *this; }
  Dual& operator*=(const Dual& o) { v = v * o.a + o.v * a; a *= o.a; return *this; }
  Dual& operator/=(const Dual& o) { *this = *this / o; return *this; }
  Dual& operator+=(double s) { a += s; return *this; }
  Dual& operator-=(double s) { a -= s; return *this; }
  Dual& operator*=(double s) { a *= s; v *= s; return *this; }
  Dual& operator/=(double s) { a /= s; v /= s; return *this; }

  friend Dual operator+(const Dual& x) { return x; }
  friend Dual operator-(const Dual& x) { return Dual(-x.a, -x.v); }
  friend Dual operator+(const Dual& x, const Dual& y) { return Dual(x.a + y.a, x.v + y.v); }
  friend Dual operator-(const Dual& x, const Dual& y) { return Dual(x.a - y.a, x.v - y.v); }
  friend Dual operator*(const Dual& x, const Dual& y) { return Dual(x.a * y.a, x.v * y.a + y.v * x.a); }
  friend Dual operator/(const Dual& x, const Dual& y) {
    const double inv = 1.0 / y.a, q = x.a * inv;
    return Dual(q, (x.v - q * y.v) * inv);
  }
  friend Dual operator+(const Dual& x, double s) { return Dual(x.a + s, x.v); }
  friend Dual operator+(double s, const Dual& x) { return Dual(x.a + s, x.v); }
  friend Dual operator-(const Dual& x, double s) { return Dual(x.a - s, x.v); }
  friend Dual operator-(double s, const Dual& x) { return Dual(s - x.a, -x.v); }
  friend Dual operator*(const Dual& x, double s) { return Dual(x.a * s, x.v * s); }
  friend Dual operator*(double s, const Dual& x) { return Dual(x.a * s, x.v * s); }
  friend Dual operator/(const Dual& x, double s) { return Dual(x.a / s, x.v / s); }
  friend Dual operator/(double s, const Dual& x) {
    const double q = s / x.a;
    return Dual(q, x.v * (-q / x.a));
  }

  friend bool operator<(const Dual& x, const Dual& y) { return x.a < y.a; }
  friend bool operator>(const Dual& x, const Dual& y) { return x.a > y.a; }
  friend bool operator<=(const Dual& x, const Dual& y) { return x.a <= y.a; }
  friend bool operator>=(const Dual& x, const Dual& y) { return x.a >= y.a; }
  friend bool operator==(const Dual& x, const Dual& y) { return x.a == y.a; }
  friend bool operator!=(const Dual& x, const Dual& y) { return x.a != y.a; }

  // Elementary functions, found by ADL (`using std::sin; sin(x)`).
  friend Dual sqrt(const Dual& x) {
    const double s = std::sqrt(x.a);
    return Dual(s, x.v * (0.5 / s));
  }
  friend Dual sin(const Dual& x) { return Dual(std::sin(x.a), x.v * std::cos(x.a)); }
  friend Dual cos(const Dual& x) { return Dual(std::cos(x.a), x.v * -std::sin(x.a)); }
  friend Dual tan(const Dual& x) {
    const double t = std::tan(x.a);
    return Dual(t, x.v * (1.0 + t * t));
  }
  friend Dual asin(const Dual& x) { return Dual(std::asin(x.a), x.v * (1.0 / std::sqrt(1.0 - x.a * x.a))); }
  friend Dual acos(const Dual& x) { return Dual(std::acos(x.a), x.v * (-1.0 / std::sqrt(1.0 - x.a * x.a))); }
  friend Dual atan(const Dual& x) { return Dual(std::atan(x.a), x.v * (1.0 / (1.0 + x.a * x.a))); }
  friend Dual atan2(const Dual& y, const Dual& x) {
    const double d = 1.0 / (x.a * x.a + y.a * y.a);
    return Dual(std::atan2(y.a, x.a), (x.v * -y.a + y.v * x.a) * d);
  }
  friend Dual exp(const Dual& x) {
    const double e = std::exp(x.a);
    return Dual(e, x.v * e);
  }
  friend Dual log(const Dual& x) { return Dual(std::log(x.a), x.v * (1.0 / x.a)); }
  friend Dual pow(const Dual& x, double p) {
    const double r = std::pow(x.a, p);
    return Dual(r, x.v * (p * std::pow(x.a, p - 1.0)));
  }
  friend Dual abs(const Dual& x) { return x.a < 0 ? -x : x; }
  friend Dual fabs(const Dual& x) { return x.a < 0 ? -x : x; }
  friend Dual hypot(const Dual& x, const Dual& y) { return sqrt(x * x + y * y); }
  friend bool isfinite(const Dual& x) { return std::isfinite(x.a) && x.v.allFinite(); }
  friend bool isnan(const Dual& x) { return std::isnan(x.a); }
};

}  // namespace iso::solve::detail
