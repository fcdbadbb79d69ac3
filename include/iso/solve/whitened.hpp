#pragma once
/// \file
/// `Whitened<O>`: the stochastic model of an observation as a decorator. With the a-priori covariance
/// K_ll = s0² Q_ll (eq 4.10.6) of the kNumResiduals observations, Q_ll = L Lᵀ (Cholesky) and the
/// whitening W = L⁻¹: the decorated residual is W r, so that the weight matrix P = Q_ll⁻¹ = Wᵀ W and
/// the solver minimises ½ Σ |W r|² (eq 4.10.1). Scalar sigma and per-component sigmas are the
/// diagonal special cases. Sigmas are in the units of the residual (px, m, rad).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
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
    for (int i = 0; i < kNumResiduals; ++i) W(i, i) = 1.0 / sigmas[i];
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

 private:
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
