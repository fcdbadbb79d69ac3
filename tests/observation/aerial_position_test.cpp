#include <doctest/doctest.h>

#include <array>
#include <vector>

#include "iso/lie/so3.hpp"
#include "iso/observation/absolute_position.hpp"
#include "iso/observation/prior.hpp"
#include "iso/observation/relative_position.hpp"
#include "tests/support/numeric_diff.hpp"

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_observation_aerial_position_test {

namespace obs = iso::observation;

namespace {
const double kX0[3] = {512.4, -347.2, 612.3};  // local frame: keeps central differences well conditioned
const double kW[3] = {0.03, -0.02, 1.1};
const double kLever[3] = {-0.433, -0.031, 0.147};  // thesis §7.3.2 lever-arm, m
const double kShift[3] = {0.05, -0.08, 0.12};
const double kDrift[3] = {0.001, 0.002, -0.003};
}  // namespace

TEST_CASE("absolute position: exact observation of eq 4.5.1 gives a zero residual") {
  double ra[3];
  iso::lie::so3_rotate(kW, kLever, ra);
  obs::AbsolutePosition<obs::GnssBias::kShiftDrift> o;
  o.time_since_reference_s = 12.5;
  for (int i = 0; i < 3; ++i) o.observed_in_m[i] = kX0[i] + ra[i] + kShift[i] + kDrift[i] * 12.5;
  double r[3];
  REQUIRE(o(kX0, kW, kLever, kShift, kDrift, r));
  for (double v : r) CHECK(std::abs(v) < 1e-9);
  // a 10 cm error of the GNSS observation in X appears as -0.1 m residual (prediction - observation)
  o.observed_in_m[0] += 0.1;
  REQUIRE(o(kX0, kW, kLever, kShift, kDrift, r));
  CHECK(r[0] == doctest::Approx(-0.1).epsilon(1e-9));
  // the lever-arm is rotated into the mapping frame: with kappa = 90 deg about z, A = (1, 0, 0) -> (0, 1, 0)
  obs::AbsolutePosition<> plain;
  const double w90[3] = {0, 0, iso::core::kPi<double> / 2}, a[3] = {1, 0, 0}, x0[3] = {0, 0, 0};
  REQUIRE(plain(x0, w90, a, r));
  CHECK(r[0] == doctest::Approx(0.0).scale(1));
  CHECK(r[1] == doctest::Approx(1.0));
}

TEST_CASE("absolute position: analytic Jacobians equal central differences for every bias model") {
  obs::AbsolutePosition<obs::GnssBias::kShiftDrift> o;
  o.observed_in_m = {512.0, -347.0, 612.0};
  o.time_since_reference_s = -7.25;
  double r[3], J[5][9];
  REQUIRE(o.evaluate(kX0, kW, kLever, kShift, kDrift, r, J[0], J[1], J[2], J[3], J[4]));
  const double* blocks[5] = {kX0, kW, kLever, kShift, kDrift};
  for (int b = 0; b < 5; ++b) {
    std::vector<double> x(blocks[b], blocks[b] + 3);
    auto f = [&](const double* xb, double* out) {
      const double* p[5] = {kX0, kW, kLever, kShift, kDrift};
      p[b] = xb;
      o(p[0], p[1], p[2], p[3], p[4], out);
    };
    auto num = iso::test::central_diff(f, x, 3, 1e-6);
    CHECK(iso::test::max_rel_diff(J[b], num.data(), 9) < 1e-6);
  }
  // the reduced models agree with the full one
  obs::AbsolutePosition<obs::GnssBias::kShift> s;
  s.observed_in_m = o.observed_in_m;
  double rs[3], j0[9], j1[9], j2[9], j3[9];
  REQUIRE(s.evaluate(kX0, kW, kLever, kShift, rs, j0, j1, j2, j3));
  for (int k = 0; k < 9; ++k) CHECK(j1[k] == doctest::Approx(J[1][k]));
}

TEST_CASE("relative position: eq 4.6.1 cancels the shift, Jacobians equal central differences") {
  const double x0i[3] = {100, 200, 120}, wi[3] = {0.01, 0.02, 0.5};
  const double x0j[3] = {112, 203, 121}, wj[3] = {0.015, -0.01, 0.52};
  double ai[3], aj[3];
  iso::lie::so3_rotate(wi, kLever, ai);
  iso::lie::so3_rotate(wj, kLever, aj);
  obs::RelativePosition o;
  for (int k = 0; k < 3; ++k) {
    // both GNSS epochs share the same bias: it cancels in the difference
    const double gi = x0i[k] + ai[k] + kShift[k], gj = x0j[k] + aj[k] + kShift[k];
    o.observed_delta_in_m[k] = gj - gi;
  }
  double r[3], J[5][9];
  REQUIRE(o.evaluate(x0i, wi, x0j, wj, kLever, r, J[0], J[1], J[2], J[3], J[4]));
  for (double v : r) CHECK(std::abs(v) < 1e-12);
  const double* blocks[5] = {x0i, wi, x0j, wj, kLever};
  for (int b = 0; b < 5; ++b) {
    std::vector<double> x(blocks[b], blocks[b] + 3);
    auto f = [&](const double* xb, double* out) {
      const double* p[5] = {x0i, wi, x0j, wj, kLever};
      p[b] = xb;
      o(p[0], p[1], p[2], p[3], p[4], out);
    };
    auto num = iso::test::central_diff(f, x, 3, 1e-6);
    CHECK(iso::test::max_rel_diff(J[b], num.data(), 9) < 1e-6);
  }
}

TEST_CASE("priors: GCP residual and identity Jacobian, rotation prior is the local rotation error") {
  obs::GroundControlPoint gcp;
  gcp.observed = {10.0, 20.0, 30.0};
  const double x[3] = {10.01, 19.98, 30.0};
  double r[3], J[9];
  REQUIRE(gcp.evaluate(x, r, J));
  CHECK(r[0] == doctest::Approx(0.01));
  CHECK(r[1] == doctest::Approx(-0.02));
  CHECK(J[0] == 1.0);
  CHECK(J[1] == 0.0);
  CHECK(J[4] == 1.0);
  CHECK(J[8] == 1.0);
  obs::RotationPrior rp;
  rp.observed_angle_axis = {0.0, 0.0, 0.3};
  const double w[3] = {0.0, 0.0, 0.3 + 0.001};
  double e[3];
  REQUIRE(rp(w, e));
  CHECK(e[2] == doctest::Approx(0.001).epsilon(1e-9));
  CHECK(std::abs(e[0]) < 1e-15);
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("absolute position: Jet autodiff equals the analytic Jacobian") {
  using J = ceres::Jet<double, 9>;
  obs::AbsolutePosition<> o;
  o.observed_in_m = {512.0, -347.0, 612.0};
  J x0[3], w[3], a[3], r[3];
  for (int i = 0; i < 3; ++i) {
    x0[i] = J(kX0[i], i);
    w[i] = J(kW[i], 3 + i);
    a[i] = J(kLever[i], 6 + i);
  }
  REQUIRE(o(x0, w, a, r));
  double rd[3], j0[9], j1[9], j2[9];
  REQUIRE(o.evaluate(kX0, kW, kLever, rd, j0, j1, j2));
  for (int i = 0; i < 3; ++i) {
    CHECK(r[i].a == doctest::Approx(rd[i]));
    for (int c = 0; c < 3; ++c) {
      CHECK(r[i].v[c] == doctest::Approx(j0[3 * i + c]));
      CHECK(r[i].v[3 + c] == doctest::Approx(j1[3 * i + c]).epsilon(1e-12));
      CHECK(r[i].v[6 + c] == doctest::Approx(j2[3 * i + c]).epsilon(1e-12));
    }
  }
}
#endif
}  // namespace iso_tests_observation_aerial_position_test
