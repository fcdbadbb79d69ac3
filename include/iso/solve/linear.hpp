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
/// - `SchurAuto`: dense or sparse by the structure, decided once per solve from the block pattern
///   of S (solve::detail::DenseChoice{2000, 0.10}, as the covariances decide): dense up to 2000
///   unknowns, or up to 4000 when the pattern fills at least a tenth of S (aerial blocks at two
///   flying heights), sparse above. Measured on the simulated blocks (docs/scale.md): the 287-image
///   fw1 block (2733 unknowns in S, 39 % full) solves 5x faster dense, the 500-image nadir block
///   (3000 unknowns, sparse pattern) 1.8x faster sparse.

namespace iso::solve::linear {

/// kAuto is resolved to kDense or kSparse when the solver builds the structure.
enum class ReducedSolver { kDense, kSparse, kPcg, kAuto };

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
using SchurAuto = Policy<true, ReducedSolver::kAuto>;

/// Name of a policy ("dense-ldlt", "sparse-cholesky", "dense-schur", "sparse-schur", "pcg-schur",
/// "auto-schur").
template <class L>
constexpr const char* name() noexcept {
  if constexpr (!L::kSchur) return L::kSolver == ReducedSolver::kDense ? "dense-ldlt" : "sparse-cholesky";
  else if constexpr (L::kSolver == ReducedSolver::kAuto) return "auto-schur";
  else if constexpr (L::kSolver == ReducedSolver::kDense) return "dense-schur";
  else if constexpr (L::kSolver == ReducedSolver::kSparse) return "sparse-schur";
  else return "pcg-schur";
}

}  // namespace iso::solve::linear
