#pragma once
// Dense Cholesky factorisation S = L Lᵀ and the inverse S⁻¹ from L, blocked, with the level-3 work
// (triangular panel solves, trailing updates, products with the inverse) split over threads in
// fixed tiles: every tile is one product of fixed shape, so the result is the same for every thread
// count. The products run through `gemm` (dense_kernel.hpp: AVX2+FMA when the CPU has it).
// Private to module solve (the dense reduced camera system).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>

#include "iso/solve/detail/buffer.hpp"
#include "iso/solve/detail/dense_kernel.hpp"
#include "iso/solve/detail/parallel.hpp"

namespace iso::solve::detail {

/// Columns per panel of the factorisation / inverse, also the rows or columns of a parallel tile:
/// 64 up to n = 1536 (the serial panel factorisation and the triangular panel solves weigh less,
/// and small systems split into more tiles: a BAL-size S of 441 unknowns factorises 1.2-1.4x
/// faster), 128 above (longer products: 1.2x faster at n = 2830). A function of n only, so the
/// bits do not depend on the thread count.
inline Eigen::Index dense_panel(Eigen::Index n) { return n <= 1536 ? 64 : 128; }

/// Right-looking blocked Cholesky in place on the lower triangle of the column-major n x n matrix at
/// `a` (the strict upper triangle is neither read nor kept meaningful): per panel of kb = `panel`
/// columns, the diagonal block L11 (Eigen's LLT), the panel below L21 = A21 L11⁻ᵀ (row tiles) and
/// the trailing update A22 -= L21 L21ᵀ (lower part, column tiles, widest first). False on a
/// non-positive pivot (the matrix is not positive definite).
template <class Scalar>
bool dense_cholesky(Scalar* a, Eigen::Index n, int threads, Eigen::Index panel = 0) {
  if (panel <= 0) panel = dense_panel(n);
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Eigen::Map<Mat> A(a, n, n);
  for (Eigen::Index k0 = 0; k0 < n; k0 += panel) {
    const Eigen::Index kb = std::min(panel, n - k0), r0 = k0 + kb, nr = n - r0;
    Eigen::Ref<Mat> A11 = A.block(k0, k0, kb, kb);
    Eigen::LLT<Eigen::Ref<Mat>, Eigen::Lower> llt(A11);
    if (llt.info() != Eigen::Success) return false;
    if (nr == 0) break;
    const auto L11 = A.block(k0, k0, kb, kb);
    parallel_chunks(threads, static_cast<int>(nr), static_cast<int>(panel), [&](int, int b, int e) {
      L11.transpose().template triangularView<Eigen::Upper>().template solveInPlace<Eigen::OnTheRight>(
          A.block(r0 + b, k0, e - b, kb));
    });
    // tile [b, e): columns r0 + b .. r0 + e of the trailing matrix, rows from r0 + b down (the
    // upper part of the diagonal square is updated too, never read)
    parallel_chunks(threads, static_cast<int>(nr), static_cast<int>(panel), [&](int, int b, int e) {
      const Eigen::Index c0 = r0 + b, w = e - b, h = n - c0;
      gemm<Scalar>(h, w, kb, Scalar(-1), a + c0 + k0 * n, n, GemmOp::kN, a + c0 + k0 * n, n, GemmOp::kT, a + c0 + c0 * n, n);
    });
  }
  return true;
}

/// X = S⁻¹ (full symmetric, column-major n x n at `x`) from the factor of dense_cholesky (lower
/// triangle at `l`), by panels J of `panel` columns from the last (default dense_panel(n)), with R
/// the rows below J:
///   U = L_RJ L_JJ⁻¹,  X_RJ = -X_RR U,  X_JJ = L_JJ⁻ᵀ L_JJ⁻¹ - Uᵀ X_RJ
/// (the Takahashi recurrence in blocks; about 2/3 n³ flops). X_RJ and U in row tiles, the update of
/// X_JJ in column tiles.
template <class Scalar>
void dense_inverse_from_cholesky(const Scalar* l, Eigen::Index n, Scalar* x, int threads, Eigen::Index panel = 0) {
  if (panel <= 0) panel = dense_panel(n);
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Eigen::Map<const Mat> L(l, n, n);
  Eigen::Map<Mat> X(x, n, n);
  Mat Wi;
  if (n == 0) return;
  // U (nr x nc, nr growing from panel to panel) in one buffer on huge pages: a fresh matrix per
  // panel had touched 4 n² bytes of new 4 KiB pages (about 110 ms for n = 2830 on the 2-core VM)
  BigVector<Scalar> ubuf(static_cast<std::size_t>(n) * static_cast<std::size_t>(std::min(panel, n)));
  for (Eigen::Index j0 = ((n - 1) / panel) * panel; j0 >= 0; j0 -= panel) {
    const Eigen::Index nc = std::min(panel, n - j0), r0 = j0 + nc, nr = n - r0;
    Wi = L.block(j0, j0, nc, nc).template triangularView<Eigen::Lower>().solve(Mat::Identity(nc, nc));
    X.block(j0, j0, nc, nc).noalias() = Wi.transpose() * Wi;
    if (nr == 0) continue;
    Eigen::Map<Mat> U(ubuf.data(), nr, nc);
    U.setZero();
    parallel_chunks(threads, static_cast<int>(nr), static_cast<int>(panel), [&](int, int b, int e) {
      gemm<Scalar>(e - b, nc, nc, Scalar(1), l + (r0 + b) + j0 * n, n, GemmOp::kN, Wi.data(), nc, GemmOp::kN,
                   U.data() + b, nr);
    });
    parallel_chunks(threads, static_cast<int>(nr), static_cast<int>(panel), [&](int, int b, int e) {
      X.block(r0 + b, j0, e - b, nc).setZero();
      gemm<Scalar>(e - b, nc, nr, Scalar(-1), x + (r0 + b) + r0 * n, n, GemmOp::kN, U.data(), nr, GemmOp::kN,
                   x + (r0 + b) + j0 * n, n);
    });
    X.block(j0, r0, nc, nr) = X.block(r0, j0, nr, nc).transpose();
    parallel_chunks(threads, static_cast<int>(nc), 32, [&](int, int b, int e) {
      gemm<Scalar>(nc, e - b, nr, Scalar(-1), U.data(), nr, GemmOp::kT, x + r0 + (j0 + b) * n, n, GemmOp::kN,
                   x + j0 + (j0 + b) * n, n);
    });
  }
}

/// B := S⁻¹ B with the factor of dense_cholesky (two triangular solves; column tiles of 32, a
/// vector right-hand side in one piece).
template <class Scalar, class Derived>
void dense_cholesky_solve_in_place(const Scalar* l, Eigen::Index n, Eigen::MatrixBase<Derived>& B, int threads) {
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Eigen::Map<const Mat> L(l, n, n);
  if constexpr (Derived::ColsAtCompileTime == 1) {  // one right-hand side: Eigen's vector solves
    static_cast<void>(threads);                     // (no blocking workspace on the heap)
    L.template triangularView<Eigen::Lower>().solveInPlace(B);
    L.transpose().template triangularView<Eigen::Upper>().solveInPlace(B);
  } else {
    parallel_chunks(threads, static_cast<int>(B.cols()), 32, [&](int, int b, int e) {
      auto Bc = B.middleCols(b, e - b);
      L.template triangularView<Eigen::Lower>().solveInPlace(Bc);
      L.transpose().template triangularView<Eigen::Upper>().solveInPlace(Bc);
    });
  }
}

}  // namespace iso::solve::detail
