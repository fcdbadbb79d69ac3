#include "iso/imu/levelling.hpp"

#include <doctest/doctest.h>

#include <cmath>

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_imu_levelling_test {

namespace {
// R_b^l (NED) of THESIS-NOTES §2 from roll, pitch, yaw.
Eigen::Matrix3d body_to_ned(double r, double p, double y) {
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p), cy = std::cos(y), sy = std::sin(y);
  Eigen::Matrix3d R;
  R << cp * cy, sp * sr * cy - sy * cr, sp * cr * cy + sr * sy, cp * sy, sp * sr * sy + cr * cy, sp * cr * sy - sr * cy,
      -sp, sr * cp, cp * cr;
  return R;
}
}  // namespace

TEST_CASE("levelling: a level IMU at rest measures (0, 0, -g) and gives zero roll and pitch") {
  auto rp = iso::imu::level_roll_pitch(Eigen::Vector3d(0.0, 0.0, -9.81));
  REQUIRE(rp.ok());
  CHECK(rp->roll == doctest::Approx(0.0));
  CHECK(rp->pitch == doctest::Approx(0.0));
}

TEST_CASE("levelling: roll and pitch recovered from f = R_b^l^T (0, 0, -g) for any yaw") {
  const double g = 9.80665;
  for (double r : {-2.5, -0.7, 0.0, 0.3, 1.2, 3.0})
    for (double p : {-1.4, -0.5, 0.0, 0.2, 1.0})
      for (double y : {0.0, 1.0, -2.0}) {
        const Eigen::Vector3d f = body_to_ned(r, p, y).transpose() * Eigen::Vector3d(0.0, 0.0, -g);
        auto rp = iso::imu::level_roll_pitch(f);
        REQUIRE(rp.ok());
        CHECK(rp->roll == doctest::Approx(r).epsilon(1e-12));
        CHECK(rp->pitch == doctest::Approx(p).epsilon(1e-12));
      }
  // Signs: nose up gives f_x > 0, right wing down gives f_y < 0.
  const Eigen::Vector3d nose_up = body_to_ned(0.0, 0.1, 0.0).transpose() * Eigen::Vector3d(0, 0, -g);
  CHECK(nose_up.x() > 0.0);
  const Eigen::Vector3d right_down = body_to_ned(0.1, 0.0, 0.0).transpose() * Eigen::Vector3d(0, 0, -g);
  CHECK(right_down.y() < 0.0);
}

TEST_CASE("levelling: eq 6.5.3 tilt error of a residual bias and its agreement with levelling") {
  const double g = 9.80665;
  auto a = iso::imu::tilt_error_from_bias(0.028 * g, g);
  REQUIRE(a.ok());
  CHECK(*a * 180.0 / M_PI == doctest::Approx(1.6045).epsilon(1e-4));  // 28 mg -> 1.6 deg (thesis: "about 2")
  // A bias b on x of a level IMU, with the norm kept at g (bias perpendicular to gravity), tilts the
  // levelled pitch by exactly asin(b / g).
  const double b = 0.028 * g;
  auto rp = iso::imu::level_roll_pitch(Eigen::Vector3d(b, 0.0, -std::sqrt(g * g - b * b)));
  REQUIRE(rp.ok());
  CHECK(rp->pitch == doctest::Approx(*a).epsilon(1e-12));
}

TEST_CASE("levelling: bad input names the value") {
  auto z = iso::imu::level_roll_pitch(Eigen::Vector3d(0.0, 0.0, 0.0));
  CHECK(!z.ok());
  auto n = iso::imu::level_roll_pitch(Eigen::Vector3d(0.0, std::nan(""), -9.8));
  CHECK(!n.ok());
  CHECK(n.status().message().find("component 1") != std::string::npos);
  auto t = iso::imu::tilt_error_from_bias(12.0, 9.81);
  CHECK(t.status().code() == iso::core::StatusCode::kOutOfDomain);
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("levelling: Jet instantiation gives the derivative of the pitch") {
  using J = ceres::Jet<double, 1>;
  const double g = 9.81, b = 0.5;
  Eigen::Matrix<J, 3, 1> f(J(b, 0), J(0.0), J(-std::sqrt(g * g - b * b)));
  auto rp = iso::imu::level_roll_pitch(f);
  REQUIRE(rp.ok());
  // d pitch / d f_x = 1 / sqrt(f_y^2 + f_z^2) / (1 + (f_x / sqrt(f_y^2+f_z^2))^2) = fz_abs / g^2
  CHECK(rp->pitch.v(0) == doctest::Approx(std::sqrt(g * g - b * b) / (g * g)).epsilon(1e-12));
}
#endif
}  // namespace iso_tests_imu_levelling_test
