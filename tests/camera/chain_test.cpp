// Chains and ready-made models: chain rule vs central differences and Jet, float, and
// project/unproject round trips over the whole image including its corners.
#include <doctest/doctest.h>

#include <cmath>

#include "iso/camera/models.hpp"
#include "tests/camera/stage_checks.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_chain_test {

using namespace iso::camera;

namespace {
// Tab. 6.7 (CR2 self-calibration of the Sony NEX-5R + 16 mm), in the parameter order of
// PhotogrammetricBrown: c, K1, K2, K3, P1, P2, x0, y0.
const double kNex5r[8] = {15.8777, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5, -0.1694, 0.1190};
const Sensor kNexSensor = Sensor::square(4912, 3264, 4.78e-3);

// Pixels -> ray -> pixels over a grid of the whole image (corners included).
template <class M>
void whole_image_round_trip(const M& model, const double* params, int width, int height, double lo, double tol_px) {
  int n = 0;
  double worst = 0;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 6; ++j) {
      const double px[2] = {lo + width * i / 8.0, lo + height * j / 6.0};
      double ray[3]{}, back[2]{};
      auto s1 = model.unproject(px, params, ray);
      REQUIRE_MESSAGE(s1.ok(), s1.to_string());
      // Any point on the ray projects to the same pixel.
      const double scale = 7.3;
      const double p[3] = {ray[0] * scale, ray[1] * scale, ray[2] * scale};
      auto s2 = model.project(p, params, back);
      REQUIRE_MESSAGE(s2.ok(), s2.to_string());
      worst = std::max({worst, std::abs(back[0] - px[0]), std::abs(back[1] - px[1])});
      ++n;
    }
  CHECK(n == 63);
  CHECK_MESSAGE(worst < tol_px, "worst round-trip error ", worst, " px");
}
}  // namespace

TEST_CASE("chain: sizes, parameter names and offsets concatenate") {
  static_assert(PhotogrammetricBrown::kIn == 3 && PhotogrammetricBrown::kOut == 2);
  static_assert(PhotogrammetricBrown::kNumParams == 8);
  static_assert(PhotogrammetricBrown::kParamNames[0] == "c");
  static_assert(PhotogrammetricBrown::kParamNames[1] == "K1");
  static_assert(PhotogrammetricBrown::kParamNames[6] == "x0");
  static_assert(PhotogrammetricBrown::kParamOffsets[2] == 6);
  static_assert(PhotogrammetricBrown::kDirection == Direction::kCorrectsMeasurement);
  static_assert(OpenCvCamera::kNumParams == 16);
  static_assert(OpenCvCamera::kParamNames[12] == "fx");
  static_assert(OpenCvCamera::kDirection == Direction::kDistortsPrediction);
  static_assert(PinholeCamera::kDirection == Direction::kExact);
  CHECK(KannalaBrandtCamera::kNumParams == 8);
}

TEST_CASE("photogrammetric brown: chain equals the thesis model, stage checks, whole-image round trip") {
  const PhotogrammetricBrown cam = make_photogrammetric_brown(kNexSensor);
  // Project a point, then check eq 4.2.1 on the measured side: x_m - x0 - delta(x_m - x0) = -c N_x/N_z.
  const double n[3] = {1.2, -0.7, -20.0};
  double px[2]{};
  REQUIRE(cam.project(n, kNex5r, px).ok());
  double mm[2]{};
  REQUIRE(kNexSensor.unproject(px, static_cast<const double*>(nullptr), mm).ok());
  const double xb = mm[0] - kNex5r[6], yb = mm[1] - kNex5r[7];
  const double r2 = xb * xb + yb * yb;
  const double rad = kNex5r[1] * r2 + kNex5r[2] * r2 * r2 + kNex5r[3] * r2 * r2 * r2;
  const double dx = xb * rad + kNex5r[5] * (r2 + 2 * xb * xb) + 2 * kNex5r[4] * xb * yb;
  const double dy = yb * rad + kNex5r[4] * (r2 + 2 * yb * yb) + 2 * kNex5r[5] * xb * yb;
  CHECK(xb - dx == doctest::Approx(-kNex5r[0] * n[0] / n[2]).epsilon(1e-12));
  CHECK(yb - dy == doctest::Approx(-kNex5r[0] * n[1] / n[2]).epsilon(1e-12));
  const double pts[][3] = {{1.2, -0.7, -20.0}, {-11.0, 7.0, -16.0}, {0.0, 0.0, -3.0}};
  for (const auto& p : pts) iso::test::camera::check_stage(cam, p, kNex5r, 1e-6);
  whole_image_round_trip(cam, kNex5r, 4912, 3264, -0.5, 1e-7);
  // Australis with the equivalent coefficients gives the same pixels.
  PhotogrammetricAustralis aus({}, {}, {}, kNexSensor);
  const double pa[8] = {kNex5r[0], -kNex5r[1], -kNex5r[2], -kNex5r[3], -kNex5r[5], -kNex5r[4], kNex5r[6], kNex5r[7]};
  double pxa[2]{};
  REQUIRE(aus.project(n, pa, pxa).ok());
  CHECK(pxa[0] == doctest::Approx(px[0]).epsilon(1e-12));
  CHECK(pxa[1] == doctest::Approx(px[1]).epsilon(1e-12));
}

TEST_CASE("photogrammetric pinhole and sensor: pixel centres, y flip, corners") {
  const Sensor s = kNexSensor;
  const double centre[2] = {0.0, 0.0};
  double px[2]{};
  REQUIRE(s.project(centre, static_cast<const double*>(nullptr), px).ok());
  CHECK(px[0] == doctest::Approx(2455.5));
  CHECK(px[1] == doctest::Approx(1631.5));
  const double up[2] = {0.0, 4.78e-3};  // one pixel up in mm is one row less
  REQUIRE(s.project(up, static_cast<const double*>(nullptr), px).ok());
  CHECK(px[1] == doctest::Approx(1630.5));
  const auto c = s.corners_px();
  CHECK(c[0][0] == -0.5);
  CHECK(c[3][0] == doctest::Approx(4911.5));
  CHECK(s.width_mm() == doctest::Approx(23.479).epsilon(1e-4));
  const double tl[2] = {-0.5, -0.5};
  double mm[2]{};
  REQUIRE(s.unproject(tl, static_cast<const double*>(nullptr), mm).ok());
  CHECK(mm[0] == doctest::Approx(-0.5 * s.width_mm()));
  CHECK(mm[1] == doctest::Approx(0.5 * s.height_mm()));
  Sensor half = Sensor::square(4912, 3264, 4.78e-3, PixelConvention::kHalfIntegerCentres);
  REQUIRE(half.project(centre, static_cast<const double*>(nullptr), px).ok());
  CHECK(px[0] == doctest::Approx(2456.0));
  CHECK(half.contains(px));
  const double outside[2] = {5000.0, 10.0};
  CHECK_FALSE(half.contains(outside));
  CHECK_FALSE(Sensor{}.check().ok());
  PhotogrammetricPinhole pin({}, kNexSensor);
  const double io[3] = {15.8777, -0.1694, 0.1190};
  const double pts[][3] = {{1.2, -0.7, -20.0}, {-11.0, 7.0, -16.0}};
  for (const auto& p : pts) iso::test::camera::check_stage(pin, p, io);
  whole_image_round_trip(pin, io, 4912, 3264, -0.5, 1e-8);
}

TEST_CASE("opencv, pinhole and kannala-brandt cameras: stage checks and whole-image round trips") {
  const OpenCvCamera cv;
  const double p[16] = {-0.28, 0.09, 1.2e-3, -8e-4, -0.012, 0, 0, 0, 0, 0, 0, 0, 1200, 1180, 640.5, 480.25};
  const double pts[][3] = {{0.3, -0.2, 2.0}, {-1.0, 0.7, 2.5}, {0.0, 0.0, 1.0}};
  for (const auto& q : pts) iso::test::camera::check_stage(cv, q, p);
  whole_image_round_trip(cv, p, 1280, 960, -0.5, 1e-7);
  const PinholeCamera pin;
  const double pp[4] = {1200, 1180, 640.5, 480.25};
  for (const auto& q : pts) iso::test::camera::check_stage(pin, q, pp);
  whole_image_round_trip(pin, pp, 1280, 960, -0.5, 1e-8);
  // A 185-degree-class fisheye: 1000 px wide image circle, f = 320 px.
  const KannalaBrandtCamera kb;
  const double k[8] = {-0.013, 0.0018, -0.0005, 0.0001, 320, 321, 500, 500};
  const double fpts[][3] = {{0.3, -0.2, 2.0}, {1.0, 0.7, 0.1}, {0.5, 0.5, -0.2}, {0.0, 0.0, 1.0}};
  for (const auto& q : fpts) iso::test::camera::check_stage(kb, q, k);
  whole_image_round_trip(kb, k, 1000, 1000, -0.5, 1e-7);
}

TEST_CASE("chain: status names the failing stage and its domain") {
  const OpenCvCamera cv;
  const double p[16] = {-0.28, 0.09, 1.2e-3, -8e-4, -0.012, 0, 0, 0, 0, 0, 0, 0, 1200, 1180, 640.5, 480.25};
  const double behind[3] = {0.3, -0.2, -2.0};
  double px[2]{};
  auto s = cv.project(behind, p, px);
  CHECK(s.code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(s.message().find("stage 0 (perspective)") != std::string::npos);
  CHECK(s.message().find("z > 0") != std::string::npos);
}
}  // namespace iso_tests_camera_chain_test
