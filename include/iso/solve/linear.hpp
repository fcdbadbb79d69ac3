#pragma once
/// \file
/// Linear-solver policies for `GaussNewton<L>` and `LevenbergMarquardt<L>` (compile-time choice).
/// All solve the normal equations N δx = n (eq 4.10.4) of the whitened, robustified problem.
/// - `DenseLdlt`: full N dense, Cholesky/LDLT (small problems, any structure).
/// - `SparseCholesky`: full N sparse (Eigen SimplicialLDLT, AMD ordering).
/// - `SchurDense`, `SchurSparse`, `SchurPcg`: the eliminated ("point") blocks are removed by the
///   Schur complement, S = N_ff - N_fe N_ee⁻¹ N_ef; the reduced camera system S δx_f = n_f - N_fe N_ee⁻¹ n_e
///   is solved dense (Cholesky), sparse (SimplicialLDLT) or by preconditioned conjugate gradients
///   with the block-Jacobi preconditioner of S (Schur-Jacobi); then δx_e = N_ee⁻¹ (n_e - N_ef δx_f).

namespace iso::solve::linear {

enum class ReducedSolver { kDense, kSparse, kPcg };

template <bool kSchurV, ReducedSolver kSolverV>
struct Policy {
  static constexpr bool kSchur = kSchurV;
  static constexpr ReducedSolver kSolver = kSolverV;
};

using DenseLdlt = Policy<false, ReducedSolver::kDense>;
using SparseCholesky = Policy<false, ReducedSolver::kSparse>;
using SchurDense = Policy<true, ReducedSolver::kDense>;
using SchurSparse = Policy<true, ReducedSolver::kSparse>;
using SchurPcg = Policy<true, ReducedSolver::kPcg>;

/// Name of a policy ("dense-ldlt", "sparse-cholesky", "dense-schur", "sparse-schur", "pcg-schur").
template <class L>
constexpr const char* name() noexcept {
  if constexpr (!L::kSchur) return L::kSolver == ReducedSolver::kDense ? "dense-ldlt" : "sparse-cholesky";
  else if constexpr (L::kSolver == ReducedSolver::kDense) return "dense-schur";
  else if constexpr (L::kSolver == ReducedSolver::kSparse) return "sparse-schur";
  else return "pcg-schur";
}

}  // namespace iso::solve::linear
