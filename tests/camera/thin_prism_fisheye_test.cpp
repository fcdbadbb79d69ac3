// distortion::ThinPrismFisheye (COLMAP THIN_PRISM_FISHEYE): closed form against a literal
// transcription of COLMAP's formula, the Kannala-Brandt special case, stage checks of both
// directions and the ThinPrismFisheyeCamera chain.
#include <doctest/doctest.h>

#include <cmath>

#include "iso/camera/distortion/kannala_brandt.hpp"
#include "iso/camera/distortion/thin_prism_fisheye.hpp"
#include "iso/camera/models.hpp"
#include "iso/camera/registry.hpp"
#include "tests/camera/stage_checks.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_thin_prism_fisheye_test {

using namespace iso::camera;

namespace {
// k1 k2 p1 p2 k3 k4 sx1 sy1 (COLMAP's order).
const double kP[8] = {-0.021, 0.0032, 4e-4, -2.5e-4, -6e-4, 1.1e-4, 8e-4, -5e-4};
// COLMAP's formula written out: theta^2 = u^2 + v^2 on the equidistant plane.
void reference(const double* in, const double* k, double* out) {
  const double u = in[0], v = in[1], t = u * u + v * v;
  const double radial = k[0] * t + k[1] * t * t + k[4] * t * t * t + k[5] * t * t * t * t;
  out[0] = u + u * radial + 2 * k[2] * u * v + k[3] * (t + 2 * u * u) + k[6] * t;
  out[1] = v + v * radial + 2 * k[3] * u * v + k[2] * (t + 2 * v * v) + k[7] * t;
}
}  // namespace

TEST_CASE("thin prism fisheye: closed form, Kannala-Brandt special case") {
  const distortion::ThinPrismFisheye tp;
  const double pts[][2] = {{0.6, -0.8}, {1.2, 0.9}, {-0.05, 0.3}, {0.0, 0.0}};
  for (const auto& q : pts) {
    double d[2]{}, r[2]{};
    REQUIRE(tp.project(q, kP, d).ok());
    reference(q, kP, r);
    CHECK(d[0] == doctest::Approx(r[0]).epsilon(1e-15));
    CHECK(d[1] == doctest::Approx(r[1]).epsilon(1e-15));
    const double radial_only[8] = {kP[0], kP[1], 0, 0, kP[4], kP[5], 0, 0};
    const double kb_params[4] = {kP[0], kP[1], kP[4], kP[5]};
    double kb[2]{};
    REQUIRE(tp.project(q, radial_only, d).ok());
    REQUIRE(distortion::KannalaBrandt{}.project(q, kb_params, kb).ok());
    CHECK(d[0] == doctest::Approx(kb[0]).epsilon(1e-15));
    CHECK(d[1] == doctest::Approx(kb[1]).epsilon(1e-15));
  }
}

TEST_CASE("thin prism fisheye: stage checks of both directions") {
  const distortion::ThinPrismFisheye tp;
  const double pts[][2] = {{0.6, -0.8}, {1.2, 0.9}, {0.01, 0.0}, {0.0, 0.0}, {-1.0, -0.4}};
  for (const auto& q : pts) {
    iso::test::camera::check_stage(tp, q, kP);
    iso::test::camera::check_unproject_jacobians_2d(tp, q, kP);
  }
}

TEST_CASE("thin prism fisheye camera: chain Equidistant -> ThinPrismFisheye -> FocalCentre") {
  const ThinPrismFisheyeCamera cam;
  CHECK(ThinPrismFisheyeCamera::kNumParams == 12);
  CHECK(ThinPrismFisheyeCamera::kParamNames[7] == "sy1");
  double p[12];
  for (int k = 0; k < 8; ++k) p[k] = kP[k];
  p[8] = 600.0; p[9] = 601.5; p[10] = 752.5; p[11] = 480.5;  // fx fy cx cy
  const double X[3] = {0.9, -0.5, 0.6};  // about 60 deg off axis
  double px[2]{};
  REQUIRE(cam.project(X, p, px).ok());
  const double rho = std::hypot(0.9, -0.5), theta = std::atan2(rho, 0.6);
  const double ab[2] = {theta * 0.9 / rho, theta * -0.5 / rho};
  double d[2]{};
  reference(ab, kP, d);
  CHECK(px[0] == doctest::Approx(600.0 * d[0] + 752.5).epsilon(1e-14));
  CHECK(px[1] == doctest::Approx(601.5 * d[1] + 480.5).epsilon(1e-14));
  iso::test::camera::check_stage(cam, X, p);
  auto info = find_model("thin_prism_fisheye");
  REQUIRE(info.ok());
  double ray[3]{};
  REQUIRE((*info)->unproject(p, nullptr, px, ray).ok());
  CHECK(ray[0] / ray[2] == doctest::Approx(0.9 / 0.6).epsilon(1e-10));
  CHECK(ray[1] / ray[2] == doctest::Approx(-0.5 / 0.6).epsilon(1e-10));
}
}  // namespace iso_tests_camera_thin_prism_fisheye_test
