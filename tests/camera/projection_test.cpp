// Projection stages: closed forms (eq 4.2.1), domains, and the reusable checks (central differences,
// Jet, float, round trip).
#include <doctest/doctest.h>

#include <cmath>

#include "iso/camera/projection/collinearity.hpp"
#include "iso/camera/projection/equidistant.hpp"
#include "iso/camera/projection/perspective.hpp"
#include "iso/camera/projection/principal_distance.hpp"
#include "tests/camera/stage_checks.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_projection_test {

using namespace iso::camera;
using iso::core::StatusCode;

TEST_CASE("perspective: value, domain, stage checks") {
  const projection::Perspective s;
  const double p[3] = {0.6, -0.3, 2.0};
  double uv[2]{};
  REQUIRE(s.project(p, static_cast<const double*>(nullptr), uv).ok());
  CHECK(uv[0] == doctest::Approx(0.3));
  CHECK(uv[1] == doctest::Approx(-0.15));
  const double behind[3] = {0.6, -0.3, -2.0};
  CHECK(s.project(behind, static_cast<const double*>(nullptr), uv).code() == StatusCode::kOutOfDomain);
  const double dummy[1] = {0};
  const double pts[][3] = {{0.6, -0.3, 2.0}, {-3.0, 1.0, 0.5}, {0, 0, 1}};
  for (const auto& q : pts) iso::test::camera::check_stage(s, q, dummy);
}

TEST_CASE("collinearity: eq 4.2.1 for a nadir camera and the sign of x") {
  // THESIS-NOTES 1: nadir camera, omega = phi = kappa = 0 (R = I), a point with X > X0 below the
  // camera at height H gives x = x0 + c (X - X0) / H > 0.
  const projection::Collinearity s;
  const double io[3] = {15.8777, -0.1694, 0.1190};
  const double H = 120.0;
  const double n[3] = {7.0, -4.0, -H};  // N = X - X0 with R = I
  double xy[2]{};
  REQUIRE(s.project(n, io, xy).ok());
  CHECK(xy[0] == doctest::Approx(io[1] + io[0] * 7.0 / H).epsilon(1e-15));
  CHECK(xy[1] == doctest::Approx(io[2] - io[0] * 4.0 / H).epsilon(1e-15));
  CHECK(xy[0] > io[1]);
  const double above[3] = {7.0, -4.0, H};
  auto st = s.project(above, io, xy);
  CHECK(st.code() == StatusCode::kOutOfDomain);
  CHECK(st.message().find("-z") != std::string::npos);
  double ray[3]{};
  REQUIRE(s.unproject(xy, io, ray).ok());
  CHECK(ray[2] == doctest::Approx(-io[0]));
  const double pts[][3] = {{7.0, -4.0, -120.0}, {-0.3, 0.2, -1.0}, {0, 0, -5}};
  for (const auto& q : pts) iso::test::camera::check_stage(s, q, io);
}

TEST_CASE("principal distance: reduced coordinates and stage checks") {
  const projection::PrincipalDistance s;
  const double c[1] = {15.8};
  const double pts[][3] = {{7.0, -4.0, -120.0}, {-0.3, 0.2, -1.0}};
  for (const auto& q : pts) iso::test::camera::check_stage(s, q, c);
  double xy[2]{};
  REQUIRE(s.project(pts[1], c, xy).ok());
  CHECK(xy[0] == doctest::Approx(15.8 * -0.3).epsilon(1e-15));
}

TEST_CASE("equidistant: image radius equals the incidence angle, near-axis series, round trip") {
  const projection::Equidistant s;
  const double dummy[1] = {0};
  const double p[3] = {1.0, 1.0, 0.5};
  double ab[2]{};
  REQUIRE(s.project(p, dummy, ab).ok());
  const double theta = std::atan2(std::sqrt(2.0), 0.5);
  CHECK(std::hypot(ab[0], ab[1]) == doctest::Approx(theta).epsilon(1e-15));
  CHECK(ab[0] == doctest::Approx(ab[1]));
  // Beyond 90 degrees (z < 0) still valid, and exactly on the axis.
  const double pts[][3] = {{1.0, 1.0, 0.5}, {0.3, -0.8, -0.4}, {1e-5, 2e-5, 1.0}, {0.0, 0.0, 2.0}, {0.2, 0.1, 1.0}};
  for (const auto& q : pts) iso::test::camera::check_stage(s, q, dummy);
  const double axis_back[3] = {0.0, 0.0, -1.0};
  CHECK(s.project(axis_back, dummy, ab).code() == StatusCode::kOutOfDomain);
  const double big[2] = {3.2, 0.0};
  double ray[3]{};
  CHECK(s.unproject(big, dummy, ray).code() == StatusCode::kOutOfDomain);
}
}  // namespace iso_tests_camera_projection_test
