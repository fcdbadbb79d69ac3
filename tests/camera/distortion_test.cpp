// Distortion stages: the thesis Brown eq 4.3.1 against an independent transcription, Australis
// equivalence, OpenCV and Kannala-Brandt closed forms, Jacobians of both directions, inverses.
#include <doctest/doctest.h>

#include <cmath>

#include "iso/camera/distortion/australis.hpp"
#include "iso/camera/distortion/brown.hpp"
#include "iso/camera/distortion/kannala_brandt.hpp"
#include "iso/camera/distortion/none.hpp"
#include "iso/camera/distortion/open_cv.hpp"
#include "tests/camera/stage_checks.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_distortion_test {

using namespace iso::camera;
using iso::core::StatusCode;

namespace {
// Tab. 6.7 (Sony NEX-5R + 16 mm): K1 K2 K3 P1 P2.
const double kTab67[5] = {-2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5};

// Eq 4.3.1 transcribed literally (independent of the library).
void thesis_delta(double xb, double yb, const double* k, double* d) {
  const double r2 = xb * xb + yb * yb;
  const double rad = k[0] * r2 + k[1] * r2 * r2 + k[2] * r2 * r2 * r2;
  d[0] = xb * rad + k[4] * (r2 + 2 * xb * xb) + 2 * k[3] * xb * yb;
  d[1] = yb * rad + k[3] * (r2 + 2 * yb * yb) + 2 * k[4] * xb * yb;
}

// Jacobians of unproject (the closed form of correction stages, the inverse of distortion stages).
template <class S>
void check_unproject_jacobians(const S& s, const double* y, const double* p, double tol = 1e-6) {
  constexpr int kP = S::kNumParams;
  double x[2]{}, ji[4]{}, jp[2 * kP]{};
  auto st = s.unproject(y, p, x, ji, jp);
  REQUIRE_MESSAGE(st.ok(), st.to_string());
  std::vector<double> pv(p, p + kP);
  using iso::test::camera::max_col_rel_diff;
  using iso::test::camera::scaled_central_diff;
  std::vector<double> noise_in, noise_p;
  auto fd_in = scaled_central_diff([&](const double* a, double* o) { s.unproject(a, pv.data(), o).ignore(); },
                                   std::vector<double>(y, y + 2), 2, ji, &noise_in);
  auto fd_p = scaled_central_diff([&](const double* q, double* o) { s.unproject(y, q, o).ignore(); }, pv, 2, jp, &noise_p);
  CHECK(max_col_rel_diff(ji, fd_in.data(), 2, 2, noise_in, tol) < tol);
  CHECK(max_col_rel_diff(jp, fd_p.data(), 2, kP, noise_p, tol) < tol);
}
}  // namespace

TEST_CASE("brown: correction equals measured minus eq 4.3.1 (Tab. 6.7 values, whole sensor)") {
  const distortion::Brown<> b;
  for (double xb = -11.75; xb <= 11.75; xb += 2.35)
    for (double yb = -7.8; yb <= 7.8; yb += 1.56) {
      const double m[2] = {xb, yb};
      double ideal[2]{}, d[2]{};
      REQUIRE(b.unproject(m, kTab67, ideal).ok());
      thesis_delta(xb, yb, kTab67, d);
      CHECK(ideal[0] == doctest::Approx(xb - d[0]).epsilon(1e-14));
      CHECK(ideal[1] == doctest::Approx(yb - d[1]).epsilon(1e-14));
    }
  // The 16 mm lens has a "moustache" profile: barrel at mid radii (ideal point farther out than the
  // measured one, K1 r^2 dominates), almost compensated by K2 r^4 at the corners.
  const double mid[2] = {7.0, 0.0};
  double ideal[2]{};
  REQUIRE(b.unproject(mid, kTab67, ideal).ok());
  CHECK(ideal[0] == doctest::Approx(7.0 * (1 + 2.72e-4 * 49 - 1.47e-6 * 2401 - 3.46e-11 * 117649) + 3.22e-5 * 147).epsilon(1e-14));
  CHECK(ideal[0] > 7.05);
  const double corner[2] = {11.75, 7.8};
  REQUIRE(b.unproject(corner, kTab67, ideal).ok());
  CHECK(std::abs(std::hypot(ideal[0], ideal[1]) - std::hypot(corner[0], corner[1])) < 0.1);
}

TEST_CASE("brown: stage checks, both directions, with and without affinity") {
  const distortion::Brown<> b;
  const double pts[][2] = {{11.75, 7.8}, {-11.75, 7.8}, {-11.75, -7.8}, {3.0, -2.0}, {0.0, 0.0}};
  for (const auto& m : pts) {
    iso::test::camera::check_stage(b, m, kTab67);
    check_unproject_jacobians(b, m, kTab67);
  }
  const distortion::Brown<true> ba;
  const double pa[7] = {-2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5, 2e-4, -1e-4};
  for (const auto& m : pts) {
    iso::test::camera::check_stage(ba, m, pa);
    check_unproject_jacobians(ba, m, pa);
  }
  // B1, B2 act on x only: dx += B1 xb + B2 yb.
  const double m[2] = {4.0, 3.0};
  double i0[2]{}, i1[2]{};
  REQUIRE(b.unproject(m, kTab67, i0).ok());
  REQUIRE(ba.unproject(m, pa, i1).ok());
  CHECK(i1[0] == doctest::Approx(i0[0] - (2e-4 * 4.0 - 1e-4 * 3.0)).epsilon(1e-14));
  CHECK(i1[1] == doctest::Approx(i0[1]).epsilon(1e-15));
}

TEST_CASE("australis: same lens as the thesis Brown with negated and swapped coefficients") {
  const distortion::Australis<> a;
  const distortion::Brown<> b;
  const double pa[5] = {-kTab67[0], -kTab67[1], -kTab67[2], -kTab67[4], -kTab67[3]};
  const double pts[][2] = {{11.75, 7.8}, {-5.0, 2.5}, {0.3, -7.0}};
  for (const auto& m : pts) {
    double ia[2]{}, ib[2]{};
    REQUIRE(a.unproject(m, pa, ia).ok());
    REQUIRE(b.unproject(m, kTab67, ib).ok());
    CHECK(ia[0] == doctest::Approx(ib[0]).epsilon(1e-15));
    CHECK(ia[1] == doctest::Approx(ib[1]).epsilon(1e-15));
    iso::test::camera::check_stage(a, m, pa);
  }
  // P1 multiplies r^2 + 2 x^2 in Australis.
  const double only_p1[5] = {0, 0, 0, 1e-3, 0};
  const double m[2] = {2.0, 1.0};
  double ia[2]{};
  REQUIRE(a.unproject(m, only_p1, ia).ok());
  CHECK(ia[0] == doctest::Approx(2.0 + 1e-3 * (5.0 + 8.0)).epsilon(1e-15));
  CHECK(ia[1] == doctest::Approx(1.0 + 2e-3 * 2.0).epsilon(1e-15));
}

TEST_CASE("opencv: closed form, rational and thin prism terms, stage checks and undistortion") {
  const distortion::OpenCv o;
  const double p[12] = {-0.2, 0.05, 5e-4, 3e-4, -0.004, 0.02, 0.003, -0.001, 1.5e-3, -4e-4, -1e-3, 2.5e-4};
  const double x[2] = {0.3, -0.2};
  double d[2]{};
  REQUIRE(o.project(x, p, d).ok());
  const double r2 = 0.13, r4 = r2 * r2, r6 = r4 * r2;
  const double rad = (1 - 0.2 * r2 + 0.05 * r4 - 0.004 * r6) / (1 + 0.02 * r2 + 0.003 * r4 - 0.001 * r6);
  CHECK(d[0] == doctest::Approx(0.3 * rad + 2 * 5e-4 * 0.3 * -0.2 + 3e-4 * (r2 + 2 * 0.09) + 1.5e-3 * r2 - 4e-4 * r4).epsilon(1e-15));
  CHECK(d[1] == doctest::Approx(-0.2 * rad + 5e-4 * (r2 + 2 * 0.04) + 2 * 3e-4 * 0.3 * -0.2 - 1e-3 * r2 + 2.5e-4 * r4).epsilon(1e-15));
  const double pts[][2] = {{0.3, -0.2}, {-0.5, 0.4}, {0.0, 0.0}, {0.6, 0.45}};
  for (const auto& q : pts) {
    iso::test::camera::check_stage(o, q, p);
    check_unproject_jacobians(o, q, p);
  }
}

TEST_CASE("kannala-brandt: theta_d polynomial, stage checks, inverse") {
  const distortion::KannalaBrandt kb;
  const double k[4] = {-0.013, 0.0018, -0.0005, 0.0001};
  const double ab[2] = {0.6, -0.8};  // theta = 1
  double d[2]{};
  REQUIRE(kb.project(ab, k, d).ok());
  const double td = 1.0 * (1 - 0.013 + 0.0018 - 0.0005 + 0.0001);
  CHECK(std::hypot(d[0], d[1]) == doctest::Approx(td).epsilon(1e-15));
  const double pts[][2] = {{0.6, -0.8}, {1.2, 0.9}, {0.01, 0.0}, {0.0, 0.0}};
  for (const auto& q : pts) {
    iso::test::camera::check_stage(kb, q, k);
    check_unproject_jacobians(kb, q, k);
  }
}

TEST_CASE("distortion inverses: convergence status outside the fold") {
  // Strong barrel: x' = x (1 + k1 r^2) with k1 = -0.5 folds at r = sqrt(1/(3*0.5)) = 0.816, where
  // r' reaches 0.544: a distorted radius 0.7 has no preimage.
  const distortion::OpenCv o;
  const double p[12] = {-0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const double y[2] = {0.7, 0.0};
  double x[2]{};
  auto st = o.unproject(y, p, x);
  CHECK_FALSE(st.ok());
  CHECK((st.code() == StatusCode::kNotConverged || st.code() == StatusCode::kOutOfDomain));
  CHECK(st.message().find("opencv") != std::string::npos);
  const double inside[2] = {0.5, 0.0};
  CHECK(o.unproject(inside, p, x).ok());
  // None is the identity both ways.
  const distortion::None n;
  const double a[2] = {1.5, -2.5};
  double b[2]{};
  REQUIRE(n.project(a, static_cast<const double*>(nullptr), b).ok());
  CHECK(b[0] == 1.5);
  CHECK(b[1] == -2.5);
}
}  // namespace iso_tests_camera_distortion_test
