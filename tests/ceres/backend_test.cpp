// The Ceres backend on the same problems as the iso backends: same initial cost (same model),
// same minimum on a simulated block, iso's LM no worse than Ceres' after the same iterations on
// real BAL data, and the same covariance (ceres::Covariance vs iso's Schur path).
// Note: Ceres includes glog, whose CHECK macro replaces doctest's: this file uses DOCTEST_CHECK.
#include <doctest/doctest.h>

#include <cmath>

#include "examples/solve/bal_problem.hpp"
#include "iso/ceres.hpp"
#include "iso/solve.hpp"
#include "tests/support/data.hpp"

using iso_examples::BalReprojection;
using namespace iso::solve;

namespace {
SolverOptions tight() {
  SolverOptions o;
  o.max_iterations = 100;
  o.function_tolerance = 1e-12;
  o.parameter_tolerance = 1e-12;
  return o;
}
iso::ceres::Options ceres_options(SolverOptions s, ::ceres::LinearSolverType t = ::ceres::DENSE_SCHUR) {
  iso::ceres::Options o;
  o.solver = s;
  o.linear_solver = t;
  return o;
}
template <class B>
B make_backend(SolverOptions o);
template <>
LevenbergMarquardt<linear::SchurDense> make_backend(SolverOptions o) { return LevenbergMarquardt<linear::SchurDense>{o}; }
template <>
iso::ceres::Backend<BalReprojection> make_backend(SolverOptions o) { return iso::ceres::Backend<BalReprojection>{ceres_options(o)}; }
template <>
iso::ceres::Backend<> make_backend(SolverOptions o) { return iso::ceres::Backend<>{ceres_options(o, ::ceres::SPARSE_SCHUR)}; }
// rotation (SO3) + translation blocks instead of BAL's Euclidean camera: a resection-like problem
struct Proj {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::RotationBlock, iso::core::Block<3>>;
  double X[3], u, v;
  template <class T>
  bool operator()(const T* w, const T* t, T* r) const {
    const T Xp[3] = {T(X[0]), T(X[1]), T(X[2])};
    T P[3];
    iso::lie::so3_rotate(w, Xp, P);
    r[0] = (P[0] + t[0]) / (P[2] + t[2]) - T(u);
    r[1] = (P[1] + t[1]) / (P[2] + t[2]) - T(v);
    return true;
  }
};
}  // namespace

TEST_CASE_TEMPLATE("every backend reaches the simulated minimum", B, LevenbergMarquardt<linear::SchurDense>,
                   iso::ceres::Backend<BalReprojection>, iso::ceres::Backend<>) {
  static_assert(kIsBackend<B>);
  auto d = iso_examples::simulate_bal(6, 40, 7);
  Problem p;
  REQUIRE(iso_examples::build_bal_problem(d, p).ok());
  const Summary s = solve(p, make_backend<B>(tight()));
  CAPTURE(s.message);
  DOCTEST_CHECK(s.usable());
  DOCTEST_CHECK(s.final_cost == doctest::Approx(0.5 * 0.25 * 313).epsilon(0.25));
  auto d2 = iso_examples::simulate_bal(6, 40, 7);
  Problem p2;
  REQUIRE(iso_examples::build_bal_problem(d2, p2).ok());
  const Summary r = solve(p2, LevenbergMarquardt<linear::DenseLdlt>{tight()});
  DOCTEST_CHECK(s.initial_cost == doctest::Approx(r.initial_cost).epsilon(1e-12));
  DOCTEST_CHECK(s.final_cost == doctest::Approx(r.final_cost).epsilon(1e-7));
  DOCTEST_CHECK(!s.log.empty());
}

TEST_CASE("manifold blocks with fixed subsets behave alike in both backends") {
  const double w_true[3] = {0.1, -0.2, 0.3}, t_true[3] = {0.2, -0.1, 5.0};
  std::vector<Proj> obs;
  for (int i = 0; i < 12; ++i) {
    Proj o{{std::sin(i * 1.3), std::cos(i * 0.7), 0.3 * std::sin(i * 2.1)}, 0, 0};
    double r[2];
    o(w_true, t_true, r);
    o.u = r[0] + 1e-3 * std::sin(i * 5.0);
    o.v = r[1] + 1e-3 * std::cos(i * 3.0);
    obs.push_back(o);
  }
  double w1[3] = {0.0, 0.0, 0.0}, t1[3] = {0, 0, 4.0}, w2[3] = {0, 0, 0}, t2[3] = {0, 0, 4.0};
  Problem a, b;
  for (const auto& o : obs) {
    REQUIRE(a.add_residual_block(o, w1, t1).ok());
    REQUIRE(b.add_residual_block(o, w2, t2).ok());
  }
  REQUIRE(a.set_fixed_subset(t1, {2}).ok());
  REQUIRE(b.set_fixed_subset(t2, {2}).ok());
  const Summary sa = solve(a, LevenbergMarquardt<linear::DenseLdlt>{tight()});
  const Summary sb = solve(b, iso::ceres::Backend<Proj>{ceres_options(tight(), ::ceres::DENSE_QR)});
  DOCTEST_CHECK(sa.final_cost == doctest::Approx(sb.final_cost).epsilon(1e-8));
  DOCTEST_CHECK(t1[2] == 4.0);
  DOCTEST_CHECK(t2[2] == 4.0);
  for (int i = 0; i < 3; ++i) DOCTEST_CHECK(w1[i] == doctest::Approx(w2[i]).epsilon(1e-5));
  // covariance of the rotation (right-perturbation tangent) and translation agree
  auto qa = covariance(a, {w1, t1});
  auto qb = iso::ceres::covariance<Proj>(b, {w2, t2});
  REQUIRE(qa.ok());
  REQUIRE(qb.ok());
  DOCTEST_CHECK((qa->q - *qb).cwiseAbs().maxCoeff() <= 1e-6 * qa->q.cwiseAbs().maxCoeff());
}

// Not built under AddressSanitizer: Debian's static libceres.a carries its own instantiations of Eigen's
// BDCSVD (used by ceres::Covariance's dense SVD path); the linker merges them with this TU's
// sanitizer-instrumented ones (same mangled names, ODR), and ASan then reports a bad-free inside
// Eigen's aligned allocation. The same check runs in the dev configuration.
#if !defined(__SANITIZE_ADDRESS__)
TEST_CASE("ceres::Covariance agrees with the Schur-path Qxx on a bundle block") {
  auto d = iso_examples::simulate_bal(5, 30, 3);
  Problem p;
  REQUIRE(iso_examples::build_bal_problem(d, p).ok());
  REQUIRE(p.set_fixed_subset(d.cameras.data(), {0, 1, 2, 3, 4, 5}).ok());
  REQUIRE(p.set_fixed_subset(d.cameras.data() + 9, {5}).ok());
  REQUIRE(solve(p, GaussNewton<linear::SchurDense>{tight()}).status.ok());
  const std::vector<const double*> req = {d.cameras.data() + 9, d.cameras.data() + 27, d.points.data() + 12};
  auto qi = covariance(p, req);
  auto qc = iso::ceres::covariance<BalReprojection>(p, req);
  REQUIRE(qi.ok());
  REQUIRE(qc.ok());
  DOCTEST_CHECK((qi->q - *qc).cwiseAbs().maxCoeff() <= 1e-6 * qi->q.cwiseAbs().maxCoeff());
}
#endif

TEST_CASE("BAL ladybug-49: same initial cost as Ceres, iso LM no worse after 20 iterations") {
  auto d = iso_examples::read_bal(ISO_REQUIRE_DATA("bal/problem-49-7776-pre.txt"));
  REQUIRE(d.ok());
  auto d2 = *d;
  Problem pi, pc;
  REQUIRE(iso_examples::build_bal_problem(*d, pi).ok());
  REQUIRE(iso_examples::build_bal_problem(d2, pc).ok());
  SolverOptions o;
  o.max_iterations = 20;
  const Summary si = solve(pi, LevenbergMarquardt<linear::SchurDense>{o});
  const Summary sc = solve(pc, iso::ceres::Backend<BalReprojection>{ceres_options(o)});
  DOCTEST_CHECK(si.initial_cost == doctest::Approx(sc.initial_cost).epsilon(1e-9));
  DOCTEST_CHECK(sc.initial_cost == doctest::Approx(8.509125e5).epsilon(1e-6));
  DOCTEST_CHECK(sc.final_cost == doctest::Approx(1.334524e4).epsilon(1e-4));  // the reference run
  DOCTEST_CHECK(si.final_cost <= sc.final_cost * (1 + 1e-4));
}
