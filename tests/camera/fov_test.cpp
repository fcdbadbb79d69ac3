// distortion::Fov (COLMAP FOV, Devernay-Faugeras): closed-form values against a literal
// transcription of r_d = atan(2 r tan(omega/2)) / omega, the series branches near r = 0 and
// omega = 0, the closed-form inverse, domains, the reusable stage checks (central differences,
// Jet, float, round trip) and the FovCamera chain.
#include <doctest/doctest.h>

#include <cmath>

#include "iso/camera/distortion/fov.hpp"
#include "iso/camera/models.hpp"
#include "iso/camera/registry.hpp"
#include "tests/camera/stage_checks.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_fov_test {

using namespace iso::camera;
using iso::core::StatusCode;

namespace {
// The paper's formula, literally (long double: a reference for the series branches).
long double fov_radius(long double r, long double w) { return std::atan(2 * r * std::tan(w / 2)) / w; }
}  // namespace

TEST_CASE("fov: distorted radius equals atan(2 r tan(omega/2)) / omega, direction preserved") {
  const distortion::Fov f;
  const double w[1] = {0.9};
  const double x[2] = {0.6, -0.8};  // r = 1
  double d[2]{};
  REQUIRE(f.project(x, w, d).ok());
  const double rd = static_cast<double>(fov_radius(1.0L, 0.9L));
  CHECK(std::hypot(d[0], d[1]) == doctest::Approx(rd).epsilon(1e-15));
  CHECK(d[0] / d[1] == doctest::Approx(0.6 / -0.8).epsilon(1e-15));
  CHECK(rd < 0.9);  // compressed beyond r = 1/2 ...
  const double half[2] = {0.3, -0.4};  // ... and r = 1/2 is fixed for every omega: atan(tan(omega/2)) / omega
  REQUIRE(f.project(half, w, d).ok());
  CHECK(std::hypot(d[0], d[1]) == doctest::Approx(0.5).epsilon(1e-15));
  // Series branches: near the axis (s = 4 tan^2(omega/2) r^2 < 1e-3) and for small omega.
  const double cases[][2] = {{1e-5, 0.9}, {0.015, 0.9}, {0.5, 1e-4}, {1.0, 5e-3}, {2.0, 0.02}, {0.7, 2.5}};
  for (const auto& c : cases) {
    const double xr[2] = {c[0], 0.0}, wc[1] = {c[1]};
    REQUIRE(f.project(xr, wc, d).ok());
    const double ref = static_cast<double>(fov_radius(static_cast<long double>(c[0]), static_cast<long double>(c[1])));
    CHECK_MESSAGE(std::abs(d[0] - ref) <= 4.5e-16 * ref, "r = ", c[0], " omega = ", c[1], ": ", d[0], " vs ", ref);
    CHECK(d[1] == 0.0);
  }
  // omega = 0 is the identity; the model is even in omega.
  const double zero[1] = {0.0}, neg[1] = {-0.9};
  REQUIRE(f.project(x, zero, d).ok());
  CHECK(d[0] == 0.6);
  CHECK(d[1] == -0.8);
  double dn[2]{};
  REQUIRE(f.project(x, neg, dn).ok());
  REQUIRE(f.project(x, w, d).ok());
  CHECK(dn[0] == doctest::Approx(d[0]).epsilon(1e-15));
}

TEST_CASE("fov: closed-form inverse, Jacobians of both directions, Jet, float") {
  const distortion::Fov f;
  const double omegas[] = {0.9, 1e-4, 0.0, 2.8, -0.5};
  const double pts[][2] = {{0.3, -0.4}, {1e-4, 2e-4}, {0.0, 0.0}, {-0.9, 0.7}, {0.02, 0.01}};
  for (double wv : omegas)
    for (const auto& q : pts) {
      const double w[1] = {wv};
      CAPTURE(wv);
      CAPTURE(q[0]);
      iso::test::camera::check_stage(f, q, w);
      double d[2]{};
      REQUIRE(f.project(q, w, d).ok());
      iso::test::camera::check_unproject_jacobians_2d(f, d, w);
      double back[2]{};
      REQUIRE(f.unproject(d, w, back).ok());
      CHECK(back[0] == doctest::Approx(q[0]).epsilon(1e-14));
      CHECK(back[1] == doctest::Approx(q[1]).epsilon(1e-14));
    }
  // The inverse by its own formula r = tan(omega r_d) / (2 tan(omega/2)).
  const double w[1] = {1.2};
  const double y[2] = {0.6, 0.0};
  double x[2]{};
  REQUIRE(f.unproject(y, w, x).ok());
  CHECK(x[0] == doctest::Approx(std::tan(1.2 * 0.6) / (2 * std::tan(0.6))).epsilon(1e-15));
}

TEST_CASE("fov: domains") {
  const distortion::Fov f;
  const double x[2] = {0.3, 0.1};
  double d[2]{};
  const double pi[1] = {3.141592653589793};
  auto st = f.project(x, pi, d);
  CHECK(st.code() == StatusCode::kOutOfDomain);
  CHECK(st.message().find("fov") != std::string::npos);
  // unproject: omega r_d must stay below pi/2 (r -> infinity at omega r_d = pi/2).
  const double w[1] = {2.0};
  const double far[2] = {0.8, 0.0};  // 2 * 0.8 = 1.6 > pi/2
  CHECK(f.unproject(far, w, d).code() == StatusCode::kOutOfDomain);
  const double near[2] = {0.78, 0.0};
  CHECK(f.unproject(near, w, d).ok());
}

TEST_CASE("fov camera: chain Perspective -> Fov -> FocalCentre, registry entry") {
  const FovCamera cam;
  CHECK(FovCamera::kNumParams == 5);
  CHECK(FovCamera::kParamNames[0] == "omega");
  const double p[5] = {0.95, 700.0, 705.0, 640.5, 480.5};  // omega fx fy cx cy
  const double X[3] = {0.4, -0.25, 1.6};
  double px[2]{};
  REQUIRE(cam.project(X, p, px).ok());
  const double x = 0.4 / 1.6, y = -0.25 / 1.6, r = std::hypot(x, y);
  const double s = static_cast<double>(fov_radius(r, 0.95L)) / r;
  CHECK(px[0] == doctest::Approx(700.0 * s * x + 640.5).epsilon(1e-14));
  CHECK(px[1] == doctest::Approx(705.0 * s * y + 480.5).epsilon(1e-14));
  iso::test::camera::check_stage(cam, X, p);
  auto info = find_model("fov");
  REQUIRE(info.ok());
  double px2[2]{};
  REQUIRE((*info)->project(p, nullptr, X, px2).ok());
  CHECK(px2[0] == px[0]);
}
}  // namespace iso_tests_camera_fov_test
