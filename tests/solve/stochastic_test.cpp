// Stochastic output: Qxx through the Schur complement vs the dense inverse of N built from the
// problem's own Jacobians, redundancy numbers (Σ r_i = n - u), sigma0, data snooping on injected
// blunders.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_stochastic_test {

using namespace iso::solve;

namespace {
void add_block(iso_examples::BalData& d, Problem& p) {
  for (std::size_t i = 0; i < d.camera_index.size(); ++i) {
    auto o = Whitened<iso_examples::BalReprojection>::from_sigma({d.observations[2 * i], d.observations[2 * i + 1]}, 0.5);
    REQUIRE(o.ok());
    REQUIRE(p.add_residual_block(*o, d.cameras.data() + 9 * d.camera_index[i], d.points.data() + 3 * d.point_index[i]).ok());
  }
  // datum: pose of camera 0, z translation of camera 1; interior orientation (f, k1, k2) known
  REQUIRE(p.set_fixed_subset(d.cameras.data(), {0, 1, 2, 3, 4, 5, 6, 7, 8}).ok());
  REQUIRE(p.set_fixed_subset(d.cameras.data() + 9, {5, 6, 7, 8}).ok());
  for (int c = 2; c < d.num_cameras; ++c) REQUIRE(p.set_fixed_subset(d.cameras.data() + 9 * c, {6, 7, 8}).ok());
}

SolverOptions tight() {
  SolverOptions o;
  o.max_iterations = 100;
  o.function_tolerance = 1e-14;
  o.parameter_tolerance = 1e-14;
  return o;
}

// Dense J (whitened, tangent = ambient here) without the fixed columns, from evaluate_residual_block.
struct DenseModel {
  Eigen::MatrixXd J;
  std::vector<int> col_of;  // per (block, coordinate) -> column or -1
  std::vector<int> block_col;
  DenseModel(const Problem& p) {
    int n = 0;
    for (int b = 0; b < p.num_parameter_blocks(); ++b) {
      const auto& pb = p.parameter_block(b);
      block_col.push_back(static_cast<int>(col_of.size()));
      for (int k = 0; k < pb.info.size; ++k)
        col_of.push_back(std::find(pb.fixed.begin(), pb.fixed.end(), k) != pb.fixed.end() ? -1 : n++);
    }
    J = Eigen::MatrixXd::Zero(p.num_residuals(), n);
    int row = 0;
    for (int r = 0; r < p.num_residual_blocks(); ++r) {
      const auto& rb = p.residual_block(r);
      if (!rb.active) continue;
      std::vector<std::vector<double>> jac(static_cast<std::size_t>(rb.num_blocks));
      std::vector<double*> ptr;
      for (int k = 0; k < rb.num_blocks; ++k) {
        const int b = p.block_ids()[static_cast<std::size_t>(rb.first_block + k)];
        jac[static_cast<std::size_t>(k)].resize(static_cast<std::size_t>(rb.num_residuals * p.parameter_block(b).info.size));
        ptr.push_back(jac[static_cast<std::size_t>(k)].data());
      }
      std::vector<double> res(static_cast<std::size_t>(rb.num_residuals));
      REQUIRE(p.evaluate_residual_block(r, res.data(), ptr.data()));
      for (int k = 0; k < rb.num_blocks; ++k) {
        const int b = p.block_ids()[static_cast<std::size_t>(rb.first_block + k)];
        const int sz = p.parameter_block(b).info.size;
        for (int i = 0; i < rb.num_residuals; ++i)
          for (int c = 0; c < sz; ++c) {
            const int col = col_of[static_cast<std::size_t>(block_col[static_cast<std::size_t>(b)] + c)];
            if (col >= 0) J(row + i, col) = jac[static_cast<std::size_t>(k)][static_cast<std::size_t>(i * sz + c)];
          }
      }
      row += rb.num_residuals;
    }
    J.conservativeResize(row, n);
  }
};
}  // namespace

TEST_CASE("Qxx through the Schur complement equals the dense inverse of N") {
  auto d = iso_examples::simulate_bal(6, 40, 11);
  Problem p;
  add_block(d, p);
  REQUIRE(solve(p, GaussNewton<linear::SchurDense>{tight()}).status.ok());
  const std::vector<const double*> req = {d.cameras.data() + 18, d.points.data() + 9, d.points.data() + 30,
                                          d.cameras.data() + 9};
  auto cov = covariance(p, req);
  REQUIRE(cov.ok());
  DenseModel dm(p);
  const Eigen::MatrixXd Q = (dm.J.transpose() * dm.J).ldlt().solve(Eigen::MatrixXd::Identity(dm.J.cols(), dm.J.cols()));
  double max_rel = 0;
  for (std::size_t i = 0; i < req.size(); ++i)
    for (std::size_t k = 0; k < req.size(); ++k) {
      const int bi = p.block_id(req[i]), bk = p.block_id(req[k]);
      const Eigen::MatrixXd B = cov->block(static_cast<int>(i), static_cast<int>(k));
      for (int r = 0; r < B.rows(); ++r)
        for (int c = 0; c < B.cols(); ++c) {
          const int cr = dm.col_of[static_cast<std::size_t>(dm.block_col[static_cast<std::size_t>(bi)] + r)];
          const int cc = dm.col_of[static_cast<std::size_t>(dm.block_col[static_cast<std::size_t>(bk)] + c)];
          const double ref = (cr >= 0 && cc >= 0) ? Q(cr, cc) : 0.0;
          const double scale = std::sqrt(std::abs(Q(cr >= 0 ? cr : 0, cr >= 0 ? cr : 0)) *
                                         std::abs(Q(cc >= 0 ? cc : 0, cc >= 0 ? cc : 0)));
          max_rel = std::max(max_rel, std::abs(B(r, c) - ref) / scale);
        }
    }
  CHECK(max_rel < 1e-10);
  // the fixed z translation of camera 1 has zero variance; correlations are in [-1, 1]
  CHECK(cov->block(3, 3)(5, 5) == 0.0);
  const Eigen::MatrixXd R = cov->correlation();
  CHECK(R.cwiseAbs().maxCoeff() <= 1.0 + 1e-12);
  CHECK(R(0, 0) == doctest::Approx(1.0));
  // sparse reduced system gives the same
  CovarianceOptions so;
  so.dense_limit = 0;
  auto cov_sparse = covariance(p, req, so);
  REQUIRE(cov_sparse.ok());
  CHECK((cov_sparse->q - cov->q).cwiseAbs().maxCoeff() <= 1e-9 * cov->q.cwiseAbs().maxCoeff());
}

TEST_CASE("redundancy numbers sum to n - u, match the dense Qvv, and sigma0 is near 1") {
  auto d = iso_examples::simulate_bal(6, 40, 11);
  Problem p;
  add_block(d, p);
  REQUIRE(solve(p, GaussNewton<linear::SchurDense>{tight()}).status.ok());
  auto st = statistics(p);
  REQUIRE(st.ok());
  CHECK(st->num_observations == 480);
  CHECK(st->num_unknowns == 6 * 6 + 40 * 3 - 7);
  CHECK(st->redundancy == 480 - 149);
  CHECK(st->sum_redundancy_numbers == doctest::Approx(331.0).epsilon(1e-9));
  CHECK(st->sigma0 == doctest::Approx(1.0).epsilon(0.15));  // simulated with the a-priori sigma
  DenseModel dm(p);
  const Eigen::MatrixXd N = dm.J.transpose() * dm.J;
  const Eigen::MatrixXd H = dm.J * N.ldlt().solve(dm.J.transpose());
  double err = 0;
  for (int i = 0; i < 480; ++i) err = std::max(err, std::abs(st->residuals[static_cast<std::size_t>(i)].redundancy - (1.0 - H(i, i))));
  CHECK(err < 1e-10);
  const auto& r0 = st->residuals[7];
  CHECK(r0.w_a_priori == doctest::Approx(r0.v / std::sqrt(r0.redundancy)));
  CHECK(r0.w_a_posteriori == doctest::Approx(r0.w_a_priori / st->sigma0));
}

namespace {
// Residuals with two kept blocks (and one with a kept and an eliminated one): the translation
// difference of two cameras and the distance-like link of a camera to a point, so that the
// redundancy numbers need Q of camera pairs on and off the e-block neighbourhoods.
struct CameraLink {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<iso::core::Block<9>, iso::core::Block<9>>;
  double d[3] = {0, 0, 0};
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = (b[3 + k] - a[3 + k] - T(d[k])) / T(0.05);
    return true;
  }
};
struct CameraPointLink {
  static constexpr int kNumResiduals = 1;
  using Blocks = std::tuple<iso::core::Block<9>, iso::core::Block<9>, iso::core::Block<3>>;
  double value = 0;
  template <class T>
  bool operator()(const T* a, const T* b, const T* x, T* r) const {
    r[0] = (a[3] + b[4] - x[2] - T(value)) / T(0.1);
    return true;
  }
};
}  // namespace

TEST_CASE("redundancy numbers with residuals on two kept blocks: on the pattern, dense, sparse and joint") {
  auto d = iso_examples::simulate_bal(6, 40, 13);
  Problem p;
  add_block(d, p);
  for (int c = 0; c + 1 < 6; c += 2) {  // links 0-1, 2-3, 4-5 (pairs not all coupled by shared points)
    CameraLink l;
    for (int k = 0; k < 3; ++k) l.d[k] = d.cameras[static_cast<std::size_t>(9 * (c + 1) + 3 + k)] - d.cameras[static_cast<std::size_t>(9 * c + 3 + k)] + 0.01 * (k - 1);
    REQUIRE(p.add_residual_block(l, d.cameras.data() + 9 * c, d.cameras.data() + 9 * (c + 1)).ok());
  }
  CameraPointLink cp;
  cp.value = d.cameras[3] + d.cameras[9 * 5 + 4] - d.points[2] + 0.05;
  REQUIRE(p.add_residual_block(cp, d.cameras.data(), d.cameras.data() + 45, d.points.data()).ok());
  REQUIRE(solve(p, GaussNewton<linear::SchurDense>{tight()}).status.ok());
  DenseModel dm(p);
  const Eigen::MatrixXd N = dm.J.transpose() * dm.J;
  const Eigen::MatrixXd H = dm.J * N.ldlt().solve(dm.J.transpose());
  const int n = static_cast<int>(dm.J.rows());
  for (const int dense_limit : {2000, 0}) {
    CAPTURE(dense_limit);
    StatisticsOptions so;
    so.dense_limit = dense_limit;
    so.num_threads = 2;
    auto st = statistics(p, so);
    REQUIRE(st.ok());
    REQUIRE(static_cast<int>(st->residuals.size()) == n);
    double err = 0;
    for (int i = 0; i < n; ++i) err = std::max(err, std::abs(st->residuals[static_cast<std::size_t>(i)].redundancy - (1.0 - H(i, i))));
    CHECK(err < 1e-9);
    CHECK(st->sum_redundancy_numbers == doctest::Approx(static_cast<double>(st->redundancy)).epsilon(1e-9));
    // one factorisation for both: the same statistics and covariances as the separate calls
    StochasticOptions o;
    o.dense_limit = dense_limit;
    const std::vector<const double*> joint = {d.cameras.data() + 9, d.points.data() + 3};
    const std::vector<const double*> marg = {d.cameras.data() + 27, d.points.data() + 6, d.points.data()};
    auto both = stochastic(p, joint, marg, o);
    REQUIRE(both.ok());
    CovarianceOptions co;
    co.dense_limit = dense_limit;
    auto cov = covariances(p, joint, marg, co);
    REQUIRE(cov.ok());
    CHECK((both->covariances.joint.q - cov->joint.q).cwiseAbs().maxCoeff() <= 1e-12 * cov->joint.q.cwiseAbs().maxCoeff());
    for (std::size_t k = 0; k < marg.size(); ++k)
      CHECK((both->covariances.marginal[k] - cov->marginal[k]).cwiseAbs().maxCoeff() <= 1e-12 * cov->marginal[k].cwiseAbs().maxCoeff());
    double err2 = 0;
    for (int i = 0; i < n; ++i)
      err2 = std::max(err2, std::abs(both->statistics.residuals[static_cast<std::size_t>(i)].redundancy - st->residuals[static_cast<std::size_t>(i)].redundancy));
    CHECK(err2 < 1e-12);
    CHECK(both->statistics.sigma0 == doctest::Approx(st->sigma0));
  }
}

TEST_CASE("data snooping finds the injected 5-20 sigma blunders and only them") {
  const std::vector<std::pair<int, double>> blunders = {{13, 5.5}, {101, 8.0}, {160, 20.0}, {222, 12.0}};
  for (int mode = 0; mode < 3; ++mode) {
    auto d = iso_examples::simulate_bal(6, 40, 11);
    REQUIRE(d.camera_index.size() == 240);
    for (const auto& b : blunders) d.observations[2 * static_cast<std::size_t>(b.first)] += b.second * 0.5;  // sigma 0.5 px
    Problem p;
    add_block(d, p);
    SnoopingOptions so;
    so.critical_value = 3.29;
    so.a_posteriori = mode == 1;
    so.multiple_rejection = mode == 2;
    auto res = data_snooping(p, GaussNewton<linear::SchurDense>{tight()}, so);
    REQUIRE(res.ok());
    std::set<int> found;
    for (const auto& r : res->rejected) found.insert(r.residual);
    CAPTURE(mode);
    std::string list;
    for (const auto& r : res->rejected) list += std::to_string(r.residual) + "(" + std::to_string(r.w) + ") ";
    CAPTURE(list);
    CHECK(found == std::set<int>{13, 101, 160, 222});
    if (mode != 2) CHECK(res->cycles == 5);
    if (mode != 2) CHECK(res->rejected.front().residual == 160);  // the largest first
    CHECK(res->statistics.sigma0 == doctest::Approx(1.0).epsilon(0.15));
  }
}
}  // namespace iso_tests_solve_stochastic_test
