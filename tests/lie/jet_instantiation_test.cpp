// Every lie kernel instantiated with ceres::Jet, with derivative checks where a closed form exists.
#include <doctest/doctest.h>

#include <cmath>

#include "iso/lie.hpp"
#include "lie_test_util.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_jet_instantiation_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

TEST_CASE("lie: a bare nullptr means not requested for every Jacobian argument") {
  const double w[3] = {0.1, 0.2, 0.3}, p[3] = {1, 2, 3};
  double a[3], b[3], J[9];
  lie::so3_rotate(w, p, a, nullptr, nullptr);
  lie::so3_rotate(w, p, b, J, nullptr);
  CHECK(max_abs_diff(a, b, 3) < 1e-15);
  const double pose[6] = {0.1, 0.2, 0.3, 1, 2, 3};
  lie::se3_act(pose, p, a, nullptr, nullptr);
  lie::se3_act(pose, p, b);
  CHECK(max_abs_diff(a, b, 3) == 0.0);
}

#ifdef ISO_TEST_HAVE_CERES
namespace {
using J3 = ceres::Jet<double, 3>;
constexpr double kPi = 3.141592653589793238462643;
}  // namespace

TEST_CASE("lie: Jet derivative of log(exp(w)) is the identity up to just below pi") {
  for (const auto& n : iso::test::test_axes(4))
    for (double theta : {kPi - 1e-3, kPi - 1e-6}) {
      const double w[3] = {theta * n[0], theta * n[1], theta * n[2]};
      const auto jet = iso::test::jet_jacobian<3>(
          [](const auto* x, auto* out) {
            using J = std::decay_t<decltype(x[0])>;
            J R[9];
            lie::so3_exp(x, R);
            lie::so3_log(R, out);
          },
          w, 3);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(std::abs(jet[3 * i + j] - (i == j ? 1.0 : 0.0)) < 1e-8);
    }
}

TEST_CASE("lie: se3, quaternion, bal, interpolation and Euler kernels run with Jet") {
  J3 pose[6] = {J3(0.1, 0), J3(-0.2, 1), J3(0.3, 2), J3(1.0), J3(2.0), J3(3.0)};
  J3 other[6] = {J3(0.5), J3(0.1), J3(-0.4), J3(-1.0), J3(0.5), J3(2.0)};
  J3 c[6], inv[6], xi[6], back[6], d[6], q[4], w[3], R[9], Jp[36];
  lie::se3_compose(pose, other, c);
  lie::se3_inverse(pose, inv);
  lie::se3_log(pose, xi);
  lie::se3_exp(xi, back);
  for (int i = 0; i < 6; ++i) CHECK(std::abs(back[i].a - pose[i].a) < 1e-14);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(back[i].v[i] - 1.0) < 1e-12);  // d exp(log(w))/dw = I
  lie::se3_minus(other, pose, d);
  lie::se3_plus(pose, d, back);
  for (int i = 0; i < 6; ++i) CHECK(std::abs(back[i].a - other[i].a) < 1e-13);
  lie::se3_plus_jacobian(pose, Jp);
  lie::angle_axis_to_quaternion(pose, q);
  lie::quaternion_to_rotation(q, R);
  lie::rotation_to_quaternion(R, q);
  lie::quaternion_to_angle_axis(q, w);
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(w[i].a - pose[i].a) < 1e-14);
    CHECK(std::abs(w[i].v[i] - 1.0) < 1e-12);
  }
  J3 wm[3], X0[3], cam[6], x_c[3];
  lie::eo_from_bal_pose(pose, wm, X0);
  lie::bal_pose_from_eo(wm, X0, cam);
  lie::bal_camera_from_world(cam, X0, x_c);
  CHECK(std::abs(x_c[0].a) + std::abs(x_c[1].a) + std::abs(x_c[2].a) < 1e-14);
  J3 s[3];
  lie::so3_interpolate(pose, other, J3(0.3), s);
  lie::RpyNed<J3> rpy{J3(0), J3(0), J3(0)};
  lie::from_rpy_ned(pose[0], pose[1], pose[2], R);
  CHECK(lie::to_rpy_ned(R, &rpy).ok());
  CHECK(std::abs(rpy.yaw.v[2] - 1.0) < 1e-13);
  const lie::Mat3<J3> M = lie::rotation_from_angle_axis(lie::Vec3<J3>(pose[0], pose[1], pose[2]));
  const lie::Vec3<J3> v = lie::angle_axis_from_rotation(M);
  CHECK(std::abs(v[1].v[1] - 1.0) < 1e-12);
  J3 E[9], p_ned[3];
  lie::enu_ned_swap_matrix(E);
  lie::ned_from_enu(pose + 3, p_ned);
  CHECK(p_ned[2].a == -3.0);
}
#endif
}  // namespace iso_tests_lie_jet_instantiation_test
