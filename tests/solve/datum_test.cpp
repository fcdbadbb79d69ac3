// Free-network datum (solve/datum.hpp). Truth: for a 3D distance network (8 points, all 28
// distances: datum defect 6 = 3 translations + 3 rotations) the cofactor matrix of the inner
// constraints on all points is the Moore-Penrose pseudo-inverse N⁺ of the normal matrix, computed
// here independently by a complete orthogonal decomposition; the S-transformation must reach it from
// any minimal datum, including the one the engine's covariance() returns.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "iso/observation/distance.hpp"
#include "iso/solve/covariance.hpp"
#include "iso/solve/datum.hpp"
#include "iso/solve/gauss_newton.hpp"
#include "iso/solve/problem.hpp"
#include "iso/solve/solve.hpp"
#include "iso/solve/whitened.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_datum_test {

using namespace iso;

namespace {

std::vector<Eigen::Vector3d> network() {
  return {{0, 0, 0},    {10, 0.5, 0.2}, {10.3, 9.8, -0.4}, {-0.2, 10.1, 0.3},
          {0.4, 0.2, 7}, {9.6, -0.3, 8}, {10.2, 10.4, 7.5}, {0.1, 9.7, 8.3}};
}

/// N = Jᵀ J of all pairwise distances (unit weights).
Eigen::MatrixXd normal_matrix(const std::vector<Eigen::Vector3d>& x) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      Eigen::RowVectorXd a = Eigen::RowVectorXd::Zero(3 * n);
      const Eigen::Vector3d u = (x[static_cast<std::size_t>(j)] - x[static_cast<std::size_t>(i)]).normalized();
      a.segment<3>(3 * i) = -u.transpose();
      a.segment<3>(3 * j) = u.transpose();
      N += a.transpose() * a;
    }
  return N;
}

/// Q of a minimal datum: the coordinates `fixed` held, N inverted on the others, zeros elsewhere.
Eigen::MatrixXd minimal_datum_q(const Eigen::MatrixXd& N, const std::vector<int>& fixed) {
  std::vector<int> keep;
  for (int i = 0; i < N.rows(); ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end()) keep.push_back(i);
  const int m = static_cast<int>(keep.size());
  Eigen::MatrixXd R(m, m);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) R(a, b) = N(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
  const Eigen::MatrixXd Ri = R.inverse();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(N.rows(), N.cols());
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) Q(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]) = Ri(a, b);
  return Q;
}

double rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

}  // namespace

TEST_CASE("datum: the S-transformation takes any minimal datum to N+ (inner constraints on all points)") {
  const auto x = network();
  const Eigen::MatrixXd N = normal_matrix(x);
  const Eigen::MatrixXd pinv = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(N).pseudoInverse();
  auto g = solve::similarity_null_space(x, solve::DatumDefect{true, true, false});
  REQUIRE(g.ok());
  CHECK(g->rows() == 24);
  CHECK(g->cols() == 6);
  CHECK((N * *g).norm() < 1e-10 * N.norm());  // G spans the null space of N
  const Eigen::VectorXd all = Eigen::VectorXd::Ones(24);
  // two different 3-2-1 minimal datums
  const Eigen::MatrixXd q1 = minimal_datum_q(N, {0, 1, 2, 4, 5, 8});
  const Eigen::MatrixXd q2 = minimal_datum_q(N, {9, 10, 11, 19, 20, 23});
  CHECK(rel_diff(q1, q2) > 0.1);  // the minimal datums differ
  auto e1 = solve::s_transform(q1, *g, all);
  auto e2 = solve::s_transform(q2, *g, all);
  REQUIRE(e1.ok());
  REQUIRE(e2.ok());
  CHECK(rel_diff(*e1, pinv) < 1e-10);
  CHECK(rel_diff(*e2, pinv) < 1e-10);
  CHECK(e1->trace() < q1.trace());  // the inner datum has the minimal trace
  CHECK(e1->trace() < q2.trace());
}

TEST_CASE("datum: inner constraints on a subset of datum points are datum-invariant and hold") {
  const auto x = network();
  const Eigen::MatrixXd N = normal_matrix(x);
  auto g = solve::similarity_null_space(x, solve::DatumDefect{true, true, false});
  REQUIRE(g.ok());
  Eigen::VectorXd e = Eigen::VectorXd::Zero(24);
  e.head(12).setOnes();  // points 0..3 define the datum
  auto e1 = solve::s_transform(minimal_datum_q(N, {0, 1, 2, 4, 5, 8}), *g, e);
  auto e2 = solve::s_transform(minimal_datum_q(N, {9, 10, 11, 19, 20, 23}), *g, e);
  REQUIRE(e1.ok());
  REQUIRE(e2.ok());
  CHECK(rel_diff(*e1, *e2) < 1e-10);
  CHECK((g->transpose() * e.asDiagonal() * *e1).norm() < 1e-10 * e1->norm());  // Gᵀ E Q_E = 0
  // the S-transformation is a projection: applying it twice changes nothing
  auto e3 = solve::s_transform(*e1, *g, e);
  REQUIRE(e3.ok());
  CHECK(rel_diff(*e3, *e1) < 1e-12);
}

TEST_CASE("datum: the engine's minimal-datum covariance S-transformed equals N+") {
  std::vector<Eigen::Vector3d> x = network();
  std::vector<std::array<double, 3>> p;
  for (const auto& v : x) p.push_back({v.x(), v.y(), v.z()});
  solve::Problem problem;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      auto o = solve::Whitened<observation::Distance>::from_sigma(observation::Distance{(x[j] - x[i]).norm()}, 1.0);
      REQUIRE(o.ok());
      REQUIRE(problem.add_residual_block(std::move(*o), p[i].data(), p[j].data()).ok());
    }
  REQUIRE(problem.set_fixed_subset(p[0].data(), {0, 1, 2}).ok());
  REQUIRE(problem.set_fixed_subset(p[1].data(), {1, 2}).ok());
  REQUIRE(problem.set_fixed_subset(p[2].data(), {2}).ok());
  const solve::Summary sum = solve::solve(problem, solve::GaussNewton<solve::linear::DenseLdlt>{});
  REQUIRE_MESSAGE(sum.usable(), sum.message);
  std::vector<const double*> blocks;
  for (auto& b : p) blocks.push_back(b.data());
  auto q = solve::covariance(problem, blocks);
  REQUIRE_MESSAGE(q.ok(), q.status().to_string());
  CHECK(q->q(0, 0) == 0.0);  // fixed coordinates: zero rows
  auto g = solve::similarity_null_space(x, solve::DatumDefect{true, true, false});
  REQUIRE(g.ok());
  auto e = solve::s_transform(q->q, *g, Eigen::VectorXd::Ones(24));
  REQUIRE(e.ok());
  const Eigen::MatrixXd pinv = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(normal_matrix(x)).pseudoInverse();
  CHECK(rel_diff(*e, pinv) < 1e-8);
}

TEST_CASE("datum: a free scale adds the seventh null-space column") {
  const auto x = network();
  auto g = solve::similarity_null_space(x, solve::DatumDefect{true, true, true});
  REQUIRE(g.ok());
  CHECK(g->cols() == 7);
  // every column is an infinitesimal similarity: it leaves all distances unchanged to first order,
  // except the scale column, which changes each distance in proportion to its length
  const Eigen::MatrixXd N = normal_matrix(x);
  CHECK((N * g->leftCols(6)).norm() < 1e-10 * N.norm());
  CHECK((N * g->col(6)).norm() > 0.1);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(*g);
  CHECK(svd.singularValues().minCoeff() > 0.1);  // full column rank
}

TEST_CASE("datum: fit_to_datum recovers a similarity and excludes reflections") {
  const auto x = network();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.2, 0.9).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(1000.5, -250.25, 40.0);
  const double s = 1.0025;
  std::vector<Eigen::Vector3d> ref;
  for (const auto& v : x) ref.push_back(s * (R * v) + t);
  auto sim = solve::fit_to_datum(x, ref, solve::DatumDefect{true, true, true});
  REQUIRE(sim.ok());
  CHECK((sim->rotation - R).norm() < 1e-12);
  CHECK(std::abs(sim->scale - s) < 1e-12);
  CHECK((sim->translation - t).norm() < 1e-9);
  auto rigid = solve::fit_to_datum(x, ref, solve::DatumDefect{true, true, false});
  REQUIRE(rigid.ok());
  CHECK((rigid->rotation - R).norm() < 1e-12);  // same rotation, scale kept at 1
  CHECK(rigid->scale == 1.0);
  // non-datum points do not influence the fit
  std::vector<Eigen::Vector3d> ref2 = ref;
  ref2[7] += Eigen::Vector3d(5, -3, 2);
  std::vector<bool> datum(8, true);
  datum[7] = false;
  auto sub = solve::fit_to_datum(x, ref2, solve::DatumDefect{true, true, true}, datum);
  REQUIRE(sub.ok());
  CHECK((sub->apply(x[7]) - ref[7]).norm() < 1e-9);
  // a mirrored reference: the best proper rotation, never a reflection
  std::vector<Eigen::Vector3d> mirrored;
  for (const auto& v : x) mirrored.emplace_back(v.x(), v.y(), -v.z());
  auto m = solve::fit_to_datum(x, mirrored, solve::DatumDefect{true, true, false});
  REQUIRE(m.ok());
  CHECK(m->rotation.determinant() == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("datum: bad input is named") {
  const auto x = network();
  auto g = solve::similarity_null_space(x, solve::DatumDefect{true, true, false});
  REQUIRE(g.ok());
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(24, 24);
  Eigen::VectorXd two = Eigen::VectorXd::Zero(24);
  two.head(6).setOnes();  // two datum points cannot fix a rotation
  auto r = solve::s_transform(Q, *g, two);
  CHECK(r.status().code() == core::StatusCode::kRankDeficient);
  CHECK(r.status().message().find("too few datum points") != std::string::npos);
  CHECK(solve::s_transform(Q, *g, Eigen::VectorXd::Ones(23)).status().code() == core::StatusCode::kInvalidArgument);
  Eigen::VectorXd neg = Eigen::VectorXd::Ones(24);
  neg[5] = -1;
  auto rn = solve::s_transform(Q, *g, neg);
  CHECK(rn.status().message().find("datum weight 5 = -1") != std::string::npos);
  CHECK(solve::similarity_null_space({}, {}).status().code() == core::StatusCode::kInvalidArgument);
  CHECK(solve::similarity_null_space(x, solve::DatumDefect{false, false, false}).status().code() ==
        core::StatusCode::kInvalidArgument);
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  CHECK(solve::fit_to_datum(line, line, solve::DatumDefect{}).status().code() == core::StatusCode::kRankDeficient);
  CHECK(solve::fit_to_datum(x, line, solve::DatumDefect{}).status().code() == core::StatusCode::kInvalidArgument);
}
}  // namespace iso_tests_solve_datum_test
