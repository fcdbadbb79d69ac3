// The linearisation pass (issue 5, speed): one evaluation writes the residuals and Jacobians and, in
// the same pass, the squared column norms |J_c|² and the gradient Jᵀ r; the Jacobi scaling is fixed
// at its first application (as Ceres' trust-region minimizer) and later evaluations write the
// Jacobians already scaled. Truth: the column norms and the gradient summed directly from the
// stored Jacobian and residuals, and the Jacobian of a fresh (unscaled) linearisation times the
// scale. Also Levenberg-Marquardt with rejected steps (the candidate's Jacobians are evaluated with
// its cost and re-evaluated at the kept state after a rejection): same minimum as a run without
// rejections, bit-identical repeated runs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"
#include "iso/solve/detail/normal_equations.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_linearization_test {

using namespace iso::solve;
using iso::solve::detail::Idx;

namespace {

// A simulated BAL block with a Huber loss on every third observation (the robust correction runs
// before the column norms) and the focal length of camera 0 fixed (a zeroed column), and its
// structure (points eliminated, S dense).
void build(iso_examples::BalData& d, Problem& p, detail::Structure& st) {
  for (std::size_t i = 0; i < d.camera_index.size(); ++i) {
    const iso_examples::BalReprojection o{d.observations[2 * i], d.observations[2 * i + 1]};
    const Loss loss = i % 3 == 0 ? Loss::huber(1.0) : Loss::none();
    REQUIRE(p.add_residual_block(o, loss, d.cameras.data() + 9 * d.camera_index[i], d.points.data() + 3 * d.point_index[i])
                .ok());
  }
  REQUIRE(p.set_fixed_subset(d.cameras.data(), {6}).ok());
  REQUIRE(detail::build_structure(p, true, true, st).ok());
}

// |J_c|² and Jᵀ r summed from the stored Jacobian blocks (row-major, m x tangent size per slot)
void direct_norms(const detail::Structure& st, const detail::Linearization& lin, std::vector<double>& n2,
                  std::vector<double>& g) {
  n2.assign(static_cast<std::size_t>(st.n_dim), 0.0);
  g.assign(static_cast<std::size_t>(st.n_dim), 0.0);
  const auto& J = lin.jacobian_values();
  const auto& r = lin.residuals();
  const int nr = static_cast<int>(st.res_id.size());
  for (int i = 0; i < nr; ++i) {
    const int row0 = st.row[static_cast<std::size_t>(i)];
    const int m = (i + 1 < nr ? st.row[static_cast<std::size_t>(i) + 1] : st.num_rows) - row0;
    for (int s = st.slot_begin[static_cast<std::size_t>(i)]; s < st.slot_begin[static_cast<std::size_t>(i) + 1]; ++s) {
      const int v = st.slot_var[static_cast<std::size_t>(s)];
      if (v < 0) continue;
      const int ts = st.tsize[static_cast<std::size_t>(v)], off = st.offset[static_cast<std::size_t>(v)];
      const double* Jb = J.data() + st.slot_jac[static_cast<std::size_t>(s)];
      for (int row = 0; row < m; ++row)
        for (int c = 0; c < ts; ++c) {
          n2[static_cast<std::size_t>(off + c)] += Jb[row * ts + c] * Jb[row * ts + c];
          g[static_cast<std::size_t>(off + c)] += Jb[row * ts + c] * r[static_cast<std::size_t>(row0 + row)];
        }
    }
  }
}

double max_rel(const Eigen::Ref<const Eigen::VectorXd>& a, const std::vector<double>& b) {
  double m = 0;
  for (Idx i = 0; i < a.size(); ++i)
    m = std::max(m, std::abs(a[i] - b[static_cast<std::size_t>(i)]) / std::max(1.0, std::abs(b[static_cast<std::size_t>(i)])));
  return m;
}

// max |a_k - b_k s_c| over the stored Jacobian entries of 2-row residuals, c the column of entry k
template <class A, class B>
double max_scaled_diff(const detail::Structure& st, const A& a, const B& b, const Eigen::VectorXd& s) {
  double worst = 0;
  const int nr = static_cast<int>(st.res_id.size());
  for (int i = 0; i < nr; ++i)
    for (int q = st.slot_begin[static_cast<std::size_t>(i)]; q < st.slot_begin[static_cast<std::size_t>(i) + 1]; ++q) {
      const int v = st.slot_var[static_cast<std::size_t>(q)];
      if (v < 0) continue;
      const int ts = st.tsize[static_cast<std::size_t>(v)], off = st.offset[static_cast<std::size_t>(v)];
      const Idx o = st.slot_jac[static_cast<std::size_t>(q)];
      for (int k = 0; k < 2 * ts; ++k)
        worst = std::max(worst, std::abs(a[static_cast<std::size_t>(o + k)] - b[static_cast<std::size_t>(o + k)] * s[off + k % ts]));
    }
  return worst;
}

}  // namespace

TEST_CASE("one evaluation pass gives the column norms and the gradient of its Jacobian, for 1 to 3 threads") {
  // 3000 observations: several chunks of 1024 residuals, so the threads split them
  auto d = iso_examples::simulate_bal(10, 300, 5);
  Problem p;
  detail::Structure st;
  build(d, p, st);
  REQUIRE(st.res_id.size() == 3000);
  for (int threads : {1, 2, 3}) {
    CAPTURE(threads);
    detail::Linearization lin(p, st);
    double cost = 0;
    REQUIRE(lin.evaluate(true, threads, cost));
    std::vector<double> n2, g;
    direct_norms(st, lin, n2, g);
    CHECK(max_rel(lin.column_norms2(), n2) < 1e-12);
    CHECK(max_rel(lin.gradient(), g) < 1e-12);
    CHECK(n2[6] == 0.0);  // the fixed focal length of camera 0 (var 0, column 6)
    CHECK(n2[7] > 0.0);
  }
}

TEST_CASE("the Jacobi scale is fixed at its first application and later evaluations write scaled Jacobians") {
  auto d = iso_examples::simulate_bal(6, 200, 9);
  Problem p;
  detail::Structure st;
  build(d, p, st);
  detail::Linearization lin(p, st);
  double cost = 0;
  REQUIRE(lin.evaluate(true, 2, cost));
  const Eigen::VectorXd n2_unscaled = lin.column_norms2(), g_unscaled = lin.gradient();
  const std::vector<double> j_unscaled(lin.jacobian_values().begin(), lin.jacobian_values().end());
  CHECK_FALSE(lin.jacobi_applied());
  lin.apply_jacobi_scaling(2);
  REQUIRE(lin.jacobi_applied());
  const Eigen::VectorXd s = lin.scale();
  for (Idx c = 0; c < st.n_dim; ++c) {
    CAPTURE(c);
    CHECK(s[c] == doctest::Approx(1.0 / (1.0 + std::sqrt(n2_unscaled[c]))).epsilon(1e-15));
    CHECK(lin.column_norms2()[c] == doctest::Approx(n2_unscaled[c] * s[c] * s[c]).epsilon(1e-13));
    CHECK(lin.gradient()[c] == doctest::Approx(g_unscaled[c] * s[c]).epsilon(1e-13));
  }
  const std::vector<double> j_scaled(lin.jacobian_values().begin(), lin.jacobian_values().end());
  // scaled in place: every stored entry times the scale of its column, exactly
  CHECK(max_scaled_diff(st, j_scaled, j_unscaled, s) == 0.0);
  lin.apply_jacobi_scaling(2);  // idempotent: the Jacobian is not scaled twice
  CHECK(std::equal(j_scaled.begin(), j_scaled.end(), lin.jacobian_values().begin()));

  // the same parameters: evaluated scaled, bit for bit the Jacobian scaled in place
  REQUIRE(lin.evaluate(true, 2, cost));
  CHECK(std::equal(j_scaled.begin(), j_scaled.end(), lin.jacobian_values().begin()));
  CHECK(lin.scale() == s);

  // other parameters: a fresh (unscaled) linearisation times the kept scale
  for (double& x : d.points) x += 1e-3;
  REQUIRE(lin.evaluate(true, 1, cost));
  detail::Linearization fresh(p, st);
  double cost_fresh = 0;
  REQUIRE(fresh.evaluate(true, 1, cost_fresh));
  CHECK(cost == cost_fresh);
  CHECK(max_scaled_diff(st, lin.jacobian_values(), fresh.jacobian_values(), s) == 0.0);
  std::vector<double> n2, g;
  direct_norms(st, lin, n2, g);
  CHECK(max_rel(lin.column_norms2(), n2) < 1e-12);
  CHECK(max_rel(lin.gradient(), g) < 1e-12);
}

TEST_CASE("LM with rejected steps reaches the minimum of a run without them, bit-identical when repeated") {
  const auto start = iso_examples::simulate_bal(6, 120, 21);
  auto run = [&](double radius, std::vector<double>& params) {
    auto d = start;
    Problem p;
    REQUIRE(iso_examples::build_bal_problem(d, p).ok());
    SolverOptions o;
    o.max_iterations = 200;
    o.num_threads = 2;
    o.initial_trust_region_radius = radius;
    const Summary s = solve(p, LevenbergMarquardt<linear::SchurDense>{o});
    params = d.cameras;
    params.insert(params.end(), d.points.begin(), d.points.end());
    return s;
  };
  std::vector<double> x_big, x_big2, x_small;
  // a huge first trust region: undamped Gauss-Newton steps from a poor start, some rejected
  const Summary big = run(1e16, x_big), big2 = run(1e16, x_big2), small = run(1e2, x_small);
  REQUIRE(big.usable());
  REQUIRE(small.usable());
  CHECK(big.termination == Termination::kConvergence);
  CHECK(small.termination == Termination::kConvergence);
  int rejected = 0;
  for (const auto& l : big.log) rejected += l.step_accepted ? 0 : 1;
  CHECK(rejected > 0);
  CHECK(big.successful_iterations < big.iterations);
  // the rejections left the kept state's linearisation intact: the same minimum (the parameters
  // themselves differ along the free gauge of a BAL block), and the reported cost is the cost of
  // the returned parameters
  CHECK(big.final_cost == doctest::Approx(small.final_cost).epsilon(1e-8));
  {
    auto d = start;
    std::copy(x_big.begin(), x_big.begin() + static_cast<std::ptrdiff_t>(d.cameras.size()), d.cameras.begin());
    std::copy(x_big.begin() + static_cast<std::ptrdiff_t>(d.cameras.size()), x_big.end(), d.points.begin());
    Problem p;
    REQUIRE(iso_examples::build_bal_problem(d, p).ok());
    SolverOptions o;
    o.max_iterations = 0;
    CHECK(solve(p, LevenbergMarquardt<linear::SchurDense>{o}).initial_cost == doctest::Approx(big.final_cost).epsilon(1e-12));
  }
  CHECK(x_big == x_big2);
  CHECK(big.final_cost == big2.final_cost);
}

}  // namespace iso_tests_solve_linearization_test
