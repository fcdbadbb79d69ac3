// The fused thesis kernel (eq 4.2.1 + eq 4.3.1 on the measured side) and Appendix B: the partial
// derivatives B.3-B.12, derived anew (the seed's B.5-B.7 carry sign and index slips), reproduced
// numerically by central differences of an independent transcription of the model, and compared
// with the kernel's analytic Jacobians and with Jet.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

#include "iso/camera/collinearity_brown.hpp"
#include "iso/camera/distortion/brown.hpp"
#include "iso/camera/projection/principal_distance.hpp"
#include "tests/camera/stage_checks.hpp"
#include "tests/support/numeric_diff.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_collinearity_brown_test {

using iso::camera::CollinearityBrown;

namespace {
using Mat3 = std::array<double, 9>;
// R_c^m = Rx(omega) Ry(phi) Rz(kappa), THESIS-NOTES 2 (eq 4.2.2).
Mat3 rot_opk(double om, double ph, double ka) {
  const double so = std::sin(om), co = std::cos(om), sp = std::sin(ph), cp = std::cos(ph), sk = std::sin(ka), ck = std::cos(ka);
  return {cp * ck, -cp * sk, sp,
          co * sk + so * sp * ck, co * ck - so * sp * sk, -so * cp,
          so * sk - co * sp * ck, so * ck + co * sp * sk, co * cp};
}
// Unknowns u = (omega, phi, kappa, X0, Y0, Z0, X, Y, Z, c, x0, y0, K1, K2, K3, P1, P2): 17.
constexpr int kU = 17;
// Independent transcription of eq 4.2.1 with Delta of eq 4.3.1 at the measured reduced coordinates:
// v = x0 - c N_x / N_z + dx - x_m.
void model(const double* u, const double* m, double* v) {
  const Mat3 r = rot_opk(u[0], u[1], u[2]);
  const double dX = u[6] - u[3], dY = u[7] - u[4], dZ = u[8] - u[5];
  const double nx = r[0] * dX + r[3] * dY + r[6] * dZ;
  const double ny = r[1] * dX + r[4] * dY + r[7] * dZ;
  const double nz = r[2] * dX + r[5] * dY + r[8] * dZ;
  const double xb = m[0] - u[10], yb = m[1] - u[11], r2 = xb * xb + yb * yb;
  const double rad = u[12] * r2 + u[13] * r2 * r2 + u[14] * r2 * r2 * r2;
  const double dx = xb * rad + u[16] * (r2 + 2 * xb * xb) + 2 * u[15] * xb * yb;
  const double dy = yb * rad + u[15] * (r2 + 2 * yb * yb) + 2 * u[16] * xb * yb;
  v[0] = u[10] - u[9] * nx / nz + dx - m[0];
  v[1] = u[11] - u[9] * ny / nz + dy - m[1];
}

struct Case {
  std::vector<double> u;
  double m[2];
};
Case make_case() {
  // A drone image 120 m above ground, small tilts, a point off-nadir, Tab. 6.7 IO.
  Case k;
  k.u = {0.03, -0.05, 1.2, 100.0, 200.0, 520.0, 130.0, 170.0, 400.0, 15.8777, -0.1694, 0.1190,
         -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5};
  k.m[0] = 4.1;
  k.m[1] = -3.3;
  return k;
}
}  // namespace

TEST_CASE("appendix B: corrected partial derivatives reproduce central differences") {
  const Case k = make_case();
  const double* u = k.u.data();
  auto num = iso::test::central_diff([&](const double* x, double* v) { model(x, k.m, v); }, k.u, 2, 1e-7);
  const Mat3 r = rot_opk(u[0], u[1], u[2]);
  const double dX = u[6] - u[3], dY = u[7] - u[4], dZ = u[8] - u[5];
  const double nx = r[0] * dX + r[3] * dY + r[6] * dZ, ny = r[1] * dX + r[4] * dY + r[7] * dZ,
               nz = r[2] * dX + r[5] * dY + r[8] * dZ;
  const double c = u[9], nz2 = nz * nz, sk = std::sin(u[2]), ck = std::cos(u[2]);
  auto R = [&](int i, int j) { return r[(i - 1) * 3 + (j - 1)]; };
  auto J = [&](int row, int col) { return num[row * kU + col]; };
  const double tol = 1e-6;
  // B.3, B.4 (c); B.7, B.8 (angles: dx/domega with (Y - Y0) r33, not (X - X0) as printed).
  CHECK(J(0, 9) == doctest::Approx(-nx / nz).epsilon(tol));
  CHECK(J(1, 9) == doctest::Approx(-ny / nz).epsilon(tol));
  CHECK(J(0, 0) == doctest::Approx(-c * (nx * (R(3, 3) * dY - dZ * R(2, 3)) + nz * (R(2, 1) * dZ - dY * R(3, 1))) / nz2).epsilon(tol));
  CHECK(J(1, 0) == doctest::Approx(-c * (ny * (R(3, 3) * dY - dZ * R(2, 3)) + nz * (R(2, 2) * dZ - dY * R(3, 2))) / nz2).epsilon(tol));
  CHECK(J(0, 1) == doctest::Approx(-c * (nx * (ny * sk - nx * ck) - nz2 * ck) / nz2).epsilon(tol));
  CHECK(J(1, 1) == doctest::Approx(-c * (ny * (ny * sk - nx * ck) + nz2 * sk) / nz2).epsilon(tol));
  CHECK(J(0, 2) == doctest::Approx(-c * ny / nz).epsilon(tol));
  CHECK(J(1, 2) == doctest::Approx(c * nx / nz).epsilon(tol));
  // B.5, B.6 corrected: all three with +c, and N_y (not N_x) in the y equation.
  for (int j = 1; j <= 3; ++j) {
    CHECK(J(0, 2 + j) == doctest::Approx(c * (nz * R(j, 1) - nx * R(j, 3)) / nz2).epsilon(tol));
    CHECK(J(1, 2 + j) == doctest::Approx(c * (nz * R(j, 2) - ny * R(j, 3)) / nz2).epsilon(tol));
    // B.9, B.10: object point = minus the projection centre.
    CHECK(J(0, 5 + j) == doctest::Approx(c * (R(j, 3) * nx - R(j, 1) * nz) / nz2).epsilon(tol));
    CHECK(J(1, 5 + j) == doctest::Approx(c * (R(j, 3) * ny - R(j, 2) * nz) / nz2).epsilon(tol));
  }
  // The seed's printed dx/dY0 = -c (N_z r21 - N_x r23) / N_z^2 has the wrong sign.
  CHECK(J(0, 4) != doctest::Approx(-c * (nz * R(2, 1) - nx * R(2, 3)) / nz2).epsilon(1e-3));
  // B.11, B.12 on reduced measured coordinates.
  const double xb = k.m[0] - u[10], yb = k.m[1] - u[11], r2 = xb * xb + yb * yb;
  CHECK(J(0, 12) == doctest::Approx(xb * r2).epsilon(tol));
  CHECK(J(0, 13) == doctest::Approx(xb * r2 * r2).epsilon(tol));
  CHECK(J(1, 14) == doctest::Approx(yb * r2 * r2 * r2).epsilon(1e-5));
  CHECK(J(0, 15) == doctest::Approx(2 * xb * yb).epsilon(tol));
  CHECK(J(0, 16) == doctest::Approx(2 * xb * xb + r2).epsilon(tol));
  CHECK(J(1, 15) == doctest::Approx(2 * yb * yb + r2).epsilon(tol));
  CHECK(J(1, 16) == doctest::Approx(2 * xb * yb).epsilon(tol));
  // B.3 (dx/dx0 = 1) holds only without distortion: here the reduced coordinates move with x0.
  CHECK(std::abs(J(0, 10) - 1.0) > 1e-4);
}

TEST_CASE("collinearity-brown kernel: value and Jacobians equal the independent model") {
  const Case k = make_case();
  const double* u = k.u.data();
  const Mat3 r = rot_opk(u[0], u[1], u[2]);
  double v[2]{}, jr[6]{}, jc[6]{}, jx[6]{}, jio[16]{};
  auto st = CollinearityBrown::residual(r.data(), u + 3, u + 6, u + 9, k.m, v, jr, jc, jx, jio);
  REQUIRE_MESSAGE(st.ok(), st.to_string());
  double vm[2]{};
  model(u, k.m, vm);
  CHECK(v[0] == doctest::Approx(vm[0]).epsilon(1e-13));
  CHECK(v[1] == doctest::Approx(vm[1]).epsilon(1e-13));
  auto num = iso::test::central_diff([&](const double* x, double* o) { model(x, k.m, o); }, k.u, 2, 1e-7);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) {
      CHECK(jc[i * 3 + j] == doctest::Approx(num[i * kU + 3 + j]).epsilon(1e-6));
      CHECK(jx[i * 3 + j] == doctest::Approx(num[i * kU + 6 + j]).epsilon(1e-6));
    }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 8; ++j)
      CHECK(jio[i * 8 + j] == doctest::Approx(num[i * kU + 9 + j]).epsilon(1e-5).scale(1e-3));
  // Rotation: the kernel's Jacobian is w.r.t. R <- R exp([d]x); chain with d/d(angle) = vee(R^T dR/dangle).
  for (int a = 0; a < 3; ++a) {
    double e[3];
    const double h = 1e-6;
    double ap[3] = {u[0], u[1], u[2]}, am[3] = {u[0], u[1], u[2]};
    ap[a] += h;
    am[a] -= h;
    const Mat3 rp = rot_opk(ap[0], ap[1], ap[2]), rm = rot_opk(am[0], am[1], am[2]);
    Mat3 w{};  // R^T dR
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int l = 0; l < 3; ++l) s += r[l * 3 + i] * (rp[l * 3 + j] - rm[l * 3 + j]) / (2 * h);
        w[i * 3 + j] = s;
      }
    e[0] = w[7];
    e[1] = w[2];
    e[2] = w[3];
    for (int i = 0; i < 2; ++i) {
      const double d = jr[i * 3] * e[0] + jr[i * 3 + 1] * e[1] + jr[i * 3 + 2] * e[2];
      CHECK(d == doctest::Approx(num[i * kU + a]).epsilon(1e-6));
    }
  }
}

TEST_CASE("collinearity-brown kernel: equals the generic stages and Jet") {
  const Case k = make_case();
  const double* u = k.u.data();
  const Mat3 r = rot_opk(u[0], u[1], u[2]);
  double v[2]{};
  REQUIRE(CollinearityBrown::residual(r.data(), u + 3, u + 6, u + 9, k.m, v).ok());
  // Generic: PrincipalDistance(N) on the prediction, Brown::unproject on the measurement.
  const double d[3] = {u[6] - u[3], u[7] - u[4], u[8] - u[5]};
  const double n[3] = {r[0] * d[0] + r[3] * d[1] + r[6] * d[2], r[1] * d[0] + r[4] * d[1] + r[7] * d[2],
                       r[2] * d[0] + r[5] * d[1] + r[8] * d[2]};
  double pred[2]{}, corr[2]{};
  REQUIRE(iso::camera::projection::PrincipalDistance::project(n, u + 9, pred).ok());
  const double red[2] = {k.m[0] - u[10], k.m[1] - u[11]};
  REQUIRE(iso::camera::distortion::Brown<>{}.unproject(red, u + 12, corr).ok());
  CHECK(pred[0] - corr[0] == doctest::Approx(v[0]).epsilon(1e-13));
  CHECK(pred[1] - corr[1] == doctest::Approx(v[1]).epsilon(1e-13));
  // Point behind the camera.
  const double above[3] = {u[3], u[4], u[5] + 10.0};
  CHECK(CollinearityBrown::residual(r.data(), u + 3, above, u + 9, k.m, v).code() == iso::core::StatusCode::kOutOfDomain);
#ifdef ISO_TEST_HAVE_CERES
  using Jt = ceres::Jet<double, 14>;  // centre 3, point 3, io 8
  Jt rj[9], cj[3], xj[3], ioj[8], mj[2], vj[2];
  for (int i = 0; i < 9; ++i) rj[i] = Jt(r[i]);
  for (int i = 0; i < 3; ++i) cj[i] = Jt(u[3 + i], i);
  for (int i = 0; i < 3; ++i) xj[i] = Jt(u[6 + i], 3 + i);
  for (int i = 0; i < 8; ++i) ioj[i] = Jt(u[9 + i], 6 + i);
  mj[0] = Jt(k.m[0]);
  mj[1] = Jt(k.m[1]);
  REQUIRE(CollinearityBrown::residual(rj, cj, xj, ioj, mj, vj).ok());
  double jc[6]{}, jx[6]{}, jio[16]{};
  REQUIRE(CollinearityBrown::residual(r.data(), u + 3, u + 6, u + 9, k.m, v, iso::core::NoJac{}, jc, jx, jio).ok());
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) {
      CHECK(vj[i].v[j] == doctest::Approx(jc[i * 3 + j]).epsilon(1e-13));
      CHECK(vj[i].v[3 + j] == doctest::Approx(jx[i * 3 + j]).epsilon(1e-13));
    }
    for (int j = 0; j < 8; ++j) CHECK(vj[i].v[6 + j] == doctest::Approx(jio[i * 8 + j]).epsilon(1e-13));
  }
#endif
  // float instantiation.
  std::array<float, 9> rf;
  for (int i = 0; i < 9; ++i) rf[i] = static_cast<float>(r[i]);
  float uf[17], mf[2] = {static_cast<float>(k.m[0]), static_cast<float>(k.m[1])}, vf[2]{};
  for (int i = 0; i < 17; ++i) uf[i] = static_cast<float>(u[i]);
  REQUIRE(CollinearityBrown::residual(rf.data(), uf + 3, uf + 6, uf + 9, mf, vf).ok());
  CHECK(vf[0] == doctest::Approx(v[0]).epsilon(1e-3).scale(1.0));
}
}  // namespace iso_tests_camera_collinearity_brown_test
