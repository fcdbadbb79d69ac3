#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "iso/lie/interpolation.hpp"
#include "iso/lie/rotation_mean.hpp"
#include "lie_test_util.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_rotation_mean_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

namespace {
double angle_between(const double* a, const double* b) {
  double d[3];
  lie::so3_minus(a, b, d);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}
}  // namespace

TEST_CASE("rotation mean: a symmetric set around R0 averages to R0 (chordal and Karcher)") {
  const double w0[3] = {0.01, 0.63, 0.94};  // boresight-like
  std::vector<double> ws;
  for (int k = 0; k < 3; ++k)
    for (double s : {-1.0, 1.0}) {
      double d[3] = {0, 0, 0}, w[3];
      d[k] = s * 0.05;
      lie::so3_plus(w0, d, w);
      ws.insert(ws.end(), w, w + 3);
    }
  double mc[3], mk[3];
  REQUIRE(lie::chordal_mean(ws.data(), nullptr, 6, mc).ok());
  REQUIRE(lie::karcher_mean(ws.data(), nullptr, 6, mk).ok());
  CHECK(angle_between(mc, w0) < 1e-14);
  CHECK(angle_between(mk, w0) < 1e-14);
}

TEST_CASE("rotation mean: weighted Karcher mean of two rotations is the geodesic point") {
  const double a[3] = {0.2, -0.1, 0.3}, b[3] = {-0.4, 0.8, 1.2};
  const double ws[6] = {a[0], a[1], a[2], b[0], b[1], b[2]};
  for (double t : {0.0, 0.25, 0.5, 0.9}) {
    const double weights[2] = {1.0 - t, t};
    double mk[3], g[3];
    REQUIRE(lie::karcher_mean(ws, weights, 2, mk).ok());
    lie::so3_interpolate(a, b, t, g);
    CHECK(angle_between(mk, g) < 1e-12);
    // the geodesic splits the angle in the ratio t : (1 - t)
    CHECK(angle_between(a, g) == doctest::Approx(t * angle_between(a, b)).epsilon(1e-12));
  }
  // equal weights: chordal midpoint = geodesic midpoint (symmetry)
  double mc[3], mid[3];
  REQUIRE(lie::chordal_mean(ws, nullptr, 2, mc).ok());
  lie::so3_interpolate(a, b, 0.5, mid);
  CHECK(angle_between(mc, mid) < 1e-13);
}

TEST_CASE("rotation mean: noisy boresight estimates average close to the truth") {
  const double truth[3] = {-0.021 * M_PI / 180, 0.635 * M_PI / 180, 0.942 * M_PI / 180};
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1e-3);
  const int n = 400;
  std::vector<double> ws(3 * n);
  for (int i = 0; i < n; ++i) {
    const double d[3] = {g(rng), g(rng), g(rng)};
    lie::so3_plus(truth, d, &ws[3 * i]);
  }
  double mc[3], mk[3];
  REQUIRE(lie::chordal_mean(ws.data(), nullptr, n, mc).ok());
  REQUIRE(lie::karcher_mean(ws.data(), nullptr, n, mk).ok());
  // standard error of the mean: 1e-3 / sqrt(400) = 5e-5 rad per axis
  CHECK(angle_between(mk, truth) < 2.5e-4);
  CHECK(angle_between(mc, mk) < 1e-8);  // chordal and geodesic agree to second order
}

TEST_CASE("rotation mean: bad input gives statuses") {
  const double ws[6] = {0, 0, 0, 0.1, 0, 0};
  double m[3];
  const double neg[2] = {1.0, -1.0}, zero[2] = {0.0, 0.0};
  CHECK(lie::chordal_mean(ws, nullptr, 0, m).code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(lie::chordal_mean(ws, neg, 2, m).code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(lie::karcher_mean(ws, zero, 2, m).code() == iso::core::StatusCode::kInvalidArgument);
  // two rotations by pi about x and about -x... rotations by +-pi/2 about x, y cancel: rank-deficient sum
  const double pi = M_PI;
  const double spread[12] = {pi, 0, 0, 0, pi, 0, 0, 0, pi, 0, 0, 0};
  const iso::core::Status s = lie::chordal_mean(spread, nullptr, 4, m);
  CHECK(s.code() == iso::core::StatusCode::kNumericalFailure);
  // float instantiation
  const float wf[6] = {0.1f, 0.2f, 0.3f, 0.1f, 0.2f, 0.32f};
  float mf[3];
  REQUIRE(lie::karcher_mean(wf, static_cast<const float*>(nullptr), 2, mf).ok());
  CHECK(std::abs(mf[2] - 0.31f) < 1e-4f);
}

TEST_CASE("interpolation: slerp endpoints, constant rate about a common axis, quaternion form") {
  const double a[3] = {0, 0, 0.2}, b[3] = {0, 0, 1.4};
  double w[3];
  lie::so3_interpolate(a, b, 0.0, w);
  CHECK(max_abs_diff(w, a, 3) < 1e-15);
  lie::so3_interpolate(a, b, 1.0, w);
  CHECK(max_abs_diff(w, b, 3) < 1e-15);
  lie::so3_interpolate(a, b, 0.25, w);
  CHECK(w[2] == doctest::Approx(0.5).epsilon(1e-15));
  // shorter arc: from +170 deg to -170 deg about z goes through 180 deg
  const double c[3] = {0, 0, 170 * M_PI / 180}, d[3] = {0, 0, -170 * M_PI / 180};
  lie::so3_interpolate(c, d, 0.5, w);
  CHECK(std::abs(std::abs(w[2]) - M_PI) < 1e-12);
  double qa[4], qb[4], q[4], wq[3];
  const double e[3] = {0.3, -0.2, 0.9};
  lie::angle_axis_to_quaternion(a, qa);
  lie::angle_axis_to_quaternion(e, qb);
  lie::quaternion_slerp(qa, qb, 0.3, q);
  lie::quaternion_to_angle_axis(q, wq);
  lie::so3_interpolate(a, e, 0.3, w);
  CHECK(max_abs_diff(w, wq, 3) < 1e-14);
}
}  // namespace iso_tests_lie_rotation_mean_test
