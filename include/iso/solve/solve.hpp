#pragma once
/// \file
/// `solve(problem, backend)`: compile-time solver selection. The backend's type picks the
/// implementation, its value carries the options:
/// \code
///   solve(problem, GaussNewton<linear::SchurDense>{options});
///   solve(problem, LevenbergMarquardt<linear::SchurPcg>{options});
///   solve(problem, iso::ceres::Backend{ceres_options});   // module iso::ceres
/// \endcode
/// A backend is any type with `Summary run(Problem&) const` (trait `kIsBackend`).

#include <type_traits>
#include <utility>

#include "iso/solve/options.hpp"
#include "iso/solve/problem.hpp"

namespace iso::solve {

namespace detail {
template <class B, class = void>
struct IsBackend : std::false_type {};
template <class B>
struct IsBackend<B, std::void_t<decltype(std::declval<const B&>().run(std::declval<Problem&>()))>>
    : std::is_same<decltype(std::declval<const B&>().run(std::declval<Problem&>())), Summary> {};
}  // namespace detail

/// True when B can adjust a Problem.
template <class B>
inline constexpr bool kIsBackend = detail::IsBackend<B>::value;

/// Adjust `problem` with `backend`; the parameter arrays hold the estimate afterwards.
template <class Backend>
Summary solve(Problem& problem, const Backend& backend) {
  static_assert(kIsBackend<Backend>, "solve: the backend needs `Summary run(Problem&) const`");
  return backend.run(problem);
}

}  // namespace iso::solve
