#pragma once
/// \file
/// `Whitened<O>`: the stochastic model of an observation as a decorator. With the a-priori covariance
/// K_ll = s0² Q_ll (eq 4.10.6) of the kNumResiduals observations, Q_ll = L Lᵀ (Cholesky) and the
/// whitening W = L⁻¹: the decorated residual is W r, so that the weight matrix P = Q_ll⁻¹ = Wᵀ W and
/// the solver minimises ½ Σ |W r|² (eq 4.10.1). Scalar sigma and per-component sigmas are the
/// diagonal special cases. Sigmas are in the units of the residual (px, m, rad).
///
/// Every whitening factor must be usable in double: the factories reject (invalid_argument naming
/// the component and the value) a sigma that is zero, negative, not finite, or so small (4e-324,
/// a denormal) that 1/sigma overflows, or so large that the weight 1/sigma² underflows (below the
/// smallest normal double, ~2.2e-308: the observation would silently weigh nothing); for a full
/// covariance the same bounds on the diagonal of W. In practice sigma lies in ~[1.5e-154, 6.7e153].
/// `why_not_evaluable` (solve/observation.hpp) explains O first, then the whitened components.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/solve/observation.hpp"

namespace iso::solve {

template <class O>
class Whitened {
 public:
  static constexpr int kNumResiduals = O::kNumResiduals;
  using Blocks = typename O::Blocks;
  using Matrix = Eigen::Matrix<double, kNumResiduals, kNumResiduals, Eigen::RowMajor>;
  using Vector = Eigen::Matrix<double, kNumResiduals, 1>;

  /// Same sigma (> 0) for every component.
  static core::Result<Whitened> from_sigma(O obs, double sigma) {
    return from_sigmas(std::move(obs), Vector::Constant(sigma));
  }
  /// One sigma (> 0) per component.
  static core::Result<Whitened> from_sigmas(O obs, const Vector& sigmas) {
    for (int i = 0; i < kNumResiduals; ++i)
      if (!(sigmas[i] > 0.0) || !std::isfinite(sigmas[i]))
        return core::Status::invalid_argument("Whitened: sigma[" + core::to_text(i) + "] = " +
                                              core::to_text(sigmas[i]) + " must be finite and > 0");
    Matrix W = Matrix::Zero();
    for (int i = 0; i < kNumResiduals; ++i) {
      W(i, i) = 1.0 / sigmas[i];
      if (core::Status s = check_factor(W(i, i), i); !s.ok())
        return core::Status::invalid_argument("Whitened: sigma[" + core::to_text(i) + "] = " + core::to_text(sigmas[i]) +
                                              ": " + s.message());
    }
    return Whitened(std::move(obs), W, true);
  }
  /// Full covariance Q_ll (symmetric positive definite, units² of the residual).
  static core::Result<Whitened> from_covariance(O obs, const Matrix& covariance) {
    if (!covariance.allFinite() || (covariance - covariance.transpose()).cwiseAbs().maxCoeff() >
                                       1e-12 * covariance.cwiseAbs().maxCoeff())
      return core::Status::invalid_argument("Whitened: covariance must be finite and symmetric");
    Eigen::LLT<Eigen::Matrix<double, kNumResiduals, kNumResiduals>> llt(covariance);
    if (llt.info() != Eigen::Success)
      return core::Status::invalid_argument("Whitened: covariance is not positive definite");
    Matrix W = llt.matrixL().solve(Eigen::Matrix<double, kNumResiduals, kNumResiduals>::Identity());
    for (int i = 0; i < kNumResiduals; ++i)
      if (core::Status s = check_factor(W(i, i), i); !s.ok() || !W.row(i).allFinite())
        return core::Status::invalid_argument("Whitened: covariance[" + core::to_text(i) + "][" + core::to_text(i) +
                                              "] = " + core::to_text(covariance(i, i)) + " (conditional sigma " +
                                              core::to_text(1.0 / W(i, i)) + "): " +
                                              (s.ok() ? std::string("its whitening row is not finite") : s.message()));
    return Whitened(std::move(obs), W, false);
  }

  const O& observation() const noexcept { return obs_; }
  /// W = L⁻¹ (lower triangular).
  const Matrix& whitening() const noexcept { return w_; }

  /// Functor form, T deduced from the residual pointer (the last argument).
  template <class... Args>
  bool operator()(Args... args) const {
    return call(std::forward_as_tuple(args...), std::make_index_sequence<sizeof...(Args) - 1>{});
  }

  /// Analytic form, present when O has one.
  template <class... Args, class OO = O, std::enable_if_t<kHasAnalyticJacobian<OO>, int> = 0>
  bool evaluate(Args... args) const {
    auto tup = std::forward_as_tuple(args...);
    constexpr std::size_t kNb = static_cast<std::size_t>(kNumBlocks<O>);
    if (!std::apply([this](auto... a) { return obs_.evaluate(a...); }, tup)) return false;
    double* r = std::get<kNb>(tup);
    apply_w(r, 1);
    apply_jac(tup, std::make_index_sequence<kNb>{});
    return true;
  }

  /// Why not evaluable (solve/observation.hpp): O's cause (its own why_not_evaluable or the
  /// generic one, on the unwhitened residual), else a whitened component that is not finite (with
  /// the unwhitened value and the factor). Cold.
  [[gnu::cold]] core::Status why_not_evaluable(const double* const* parameters) const {
    // O's cause; its squared norm does not matter (the solver sees W r)
    if constexpr (kHasWhyNotEvaluable<O>) {
      if (core::Status s = obs_.why_not_evaluable(parameters); !s.ok()) return s;
    }
    if (core::Status s = detail::generic_explanation(obs_, parameters, "residual", false); !s.ok()) return s;
    std::array<double, static_cast<std::size_t>(kNumResiduals)> raw, r;
    raw.fill(0.0);
    if (!evaluate_observation(obs_, parameters, raw.data(), nullptr)) return {};  // explained above
    r = raw;
    apply_w(r.data(), 1);
    for (int i = 0; i < kNumResiduals; ++i)
      if (!std::isfinite(r[static_cast<std::size_t>(i)]))
        return core::Status::numerical_failure(
            "whitened residual component " + core::to_text(i) + " is not finite (" +
            core::to_text(r[static_cast<std::size_t>(i)]) + " = " + core::to_text(w_(i, i)) + " x residual " +
            core::to_text(raw[static_cast<std::size_t>(i)]) + (diagonal_ ? std::string() : std::string(" + ...")) + ")");
    return detail::generic_explanation(*this, parameters, "whitened residual");
  }

 private:
  // 1/sigma finite and its square (the weight) a normal double: neither inf nor silently 0.
  static core::Status check_factor(double w, int i) {
    if (!std::isfinite(w) || !std::isfinite(w * w))
      return core::Status::invalid_argument("the whitening factor 1/sigma = " + core::to_text(w) + " of component " +
                                            core::to_text(i) + " overflows (the weight 1/sigma^2 must be a finite double)");
    if (!(w * w >= std::numeric_limits<double>::min()))
      return core::Status::invalid_argument("the weight 1/sigma^2 = " + core::to_text(w * w) + " of component " +
                                            core::to_text(i) + " underflows (below the smallest normal double " +
                                            core::to_text(std::numeric_limits<double>::min()) + ")");
    return {};
  }

  Whitened(O obs, const Matrix& w, bool diagonal) : obs_(std::move(obs)), w_(w), diagonal_(diagonal) {}

  template <class T>
  void apply_w(T* r, int cols) const {
    // r (kNumResiduals x cols, row-major) <- W r, W lower triangular: go bottom-up in place.
    for (int c = 0; c < cols; ++c) {
      for (int i = kNumResiduals - 1; i >= 0; --i) {
        T acc = T(w_(i, i)) * r[i * cols + c];
        if (!diagonal_)
          for (int k = 0; k < i; ++k) acc += T(w_(i, k)) * r[k * cols + c];
        r[i * cols + c] = acc;
      }
    }
  }
  template <class Tup, std::size_t... I>
  void apply_jac(Tup& tup, std::index_sequence<I...>) const {
    constexpr std::size_t kNb = sizeof...(I);
    constexpr auto sizes = detail::BlockList<Blocks>::kSizes;
    ((std::get<kNb + 1 + I>(tup) != nullptr ? apply_w(std::get<kNb + 1 + I>(tup), sizes[I]) : void()), ...);
  }
  template <class Tup, std::size_t... I>
  bool call(Tup tup, std::index_sequence<I...>) const {
    constexpr std::size_t kLast = sizeof...(I);
    auto* r = std::get<kLast>(tup);
    if (!obs_(std::get<I>(tup)..., r)) return false;
    apply_w(r, 1);
    return true;
  }

  O obs_;
  Matrix w_;
  bool diagonal_ = true;
};

}  // namespace iso::solve
