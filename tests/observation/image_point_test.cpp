#include <doctest/doctest.h>

#include <array>
#include <vector>

#include "iso/camera/models.hpp"
#include "iso/lie/so3.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/solve/observation.hpp"
#include "tests/support/numeric_diff.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_observation_image_point_test {

namespace obs = iso::observation;

TEST_CASE("image point: nadir camera in ENU, THESIS-NOTES 1 check x = x0 + c (X - X0) / H") {
  const double x0[3] = {100.0, 200.0, 150.0}, w[3] = {0, 0, 0};
  const double point[3] = {112.0, 195.0, 30.0};  // 120 m below the camera
  const double io[8] = {15.8777, -0.1694, 0.1190, 0, 0, 0, 0, 0};
  obs::ImagePointBrown o;
  o.measured_mm = {-0.1694 + 15.8777 * 12.0 / 120.0, 0.1190 + 15.8777 * (-5.0) / 120.0};
  double r[2];
  REQUIRE(o(x0, w, point, io, r));
  CHECK(std::abs(r[0]) < 1e-12);
  CHECK(std::abs(r[1]) < 1e-12);
  CHECK(o.measured_mm[0] > 0);  // X > X0 gives x > x0
  // a point above the camera is not evaluable
  const double above[3] = {112.0, 195.0, 300.0};
  CHECK_FALSE(o(x0, w, above, io, r));
}

TEST_CASE("image point: Brown analytic Jacobians (all blocks) equal central differences") {
  const double x0[3] = {10.0, -20.0, 150.0}, w[3] = {0.02, -0.03, 0.8};
  const double point[3] = {25.0, -10.0, 3.0};
  const double io[8] = {15.8777, -0.1694, 0.1190, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5};  // Tab. 6.7
  obs::ImagePointBrown o;
  o.measured_mm = {3.1, -4.2};
  double r[2], J0[6], J1[6], J2[6], J3[16];
  REQUIRE(o.evaluate(x0, w, point, io, r, J0, J1, J2, J3));
  double rv[2];
  REQUIRE(o(x0, w, point, io, rv));
  CHECK(r[0] == doctest::Approx(rv[0]).epsilon(1e-14));
  const double* blocks[4] = {x0, w, point, io};
  const int sizes[4] = {3, 3, 3, 8};
  double* J[4] = {J0, J1, J2, J3};
  for (int b = 0; b < 4; ++b) {
    std::vector<double> x(blocks[b], blocks[b] + sizes[b]);
    auto f = [&](const double* xb, double* out) {
      const double* p[4] = {x0, w, point, io};
      p[b] = xb;
      o(p[0], p[1], p[2], p[3], out);
    };
    auto num = iso::test::central_diff(f, x, 2, 1e-6);
    CHECK(iso::test::max_rel_diff(J[b], num.data(), 2 * sizes[b]) < 1e-6);
  }
  // solve's contract sees the analytic path
  static_assert(iso::solve::kHasAnalyticJacobian<obs::ImagePointBrown>);
}

TEST_CASE("image point: generic model (pinhole, computer-vision frame) matches u = fx X/Z + cx") {
  obs::ImagePoint<iso::camera::PinholeCamera> o;
  const double x0[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  const double point[3] = {1.0, 2.0, 10.0};
  const double k[4] = {1000.0, 1010.0, 640.0, 480.0};
  o.measured = {1000.0 * 0.1 + 640.0, 1010.0 * 0.2 + 480.0};
  double r[2];
  REQUIRE(o(x0, w, point, k, r));
  CHECK(std::abs(r[0]) < 1e-9);
  CHECK(std::abs(r[1]) < 1e-9);
  // solve's forward-mode autodiff differentiates it (no analytic evaluate)
  static_assert(!iso::solve::kHasAnalyticJacobian<obs::ImagePoint<iso::camera::PinholeCamera>>);
  const double* params[4] = {x0, w, point, k};
  double res[2], j0[6], j1[6], j2[6], j3[8];
  double* jac[4] = {j0, j1, j2, j3};
  REQUIRE(iso::solve::evaluate_observation(o, params, res, jac));
  CHECK(j2[0] == doctest::Approx(1000.0 / 10.0));          // du/dX = fx / Z
  CHECK(j2[2] == doctest::Approx(-1000.0 * 1.0 / 100.0));  // du/dZ = -fx X / Z^2
  CHECK(j3[0] == doctest::Approx(0.1));                     // du/dfx = X/Z
}
}  // namespace iso_tests_observation_image_point_test
