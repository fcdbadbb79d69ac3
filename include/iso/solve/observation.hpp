#pragma once
/// \file
/// What `solve` requires of an observation (residual model) type O, and how it differentiates it.
///
/// \code
///   struct MyObservation {
///     static constexpr int kNumResiduals = 2;                          // residual size
///     using Blocks = std::tuple<core::Block<9>, core::Block<3>>;       // parameter blocks, in order
///     template <class T>                                               // T = double, Jet, Dual
///     bool operator()(const T* camera, const T* point, T* residuals) const;
///     // optional, analytic Jacobians w.r.t. the *ambient* block parameters (kNumResiduals x kSize,
///     // row-major); each Jacobian pointer may be nullptr (not requested):
///     bool evaluate(const double* camera, const double* point, double* residuals,
///                   double* d_r_d_camera, double* d_r_d_point) const;
///   };
/// \endcode
/// Residuals must be whitened (unit variance): wrap the model in `Whitened<O>` for sigma / covariance.
/// Without `evaluate`, solve differentiates `operator()` in forward mode with its own dual number
/// (`detail::Dual`, one derivative per ambient parameter of all blocks). Returning false means "not
/// evaluable here" (e.g. point behind the camera): the solver rejects such a step.
///
/// Why not evaluable (optional, off the hot path). `operator()` / `evaluate` only say yes or no, as
/// fast as they can. An observation type may also say why, with a member
/// \code
///   core::Status why_not_evaluable(const double* const* parameters) const;   // parameters[k]: block k
/// \endcode
/// returning the cause where `operator()` would return false or give a non-finite residual there
/// (out_of_domain, invalid_argument, numerical_failure, with the offending value: "point behind the
/// camera, N_z (value 3.2; valid: N_z < 0)"), ok when it finds none. It is called only to explain a
/// failure (`explain_observation`, `Problem::explain`, the solver's failure messages), never per
/// iteration. Types without it get a generic cause ("returned false", "residual component k is
/// not finite (value)"); `Whitened<O>` forwards to O's and adds the whitened components.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "iso/core/parameter_block.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/solve/detail/dual.hpp"

namespace iso::solve {

namespace detail {
template <class Tuple>
struct BlockList;
template <class... B>
struct BlockList<std::tuple<B...>> {
  static constexpr int kCount = static_cast<int>(sizeof...(B));
  static constexpr std::array<int, sizeof...(B)> kSizes{B::kSize...};
  static constexpr int kTotalSize = (0 + ... + B::kSize);
  static std::array<core::BlockInfo, sizeof...(B)> infos() { return {core::BlockInfo::of<B>()...}; }
};

template <class O, class Seq, class = void>
struct HasEvaluate : std::false_type {};
template <class O, std::size_t... I>
struct HasEvaluate<O, std::index_sequence<I...>,
                   std::void_t<decltype(std::declval<const O&>().evaluate(
                       ((void)I, std::declval<const double*>())..., std::declval<double*>(),
                       ((void)I, std::declval<double*>())...))>> : std::true_type {};

template <class O, class = void>
struct HasWhyNotEvaluable : std::false_type {};
template <class O>
struct HasWhyNotEvaluable<O, std::void_t<decltype(std::declval<const O&>().why_not_evaluable(
                                 std::declval<const double* const*>()))>>
    : std::is_same<decltype(std::declval<const O&>().why_not_evaluable(std::declval<const double* const*>())),
                   core::Status> {};

template <class O, std::size_t... I>
bool call_evaluate(const O& o, const double* const* p, double* r, double* const* j, std::index_sequence<I...>) {
  return o.evaluate(p[I]..., r, j[I]...);
}
template <class O, class T, std::size_t... I>
bool call_functor(const O& o, const T* const* p, T* r, std::index_sequence<I...>) {
  return o(p[I]..., r);
}
}  // namespace detail

/// Number of parameter blocks of observation type O.
template <class O>
inline constexpr int kNumBlocks = detail::BlockList<typename O::Blocks>::kCount;

/// True when O has an analytic `evaluate` with the signature documented above.
template <class O>
inline constexpr bool kHasAnalyticJacobian =
    detail::HasEvaluate<O, std::make_index_sequence<static_cast<std::size_t>(kNumBlocks<O>)>>::value;

/// True when O explains its failures (`core::Status why_not_evaluable(const double* const*) const`).
template <class O>
inline constexpr bool kHasWhyNotEvaluable = detail::HasWhyNotEvaluable<O>::value;

/// Residuals (and Jacobians w.r.t. the ambient block parameters where `jacobians[k] != nullptr`) of
/// one observation. Uses `O::evaluate` when present, forward-mode autodiff of `O::operator()`
/// otherwise. Returns the observation's own success flag.
template <class O>
bool evaluate_observation(const O& obs, const double* const* params, double* residuals, double* const* jacobians) {
  constexpr int kNb = kNumBlocks<O>;
  using Seq = std::make_index_sequence<static_cast<std::size_t>(kNb)>;
  bool any = false;
  if (jacobians != nullptr)
    for (int k = 0; k < kNb; ++k) any = any || jacobians[k] != nullptr;
  if constexpr (kHasAnalyticJacobian<O>) {
    std::array<double*, static_cast<std::size_t>(kNb)> jac{};
    if (any)
      for (int k = 0; k < kNb; ++k) jac[static_cast<std::size_t>(k)] = jacobians[k];
    return detail::call_evaluate(obs, params, residuals, jac.data(), Seq{});
  } else {
    if (!any) return detail::call_functor(obs, params, residuals, Seq{});
    using List = detail::BlockList<typename O::Blocks>;
    constexpr int kN = List::kTotalSize;
    using D = detail::Dual<kN>;
    std::array<D, static_cast<std::size_t>(kN)> x;
    std::array<const D*, static_cast<std::size_t>(kNb)> ptr{};
    int off = 0;
    for (int k = 0; k < kNb; ++k) {
      ptr[static_cast<std::size_t>(k)] = x.data() + off;
      for (int i = 0; i < List::kSizes[static_cast<std::size_t>(k)]; ++i)
        x[static_cast<std::size_t>(off + i)] = D(params[k][i], off + i);
      off += List::kSizes[static_cast<std::size_t>(k)];
    }
    std::array<D, static_cast<std::size_t>(O::kNumResiduals)> r;
    if (!detail::call_functor(obs, ptr.data(), r.data(), Seq{})) return false;
    off = 0;
    for (int k = 0; k < kNb; ++k) {
      const int n = List::kSizes[static_cast<std::size_t>(k)];
      if (double* J = jacobians[k]) {
        for (int i = 0; i < O::kNumResiduals; ++i)
          for (int c = 0; c < n; ++c) J[i * n + c] = r[static_cast<std::size_t>(i)].v[off + c];
      }
      off += n;
    }
    for (int i = 0; i < O::kNumResiduals; ++i) residuals[i] = r[static_cast<std::size_t>(i)].a;
    return true;
  }
}

namespace detail {
/// The generic part of explain_observation: value-only evaluation, then finiteness of every
/// component and, with `check_norm`, of the squared norm (the solver's cost). `which` names the
/// residual in the message ("residual", "whitened residual").
template <class O>
[[gnu::cold]] core::Status generic_explanation(const O& obs, const double* const* params, const char* which,
                                               bool check_norm = true) {
  std::array<double, static_cast<std::size_t>(O::kNumResiduals)> r;
  r.fill(0.0);
  if (!evaluate_observation(obs, params, r.data(), nullptr))
    return core::Status::numerical_failure(kHasWhyNotEvaluable<O>
                                               ? "the observation returned false (not evaluable) but its "
                                                 "why_not_evaluable finds no cause"
                                               : "the observation returned false (not evaluable; its type gives no "
                                                 "cause: no why_not_evaluable)");
  double s = 0.0;
  for (int k = 0; k < O::kNumResiduals; ++k) {
    const double v = r[static_cast<std::size_t>(k)];
    if (!std::isfinite(v))
      return core::Status::numerical_failure(std::string(which) + " component " + core::to_text(k) +
                                             " is not finite (" + core::to_text(v) + ")");
    s += v * v;
  }
  if (check_norm && !std::isfinite(s)) {
    std::string vals;
    for (int k = 0; k < O::kNumResiduals && k < 8; ++k)
      vals += (k ? ", " : "") + core::to_text(r[static_cast<std::size_t>(k)]);
    return core::Status::numerical_failure("the squared norm of the " + std::string(which) +
                                           " overflows (components " + vals + ")");
  }
  return {};
}
}  // namespace detail

/// Why `obs` is not evaluable at `params` (params[k]: the values of block k): O's own
/// `why_not_evaluable` first when it has one, then the generic causes (the observation returned
/// false; residual component k not finite; its squared norm overflows). ok: evaluable with a finite
/// residual and squared norm. Cold: for messages, never on the hot path.
template <class O>
[[gnu::cold]] core::Status explain_observation(const O& obs, const double* const* params) {
  if constexpr (kHasWhyNotEvaluable<O>) {
    core::Status s = obs.why_not_evaluable(params);
    if (!s.ok()) return s;
  }
  return detail::generic_explanation(obs, params, "residual");
}

}  // namespace iso::solve
