#pragma once
// Small dense Levenberg-Marquardt for the handful of IMU calibration parameters (9 per triad).
// The residual functor fills r (size fixed by the first call) and, when J != nullptr, the Jacobian
// dr/dp (rows = residuals). A null-Jacobian functor is differentiated by central differences.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::imu::detail {

struct LmOptions {
  int max_iterations = 100;
  double relative_cost_tolerance = 1e-12;
  double step_tolerance = 1e-12;  // relative to |p| + step_tolerance
  double initial_lambda = 1e-3;
  bool numeric_jacobian = false;  // central differences instead of the functor's Jacobian
};

struct LmResult {
  Eigen::VectorXd params;
  Eigen::MatrixXd covariance;  // s0^2 (J^T J)^-1 at the solution
  double initial_cost = 0.0;   // 0.5 |r|^2
  double final_cost = 0.0;
  double s0 = 0.0;             // sqrt(|r|^2 / (n - u))
  int iterations = 0;
  int num_residuals = 0;
};

using LmFunctor = std::function<bool(const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd* J)>;

template <class Lazy = void>
bool lm_evaluate(const LmFunctor& f, const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd* J,
                        bool numeric) {
  if (!numeric || J == nullptr) return f(p, r, J);
  if (!f(p, r, nullptr)) return false;
  J->resize(r.size(), p.size());
  Eigen::VectorXd rp, rm;
  for (int k = 0; k < p.size(); ++k) {
    const double h = 1e-6 * (std::abs(p(k)) + 1e-3);
    Eigen::VectorXd pp = p, pm = p;
    pp(k) += h;
    pm(k) -= h;
    if (!f(pp, rp, nullptr) || !f(pm, rm, nullptr)) return false;
    J->col(k) = (rp - rm) / (2.0 * h);
  }
  return true;
}

template <class Lazy = void>
core::Result<LmResult> levenberg_marquardt(const LmFunctor& f, Eigen::VectorXd p, const LmOptions& opt,
                                                  const std::string& what) {
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  if (!lm_evaluate(f, p, r, &J, opt.numeric_jacobian) || !r.allFinite() || !J.allFinite())
    return core::Status::numerical_failure(what + ": residuals not finite at the initial parameters");
  const int n = static_cast<int>(r.size()), u = static_cast<int>(p.size());
  if (n <= u)
    return core::Status::rank_deficient(what + ": " + core::to_text(n) + " residuals for " + core::to_text(u) +
                                        " parameters (need more than " + core::to_text(u) + ")");
  LmResult out;
  out.num_residuals = n;
  double cost = 0.5 * r.squaredNorm();
  out.initial_cost = cost;
  double lambda = opt.initial_lambda;
  int it = 0;
  bool converged = false;
  for (; it < opt.max_iterations && !converged; ++it) {
    const Eigen::MatrixXd N = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::MatrixXd A = N;
      A.diagonal() += lambda * N.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd dp = A.ldlt().solve(-g);
      if (!dp.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd pn = p + dp;
      Eigen::VectorXd rn;
      if (!f(pn, rn, nullptr) || !rn.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      const double cn = 0.5 * rn.squaredNorm();
      if (cn < cost) {
        const double rel = (cost - cn) / std::max(cost, std::numeric_limits<double>::min());
        const double step = dp.norm() / (p.norm() + opt.step_tolerance);
        p = pn;
        cost = cn;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (!lm_evaluate(f, p, r, &J, opt.numeric_jacobian))
          return core::Status::numerical_failure(what + ": Jacobian evaluation failed");
        converged = rel < opt.relative_cost_tolerance || step < opt.step_tolerance;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;  // no decrease possible: at the minimum within round-off
  }
  out.iterations = it;
  out.params = p;
  out.final_cost = cost;
  out.s0 = std::sqrt(2.0 * cost / static_cast<double>(n - u));
  const Eigen::MatrixXd N = J.transpose() * J;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(N);
  const double dmax = N.diagonal().maxCoeff();
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= 1e-14 * dmax)
    return core::Status::rank_deficient(what + ": normal matrix singular at the solution (the static poses do not "
                                               "constrain every parameter; use more, well distributed orientations)");
  out.covariance = out.s0 * out.s0 * ldlt.solve(Eigen::MatrixXd::Identity(u, u));
  return out;
}

}  // namespace iso::imu::detail
