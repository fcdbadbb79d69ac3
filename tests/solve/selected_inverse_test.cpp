// Marginal covariances through S⁻¹ on the pattern of the reduced system (`covariances`): the
// selected inversion of the sparse factor (Takahashi recurrence on CHOLMOD's factor, or on
// SimplicialLDLT's without CHOLMOD) and the dense path give the diagonal blocks of the joint
// covariance, which `covariance()` computes by column solves (checked against the dense inverse of
// N in stochastic_test.cpp). The block has the structure of an aerial block: residuals touching a
// station, a global block shared by every residual (like a boresight) and a point, plus priors.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "iso/solve.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_selected_inverse_test {

using namespace iso::solve;

namespace {
// A ray from a station through a point, offset by a global shift g: 2 residuals (x/z, y/z of
// p - s - g) minus the observed ratios, over blocks station (3), g (3), point (3).
struct Ray {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<3>, iso::core::Block<3>, iso::core::Block<3>>;
  double u = 0, v = 0;
  template <class T>
  bool operator()(const T* s, const T* g, const T* p, T* r) const {
    const T dx = p[0] - s[0] - g[0], dy = p[1] - s[1] - g[1], dz = p[2] - s[2] - g[2];
    r[0] = (dx / dz - T(u)) * T(1000.0);
    r[1] = (dy / dz - T(v)) * T(1000.0);
    return true;
  }
};
struct Prior3 {
  static constexpr int kNumResiduals = 3;
  using Blocks = std::tuple<iso::core::Block<3>>;
  std::array<double, 3> x{};
  double w = 1;
  template <class T>
  bool operator()(const T* s, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = (s[k] - T(x[static_cast<std::size_t>(k)])) * T(w);
    return true;
  }
};

struct Block {
  std::vector<std::array<double, 3>> stations, points;
  std::array<double, 3> g{0.1, -0.2, 0.05};
  Problem p;
};

// `strips` strips x 8 stations at 100 m, points on the ground seen by the stations within 70 m.
void build(Block& b, int strips = 3) {
  for (int s = 0; s < strips; ++s)
    for (int i = 0; i < 8; ++i) b.stations.push_back({20.0 * i, 40.0 * s, 100.0 + 0.5 * i});
  // 3 strips: points also just outside the stations; more strips: inside only (the outer points
  // of a long block are seen by few, nearly collinear stations: near-singular point blocks)
  const int y0 = strips == 3 ? -1 : 0, y1 = strips == 3 ? 10 : (40 * (strips - 1)) / 9 + 1;
  const int x0 = strips == 3 ? -1 : 0, x1 = strips == 3 ? 18 : 16;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) b.points.push_back({9.0 * x + 0.3 * (y % 3), 9.0 * y, 0.7 * std::sin(0.3 * x)});
  const std::array<double, 3> g_true{0.12, -0.18, 0.04};
  for (std::size_t s = 0; s < b.stations.size(); ++s)
    for (std::size_t i = 0; i < b.points.size(); ++i) {
      const auto& S = b.stations[s];
      const auto& P = b.points[i];
      if (std::hypot(P[0] - S[0], P[1] - S[1]) > 70.0) continue;
      const double noise = 1e-4 * static_cast<double>(static_cast<int>((s * 13 + i * 7) % 9) - 4);  // (size_t - 4 had wrapped to 1.8e19)
      Ray r;
      const double dz = P[2] - S[2] - g_true[2];
      r.u = (P[0] - S[0] - g_true[0]) / dz + noise;
      r.v = (P[1] - S[1] - g_true[1]) / dz - 0.5 * noise;
      REQUIRE(b.p.add_residual_block(r, b.stations[s].data(), b.g.data(), b.points[i].data()).ok());
    }
  for (auto& s : b.stations) {
    Prior3 pr;
    pr.x = s;
    pr.w = 20.0;  // 5 cm
    REQUIRE(b.p.add_residual_block(pr, s.data()).ok());
    s[0] += 0.03;  // start off the truth
  }
  Prior3 pg;
  pg.x = {0.1, -0.2, 0.05};
  pg.w = 10.0;
  REQUIRE(b.p.add_residual_block(pg, b.g.data()).ok());
  REQUIRE(b.p.set_fixed_subset(b.stations[5].data(), {1}).ok());  // a fixed coordinate
  for (auto& x : b.points) REQUIRE(b.p.set_elimination(x.data(), Elimination::kEliminate).ok());
}

}  // namespace

TEST_CASE("selected inversion of the reduced system gives the marginal covariances of the joint one") {
  Block b;
  build(b);
  REQUIRE(solve(b.p, LevenbergMarquardt<linear::SchurDense>{}).usable());
  std::vector<const double*> req;
  for (const auto& s : b.stations) req.push_back(s.data());
  req.push_back(b.g.data());
  for (std::size_t i = 0; i < b.points.size(); i += 5) req.push_back(b.points[i].data());
  CovarianceOptions dense;
  dense.dense_limit = 1000000;
  auto joint = covariance(b.p, req, dense);  // column solves, dense S
  REQUIRE(joint.ok());
  CovarianceOptions sparse;
  sparse.dense_limit = 0;
  const std::vector<const double*> named = {b.g.data(), b.stations[2].data()};
  auto cs = covariances(b.p, named, req, sparse);  // selected inversion of the sparse factor
  REQUIRE(cs.ok());
  auto cd = covariances(b.p, named, req, dense);   // full inverse of the dense factor
  REQUIRE(cd.ok());
  REQUIRE(cs->marginal.size() == req.size());
  REQUIRE(cd->marginal.size() == req.size());
  double worst_s = 0, worst_d = 0;
  for (std::size_t i = 0; i < req.size(); ++i) {
    const Eigen::MatrixXd ref = joint->block(static_cast<int>(i), static_cast<int>(i));
    REQUIRE(ref.cwiseAbs().maxCoeff() > 0);
    worst_s = std::max(worst_s, (cs->marginal[i] - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
    worst_d = std::max(worst_d, (cd->marginal[i] - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
  }
  CHECK(worst_s < 1e-9);
  CHECK(worst_d < 1e-9);
  CHECK(cs->marginal[5](1, 1) == 0.0);  // the fixed y of station 5
  CHECK(cs->marginal[5](0, 0) > 0.0);
  // the joint part equals covariance() of the same blocks
  auto jn = covariance(b.p, named, dense);
  REQUIRE(jn.ok());
  CHECK((cs->joint.q - jn->q).cwiseAbs().maxCoeff() < 1e-9 * jn->q.cwiseAbs().maxCoeff());
  // and the stations are correlated through their common points (Q is not block-diagonal)
  CHECK(joint->correlation().block(0, 3, 3, 69).cwiseAbs().maxCoeff() > 0.01);
  // marginal_covariances is the same path
  auto mc = marginal_covariances(b.p, req, sparse);
  REQUIRE(mc.ok());
  CHECK(((*mc)[0] - cs->marginal[0]).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("dense selected inversion over several panels and threads gives the marginals of the joint covariance") {
  // 12 strips x 8 stations + g = 291 kept unknowns: three panels of the blocked dense factor and
  // inverse (dense_factor.hpp), with 1 and 2 threads
  Block b;
  build(b, 12);
  SolverOptions so;
  so.num_threads = 2;
  REQUIRE(solve(b.p, LevenbergMarquardt<linear::SchurDense>{so}).usable());
  std::vector<const double*> req;
  for (const auto& s : b.stations) req.push_back(s.data());
  req.push_back(b.g.data());
  for (std::size_t i = 0; i < b.points.size(); i += 7) req.push_back(b.points[i].data());
  CovarianceOptions sparse;
  sparse.dense_limit = 0;
  auto joint = covariance(b.p, req, sparse);  // column solves of the sparse factor: independent of the dense code
  REQUIRE(joint.ok());
  CovarianceOptions dense1, dense2;
  dense1.dense_limit = dense2.dense_limit = 1000000;
  dense2.num_threads = 2;
  const std::vector<const double*> named = {b.g.data(), b.stations[30].data()};
  auto c1 = covariances(b.p, named, req, dense1);
  auto c2 = covariances(b.p, named, req, dense2);
  auto c2_again = covariances(b.p, named, req, dense2);
  REQUIRE(c1.ok());
  REQUIRE(c2.ok());
  REQUIRE(c2_again.ok());
  REQUIRE(c1->marginal.size() == req.size());
  double worst = 0, worst2 = 0;
  for (std::size_t i = 0; i < req.size(); ++i) {
    const Eigen::MatrixXd ref = joint->block(static_cast<int>(i), static_cast<int>(i));
    REQUIRE(ref.cwiseAbs().maxCoeff() > 0);
    worst = std::max(worst, (c1->marginal[i] - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
    worst2 = std::max(worst2, (c2->marginal[i] - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
    CHECK(c2_again->marginal[i] == c2->marginal[i]);  // a fixed thread count: the same bits
  }
  // 2 threads sum S in another order (per-thread buffers): the same to rounding, not the same bits
  INFO("max relative difference to the sparse column solves: 1 thread ", worst, ", 2 threads ", worst2);
  CHECK(worst < 1e-9);
  CHECK(worst2 < 1e-9);
  CHECK(c2_again->joint.q == c2->joint.q);
  CHECK((c2->joint.q - c1->joint.q).cwiseAbs().maxCoeff() < 1e-9 * c1->joint.q.cwiseAbs().maxCoeff());
  auto jn = covariance(b.p, named, sparse);
  REQUIRE(jn.ok());
  CHECK((c1->joint.q - jn->q).cwiseAbs().maxCoeff() < 1e-9 * jn->q.cwiseAbs().maxCoeff());
}
}  // namespace iso_tests_solve_selected_inverse_test
