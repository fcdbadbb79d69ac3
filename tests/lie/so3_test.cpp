#include <doctest/doctest.h>

#include <cmath>

#include "iso/lie/so3.hpp"
#include "lie_test_util.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_so3_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

namespace {
constexpr double kPi = 3.141592653589793238462643;

void matmul(const double* A, const double* B, double* C) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += A[3 * i + k] * B[3 * k + j];
      C[3 * i + j] = s;
    }
}
}  // namespace

TEST_CASE("so3: exp of single-axis rotations equals the hand-computed elementary matrices") {
  const double a = 0.5236;  // about 30 deg
  const double c = std::cos(a), s = std::sin(a);
  const double wx[3] = {a, 0, 0}, wy[3] = {0, a, 0}, wz[3] = {0, 0, a};
  const double Rx[9] = {1, 0, 0, 0, c, -s, 0, s, c};
  const double Ry[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  const double Rz[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  double R[9];
  lie::so3_exp(wx, R);
  CHECK(max_abs_diff(R, Rx, 9) < 1e-15);
  lie::so3_exp(wy, R);
  CHECK(max_abs_diff(R, Ry, 9) < 1e-15);
  lie::so3_exp(wz, R);
  CHECK(max_abs_diff(R, Rz, 9) < 1e-15);
  // 90 deg about z maps x to y (counter-clockwise, active rotation)
  const double w90[3] = {0, 0, kPi / 2}, p[3] = {1, 0, 0};
  double q[3];
  lie::so3_rotate(w90, p, q);
  CHECK(std::abs(q[0]) < 1e-15);
  CHECK(std::abs(q[1] - 1.0) < 1e-15);
  CHECK(std::abs(q[2]) < 1e-15);
}

TEST_CASE("so3: skew matrix reproduces the cross product") {
  const double v[3] = {0.3, -1.2, 2.5}, p[3] = {-0.7, 0.4, 1.1};
  double S[9];
  lie::skew(v, S);
  const double cross[3] = {v[1] * p[2] - v[2] * p[1], v[2] * p[0] - v[0] * p[2], v[0] * p[1] - v[1] * p[0]};
  for (int i = 0; i < 3; ++i) CHECK(S[3 * i] * p[0] + S[3 * i + 1] * p[1] + S[3 * i + 2] * p[2] == doctest::Approx(cross[i]));
}

TEST_CASE("so3: exp is orthonormal and log inverts it to 1e-12 rad, near 0 and near pi included") {
  double worst_w = 0, worst_R = 0, worst_orth = 0;
  for (const auto& n : iso::test::test_axes()) {
    for (double theta : iso::test::test_angles()) {
      const double w[3] = {theta * n[0], theta * n[1], theta * n[2]};
      double R[9], Rt[9], RtR[9], wl[3], R2[9];
      lie::so3_exp(w, R);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Rt[3 * i + j] = R[3 * j + i];
      matmul(Rt, R, RtR);
      const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      worst_orth = std::max(worst_orth, max_abs_diff(RtR, I, 9));
      lie::so3_log(R, wl);
      worst_w = std::max(worst_w, max_abs_diff(w, wl, 3));
      lie::so3_exp(wl, R2);
      worst_R = std::max(worst_R, max_abs_diff(R, R2, 9));
    }
  }
  CHECK(worst_orth < 1e-15);
  CHECK(worst_w < 1e-12);
  CHECK(worst_R < 1e-15);
}

TEST_CASE("so3: log of a rotation by exactly pi has norm pi and reproduces the matrix") {
  for (const auto& n : iso::test::test_axes()) {
    // R = 2 n n^T - I is the rotation by pi about n (closed form, independent of exp)
    double R[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R[3 * i + j] = 2 * n[i] * n[j] - (i == j ? 1.0 : 0.0);
    double w[3], R2[9];
    lie::so3_log(R, w);
    CHECK(std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) == doctest::Approx(kPi).epsilon(1e-15));
    const double dot = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
    CHECK(std::abs(std::abs(dot) - kPi) < 1e-12);  // w = +-pi n
    lie::so3_exp(w, R2);
    CHECK(max_abs_diff(R, R2, 9) < 1e-14);
  }
}

TEST_CASE("so3: log wraps angles beyond pi into the principal range") {
  const double w[3] = {0, 0, 1.5 * kPi};  // 270 deg about z == -90 deg about z
  double R[9], wl[3];
  lie::so3_exp(w, R);
  lie::so3_log(R, wl);
  CHECK(std::abs(wl[2] + kPi / 2) < 1e-14);
  CHECK(std::abs(wl[0]) < 1e-15);
}

TEST_CASE("so3: rotate equals the matrix product and the Rodrigues closed form") {
  for (const auto& n : iso::test::test_axes(4)) {
    for (double theta : {0.0, 1e-9, 0.7, 3.0}) {
      const double w[3] = {theta * n[0], theta * n[1], theta * n[2]};
      const double p[3] = {1.5, -2.0, 0.25};
      double R[9], q[3];
      lie::so3_exp(w, R);
      lie::so3_rotate(w, p, q);
      // Rodrigues: p cos + (n x p) sin + n (n.p)(1 - cos)
      const double c = std::cos(theta), s = std::sin(theta);
      const double nxp[3] = {n[1] * p[2] - n[2] * p[1], n[2] * p[0] - n[0] * p[2], n[0] * p[1] - n[1] * p[0]};
      const double ndp = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
      for (int i = 0; i < 3; ++i) {
        const double expect = p[i] * c + nxp[i] * s + n[i] * ndp * (1 - c);
        CHECK(std::abs(q[i] - expect) < 1e-14);
        CHECK(std::abs(R[3 * i] * p[0] + R[3 * i + 1] * p[1] + R[3 * i + 2] * p[2] - expect) < 1e-14);
      }
    }
  }
}

TEST_CASE("so3: compose, inverse, plus and minus are consistent") {
  const auto axes = iso::test::test_axes(6);
  for (std::size_t k = 0; k + 1 < axes.size(); ++k) {
    const double w0[3] = {1.1 * axes[k][0], 1.1 * axes[k][1], 1.1 * axes[k][2]};
    const double w1[3] = {2.9 * axes[k + 1][0], 2.9 * axes[k + 1][1], 2.9 * axes[k + 1][2]};
    double R0[9], R1[9], R01[9], Rc[9], wc[3];
    lie::so3_exp(w0, R0);
    lie::so3_exp(w1, R1);
    matmul(R0, R1, R01);
    lie::so3_compose(w0, w1, wc);
    lie::so3_exp(wc, Rc);
    CHECK(max_abs_diff(R01, Rc, 9) < 1e-14);
    // minus then plus
    double d[3], back[3];
    lie::so3_minus(w1, w0, d);
    lie::so3_plus(w0, d, back);
    CHECK(max_abs_diff(back, w1, 3) < 1e-12);
    // inverse
    double wi[3], id[3];
    lie::so3_inverse(w0, wi);
    lie::so3_compose(w0, wi, id);
    CHECK(std::sqrt(id[0] * id[0] + id[1] * id[1] + id[2] * id[2]) < 1e-15);
    // minus of the same rotation is zero
    double z[3];
    lie::so3_minus(w0, w0, z);
    CHECK(std::abs(z[0]) + std::abs(z[1]) + std::abs(z[2]) < 1e-15);
  }
}

TEST_CASE("so3: Eigen conveniences agree with the raw kernels") {
  const lie::Vec3<double> w(0.2, -0.5, 1.3);
  const lie::Mat3<double> R = lie::rotation_from_angle_axis(w);
  double r[9];
  lie::so3_exp(w.data(), r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) CHECK(R(i, j) == doctest::Approx(r[3 * i + j]).epsilon(1e-15));
  CHECK((lie::angle_axis_from_rotation(R) - w).norm() < 1e-15);
  CHECK((R.transpose() * R - lie::Mat3<double>::Identity()).norm() < 1e-15);
}

TEST_CASE("so3: float instantiation is accurate to single precision") {
  const float w[3] = {0.3f, -0.2f, 2.0f};
  float R[9], wl[3];
  lie::so3_exp(w, R);
  lie::so3_log(R, wl);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(wl[i] - w[i]) < 2e-6f);
  const float tiny[3] = {1e-4f, 0, 0};
  lie::so3_exp(tiny, R);
  lie::so3_log(R, wl);
  CHECK(std::abs(wl[0] - 1e-4f) < 1e-9f);
  float Jr[9], Ji[9], p[3] = {1, 2, 3}, q[3], J[9];
  lie::so3_right_jacobian(w, Jr);
  lie::so3_right_jacobian_inverse(w, Ji);
  lie::so3_rotate(w, p, q, J, static_cast<float*>(nullptr));
  CHECK(std::isfinite(J[0]));
}
}  // namespace iso_tests_lie_so3_test
