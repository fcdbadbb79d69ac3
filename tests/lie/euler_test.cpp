#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "iso/lie/elementary.hpp"
#include "iso/lie/enu_ned.hpp"
#include "iso/lie/mat3.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/rpy.hpp"
#include "lie_test_util.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_euler_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

namespace {
constexpr double kPi = 3.141592653589793238462643;
constexpr double kDeg = kPi / 180.0;

// The matrices exactly as printed in eq 4.2.2 (active) and eq 2.6.2 (passive).
void eq422_x(double a, double* R) {
  const double M[9] = {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
  std::copy(M, M + 9, R);
}
void eq422_y(double a, double* R) {
  const double M[9] = {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)};
  std::copy(M, M + 9, R);
}
void eq422_z(double a, double* R) {
  const double M[9] = {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1};
  std::copy(M, M + 9, R);
}
void eq262_x(double a, double* R) {
  const double M[9] = {1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a)};
  std::copy(M, M + 9, R);
}
void eq262_y(double a, double* R) {
  const double M[9] = {std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a)};
  std::copy(M, M + 9, R);
}
void eq262_z(double a, double* R) {
  const double M[9] = {std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1};
  std::copy(M, M + 9, R);
}
void mul3(const double* A, const double* B, const double* C, double* out) {
  double AB[9];
  lie::mat3_mul(A, B, AB);
  lie::mat3_mul(AB, C, out);
}
}  // namespace

TEST_CASE("opk: from_opk equals the product of the eq 4.2.2 elementary matrices") {
  for (double om : {-2.0, -0.1, 0.0, 0.4, 3.0})
    for (double ph : {-1.2, 0.0, 0.05, 1.5})
      for (double ka : {-3.1, 0.0, 0.7, 2.2}) {
        double Rx[9], Ry[9], Rz[9], P[9], R[9];
        eq422_x(om, Rx);
        eq422_y(ph, Ry);
        eq422_z(ka, Rz);
        mul3(Rx, Ry, Rz, P);
        lie::from_opk(om, ph, ka, R);
        CHECK(max_abs_diff(P, R, 9) < 1e-15);
        double ex[9];
        lie::rot_x(om, ex);
        CHECK(max_abs_diff(ex, Rx, 9) == 0.0);
      }
}

TEST_CASE("opk: single-axis cases by hand") {
  double R[9];
  // kappa = 90 deg: camera x axis points along mapping +y
  lie::from_opk(0.0, 0.0, kPi / 2, R);
  CHECK(std::abs(R[0]) < 1e-16);
  CHECK(R[3] == doctest::Approx(1.0));
  // phi = 90 deg: camera z axis (r13, r23, r33) points along mapping +x
  lie::from_opk(0.0, kPi / 2, 0.0, R);
  CHECK(R[2] == doctest::Approx(1.0));
  CHECK(std::abs(R[8]) < 1e-16);
  // omega = 90 deg: camera z axis points along mapping -y
  lie::from_opk(kPi / 2, 0.0, 0.0, R);
  CHECK(R[5] == doctest::Approx(-1.0));
  lie::Opk<double> a{};
  REQUIRE(lie::to_opk(R, &a).ok());
  CHECK(a.omega == doctest::Approx(kPi / 2).epsilon(1e-15));
  CHECK(std::abs(a.phi) < 1e-16);
  CHECK(std::abs(a.kappa) < 1e-16);
}

TEST_CASE("opk: to_opk inverts from_opk to 1e-12 rad over a grid away from the gimbal lock") {
  double worst = 0, worst_R = 0;
  for (double om = -179.0; om <= 180.0; om += 17.0)
    for (double ph : {-89.9, -60.0, -1e-9, 0.0, 1e-7, 30.0, 89.0, 89.9})
      for (double ka = -179.5; ka <= 180.0; ka += 23.0) {
        double R[9], R2[9];
        lie::from_opk(om * kDeg, ph * kDeg, ka * kDeg, R);
        lie::Opk<double> a{};
        REQUIRE(lie::to_opk(R, &a).ok());
        worst = std::max({worst, std::abs(a.omega - om * kDeg), std::abs(a.phi - ph * kDeg),
                          std::abs(a.kappa - ka * kDeg)});
        lie::from_opk(a.omega, a.phi, a.kappa, R2);
        worst_R = std::max(worst_R, max_abs_diff(R, R2, 9));
      }
  CHECK(worst < 1e-12);
  CHECK(worst_R < 1e-15);
}

TEST_CASE("opk: the right-tangent Jacobian equals central differences of to_opk(R exp([d]x))") {
  // oracle: (opk(R exp(h e_j)) - opk(R exp(-h e_j))) / 2h, the perturbation built with so3_exp
  const double h = 1e-6;
  double worst = 0;
  int n = 0;
  for (double om : {-170.0, -35.0, 0.0, 2.0, 91.0})
    for (double ph : {-80.0, -3.0, 0.0, 0.5, 45.0, 85.0})
      for (double ka : {-150.0, -90.0, 0.0, 12.0, 179.0}) {
        const lie::Opk<double> a{om * kDeg, ph * kDeg, ka * kDeg};
        const Eigen::Matrix3d R = lie::from_opk(a.omega, a.phi, a.kappa);
        const Eigen::Matrix3d J = lie::opk_from_right_tangent_jacobian(a);
        for (int j = 0; j < 3; ++j) {
          Eigen::Vector3d d = Eigen::Vector3d::Zero();
          d[j] = h;
          Eigen::Matrix3d Ep, Em;
          const Eigen::Vector3d dm = -d;
          lie::so3_exp(d.data(), Ep.data());
          lie::so3_exp(dm.data(), Em.data());
          // so3_exp writes row-major; Eigen's default is column-major: transpose back
          const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> Rp = R * Ep.transpose(), Rm = R * Em.transpose();
          lie::Opk<double> ap{}, am{};
          REQUIRE(lie::to_opk(Rp.data(), &ap).ok());
          REQUIRE(lie::to_opk(Rm.data(), &am).ok());
          auto wrap = [](double x) { return std::remainder(x, 2 * kPi); };
          const Eigen::Vector3d fd(wrap(ap.omega - am.omega) / (2 * h), (ap.phi - am.phi) / (2 * h),
                                   wrap(ap.kappa - am.kappa) / (2 * h));
          worst = std::max(worst, (J.col(j) - fd).cwiseAbs().maxCoeff() / std::max(1.0, J.col(j).cwiseAbs().maxCoeff()));
          ++n;
        }
      }
  CHECK(n == 450);
  CHECK(worst < 1e-7);
  // by hand at the identity: d = (dω, dφ, dκ); at φ = 0, κ = 90°: dω = -d_y, dφ = d_x
  CHECK(max_abs_diff(lie::opk_from_right_tangent_jacobian(lie::Opk<double>{0, 0, 0}).eval().data(),
                     Eigen::Matrix3d::Identity().eval().data(), 9) < 1e-15);
  const Eigen::Matrix3d J90 = lie::opk_from_right_tangent_jacobian(lie::Opk<double>{0.3, 0, kPi / 2});
  CHECK(std::abs(J90(0, 1) + 1) < 1e-15);
  CHECK(std::abs(J90(1, 0) - 1) < 1e-15);
  CHECK(std::abs(J90(0, 0)) < 1e-15);
}

TEST_CASE("opk: gimbal lock at phi = +-90 deg follows the documented choice or reports") {
  for (double sign : {1.0, -1.0}) {
    double R[9], R2[9];
    lie::from_opk(0.3, sign * kPi / 2, 0.5, R);
    lie::Opk<double> a{};
    REQUIRE(lie::to_opk(R, &a).ok());
    CHECK(a.omega == 0.0);
    CHECK(a.phi == doctest::Approx(sign * kPi / 2));
    // phi = +90 deg: only omega + kappa is defined; phi = -90 deg: only kappa - omega
    CHECK(a.kappa == doctest::Approx(sign > 0 ? 0.8 : 0.2).epsilon(1e-14));
    lie::from_opk(a.omega, a.phi, a.kappa, R2);
    CHECK(max_abs_diff(R, R2, 9) < 1e-15);
    const iso::core::Status s = lie::to_opk(R, &a, lie::GimbalLock::kReportError);
    CHECK(s.code() == iso::core::StatusCode::kOutOfDomain);
    CHECK(s.message().find("gimbal lock") != std::string::npos);
    CHECK(a.omega == 0.0);
  }
  // near, but not at, the lock: still separable and exact on the matrix
  double R[9], R2[9];
  lie::from_opk(0.3, kPi / 2 - 1e-6, 0.5, R);
  lie::Opk<double> a{};
  REQUIRE(lie::to_opk(R, &a, lie::GimbalLock::kReportError).ok());
  CHECK(a.omega == doctest::Approx(0.3).epsilon(1e-8));
  lie::from_opk(a.omega, a.phi, a.kappa, R2);
  CHECK(max_abs_diff(R, R2, 9) < 1e-15);
}

TEST_CASE("opk and rpy: non-finite matrices are rejected with a message") {
  double R[9];
  lie::from_opk(0.1, 0.2, 0.3, R);
  R[4] = std::numeric_limits<double>::quiet_NaN();
  lie::Opk<double> a{};
  lie::RpyNed<double> b{};
  const iso::core::Status s1 = lie::to_opk(R, &a);
  const iso::core::Status s2 = lie::to_rpy_ned(R, &b);
  CHECK(s1.code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(s2.code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(s1.message().find("r[4]") != std::string::npos);
}

TEST_CASE("rpy: from_rpy_ned is the transpose of the eq 2.6.1-2.6.2 passive product") {
  for (double r : {-3.0, -0.2, 0.0, 0.6})
    for (double p : {-1.4, 0.0, 0.3})
      for (double y : {-2.5, 0.0, 1.0, 3.1}) {
        double Rx[9], Ry[9], Rz[9], Rlb[9], Rbl[9], R[9];
        eq262_x(r, Rx);
        eq262_y(p, Ry);
        eq262_z(y, Rz);
        mul3(Rx, Ry, Rz, Rlb);  // R_l^b (eq 2.6.1)
        lie::mat3_transpose(Rlb, Rbl);
        lie::from_rpy_ned(r, p, y, R);
        CHECK(max_abs_diff(R, Rbl, 9) < 1e-15);
      }
}

TEST_CASE("rpy: physical meaning of heading, pitch and roll in NED") {
  double R[9], v[3];
  const double fwd[3] = {1, 0, 0}, right[3] = {0, 1, 0};
  lie::from_rpy_ned(0.0, 0.0, kPi / 2, R);  // heading east: nose points east
  lie::mat3_apply(R, fwd, v);
  CHECK(v[1] == doctest::Approx(1.0));
  lie::from_rpy_ned(0.0, 10 * kDeg, 0.0, R);  // nose up 10 deg: forward has negative down component
  lie::mat3_apply(R, fwd, v);
  CHECK(v[0] == doctest::Approx(std::cos(10 * kDeg)));
  CHECK(v[2] == doctest::Approx(-std::sin(10 * kDeg)));
  lie::from_rpy_ned(kPi / 2, 0.0, 0.0, R);  // roll 90 deg right: the right wing points down
  lie::mat3_apply(R, right, v);
  CHECK(v[2] == doctest::Approx(1.0));
}

TEST_CASE("rpy: round trip over a grid and gimbal lock at pitch = +-90 deg") {
  double worst = 0;
  for (double r = -179.0; r <= 180.0; r += 19.0)
    for (double p : {-89.9, -45.0, 0.0, 1e-8, 12.0, 89.9})
      for (double y = -179.0; y <= 180.0; y += 29.0) {
        double R[9];
        lie::from_rpy_ned(r * kDeg, p * kDeg, y * kDeg, R);
        lie::RpyNed<double> a{};
        REQUIRE(lie::to_rpy_ned(R, &a).ok());
        worst = std::max({worst, std::abs(a.roll - r * kDeg), std::abs(a.pitch - p * kDeg),
                          std::abs(a.yaw - y * kDeg)});
      }
  CHECK(worst < 1e-12);
  for (double sign : {1.0, -1.0}) {
    double R[9], R2[9];
    lie::from_rpy_ned(0.3, sign * kPi / 2, 0.5, R);
    lie::RpyNed<double> a{};
    REQUIRE(lie::to_rpy_ned(R, &a).ok());
    CHECK(a.roll == 0.0);
    // pitch = +90 deg: only yaw - roll is defined; pitch = -90 deg: only yaw + roll
    CHECK(a.yaw == doctest::Approx(sign > 0 ? 0.2 : 0.8).epsilon(1e-14));
    lie::from_rpy_ned(a.roll, a.pitch, a.yaw, R2);
    CHECK(max_abs_diff(R, R2, 9) < 1e-15);
    CHECK(lie::to_rpy_ned(R, &a, lie::GimbalLock::kReportError).code() == iso::core::StatusCode::kOutOfDomain);
  }
}

TEST_CASE("rpy to opk: a level camera looking down with known yaw has omega = phi = 0, kappa = -yaw") {
  // Nominal nadir mount: camera x = body right, camera y = body forward, camera z = body up.
  const double c_in_b[9] = {0, 1, 0, 1, 0, 0, 0, 0, -1};  // R_c^b, columns = camera axes in b
  for (double yaw_deg : {0.0, 30.0, 90.0, 135.0, -60.0}) {
    const double yaw = yaw_deg * kDeg;
    double Rbn[9], Rbe[9], Rce[9];
    lie::from_rpy_ned(0.0, 0.0, yaw, Rbn);
    lie::swap_enu_ned_target(Rbn, Rbe);  // R_b^enu
    lie::mat3_mul(Rbe, c_in_b, Rce);     // R_c^enu
    // Geometry: image "up" (camera y) points along the heading, the viewing direction -z is down.
    CHECK(Rce[1] == doctest::Approx(std::sin(yaw)));
    CHECK(Rce[4] == doctest::Approx(std::cos(yaw)));
    CHECK(Rce[8] == doctest::Approx(1.0));
    lie::Opk<double> a{};
    REQUIRE(lie::to_opk(Rce, &a).ok());
    CHECK(std::abs(a.omega) < 1e-15);
    CHECK(std::abs(a.phi) < 1e-15);
    CHECK(a.kappa == doctest::Approx(-yaw).epsilon(1e-15));
  }
}

TEST_CASE("enu_ned: the axis swap of vectors and of rotations") {
  const double p_enu[3] = {1.0, 2.0, 3.0};
  double p_ned[3], back[3];
  lie::ned_from_enu(p_enu, p_ned);
  CHECK(p_ned[0] == 2.0);
  CHECK(p_ned[1] == 1.0);
  CHECK(p_ned[2] == -3.0);
  lie::enu_from_ned(p_ned, back);
  CHECK(max_abs_diff(back, p_enu, 3) == 0.0);
  double E[9], R[9], ER[9], RE[9], t1[9], t2[9];
  lie::enu_ned_swap_matrix(E);
  lie::from_opk(0.2, -0.4, 1.1, R);
  lie::mat3_mul(E, R, ER);
  lie::mat3_mul(R, E, RE);
  lie::swap_enu_ned_target(R, t1);
  lie::swap_enu_ned_source(R, t2);
  CHECK(max_abs_diff(ER, t1, 9) == 0.0);
  CHECK(max_abs_diff(RE, t2, 9) == 0.0);
  double EE[9];
  lie::mat3_mul(E, E, EE);
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  CHECK(max_abs_diff(EE, I, 9) == 0.0);
}

TEST_CASE("opk and rpy: float instantiation") {
  float R[9];
  lie::from_opk(0.1f, -0.2f, 0.3f, R);
  lie::Opk<float> a{};
  REQUIRE(lie::to_opk(R, &a).ok());
  CHECK(std::abs(a.kappa - 0.3f) < 1e-6f);
  lie::from_rpy_ned(0.1f, -0.2f, 0.3f, R);
  lie::RpyNed<float> b{};
  REQUIRE(lie::to_rpy_ned(R, &b).ok());
  CHECK(std::abs(b.yaw - 0.3f) < 1e-6f);
  const lie::Mat3<float> M = lie::from_opk(0.1f, -0.2f, 0.3f);
  CHECK(M(0, 2) == doctest::Approx(std::sin(-0.2f)));
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("opk and rpy: Jet derivatives of to(from(x)) are the identity") {
  const double x[3] = {0.3, -0.7, 2.0};
  const auto j1 = iso::test::jet_jacobian<3>(
      [](const auto* in, auto* out) {
        using J = std::decay_t<decltype(in[0])>;
        J R[9];
        lie::from_opk(in[0], in[1], in[2], R);
        lie::Opk<J> a{};
        lie::to_opk(R, &a).ignore();
        out[0] = a.omega, out[1] = a.phi, out[2] = a.kappa;
      },
      x, 3);
  const auto j2 = iso::test::jet_jacobian<3>(
      [](const auto* in, auto* out) {
        using J = std::decay_t<decltype(in[0])>;
        J R[9];
        lie::from_rpy_ned(in[0], in[1], in[2], R);
        lie::RpyNed<J> a{};
        lie::to_rpy_ned(R, &a).ignore();
        out[0] = a.roll, out[1] = a.pitch, out[2] = a.yaw;
      },
      x, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      CHECK(std::abs(j1[3 * i + j] - (i == j ? 1.0 : 0.0)) < 1e-13);
      CHECK(std::abs(j2[3 * i + j] - (i == j ? 1.0 : 0.0)) < 1e-13);
    }
}
#endif
}  // namespace iso_tests_lie_euler_test
