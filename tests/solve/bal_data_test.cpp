// Real data: BAL ladybug-49 and trafalgar-21 (Agarwal et al. 2010) with LM + dense Schur against
// the Ceres 2.1 DENSE_SCHUR reference run of bundle_adjuster (issue 5): same initial cost (same
// model, same data), and after the same number of iterations a cost no higher than Ceres'.
#include <doctest/doctest.h>

#include "examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_bal_data_test {

using namespace iso::solve;

namespace {
Summary run_bal(const char* file, int iterations) {
  auto d = iso_examples::read_bal(ISO_REQUIRE_DATA(file));
  REQUIRE(d.ok());
  Problem p;
  REQUIRE(iso_examples::build_bal_problem(*d, p).ok());
  SolverOptions o;
  o.max_iterations = iterations;
  o.num_threads = 2;
  return solve(p, LevenbergMarquardt<linear::SchurDense>{o});
}
}  // namespace

TEST_CASE("BAL ladybug-49: LM reaches Ceres' cost after 20 iterations") {
  const Summary s = run_bal("bal/problem-49-7776-pre.txt", 20);
  CHECK(s.initial_cost == doctest::Approx(8.509125e5).epsilon(1e-6));  // the reference has 7 digits
  CHECK(s.iterations == 20);
  CHECK(s.final_cost <= 1.334524e4 * (1 + 1e-4));
  CHECK(s.final_cost > 1.2e4);
}

TEST_CASE("BAL trafalgar-21: LM reaches Ceres' converged cost") {
  const Summary s = run_bal("bal/problem-21-11315-pre.txt", 20);
  CHECK(s.initial_cost == doctest::Approx(4.413239e6).epsilon(1e-6));
  CHECK(s.final_cost <= 3.037864e4 * (1 + 1e-4));
  CHECK(s.final_cost > 2.9e4);
}
}  // namespace iso_tests_solve_bal_data_test
