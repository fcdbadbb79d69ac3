#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>

#include "iso/lie/se3.hpp"
#include "lie_test_util.hpp"
#include "tests/support/numeric_diff.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_se3_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

namespace {
// 4x4 homogeneous matrix of a pose (via so3_exp).
Eigen::Matrix4d homogeneous(const double* pose) {
  double R[9];
  lie::so3_exp(pose, R);
  Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) H(i, j) = R[3 * i + j];
    H(i, 3) = pose[3 + i];
  }
  return H;
}

// exp of the 4x4 twist matrix by scaling and squaring of the Taylor series: an independent truth.
Eigen::Matrix4d expm(const Eigen::Matrix4d& A) {
  int s = 0;
  double n = A.norm();
  while (n > 0.1) {
    n /= 2;
    ++s;
  }
  const Eigen::Matrix4d B = A / std::pow(2.0, s);
  Eigen::Matrix4d E = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
  for (int k = 1; k < 25; ++k) {
    term = term * B / k;
    E += term;
  }
  for (int i = 0; i < s; ++i) E = E * E;
  return E;
}
}  // namespace

TEST_CASE("se3: act, compose and inverse agree with 4x4 homogeneous matrices") {
  const double a_from_b[6] = {0.3, -1.2, 0.8, 10.0, -5.0, 2.5};
  const double b_from_c[6] = {-2.0, 0.4, 0.1, -1.0, 3.0, 100.0};
  double a_from_c[6], b_from_a[6];
  lie::se3_compose(a_from_b, b_from_c, a_from_c);
  lie::se3_inverse(a_from_b, b_from_a);
  CHECK((homogeneous(a_from_c) - homogeneous(a_from_b) * homogeneous(b_from_c)).norm() < 1e-12);
  CHECK((homogeneous(b_from_a) - homogeneous(a_from_b).inverse()).norm() < 1e-12);
  const double p[3] = {4.0, 5.0, -6.0};
  double q[3];
  lie::se3_act(a_from_b, p, q);
  const Eigen::Vector4d qh = homogeneous(a_from_b) * Eigen::Vector4d(p[0], p[1], p[2], 1.0);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(q[i] - qh(i)) < 1e-12);
  // aliasing: compose in place
  double x[6] = {a_from_b[0], a_from_b[1], a_from_b[2], a_from_b[3], a_from_b[4], a_from_b[5]};
  lie::se3_compose(x, b_from_c, x);
  CHECK(max_abs_diff(x, a_from_c, 6) < 1e-15);
}

TEST_CASE("se3: group exp equals the matrix exponential of the twist and log inverts it") {
  for (const auto& n : iso::test::test_axes(6)) {
    for (double theta : {0.0, 1e-9, 1e-4, 0.5, 2.0, 3.1}) {
      const double xi[6] = {theta * n[0], theta * n[1], theta * n[2], 1.5, -0.3, 2.0};
      Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
      A << 0, -xi[2], xi[1], xi[3], xi[2], 0, -xi[0], xi[4], -xi[1], xi[0], 0, xi[5], 0, 0, 0, 0;
      double pose[6], back[6];
      lie::se3_exp(xi, pose);
      CHECK((homogeneous(pose) - expm(A)).norm() < 1e-12);
      lie::se3_log(pose, back);
      CHECK(max_abs_diff(back, xi, 6) < 1e-11);
    }
  }
}

TEST_CASE("se3: act Jacobians match central differences") {
  const double pose[6] = {0.7, 0.2, -2.1, 3.0, -4.0, 5.0};
  const double p[3] = {-20.0, 8.0, 150.0};
  double q[3], Jx[18], Jp[9];
  lie::se3_act(pose, p, q, Jx, Jp);
  const auto nx = iso::test::central_diff([&](const double* x, double* out) { lie::se3_act(x, p, out); },
                                          {pose, pose + 6}, 3);
  const auto np = iso::test::central_diff([&](const double* x, double* out) { lie::se3_act(pose, x, out); },
                                          {p, p + 3}, 3);
  CHECK(iso::test::max_rel_diff(Jx, nx.data(), 18) < 1e-7);
  CHECK(iso::test::max_rel_diff(Jp, np.data(), 9) < 1e-8);
  double q2[3], Jp2[9];
  lie::se3_act(pose, p, q2, iso::core::NoJac{}, Jp2);
  CHECK(max_abs_diff(q, q2, 3) == 0.0);
  CHECK(max_abs_diff(Jp, Jp2, 9) == 0.0);
}

TEST_CASE("se3: manifold plus and minus follow kSE3AngleAxis and the plus Jacobian is right") {
  const double pose0[6] = {0.1, -0.4, 1.9, 10.0, 20.0, 30.0};
  const double pose1[6] = {-0.5, 0.9, 0.3, 12.0, 18.0, 33.0};
  double d[6], back[6];
  lie::se3_minus(pose1, pose0, d);
  lie::se3_plus(pose0, d, back);
  CHECK(max_abs_diff(back, pose1, 6) < 1e-12);
  CHECK(d[3] == doctest::Approx(2.0));  // translation is updated additively
  double J[36];
  lie::se3_plus_jacobian(pose0, J);
  const auto num = iso::test::central_diff([&](const double* x, double* out) { lie::se3_plus(pose0, x, out); },
                                           std::vector<double>(6, 0.0), 6);
  CHECK(iso::test::max_rel_diff(J, num.data(), 36) < 1e-7);
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("se3: act Jacobian matches ceres Jet") {
  const double pose[6] = {1e-10, 0.0, 0.0, 1.0, 2.0, 3.0};
  const double p[3] = {3.0, -1.0, 7.0};
  double q[3], Jx[18];
  lie::se3_act(pose, p, q, Jx);
  const auto jet = iso::test::jet_jacobian<6>(
      [&](const auto* x, auto* out) {
        using J = std::decay_t<decltype(x[0])>;
        const J pj[3] = {J(p[0]), J(p[1]), J(p[2])};
        lie::se3_act(x, pj, out);
      },
      pose, 3);
  CHECK(max_abs_diff(Jx, jet.data(), 18) < 1e-13);
}
#endif
}  // namespace iso_tests_lie_se3_test
