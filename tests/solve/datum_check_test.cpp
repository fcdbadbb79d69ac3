// The datum check without an eigendecomposition of a regular system (issue 24): the relative pivots
// of the solver's Cholesky factorisation decide a regular system; the rank analysis (dense
// eigenvalues, or subspace inverse iteration at scale) runs only when they are suspicious.
// Truth: a free bundle network has exactly 7 datum defects (3 translations, 3 rotations, scale), k
// disconnected free networks 7 k; the dense eigendecomposition is the oracle of the subspace method.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include "examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_datum_check_test {

using namespace iso::solve;
namespace sd = iso::solve::detail;

namespace {
// k independent free BAL networks in one problem (each camera 9 unknowns: pose, focal, 2 distortion)
struct Networks {
  std::vector<iso_examples::BalData> data;
  Problem problem;
  Networks(int k, int cameras, int points, bool minimal_constraints = false) {
    data.reserve(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) data.push_back(iso_examples::simulate_bal(cameras, points, 11u + static_cast<unsigned>(i)));
    for (auto& d : data) {
      REQUIRE(iso_examples::build_bal_problem(d, problem).ok());
      if (minimal_constraints) {  // pose of camera 0 and one coordinate of camera 1 (scale)
        REQUIRE(problem.set_fixed_subset(d.cameras.data(), {0, 1, 2, 3, 4, 5}).ok());
        REQUIRE(problem.set_fixed_subset(d.cameras.data() + 9, {5}).ok());
      }
    }
  }
};

// The reduced system at the current values (undamped), as the covariance set-up builds it.
struct Reduced {
  sd::Structure st;
  std::unique_ptr<sd::LinearizationT<void>> lin;
  std::unique_ptr<sd::ReducedSystemT<void>> rs;
  Reduced(const Problem& p, bool dense) {
    REQUIRE(sd::build_structure<void>(p, true, sd::DenseChoice::always(dense), st).ok());
    lin = std::make_unique<sd::LinearizationT<void>>(p, st);
    double cost = 0;
    REQUIRE(lin->evaluate(true, 1, cost));
    rs = std::make_unique<sd::ReducedSystemT<void>>(st, dense ? linear::ReducedSolver::kDense : linear::ReducedSolver::kSparse);
    build();
  }
  void build() { rs->build(*lin, sd::fixed_diagonal<void>(st), 1); }
};

int defect_of(const std::string& message) {
  const auto at = message.find("rank defect ");
  if (at == std::string::npos) return -1;
  std::size_t p = at + 12;
  if (message.compare(p, 9, "at least ") == 0) p += 9;
  return std::stoi(message.substr(p));
}
}  // namespace

TEST_CASE("datum check: a regular network passes on its pivots, a free one is caught by them") {
  for (const bool dense : {true, false}) {
    CAPTURE(dense);
    Networks fixed(1, 6, 40, true);
    Reduced r(fixed.problem, dense);
    CHECK(r.rs->factorize().ok());
    // regular: every relative pivot well above the threshold (no rank analysis needed)
    CHECK(r.rs->min_relative_pivot() > sd::kDatumPivotSuspect);
    CHECK(r.rs->min_relative_pivot() <= 1.0);
    r.build();
    CHECK(sd::factorize_with_datum_check(fixed.problem, r.st, *r.rs, [&] { r.build(); }).ok());

    Networks free(1, 6, 40, false);
    Reduced f(free.problem, dense);
    const iso::core::Status fs = f.rs->factorize();
    // the defect drives a pivot to rounding level (or the factorisation fails)
    CHECK((!fs.ok() || f.rs->min_relative_pivot() < 1e-10));
    std::vector<int> blocks;
    f.build();  // the dense factorisation overwrote S
    const iso::core::Status ds = sd::factorize_with_datum_check(free.problem, f.st, *f.rs, [&] { f.build(); }, &blocks);
    CHECK(ds.code() == iso::core::StatusCode::kRankDeficient);
    CHECK(defect_of(ds.message()) == 7);
    CHECK_FALSE(blocks.empty());
  }
}

namespace {
double scaled_lambda_min(const Reduced& r) {
  Eigen::MatrixXd S = r.rs->dense_s();
  Eigen::VectorXd d = S.diagonal().cwiseSqrt().cwiseInverse();
  S = d.asDiagonal() * S * d.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}
// A prior of sigma `sigma` on every camera coordinate: a free network becomes regular with tiny
// eigenvalues in the 7 datum directions (a near defect).
struct CameraPrior {
  static constexpr int kNumResiduals = 9;
  using Blocks = std::tuple<iso::core::Block<9>>;
  std::array<double, 9> x0{};
  double sigma = 1.0;
  template <class T>
  bool operator()(const T* c, T* r) const {
    for (int k = 0; k < 9; ++k) r[k] = (c[k] - T(x0[static_cast<std::size_t>(k)])) / T(sigma);
    return true;
  }
};
}  // namespace

TEST_CASE("datum check: the inverse-iteration estimate bounds the smallest eigenvalue and catches near defects") {
  for (const bool dense : {true, false}) {
    CAPTURE(dense);
    Networks fixed(1, 6, 40, true);
    Reduced r(fixed.problem, dense);
    const double truth = scaled_lambda_min(r);
    REQUIRE(r.rs->factorize().ok());
    const double est = r.rs->min_scaled_eigenvalue_estimate();
    CHECK(est >= truth * (1 - 1e-9));
    CHECK(est <= 10 * truth);
    // a BAL network with free focal lengths and distortion is weak (λ_min ~ 7e-8 < the threshold):
    // the rank analysis runs and finds it regular
    r.build();
    CHECK(sd::factorize_with_datum_check(fixed.problem, r.st, *r.rs, [&] { r.build(); }).ok());
  }
  // near defects: weak priors on the cameras of a free network; sigma 1 leaves it regular (the
  // check passes), sigma 1e3 puts the datum eigenvalues under 1e-10 λ_max (the analysis names it)
  for (const double sigma : {1.0, 1e3}) {
    CAPTURE(sigma);
    Networks free(1, 6, 40);
    for (int c = 0; c < 6; ++c) {
      CameraPrior pr;
      for (int k = 0; k < 9; ++k) pr.x0[static_cast<std::size_t>(k)] = free.data[0].cameras[static_cast<std::size_t>(9 * c + k)];
      pr.sigma = sigma;
      REQUIRE(free.problem.add_residual_block(pr, free.data[0].cameras.data() + 9 * c).ok());
    }
    Reduced r(free.problem, true);
    const double truth = scaled_lambda_min(r);
    const iso::core::Status s = sd::factorize_with_datum_check(free.problem, r.st, *r.rs, [&] { r.build(); });
    if (sigma < 1e2) {
      CHECK(truth > 1e-10 * 4);
      CHECK(s.ok());
    } else {
      CHECK(truth < 1e-10);
      CHECK(s.code() == iso::core::StatusCode::kRankDeficient);
      CHECK(defect_of(s.message()) == 7);
    }
  }
}

TEST_CASE("datum check: the subspace rank analysis finds the eigendecomposition's defect and blocks") {
  Networks free(1, 8, 60);
  Reduced r(free.problem, true);
  std::vector<int> be, bs;
  const auto se = sd::datum_status(free.problem, r.st, *r.rs, &be, sd::NullSpaceMethod::kEigen);
  const auto ss = sd::datum_status(free.problem, r.st, *r.rs, &bs, sd::NullSpaceMethod::kSubspace);
  CHECK(defect_of(se.message()) == 7);
  CHECK(defect_of(ss.message()) == 7);
  CHECK(ss.message().find("at least") == std::string::npos);
  // both name the same blocks carrying the null space (all 8 cameras of a free network)
  CHECK(std::set<int>(be.begin(), be.end()) == std::set<int>(bs.begin(), bs.end()));
  CHECK(be.size() == 8u);
}

TEST_CASE("datum check: disconnected free networks add their defects, the subspace method says 'at least'") {
  Networks three(3, 5, 30);  // 21 defects: below the 24 subspace vectors
  Reduced r3(three.problem, false);
  CHECK(defect_of(sd::datum_status(three.problem, r3.st, *r3.rs, nullptr, sd::NullSpaceMethod::kEigen).message()) == 21);
  CHECK(defect_of(sd::datum_status(three.problem, r3.st, *r3.rs, nullptr, sd::NullSpaceMethod::kSubspace).message()) == 21);
  Networks four(4, 5, 30);  // 28 defects: the 24 vectors saturate
  Reduced r4(four.problem, false);
  CHECK(defect_of(sd::datum_status(four.problem, r4.st, *r4.rs, nullptr, sd::NullSpaceMethod::kEigen).message()) == 28);
  const auto s4 = sd::datum_status(four.problem, r4.st, *r4.rs, nullptr, sd::NullSpaceMethod::kSubspace);
  CHECK(s4.message().find("rank defect at least 24") != std::string::npos);
}

TEST_CASE("datum check: covariance, statistics and datum_report name a free network at any size") {
  Networks free(1, 6, 40);
  for (const int dense_limit : {2000, 10}) {  // dense and sparse storage of S
    CAPTURE(dense_limit);
    CovarianceOptions co;
    co.dense_limit = dense_limit;
    const auto c = covariance(free.problem, {free.data[0].cameras.data()}, co);
    REQUIRE_FALSE(c.ok());
    CHECK(c.status().code() == iso::core::StatusCode::kRankDeficient);
    CHECK(defect_of(c.status().message()) == 7);
    StatisticsOptions so;
    so.dense_limit = dense_limit;
    const auto st = statistics(free.problem, so);
    REQUIRE_FALSE(st.ok());
    CHECK(defect_of(st.status().message()) == 7);
  }
  const DatumReport rep = datum_report(free.problem);
  CHECK(defect_of(rep.status.message()) == 7);
  CHECK(rep.free_blocks.size() == 6u);
  Networks fixed(1, 6, 40, true);
  const DatumReport ok = datum_report(fixed.problem);
  CHECK(ok.status.ok());
  CHECK(ok.free_blocks.empty());
}

}  // namespace iso_tests_solve_datum_check_test
