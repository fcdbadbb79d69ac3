#include <doctest/doctest.h>

#include <array>
#include <cmath>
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
  double rv[2] = {0, 0};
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

TEST_CASE("image point: Australis vanishes at the measurement of Fraser's correction, analytic Jacobians equal central differences") {
  // independent truth: the measured point whose Australis correction (camera::distortion::Australis,
  // ideal = measured + delta) is the ideal collinearity point x - x0 = -c N_x / N_z
  const double x0[3] = {10.0, -20.0, 150.0}, w[3] = {0.02, -0.03, 0.8};
  const double point[3] = {25.0, -10.0, 3.0};
  const double io[8] = {15.8777, -0.1694, 0.1190, 2.72e-4, -1.47e-6, 3.46e-11, -3.22e-5, 3.02e-5};  // c x0 y0 K1 K2 K3 P1 P2
  double R[9];
  iso::lie::so3_exp(w, R);
  const double d[3] = {point[0] - x0[0], point[1] - x0[1], point[2] - x0[2]};
  double n[3];
  for (int i = 0; i < 3; ++i) n[i] = R[i] * d[0] + R[3 + i] * d[1] + R[6 + i] * d[2];
  REQUIRE(n[2] < 0);
  const double ideal[2] = {-io[0] * n[0] / n[2], -io[0] * n[1] / n[2]};
  double red[2] = {0, 0};
  REQUIRE(iso::camera::distortion::Australis<>{}.project(ideal, io + 3, red).ok());
  double back[2] = {0, 0};
  REQUIRE(iso::camera::distortion::Australis<>::closed_form(red, io + 3, back).ok());
  REQUIRE(std::abs(back[0] - ideal[0]) < 1e-12);
  CHECK(std::hypot(red[0] - ideal[0], red[1] - ideal[1]) > 1e-4);  // the distortion matters here (0.56 um)
  obs::ImagePointAustralis o;
  o.measured_mm = {io[1] + red[0], io[2] + red[1]};
  double r[2];
  REQUIRE(o(x0, w, point, io, r));
  CHECK(std::abs(r[0]) < 1e-11);
  CHECK(std::abs(r[1]) < 1e-11);
  // off the measurement: analytic = central differences for every block
  o.measured_mm = {3.1, -4.2};
  double J0[6], J1[6], J2[6], J3[16];
  REQUIRE(o.evaluate(x0, w, point, io, r, J0, J1, J2, J3));
  double rv[2] = {0, 0};
  REQUIRE(o(x0, w, point, io, rv));
  CHECK(r[0] == doctest::Approx(rv[0]).epsilon(1e-14));
  CHECK(r[1] == doctest::Approx(rv[1]).epsilon(1e-14));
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
    INFO("block ", b);
    CHECK(iso::test::max_rel_diff(J[b], num.data(), 2 * sizes[b]) < 1e-6);
  }
  static_assert(iso::solve::kHasAnalyticJacobian<obs::ImagePointAustralis>);
}

TEST_CASE("image point: generic model (pinhole) sees c rotated 180 deg about x: u = fx X/Z + cx in the CV frame") {
  obs::ImagePoint<iso::camera::PinholeCamera> o;
  static_assert(obs::ImagePoint<iso::camera::PinholeCamera>::kFlip);
  // thesis camera frame c = mapping frame (w = 0): the camera looks along -z, so the point is below
  // it; in the computer-vision frame (x, -y, -z) it is at (1, -2, 10)
  const double x0[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  const double point[3] = {1.0, 2.0, -10.0};
  const double k[4] = {1000.0, 1010.0, 640.0, 480.0};
  o.measured = {1000.0 * 0.1 + 640.0, 1010.0 * -0.2 + 480.0};
  double r[2];
  REQUIRE(o(x0, w, point, k, r));
  CHECK(std::abs(r[0]) < 1e-9);
  CHECK(std::abs(r[1]) < 1e-9);
  // a point above the camera (in front of it in the model's own +z frame before the flip) is behind
  const double above[3] = {1.0, 2.0, 10.0};
  CHECK_FALSE(o(x0, w, above, k, r));
  // solve uses the analytic evaluate
  static_assert(iso::solve::kHasAnalyticJacobian<obs::ImagePoint<iso::camera::PinholeCamera>>);
  const double* params[4] = {x0, w, point, k};
  double res[2], j0[6], j1[6], j2[6], j3[8];
  double* jac[4] = {j0, j1, j2, j3};
  REQUIRE(iso::solve::evaluate_observation(o, params, res, jac));
  CHECK(j2[0] == doctest::Approx(1000.0 / 10.0));          // du/dX = fx / Z_cv
  CHECK(j2[2] == doctest::Approx(1000.0 * 1.0 / 100.0));   // Z_cv = -Z: du/dZ = +fx X / Z_cv^2
  CHECK(j2[4] == doctest::Approx(-1010.0 / 10.0));         // Y_cv = -Y: dv/dY = -fy / Z_cv
  CHECK(j3[0] == doctest::Approx(0.1));                    // du/dfx = X/Z
}

namespace {
// Analytic Jacobians of ImagePoint<Model> against central differences of its functor, and the
// value against the functor (the functor is the one that runs with Jet).
template <class Model>
void check_generic_jacobians(const std::vector<double>& params) {
  obs::ImagePoint<Model> o;
  const double x0[3] = {10.0, -20.0, 150.0}, w[3] = {0.02, -0.03, 0.8};  // near-nadir (R_c^m ~ I: c looks along -z)
  const double point[3] = {25.0, -10.0, 3.0};
  double rv[2] = {0, 0};
  REQUIRE(o(x0, w, point, params.data(), rv));
  o.measured = {rv[0] + 0.7, rv[1] - 1.3};
  constexpr int kP = Model::kNumParams;
  double r[2] = {0, 0}, J0[6] = {}, J1[6] = {}, J2[6] = {};
  std::vector<double> J3(2 * kP);
  REQUIRE(o.evaluate(x0, w, point, params.data(), r, J0, J1, J2, J3.data()));
  double rf[2] = {0, 0};
  REQUIRE(o(x0, w, point, params.data(), rf));
  CHECK(r[0] == doctest::Approx(rf[0]).epsilon(1e-10));
  CHECK(r[1] == doctest::Approx(rf[1]).epsilon(1e-10));
  const double* blocks[4] = {x0, w, point, params.data()};
  const int sizes[4] = {3, 3, 3, kP};
  double* J[4] = {J0, J1, J2, J3.data()};
  for (int b = 0; b < 4; ++b) {
    std::vector<double> x(blocks[b], blocks[b] + sizes[b]);
    auto f = [&](const double* xb, double* out) {
      const double* p[4] = {x0, w, point, params.data()};
      p[b] = xb;
      o(p[0], p[1], p[2], p[3], out);
    };
    auto num = iso::test::central_diff(f, x, 2, 1e-7);
    INFO("model ", Model::kName, " block ", b);
    CHECK(iso::test::max_rel_diff(J[b], num.data(), 2 * sizes[b]) < 2e-6);
  }
  // value-only and partial requests agree with the full one
  double r2[2] = {0, 0}, J2b[6] = {};
  REQUIRE(o.evaluate(x0, w, point, params.data(), r2, nullptr, nullptr, J2b, nullptr));
  CHECK(r2[0] == r[0]);
  for (int k = 0; k < 6; ++k) CHECK(J2b[k] == J2[k]);
  static_assert(iso::solve::kHasAnalyticJacobian<obs::ImagePoint<Model>>);
}
}  // namespace

TEST_CASE("image point: analytic Jacobians of the generic models equal central differences") {
  // fx fy cx cy of a 4912 x 3264 px camera with a 16 mm lens (pixel 4.78 um)
  check_generic_jacobians<iso::camera::PinholeCamera>({3313.0, 3314.5, 2470.2, 1619.6});
  check_generic_jacobians<iso::camera::OpenCvCamera>(
      {-0.11, 0.09, 1.2e-4, -2.1e-4, -0.02, 0.001, -0.002, 0.003, 1e-4, -2e-4, 3e-4, -1e-4, 3313.0, 3314.5, 2470.2, 1619.6});
  check_generic_jacobians<iso::camera::KannalaBrandtCamera>({0.02, -0.01, 0.003, -0.001, 3313.0, 3314.5, 2470.2, 1619.6});
  check_generic_jacobians<iso::camera::BalCamera>({3313.0, -0.11, 0.09});
}

}  // namespace iso_tests_observation_image_point_test
