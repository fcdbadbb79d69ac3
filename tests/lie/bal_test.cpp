#include <doctest/doctest.h>

#include <cmath>

#include "iso/lie/bal.hpp"
#include "iso/lie/mat3.hpp"
#include "lie_test_util.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_bal_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

TEST_CASE("bal: the projection centre maps to the camera origin and EO round-trips") {
  const double camera[6] = {0.02, -0.3, 2.8, 15.0, -7.0, 120.0};  // BAL camera_from_world
  double w_mc[3], X0[3], back[6];
  lie::eo_from_bal_pose(camera, w_mc, X0);
  double x_c[3];
  lie::bal_camera_from_world(camera, X0, x_c);
  CHECK(std::abs(x_c[0]) + std::abs(x_c[1]) + std::abs(x_c[2]) < 1e-12);
  // R_c^m = R(w)^T
  double R_cw[9], R_mc[9], Rt[9];
  lie::so3_exp(camera, R_cw);
  lie::so3_exp(w_mc, R_mc);
  lie::mat3_transpose(R_cw, Rt);
  CHECK(max_abs_diff(R_mc, Rt, 9) < 1e-15);
  lie::bal_pose_from_eo(w_mc, X0, back);
  CHECK(max_abs_diff(back, camera, 6) < 1e-12);
}

TEST_CASE("bal: a camera at height H looking down sees a ground point on its -z axis") {
  // EO: nadir camera (R_c^m = I in an ENU-like frame), 100 m above the origin.
  const double w_mc[3] = {0, 0, 0}, X0[3] = {0, 0, 100};
  double camera[6];
  lie::bal_pose_from_eo(w_mc, X0, camera);
  const double ground[3] = {0, 0, 0};
  double x_c[3];
  lie::bal_camera_from_world(camera, ground, x_c);
  CHECK(x_c[2] == doctest::Approx(-100.0));  // in front of a BAL camera means z_c < 0
  // BAL pixel p = -(x_c, y_c)/z_c: a point east of nadir projects to +x (THESIS-NOTES §1 check)
  const double east[3] = {10, 0, 0};
  lie::bal_camera_from_world(camera, east, x_c);
  CHECK(-x_c[0] / x_c[2] == doctest::Approx(0.1));
}
}  // namespace iso_tests_lie_bal_test
