// The blocked, threaded dense Cholesky factorisation and inverse of the reduced system
// (detail/dense_factor.hpp) against Eigen's unblocked references: several panels (sizes that are
// and are not multiples of the panel), 1, 2 and 3 threads with bit-identical results, and the
// failure on a matrix that is not positive definite.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "iso/solve/detail/dense_factor.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_dense_factor_test {

using iso::solve::detail::dense_cholesky;
using iso::solve::detail::dense_cholesky_solve_in_place;
using iso::solve::detail::dense_inverse_from_cholesky;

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

TEST_CASE("blocked dense Cholesky and inverse agree with Eigen's, the same bits for 1, 2 and 3 threads") {
  for (Eigen::Index n : {1, 7, 128, 129, 300, 517}) {
    CAPTURE(n);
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
      REQUIRE(dense_cholesky(Lt.data(), n, t));
      Eigen::MatrixXd lower = Lt.triangularView<Eigen::Lower>();
      CHECK((lower - Lref).cwiseAbs().maxCoeff() < 1e-12 * Lref.cwiseAbs().maxCoeff());
      CHECK((lower * lower.transpose() - A).cwiseAbs().maxCoeff() < 1e-12 * A.cwiseAbs().maxCoeff());
      auto& Xt = X[static_cast<std::size_t>(t - 1)];
      Xt.setConstant(n, n, -7.0);
      dense_inverse_from_cholesky(Lt.data(), n, Xt.data(), t);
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
