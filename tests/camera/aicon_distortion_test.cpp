// distortion::Aicon (AICON 3D Studio radial A1..A3 with zero crossing R0, decentering B1 B2,
// affinity/shear C1 C2): closed form against an independent transcription, the zero crossing at
// r0, the B/C terms in isolation, Jacobians (central differences, Jet), float, Newton inverse.
// The agreement with AICON's own residuals is checked in tests/io/aicon_network_test.cpp.
#include <doctest/doctest.h>

#include <cmath>

#include "iso/camera/chain.hpp"
#include "iso/camera/distortion/aicon.hpp"
#include "iso/camera/intrinsics/principal_point.hpp"
#include "iso/camera/projection/principal_distance.hpp"
#include "tests/camera/stage_checks.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_aicon_distortion_test {

using iso::camera::distortion::Aicon;

namespace {
// The camera of ../shared/data/jaicov_aicon_closerange/example.ior (AICON's adjusted values):
// A1 A2 A3 B1 B2 C1 C2 R0.
const double kExample[8] = {-1.09607e-4, 1.49566e-7, 0.0, 5.79843e-6, -8.64454e-6, -7.00801e-5, -3.12627e-5, 13.488};
// Same with a non-zero A3 so that every column is exercised.
const double kWithA3[8] = {-1.09607e-4, 1.49566e-7, -2.0e-10, 5.79843e-6, -8.64454e-6, -7.00801e-5, -3.12627e-5, 13.488};

// Written out term by term, independent of the library's factorisation.
void transcribed(double x, double y, const double* p, double* o) {
  const double r = std::sqrt(x * x + y * y), r0 = p[7];
  const double radial = p[0] * (std::pow(r, 2) - std::pow(r0, 2)) + p[1] * (std::pow(r, 4) - std::pow(r0, 4)) +
                        p[2] * (std::pow(r, 6) - std::pow(r0, 6));
  o[0] = x + x * radial + p[3] * (r * r + 2 * x * x) + 2 * p[4] * x * y + p[5] * x + p[6] * y;
  o[1] = y + y * radial + p[4] * (r * r + 2 * y * y) + 2 * p[3] * x * y;
}
}  // namespace

TEST_CASE("aicon distortion: closed form equals the term-by-term transcription over the sensor") {
  Aicon a;
  int n = 0;
  for (double x = -17.9; x <= 18.0; x += 3.1)
    for (double y = -11.9; y <= 12.0; y += 2.3) {
      const double in[2] = {x, y};
      double got[2], want[2];
      REQUIRE(a.project(in, kWithA3, got).ok());
      transcribed(x, y, kWithA3, want);
      CHECK(got[0] == doctest::Approx(want[0]).epsilon(1e-14));
      CHECK(got[1] == doctest::Approx(want[1]).epsilon(1e-14));
      ++n;
    }
  CHECK(n > 100);
}

TEST_CASE("aicon distortion: radial part vanishes at r = r0 and is a scale change at the centre") {
  Aicon a;
  double p[8] = {kWithA3[0], kWithA3[1], kWithA3[2], 0, 0, 0, 0, kWithA3[7]};
  const double r0 = p[7];
  for (double t = 0; t < 6.2; t += 0.7) {
    const double in[2] = {r0 * std::cos(t), r0 * std::sin(t)};
    double out[2];
    REQUIRE(a.project(in, p, out).ok());
    CHECK(out[0] == doctest::Approx(in[0]).epsilon(1e-15));
    CHECK(out[1] == doctest::Approx(in[1]).epsilon(1e-15));
  }
  // near the centre: x' = x (1 - A1 r0^2 - A2 r0^4 - A3 r0^6) to first order
  const double k0 = 1 - p[0] * r0 * r0 - p[1] * std::pow(r0, 4) - p[2] * std::pow(r0, 6);
  const double in[2] = {1e-4, -2e-4};
  double out[2];
  REQUIRE(a.project(in, p, out).ok());
  CHECK(out[0] / in[0] == doctest::Approx(k0).epsilon(1e-9));
  CHECK(out[1] / in[1] == doctest::Approx(k0).epsilon(1e-9));
}

TEST_CASE("aicon distortion: decentering B1 B2 and affinity C1 C2 act as documented") {
  Aicon a;
  const double in[2] = {3.0, -2.0};
  double out[2];
  const double b1[8] = {0, 0, 0, 1e-5, 0, 0, 0, 0};  // dx = B1 (r^2 + 2x^2), dy = 2 B1 x y
  REQUIRE(a.project(in, b1, out).ok());
  CHECK(out[0] - in[0] == doctest::Approx(1e-5 * (13 + 18)).epsilon(1e-12));
  CHECK(out[1] - in[1] == doctest::Approx(1e-5 * 2 * 3 * -2).epsilon(1e-12));
  const double c[8] = {0, 0, 0, 0, 0, 2e-4, -1e-4, 0};  // dx = C1 x + C2 y, dy = 0
  REQUIRE(a.project(in, c, out).ok());
  CHECK(out[0] - in[0] == doctest::Approx(2e-4 * 3 + 1e-4 * 2).epsilon(1e-12));
  CHECK(out[1] == in[1]);
}

TEST_CASE("aicon distortion: stage checks (Jacobians vs central differences and Jet, float, inverse)") {
  Aicon a;
  const double samples[4][2] = {{7.11, 3.56}, {-1.24, -10.19}, {16.7, -7.09}, {-17.5, 11.4}};
  for (const auto& s : samples) {
    iso::test::camera::check_stage(a, s, kExample);
    iso::test::camera::check_stage(a, s, kWithA3);
  }
}

TEST_CASE("aicon distortion: in the AICON chain, the principal distance and principal point compose") {
  using Model = iso::camera::Chain<iso::camera::projection::PrincipalDistance, Aicon, iso::camera::intrinsics::PrincipalPoint>;
  Model m;
  // c, A1 A2 A3 B1 B2 C1 C2 R0, x0, y0
  const double p[11] = {28.78507, kWithA3[0], kWithA3[1], kWithA3[2], kWithA3[3], kWithA3[4], kWithA3[5], kWithA3[6],
                        kWithA3[7], 0.01735, 0.05669};
  const double n[3] = {0.21, -0.13, -0.85};  // camera frame, looking along -z
  double got[2];
  REQUIRE(m.project(n, p, got).ok());
  const double xs = -p[0] * n[0] / n[2], ys = -p[0] * n[1] / n[2];
  double want[2];
  transcribed(xs, ys, kWithA3, want);
  CHECK(got[0] == doctest::Approx(want[0] + p[9]).epsilon(1e-14));
  CHECK(got[1] == doctest::Approx(want[1] + p[10]).epsilon(1e-14));
  iso::test::camera::check_stage(m, n, p);
}
}  // namespace iso_tests_camera_aicon_distortion_test
