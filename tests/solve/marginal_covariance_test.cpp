// marginal_covariances: per-block Q_bb from one factorisation equals the diagonal blocks of the
// joint covariance() (itself checked against the dense inverse of N in stochastic_test.cpp), for kept
// and eliminated blocks and with fixed coordinates.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <array>
#include <tuple>
#include <vector>

#include "iso/solve.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_marginal_covariance_test {

using namespace iso::solve;

namespace {
// Difference of a point and a station observed in 3D: r = (X - S - d) / sigma, with a nonlinear
// range component so the normal matrix is not block-trivial.
struct PointFromStation {
  static constexpr int kNumResiduals = 4;
  using Blocks = std::tuple<iso::core::Block<3>, iso::core::Block<3>>;
  std::array<double, 3> d{};
  double range = 0;
  template <class T>
  bool operator()(const T* station, const T* point, T* r) const {
    using std::sqrt;
    T dx[3];
    for (int k = 0; k < 3; ++k) {
      dx[k] = point[k] - station[k];
      r[k] = dx[k] - T(d[static_cast<std::size_t>(k)]);
    }
    r[3] = (sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]) - T(range)) * T(10.0);
    return true;
  }
};
}  // namespace

TEST_CASE("marginal covariances equal the diagonal blocks of the joint covariance") {
  std::vector<std::array<double, 3>> stations = {{0, 0, 0}, {10, 0, 1}, {0, 12, -1}, {9, 11, 2}};
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < 6; ++i) points.push_back({1.0 + 1.5 * i, 2.0 + 0.7 * i * i, 3.0 - 0.4 * i});
  Problem p;
  for (std::size_t s = 0; s < stations.size(); ++s)
    for (std::size_t i = 0; i < points.size(); ++i) {
      if ((s + i) % 3 == 0 && s > 0) continue;  // not every station sees every point
      PointFromStation o;
      for (int k = 0; k < 3; ++k)
        o.d[static_cast<std::size_t>(k)] = points[i][static_cast<std::size_t>(k)] - stations[s][static_cast<std::size_t>(k)] + 0.01 * static_cast<double>((s * 7 + i * 3 + static_cast<std::size_t>(k)) % 5);
      o.range = std::sqrt(o.d[0] * o.d[0] + o.d[1] * o.d[1] + o.d[2] * o.d[2]) + 0.003;
      REQUIRE(p.add_residual_block(o, stations[s].data(), points[i].data()).ok());
    }
  REQUIRE(p.set_constant(stations[0].data()).ok());          // datum
  REQUIRE(p.set_fixed_subset(stations[1].data(), {2}).ok());  // a fixed coordinate
  for (auto& x : points) REQUIRE(p.set_elimination(x.data(), Elimination::kEliminate).ok());
  REQUIRE(solve(p, GaussNewton<linear::SchurDense>{}).usable());

  std::vector<const double*> req = {stations[1].data(), points[0].data(), stations[3].data(), points[5].data(),
                                    points[2].data()};
  auto joint = covariance(p, req);
  REQUIRE(joint.ok());
  auto marg = marginal_covariances(p, req);
  REQUIRE(marg.ok());
  REQUIRE(marg->size() == req.size());
  for (std::size_t i = 0; i < req.size(); ++i) {
    const Eigen::MatrixXd ref = joint->block(static_cast<int>(i), static_cast<int>(i));
    CHECK(((*marg)[i] - ref).cwiseAbs().maxCoeff() <= 1e-12 * ref.cwiseAbs().maxCoeff());
    CHECK(ref.cwiseAbs().maxCoeff() > 0);
  }
  CHECK((*marg)[0](2, 2) == 0.0);  // the fixed z of station 1
  // an unknown block is named, not a crash
  double other[3] = {0, 0, 0};
  auto bad = marginal_covariances(p, {other});
  CHECK_FALSE(bad.ok());
}
}  // namespace iso_tests_solve_marginal_covariance_test
