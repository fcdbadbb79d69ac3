#include <doctest/doctest.h>

#include <cmath>

#include "iso/lie/quaternion.hpp"
#include "iso/lie/so3.hpp"
#include "lie_test_util.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_quaternion_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

TEST_CASE("quaternion: hand-computed 90 degree rotation about z and the Hamilton product") {
  const double w[3] = {0, 0, M_PI / 2};
  double q[4];
  lie::angle_axis_to_quaternion(w, q);
  CHECK(q[0] == doctest::Approx(std::sqrt(0.5)));
  CHECK(std::abs(q[1]) < 1e-17);
  CHECK(q[3] == doctest::Approx(std::sqrt(0.5)));
  // i * j = k (Hamilton)
  const double i[4] = {0, 1, 0, 0}, j[4] = {0, 0, 1, 0};
  double k[4];
  lie::quaternion_product(i, j, k);
  CHECK(k[0] == 0.0);
  CHECK(k[3] == 1.0);
  const double p[3] = {1, 0, 0};
  double r[3];
  lie::quaternion_rotate(q, p, r);
  CHECK(std::abs(r[0]) < 1e-15);
  CHECK(r[1] == doctest::Approx(1.0));
}

TEST_CASE("quaternion: conversions agree with so3 and round-trip over the grid near 0 and pi") {
  double worst_R = 0, worst_q = 0, worst_w = 0, worst_prod = 0;
  const auto axes = iso::test::test_axes();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const auto& n = axes[a];
    for (double theta : iso::test::test_angles()) {
      const double w[3] = {theta * n[0], theta * n[1], theta * n[2]};
      double q[4], Rq[9], Rw[9], q2[4], w2[3];
      lie::angle_axis_to_quaternion(w, q);
      lie::quaternion_to_rotation(q, Rq);
      lie::so3_exp(w, Rw);
      worst_R = std::max(worst_R, max_abs_diff(Rq, Rw, 9));
      lie::rotation_to_quaternion(Rw, q2);  // Shepperd: q_w >= 0, same as q here (theta <= pi)
      worst_q = std::max(worst_q, max_abs_diff(q, q2, 4));
      lie::quaternion_to_angle_axis(q2, w2);
      worst_w = std::max(worst_w, max_abs_diff(w, w2, 3));
      // R(q1 q2) = R(q1) R(q2)
      const auto& m = axes[(a + 3) % axes.size()];
      const double v[3] = {0.9 * m[0], 0.9 * m[1], 0.9 * m[2]};
      double qv[4], qp[4], Rv[9], Rp[9];
      lie::angle_axis_to_quaternion(v, qv);
      lie::quaternion_product(q, qv, qp);
      lie::quaternion_to_rotation(qp, Rp);
      lie::so3_exp(v, Rv);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          double s = 0;
          for (int k = 0; k < 3; ++k) s += Rw[3 * r + k] * Rv[3 * k + c];
          worst_prod = std::max(worst_prod, std::abs(s - Rp[3 * r + c]));
        }
    }
  }
  CHECK(worst_R < 1e-15);
  CHECK(worst_q < 1e-15);
  CHECK(worst_w < 1e-12);
  CHECK(worst_prod < 4e-15);
}

TEST_CASE("quaternion: q and -q give the same angle-axis with angle at most pi") {
  const double w[3] = {0.3, -2.0, 1.1};
  double q[4], w1[3], w2[3];
  lie::angle_axis_to_quaternion(w, q);
  lie::quaternion_to_angle_axis(q, w1);
  for (double& x : q) x = -x;
  lie::quaternion_to_angle_axis(q, w2);
  CHECK(max_abs_diff(w1, w, 3) < 1e-15);
  CHECK(max_abs_diff(w2, w, 3) < 1e-15);
  // unnormalised input: only the direction matters
  for (double& x : q) x *= -3.0;
  lie::quaternion_to_angle_axis(q, w2);
  CHECK(max_abs_diff(w2, w, 3) < 1e-15);
}
}  // namespace iso_tests_lie_quaternion_test
