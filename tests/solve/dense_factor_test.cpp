// The blocked, threaded dense Cholesky factorisation and inverse of the reduced system
// (detail/dense_factor.hpp) against Eigen's unblocked references: several panels (sizes that are
// and are not multiples of the panel), 1, 2 and 3 threads with bit-identical results, and the
// failure on a matrix that is not positive definite; each with Eigen's products and with the
// AVX2+FMA kernel (detail/dense_kernel.hpp, where the CPU has it), whose general product is
// checked against a plain triple loop for every transpose combination and edge shape.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "iso/solve/detail/dense_factor.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_dense_factor_test {

using iso::solve::detail::dense_cholesky;
using iso::solve::detail::dense_cholesky_solve_in_place;
using iso::solve::detail::dense_inverse_from_cholesky;
using iso::solve::detail::DenseKernel;
using iso::solve::detail::GemmOp;

// Selects a kernel for one scope, then restores the automatic choice.
struct KernelScope {
  explicit KernelScope(DenseKernel k) { iso::solve::detail::set_dense_kernel(k); }
  ~KernelScope() { iso::solve::detail::set_dense_kernel(DenseKernel::kAuto); }
  KernelScope(const KernelScope&) = delete;
  KernelScope& operator=(const KernelScope&) = delete;
};

namespace {

// A = B Bᵀ + n I with a fixed pseudo-random B: symmetric positive definite, condition ~ 10.
Eigen::MatrixXd spd(Eigen::Index n, unsigned seed) {
  Eigen::MatrixXd B(n, n);
  unsigned s = seed;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      s = s * 1664525u + 1013904223u;
      B(i, j) = static_cast<double>(s >> 8) / static_cast<double>(1u << 24) - 0.5;
    }
  Eigen::MatrixXd A = B * B.transpose();
  A.diagonal().array() += static_cast<double>(n);
  return A;
}

}  // namespace

TEST_CASE("general product C += alpha op(A) op(B) of every kernel equals a triple loop") {
  const int level = iso::solve::detail::dense_kernel_level();
  MESSAGE("SIMD kernel on this CPU: " << (level == 2 ? "AVX-512F" : level == 1 ? "AVX2+FMA" : "none (Eigen)"));
  const Eigen::MatrixXd P = spd(700, 5u) / 700.0, Q = spd(700, 9u) / 700.0;  // entries ~ ±0.5/700 .. 1
  struct Shape {
    Eigen::Index m, n, k;
  };
  // edges of the register tiles (8 x 6, 16 x 12), of the A slices (128, 144 rows), k slices (256, 192)
  // and B slices (512, 528 columns)
  for (const Shape sh : {Shape{1, 1, 1}, Shape{8, 6, 1}, Shape{7, 5, 3}, Shape{9, 7, 257}, Shape{129, 13, 300},
                         Shape{300, 130, 128}, Shape{40, 517, 20}, Shape{136, 12, 513}, Shape{16, 12, 1},
                         Shape{15, 11, 193}, Shape{17, 13, 385}, Shape{145, 25, 200}, Shape{33, 529, 10}}) {
    for (GemmOp opa : {GemmOp::kN, GemmOp::kT})
      for (GemmOp opb : {GemmOp::kN, GemmOp::kT})
        for (DenseKernel kern : {DenseKernel::kAuto, DenseKernel::kAvx2, DenseKernel::kEigen}) {
          CAPTURE(sh.m);
          CAPTURE(sh.n);
          CAPTURE(sh.k);
          CAPTURE(static_cast<int>(opa));
          CAPTURE(static_cast<int>(opb));
          CAPTURE(static_cast<int>(kern));
          const KernelScope scope(kern);
          const Eigen::Index lda = 700, ldb = 700, ldc = sh.m + 3;  // sub-blocks of larger matrices
          const double* a = P.data() + 11;
          const double* b = Q.data() + 5 * 700 + 2;
          auto opA = [&](Eigen::Index i, Eigen::Index p) { return opa == GemmOp::kN ? a[i + p * lda] : a[p + i * lda]; };
          auto opB = [&](Eigen::Index p, Eigen::Index j) { return opb == GemmOp::kN ? b[p + j * ldb] : b[j + p * ldb]; };
          std::vector<double> c(static_cast<std::size_t>(ldc * sh.n), 0.0), ref;
          for (std::size_t i = 0; i < c.size(); ++i) c[i] = 0.001 * static_cast<double>(i % 17);
          ref = c;
          const double alpha = -0.75;
          iso::solve::detail::gemm(sh.m, sh.n, sh.k, alpha, a, lda, opa, b, ldb, opb, c.data(), ldc);
          double worst = 0, scale = 0;
          for (Eigen::Index j = 0; j < sh.n; ++j)
            for (Eigen::Index i = 0; i < sh.m; ++i) {
              double sum = 0, abs_sum = 0;
              for (Eigen::Index p = 0; p < sh.k; ++p) {
                sum += opA(i, p) * opB(p, j);
                abs_sum += std::abs(opA(i, p) * opB(p, j));
              }
              const double want = ref[static_cast<std::size_t>(i + j * ldc)] + alpha * sum;
              worst = std::max(worst, std::abs(c[static_cast<std::size_t>(i + j * ldc)] - want));
              scale = std::max(scale, abs_sum + 1.0);
            }
          CHECK(worst <= 4e-16 * static_cast<double>(sh.k + 2) * scale);
          // the padding rows of C (between m and ldc) are never written
          bool pad_kept = true;
          for (Eigen::Index j = 0; j < sh.n; ++j)
            for (Eigen::Index i = sh.m; i < ldc; ++i)
              pad_kept = pad_kept && c[static_cast<std::size_t>(i + j * ldc)] == ref[static_cast<std::size_t>(i + j * ldc)];
          CHECK(pad_kept);
        }
  }
}

TEST_CASE("blocked dense Cholesky and inverse agree with Eigen's, the same bits for 1, 2 and 3 threads") {
  CHECK(iso::solve::detail::dense_panel(1536) == 64);
  CHECK(iso::solve::detail::dense_panel(1537) == 128);
  struct Case {
    Eigen::Index n, panel;  // panel 0: the default for n (64 for these sizes)
  };
  for (const Case cs : {Case{1, 0}, Case{7, 0}, Case{64, 0}, Case{129, 0}, Case{300, 0}, Case{517, 0}, Case{300, 128},
                        Case{517, 128}})
  for (DenseKernel kern : {DenseKernel::kAuto, DenseKernel::kAvx2, DenseKernel::kEigen}) {
    const Eigen::Index n = cs.n;
    CAPTURE(n);
    CAPTURE(cs.panel);
    CAPTURE(static_cast<int>(kern));
    const KernelScope scope(kern);
    const Eigen::MatrixXd A = spd(n, 17u + static_cast<unsigned>(n));
    Eigen::MatrixXd Aj = A;  // junk in the strict upper triangle: never read
    Aj.triangularView<Eigen::StrictlyUpper>().setConstant(1e30);
    const Eigen::LLT<Eigen::MatrixXd> ref(A);
    REQUIRE(ref.info() == Eigen::Success);
    const Eigen::MatrixXd Lref = ref.matrixL();
    const Eigen::MatrixXd Xref = ref.solve(Eigen::MatrixXd::Identity(n, n));
    std::vector<Eigen::MatrixXd> L(3), X(3);
    for (int t = 1; t <= 3; ++t) {
      auto& Lt = L[static_cast<std::size_t>(t - 1)];
      Lt = Aj;
      REQUIRE(dense_cholesky(Lt.data(), n, t, cs.panel));
      Eigen::MatrixXd lower = Lt.triangularView<Eigen::Lower>();
      CHECK((lower - Lref).cwiseAbs().maxCoeff() < 1e-12 * Lref.cwiseAbs().maxCoeff());
      CHECK((lower * lower.transpose() - A).cwiseAbs().maxCoeff() < 1e-12 * A.cwiseAbs().maxCoeff());
      auto& Xt = X[static_cast<std::size_t>(t - 1)];
      Xt.setConstant(n, n, -7.0);
      dense_inverse_from_cholesky(Lt.data(), n, Xt.data(), t, cs.panel);
      CHECK((Xt - Xref).cwiseAbs().maxCoeff() < 1e-12 * Xref.cwiseAbs().maxCoeff());
      CHECK((A * Xt - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff() < 1e-11);
      // solves: one column and a block of 70 (several column tiles)
      Eigen::MatrixXd R = A.leftCols(std::min<Eigen::Index>(n, 70));
      dense_cholesky_solve_in_place(Lt.data(), n, R, t);
      CHECK((R - Eigen::MatrixXd::Identity(n, R.cols())).cwiseAbs().maxCoeff() < 1e-11);
      Eigen::VectorXd v = A.col(0);
      auto head = v.head(n);
      dense_cholesky_solve_in_place(Lt.data(), n, head, t);
      CHECK(std::abs(v[0] - 1.0) < 1e-11);
    }
    for (int t = 2; t <= 3; ++t) {
      const auto i = static_cast<std::size_t>(t - 1);
      CHECK(Eigen::MatrixXd(L[i].triangularView<Eigen::Lower>()) == Eigen::MatrixXd(L[0].triangularView<Eigen::Lower>()));
      CHECK(X[i] == X[0]);
    }
  }
}

TEST_CASE("blocked dense Cholesky reports a matrix that is not positive definite") {
  for (Eigen::Index bad : {0, 5, 200, 299}) {
    CAPTURE(bad);
    Eigen::MatrixXd A = spd(300, 3u);
    // the pivot at `bad` becomes -1 - (a sum of squares) < 0; the ones before stay positive
    A(bad, bad) = -1.0;
    for (int t = 1; t <= 2; ++t) {
      Eigen::MatrixXd M = A;
      CHECK_FALSE(dense_cholesky(M.data(), 300, t));
    }
  }
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(140, 140);  // singular: zero pivot
  CHECK_FALSE(dense_cholesky(Z.data(), 140, 2));
}

}  // namespace iso_tests_solve_dense_factor_test
