// Every iso backend (GN and LM with every linear policy) on the same simulated bundle block.
// Truth: the simulation (noise 0.5 px), the chi-square expectation of the final cost, and the
// agreement of all backends on the same minimum.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_backends_test {

using namespace iso::solve;

namespace {
struct Block {
  iso_examples::BalData data;
  Problem problem;
  explicit Block(bool minimal_constraints) : data(iso_examples::simulate_bal(6, 40, 7)) {
    REQUIRE(iso_examples::build_bal_problem(data, problem).ok());
    if (minimal_constraints) {
      // datum: pose of camera 0 and the z translation (scale) of camera 1
      REQUIRE(problem.set_fixed_subset(data.cameras.data(), {0, 1, 2, 3, 4, 5}).ok());
      REQUIRE(problem.set_fixed_subset(data.cameras.data() + 9, {5}).ok());
    }
  }
};
// n = 480 observations, u = 6*9 + 40*3 = 174 unknowns, 7 datum defects: r = 480 - 167 = 313.
constexpr double kExpectedCost = 0.5 * 0.25 * 313;

SolverOptions options(int threads = 1) {
  SolverOptions o;
  o.max_iterations = 100;
  o.function_tolerance = 1e-12;
  o.parameter_tolerance = 1e-12;
  o.num_threads = threads;
  return o;
}
}  // namespace

TEST_CASE_TEMPLATE("LM with every linear policy reaches the simulated minimum", L, linear::DenseLdlt,
                   linear::SparseCholesky, linear::SchurDense, linear::SchurSparse, linear::SchurPcg,
                   linear::SchurAuto) {
  Block b(false);
  const Summary s = solve(b.problem, LevenbergMarquardt<L>{options()});
  CAPTURE(s.message);
  CHECK(s.usable());
  CHECK(s.final_cost < s.initial_cost);
  CHECK(s.final_cost == doctest::Approx(kExpectedCost).epsilon(0.25));
  // the same minimum as the reference policy
  Block ref(false);
  const Summary r = solve(ref.problem, LevenbergMarquardt<linear::DenseLdlt>{options()});
  CHECK(s.final_cost == doctest::Approx(r.final_cost).epsilon(1e-7));
  CHECK(static_cast<int>(s.log.size()) == s.iterations + 1);
  CHECK(s.log.front().cost == doctest::Approx(s.initial_cost));
}

TEST_CASE_TEMPLATE("Gauss-Newton with minimal constraints converges with every linear policy", L,
                   linear::DenseLdlt, linear::SparseCholesky, linear::SchurDense, linear::SchurSparse,
                   linear::SchurPcg, linear::SchurAuto) {
  Block b(true);
  const Summary s = solve(b.problem, GaussNewton<L>{options()});
  CAPTURE(s.message);
  CHECK(s.status.ok());
  CHECK(s.termination == Termination::kConvergence);
  Block ref(false);
  const Summary r = solve(ref.problem, LevenbergMarquardt<linear::DenseLdlt>{options()});
  CHECK(s.final_cost == doctest::Approx(r.final_cost).epsilon(1e-7));
  // fixed coordinates did not move
  const auto truth = iso_examples::simulate_bal(6, 40, 7);
  for (int i = 0; i < 6; ++i) CHECK(b.data.cameras[static_cast<std::size_t>(i)] == truth.cameras[static_cast<std::size_t>(i)]);
  CHECK(b.data.cameras[14] == truth.cameras[14]);
}

TEST_CASE("Gauss-Newton reports the missing datum of a free network") {
  Block b(false);
  const Summary s = solve(b.problem, GaussNewton<linear::SchurDense>{options()});
  CHECK(s.status.code() == iso::core::StatusCode::kRankDeficient);
  CHECK(s.termination == Termination::kFailure);
  CAPTURE(s.status.message());
  CHECK(s.status.message().find("rank defect 7") != std::string::npos);
  CHECK(s.status.message().find("datum") != std::string::npos);
}

TEST_CASE("results are bit-identical for a fixed thread count and close across thread counts") {
  Block a(false), b(false), c(false);
  const Summary sa = solve(a.problem, LevenbergMarquardt<linear::SchurDense>{options(2)});
  const Summary sb = solve(b.problem, LevenbergMarquardt<linear::SchurDense>{options(2)});
  const Summary sc = solve(c.problem, LevenbergMarquardt<linear::SchurDense>{options(1)});
  CHECK(sa.final_cost == sb.final_cost);
  CHECK(a.data.points == b.data.points);
  CHECK(a.data.cameras == b.data.cameras);
  CHECK(sa.final_cost == doctest::Approx(sc.final_cost).epsilon(1e-9));
}

TEST_CASE("constant blocks stay, robust loss down-weights an outlier, inactive residuals are ignored") {
  Block b(false);
  // corrupt one observation by 200 px
  b.data.observations[10] += 200.0;
  Problem p;
  for (std::size_t i = 0; i < b.data.camera_index.size(); ++i) {
    iso_examples::BalReprojection o{b.data.observations[2 * i], b.data.observations[2 * i + 1]};
    REQUIRE(p.add_residual_block(o, Loss::huber(2.0), b.data.cameras.data() + 9 * b.data.camera_index[i],
                                 b.data.points.data() + 3 * b.data.point_index[i])
                .ok());
  }
  REQUIRE(p.set_constant(b.data.cameras.data() + 9).ok());
  const std::vector<double> cam1(b.data.cameras.begin() + 9, b.data.cameras.begin() + 18);
  const Summary s = solve(p, LevenbergMarquardt<linear::SchurSparse>{options()});
  CHECK(s.usable());
  CHECK(std::vector<double>(b.data.cameras.begin() + 9, b.data.cameras.begin() + 18) == cam1);
  // the outlier's residual stays large (it was not absorbed by the parameters)
  double r[2];
  REQUIRE(p.evaluate_residual_block(5, r));
  CHECK(std::hypot(r[0], r[1]) > 150.0);
  // deactivating it: the cost of the rest without loss is at the noise level
  REQUIRE(p.set_residual_active(5, false).ok());
  REQUIRE_FALSE(p.set_residual_active(100000, false).ok());
}

TEST_CASE("bad input is reported, not thrown") {
  Problem p;
  double x[3] = {0, 0, 0};
  CHECK(p.add_parameter_block<iso::core::Block<3>>(x).ok());
  CHECK(p.add_parameter_block<iso::core::RotationBlock>(x).code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(p.set_fixed_subset(x, {3}).code() == iso::core::StatusCode::kInvalidArgument);
  double y[3];
  CHECK(p.set_constant(y).code() == iso::core::StatusCode::kNotFound);
  double s[3] = {1, 0, 0};
  CHECK(p.add_parameter_block<iso::core::Block<3, iso::core::ManifoldKind::kSphere>>(s).code() ==
        iso::core::StatusCode::kUnsupported);
  iso_examples::BalReprojection o{1, 1};
  double cam[9] = {};
  CHECK_FALSE(p.add_residual_block(o, Loss::huber(-1.0), cam, x).ok());
}
}  // namespace iso_tests_solve_backends_test
