// BAL / Bundler model: stage checks, the full 9-parameter camera, and the residuals of the first 100
// observations of ladybug-49 against an independent Snavely formula (Eigen AngleAxis rotation).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <vector>

#include "iso/camera/bal_snavely.hpp"
#include "iso/camera/projection/bal.hpp"
#include "tests/camera/stage_checks.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_bal_test {

using iso::camera::BalSnavely;
using iso::camera::projection::Bal;

TEST_CASE("bal stage: Jacobians, Jet, float, round trip") {
  const Bal bal;
  const double params[3] = {399.75, -3.2e-7 * 399.75 * 399.75, 5.9e-13 * std::pow(399.75, 4)};
  const double pts[][3] = {{0.3, -0.2, -1.5}, {-1.0, 0.7, -2.0}, {0.0, 0.0, -3.0}, {0.01, 0.02, -0.5}};
  for (const auto& p : pts) iso::test::camera::check_stage(bal, p, params);
}

TEST_CASE("bal stage: closed form value and domain") {
  const double params[3] = {500.0, 0.1, 0.01};
  const double p[3] = {1.0, 2.0, -4.0};
  double px[2]{};
  REQUIRE(Bal::project(p, params, px).ok());
  const double x = 0.25, y = 0.5, r2 = x * x + y * y, d = 1 + 0.1 * r2 + 0.01 * r2 * r2;
  CHECK(px[0] == doctest::Approx(500 * d * x).epsilon(1e-15));
  CHECK(px[1] == doctest::Approx(500 * d * y).epsilon(1e-15));
  const double behind[3] = {1.0, 2.0, 4.0};
  auto s = Bal::project(behind, params, px);
  CHECK(s.code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(s.message().find("behind") != std::string::npos);
  CHECK(px[0] == doctest::Approx(-500 * d * x));  // still written
  const double on_plane[3] = {1.0, 2.0, 0.0};
  CHECK(Bal::project(on_plane, params, px).code() == iso::core::StatusCode::kOutOfDomain);
}

namespace {
// Independent Snavely reprojection: Eigen angle-axis, P = R X + t, p = -P/P_z, f (1 + k1 r2 + k2 r4) p.
Eigen::Vector2d snavely(const double* cam, const double* X) {
  Eigen::Vector3d w(cam[0], cam[1], cam[2]);
  const double th = w.norm();
  Eigen::Matrix3d R = th > 0 ? Eigen::AngleAxisd(th, w / th).toRotationMatrix() : Eigen::Matrix3d::Identity();
  Eigen::Vector3d P = R * Eigen::Vector3d(X[0], X[1], X[2]) + Eigen::Vector3d(cam[3], cam[4], cam[5]);
  Eigen::Vector2d p(-P.x() / P.z(), -P.y() / P.z());
  const double r2 = p.squaredNorm();
  return cam[6] * (1.0 + cam[7] * r2 + cam[8] * r2 * r2) * p;
}
}  // namespace

TEST_CASE("bal camera: Jacobians w.r.t. the 9 camera parameters and the point") {
  const double cam[9] = {0.3, -0.2, 0.1, 0.5, -0.3, -5.0, 600.0, -0.05, 0.002};
  const double X[3] = {0.4, 0.2, 0.3};
  double px[2]{}, jc[18]{}, jp[6]{};
  REQUIRE(BalSnavely::project(cam, X, px, jc, jp).ok());
  Eigen::Vector2d ref = snavely(cam, X);
  CHECK(px[0] == doctest::Approx(ref.x()).epsilon(1e-13));
  CHECK(px[1] == doctest::Approx(ref.y()).epsilon(1e-13));
  auto fd_c = iso::test::central_diff([&](const double* c, double* o) { BalSnavely::project(c, X, o).ignore(); },
                                      std::vector<double>(cam, cam + 9), 2);
  auto fd_p = iso::test::central_diff([&](const double* x, double* o) { BalSnavely::project(cam, x, o).ignore(); },
                                      std::vector<double>(X, X + 3), 2);
  CHECK(iso::test::max_rel_diff(jc, fd_c.data(), 18) < 1e-6);
  CHECK(iso::test::max_rel_diff(jp, fd_p.data(), 6) < 1e-6);
  // Near-zero rotation: series branch, same Jacobian.
  const double cam0[9] = {1e-6, -2e-6, 3e-7, 0.5, -0.3, -5.0, 600.0, -0.05, 0.002};
  REQUIRE(BalSnavely::project(cam0, X, px, jc, jp).ok());
  auto fd_c0 = iso::test::central_diff([&](const double* c, double* o) { BalSnavely::project(c, X, o).ignore(); },
                                       std::vector<double>(cam0, cam0 + 9), 2);
  CHECK(iso::test::max_rel_diff(jc, fd_c0.data(), 18) < 1e-6);
#ifdef ISO_TEST_HAVE_CERES
  using J = ceres::Jet<double, 12>;
  J jcam[9]{}, jx[3]{}, jpx[2]{};
  for (int i = 0; i < 9; ++i) jcam[i] = J(cam[i], i);
  for (int i = 0; i < 3; ++i) jx[i] = J(X[i], 9 + i);
  REQUIRE(BalSnavely::project(jcam, jx, jpx).ok());
  REQUIRE(BalSnavely::project(cam, X, px, jc, jp).ok());
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 9; ++c) CHECK(jpx[r].v[c] == doctest::Approx(jc[r * 9 + c]).epsilon(1e-12));
    for (int c = 0; c < 3; ++c) CHECK(jpx[r].v[9 + c] == doctest::Approx(jp[r * 3 + c]).epsilon(1e-12));
  }
#endif
}

TEST_CASE("bal camera: residuals of the first 100 observations of ladybug-49 equal Snavely's formula") {
  const std::string path = ISO_REQUIRE_DATA("bal/problem-49-7776-pre.txt");
  std::ifstream in(path);
  REQUIRE(in.good());
  int n_cam = 0, n_pt = 0, n_obs = 0;
  in >> n_cam >> n_pt >> n_obs;
  REQUIRE(n_cam == 49);
  REQUIRE(n_pt == 7776);
  std::vector<int> ci(n_obs), pi(n_obs);
  std::vector<double> obs(2 * n_obs);
  for (int i = 0; i < n_obs; ++i) in >> ci[i] >> pi[i] >> obs[2 * i] >> obs[2 * i + 1];
  std::vector<double> cams(9 * n_cam), pts(3 * n_pt);
  for (auto& v : cams) in >> v;
  for (auto& v : pts) in >> v;
  REQUIRE(in.good());
  double max_diff = 0, sum_sq = 0;
  for (int i = 0; i < 100; ++i) {
    const double* cam = &cams[9 * ci[i]];
    const double* X = &pts[3 * pi[i]];
    double r[2]{};
    auto s = BalSnavely::residual(cam, X, &obs[2 * i], r);
    CHECK_MESSAGE(s.ok(), s.to_string());
    Eigen::Vector2d ref = snavely(cam, X) - Eigen::Vector2d(obs[2 * i], obs[2 * i + 1]);
    max_diff = std::max({max_diff, std::abs(r[0] - ref.x()), std::abs(r[1] - ref.y())});
    sum_sq += r[0] * r[0] + r[1] * r[1];
  }
  CHECK(max_diff < 1e-9);
  // The "-pre" problems are initialised by a previous reconstruction: residuals are a few pixels,
  // which a wrong sign convention (+z, or y down) would turn into hundreds of pixels.
  const double rms = std::sqrt(sum_sq / 200);
  MESSAGE("RMS residual of the first 100 observations: ", rms, " px");
  CHECK(rms < 10.0);
}

TEST_CASE("bal stage: pixels -> ray -> pixels over a whole 1024 x 768 image including the corners") {
  // BAL pixels are measured from the image centre, y up: the image spans [-512, 512] x [-384, 384].
  const Bal bal;
  const double params[3] = {399.75, -0.05, 0.015};
  double worst = 0;
  int n = 0;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 6; ++j) {
      const double px[2] = {-512.0 + 128.0 * i, -384.0 + 128.0 * j};
      double ray[3]{}, back[2]{};
      auto s = bal.unproject(px, params, ray);
      REQUIRE_MESSAGE(s.ok(), s.to_string());
      CHECK(ray[2] == -1.0);
      const double p[3] = {2.5 * ray[0], 2.5 * ray[1], 2.5 * ray[2]};
      REQUIRE(bal.project(p, params, back).ok());
      worst = std::max({worst, std::abs(back[0] - px[0]), std::abs(back[1] - px[1])});
      ++n;
    }
  CHECK(n == 63);
  CHECK(worst < 1e-9);
  // Beyond the fold of 1 + k1 r^2 + k2 r^4 (here with k1 strongly negative) the inverse fails with a status.
  const double folded[3] = {400.0, -0.9, 0.0};
  const double far_px[2] = {600.0, 0.0};
  double ray[3]{};
  CHECK_FALSE(bal.unproject(far_px, folded, ray).ok());
}
}  // namespace iso_tests_camera_bal_test
