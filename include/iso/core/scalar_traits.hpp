#pragma once
/// \file
/// Scalar traits: what iso needs to know about a scalar type T (double, float, ceres::Jet<double, N>
/// or a user type with the same interface). Kernels never name ceres: a Jet is recognised
/// structurally (public members `a` (value) and `v` (derivative vector)), so the core does not depend
/// on Ceres.

#include <cmath>
#include <limits>
#include <type_traits>

namespace iso::core {

namespace detail {
template <class T, class = void>
struct HasJetMembers : std::false_type {};
template <class T>
struct HasJetMembers<T, std::void_t<decltype(std::declval<const T&>().a),
                                    decltype(std::declval<const T&>().v)>> : std::true_type {};
}  // namespace detail

/// True for dual-number (autodiff) scalars such as ceres::Jet: anything with members `a` and `v`.
template <class T>
inline constexpr bool kIsJet = detail::HasJetMembers<T>::value;

/// Traits of a scalar type. `Real` is the underlying floating-point type: `T` itself for float and
/// double, the value type of a Jet otherwise.
template <class T, class = void>
struct ScalarTraits {
  static_assert(std::is_floating_point_v<T>, "iso: unsupported scalar type (need float, double or a Jet)");
  using Real = T;
  static constexpr bool kIsAutodiff = false;
  static constexpr Real value(const T& x) noexcept { return x; }
};

template <class T>
struct ScalarTraits<T, std::enable_if_t<kIsJet<T>>> {
  using Real = std::decay_t<decltype(std::declval<const T&>().a)>;
  static constexpr bool kIsAutodiff = true;
  static constexpr Real value(const T& x) noexcept { return x.a; }
};

/// Underlying real type of a scalar (double for Jet<double, N>).
template <class T>
using RealOf = typename ScalarTraits<T>::Real;

/// The value part of a scalar: x for float/double, x.a for a Jet. Use it only for branching
/// decisions (domain checks, series switches), never to build a result: that would drop derivatives.
template <class T>
constexpr RealOf<T> value_of(const T& x) noexcept {
  return ScalarTraits<T>::value(x);
}

/// Machine epsilon of the scalar's real type.
template <class T>
constexpr RealOf<T> epsilon() noexcept {
  return std::numeric_limits<RealOf<T>>::epsilon();
}

/// Pi in the requested real type.
template <class R = double>
inline constexpr R kPi = static_cast<R>(3.141592653589793238462643383279502884L);

/// True when the value part of x is finite (not NaN, not +-inf).
template <class T>
bool is_finite(const T& x) noexcept {
  using std::isfinite;
  return isfinite(value_of(x));
}

/// Convert a real constant into scalar T (a Jet with zero derivative part).
template <class T>
constexpr T constant(double c) {
  return T(static_cast<RealOf<T>>(c));
}

}  // namespace iso::core
