#pragma once
/// \file
/// `LevenbergMarquardt<L>`: damped Gauss-Newton (thesis §4.10, "a damping factor to the normal
/// equations") as a trust-region method with Ceres' strategy, so that both backends take the same
/// steps: (JᵀJ + diag(clamp(JᵀJ))/radius) δx = -Jᵀr on the Jacobi-scaled Jacobian; a step is accepted
/// when (actual / predicted decrease) > min_relative_decrease, then radius /= max(1/3, 1-(2ρ-1)³);
/// otherwise radius /= ν, ν *= 2. Iterations count accepted and rejected steps.

#include "iso/solve/detail/minimizer.hpp"
#include "iso/solve/linear.hpp"
#include "iso/solve/options.hpp"
#include "iso/solve/problem.hpp"

namespace iso::solve {

template <class L = linear::SchurDense>
struct LevenbergMarquardt {
  using Linear = L;
  SolverOptions options;

  /// Adjust `problem` in place (the parameter arrays hold the estimate afterwards).
  Summary run(Problem& problem) const {
    return detail::Minimizer::run(problem, options, detail::Minimizer::Kind::kLevenbergMarquardt, L::kSchur,
                                  L::kSolver);
  }
};

}  // namespace iso::solve
