#pragma once
/// \file
/// `GaussNewton<L>`: the weighted Gauss-Newton adjustment of the thesis (eqs 4.10.2-4.10.5):
/// N δx = n with N = Aᵀ P A, n = Aᵀ P l (here in whitened form, P = I), x = x0 ⊞ δx, iterated until
/// the maximal correction, the relative cost decrease or the gradient is below its tolerance
/// (`SolverOptions`). A step that increases the cost is halved (up to max_step_halvings). Before the
/// first step the rank of N is checked (option check_datum): a missing datum returns kRankDeficient
/// with a message naming it, instead of an arbitrary solution.

#include "iso/solve/detail/minimizer.hpp"
#include "iso/solve/linear.hpp"
#include "iso/solve/options.hpp"
#include "iso/solve/problem.hpp"

namespace iso::solve {

template <class L = linear::SchurDense>
struct GaussNewton {
  using Linear = L;
  SolverOptions options;

  /// Adjust `problem` in place (the parameter arrays hold the estimate afterwards).
  Summary run(Problem& problem) const {
    return detail::Minimizer::run(problem, options, detail::Minimizer::Kind::kGaussNewton, L::kSchur, L::kSolver);
  }
};

}  // namespace iso::solve
