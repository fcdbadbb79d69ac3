// Rolling-shutter image point (observation/rolling_shutter_image_point.hpp): analytic Jacobians of
// all seven blocks against central differences of the functor, for the generic camera models; with
// tau = 0 it is the global-shutter ImagePoint<Model>; and its motion model against the closed form
// of a camera that translates only (the row's pose is X0 + V tau s).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "iso/camera/registry.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/observation/rolling_shutter_image_point.hpp"
#include "iso/solve/observation.hpp"
#include "tests/support/numeric_diff.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_observation_rolling_shutter_image_point_test {

namespace obs = iso::observation;

namespace {
template <class Model>
void check_rs_jacobians(const std::vector<double>& params) {
  obs::RollingShutterImagePoint<Model> o;
  const double x0[3] = {10.0, -20.0, 150.0}, w[3] = {0.02, -0.03, 0.8};
  const double point[3] = {25.0, -10.0, 3.0};
  const double velocity[3] = {9.5, -2.0, 0.4}, rate[3] = {0.05, -0.12, 0.6}, readout[1] = {0.033};
  o.row_fraction = 0.31;
  double rv[2] = {0, 0};
  REQUIRE(o(x0, w, point, params.data(), velocity, rate, readout, rv));
  o.measured = {rv[0] + 0.7, rv[1] - 1.3};
  constexpr int kP = Model::kNumParams;
  double r[2] = {0, 0}, J0[6] = {}, J1[6] = {}, J2[6] = {}, J4[6] = {}, J5[6] = {}, J6[2] = {};
  std::vector<double> J3(2 * kP);
  REQUIRE(o.evaluate(x0, w, point, params.data(), velocity, rate, readout, r, J0, J1, J2, J3.data(), J4, J5, J6));
  double rf[2] = {0, 0};
  REQUIRE(o(x0, w, point, params.data(), velocity, rate, readout, rf));
  CHECK(r[0] == doctest::Approx(rf[0]).epsilon(1e-10));
  CHECK(r[1] == doctest::Approx(rf[1]).epsilon(1e-10));
  const double* blocks[7] = {x0, w, point, params.data(), velocity, rate, readout};
  const int sizes[7] = {3, 3, 3, kP, 3, 3, 1};
  double* J[7] = {J0, J1, J2, J3.data(), J4, J5, J6};
  for (int b = 0; b < 7; ++b) {
    std::vector<double> x(blocks[b], blocks[b] + sizes[b]);
    auto f = [&](const double* xb, double* out) {
      const double* p[7] = {x0, w, point, params.data(), velocity, rate, readout};
      p[b] = xb;
      o(p[0], p[1], p[2], p[3], p[4], p[5], p[6], out);
    };
    auto num = iso::test::central_diff(f, x, 2, 1e-7);
    INFO("model ", Model::kName, " block ", b);
    CHECK(iso::test::max_rel_diff(J[b], num.data(), 2 * sizes[b]) < 2e-6);
  }
  // the motion matters: the readout Jacobian is of the order of the image speed (px/s) times s
  CHECK(std::hypot(J6[0], J6[1]) > 1.0);
  // tau = 0: the global-shutter observation
  obs::ImagePoint<Model> g;
  g.measured = o.measured;
  const double zero[1] = {0.0};
  double rg[2] = {0, 0}, rz[2] = {0, 0};
  REQUIRE(g(x0, w, point, params.data(), rg));
  REQUIRE(o(x0, w, point, params.data(), velocity, rate, zero, rz));
  CHECK(rz[0] == doctest::Approx(rg[0]).epsilon(1e-12));
  CHECK(rz[1] == doctest::Approx(rg[1]).epsilon(1e-12));
  static_assert(iso::solve::kHasAnalyticJacobian<obs::RollingShutterImagePoint<Model>>);
}
}  // namespace

TEST_CASE("rolling shutter image point: analytic Jacobians of all blocks equal central differences") {
  check_rs_jacobians<iso::camera::PinholeCamera>({3313.0, 3314.5, 2470.2, 1619.6});
  check_rs_jacobians<iso::camera::OpenCvCamera>(
      {-0.11, 0.09, 1.2e-4, -2.1e-4, -0.02, 0.001, -0.002, 0.003, 1e-4, -2e-4, 3e-4, -1e-4, 3313.0, 3314.5, 2470.2, 1619.6});
  check_rs_jacobians<iso::camera::KannalaBrandtCamera>({0.02, -0.01, 0.003, -0.001, 3313.0, 3314.5, 2470.2, 1619.6});
  check_rs_jacobians<iso::camera::BalCamera>({3313.0, -0.11, 0.09});
}

TEST_CASE("rolling shutter image point: a translating camera sees the point of the row's own position") {
  // nadir pinhole camera 80 m above a point, flying 10 m/s along x; the row with s = 0.5 of a
  // 33 ms readout is exposed 16.5 ms late: 0.165 m further along x
  using Cam = iso::camera::PinholeCamera;
  const std::vector<double> k = {3000.0, 3000.0, 2000.0, 1500.0};
  const double w[3] = {0.0, 0.0, 0.0};  // R_c^m = I: c looks along -z, down (the model's +z after the flip)
  const double x0[3] = {0.0, 0.0, 80.0}, point[3] = {0.0, 0.0, 0.0};
  const double velocity[3] = {10.0, 0.0, 0.0}, rate[3] = {0.0, 0.0, 0.0}, readout[1] = {0.033};
  obs::RollingShutterImagePoint<Cam> o;
  o.row_fraction = 0.5;
  double r[2] = {0, 0};
  REQUIRE(o(x0, w, point, k.data(), velocity, rate, readout, r));
  // global shutter at the moved centre
  obs::ImagePoint<Cam> g;
  const double moved[3] = {0.165, 0.0, 80.0};
  double rg[2] = {0, 0};
  REQUIRE(g(moved, w, point, k.data(), rg));
  CHECK(r[0] == doctest::Approx(rg[0]).epsilon(1e-12));
  CHECK(r[1] == doctest::Approx(rg[1]).epsilon(1e-12));
  // 0.165 m at 80 m with f = 3000 px: 6.19 px in the image
  double r0[2] = {0, 0};
  REQUIRE(g(x0, w, point, k.data(), r0));
  CHECK(std::hypot(r[0] - r0[0], r[1] - r0[1]) == doctest::Approx(3000.0 * 0.165 / 80.0).epsilon(1e-9));
}

}  // namespace iso_tests_observation_rolling_shutter_image_point_test
