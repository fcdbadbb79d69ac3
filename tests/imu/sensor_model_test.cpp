#include "iso/imu/sensor_model.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "iso/imu/gyro_model.hpp"

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_imu_sensor_model_test {

using iso::imu::SensorModel;

namespace {
template <class T>
SensorModel<T> example_model() {
  SensorModel<T> m;
  m.scale_error = iso::imu::Vec3<T>(T(0.01), T(-0.02), T(0.005));
  m.th_xy = T(0.003);
  m.th_xz = T(-0.002);
  m.th_yz = T(0.004);
  m.bias = iso::imu::Vec3<T>(T(0.1), T(-0.2), T(0.3));
  return m;
}
}  // namespace

TEST_CASE("SensorModel: eq 6.5.1 written out element by element") {
  const auto m = example_model<double>();
  const Eigen::Vector3d l(1.5, -2.0, 9.0);
  // Eq (6.5.1) by hand: l_hat_x = (1+Sx) lx + bx, l_hat_y = -th_xy lx + (1+Sy) ly + by,
  // l_hat_z = th_xz lx - th_yz ly + (1+Sz) lz + bz.
  const Eigen::Vector3d expected(1.01 * 1.5 + 0.1, -0.003 * 1.5 + 0.98 * -2.0 - 0.2,
                                 -0.002 * 1.5 - 0.004 * -2.0 + 1.005 * 9.0 + 0.3);
  const Eigen::Vector3d got = m.apply(l);
  for (int i = 0; i < 3; ++i) CHECK(got(i) == doctest::Approx(expected(i)).epsilon(1e-15));
  CHECK(m.matrix()(0, 1) == 0.0);
  CHECK(m.matrix()(0, 2) == 0.0);
  CHECK(m.matrix()(1, 2) == 0.0);
}

TEST_CASE("SensorModel: invert undoes apply (double and float) and the vector round trip") {
  const auto m = example_model<double>();
  const Eigen::Vector3d l(0.3, 4.0, -9.7);
  const Eigen::Vector3d back = m.invert(m.apply(l));
  CHECK((back - l).norm() < 1e-14);
  const auto mf = example_model<float>();
  const Eigen::Vector3f lf(0.3f, 4.0f, -9.7f);
  CHECK((mf.invert(mf.apply(lf)) - lf).norm() < 1e-5f);
  const auto p = m.to_vector();
  CHECK((SensorModel<double>::from_vector(p).to_vector() - p).norm() == 0.0);
  CHECK(m.validate().ok());
}

TEST_CASE("SensorModel: validate names a NaN parameter and a singular diagonal") {
  auto m = example_model<double>();
  m.th_xz = std::numeric_limits<double>::quiet_NaN();
  const auto st = m.validate();
  CHECK(!st.ok());
  CHECK(st.message().find("th_xz") != std::string::npos);
  auto m2 = example_model<double>();
  m2.scale_error.y() = -1.0;
  const auto st2 = m2.validate();
  CHECK(!st2.ok());
  CHECK(st2.message().find("Sy") != std::string::npos);
}

TEST_CASE("GyroModel: rotation into the accelerometer frame and its inverse") {
  iso::imu::GyroModel<double> g;
  g.triad = example_model<double>();
  g.accel_from_gyro_rotvec = Eigen::Vector3d(0.0, 0.0, 0.5 * M_PI);  // 90 deg about z
  const Eigen::Vector3d raw(1.0, 0.0, 0.0);
  const Eigen::Vector3d in_triad = g.triad.apply(raw);
  const Eigen::Vector3d w = g.apply(raw);
  CHECK(w.x() == doctest::Approx(-in_triad.y()).epsilon(1e-14));
  CHECK(w.y() == doctest::Approx(in_triad.x()).epsilon(1e-14));
  CHECK(w.z() == doctest::Approx(in_triad.z()).epsilon(1e-14));
  CHECK((g.invert(w) - raw).norm() < 1e-14);
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("SensorModel: ceres::Jet derivatives equal the matrix T") {
  using J = ceres::Jet<double, 3>;
  const auto m = example_model<double>().cast<J>();
  iso::imu::Vec3<J> l(J(1.0, 0), J(2.0, 1), J(3.0, 2));
  const auto out = m.apply(l);
  const Eigen::Matrix3d T = example_model<double>().matrix();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) CHECK(out(i).v(k) == doctest::Approx(T(i, k)).epsilon(1e-15));
  const auto back = m.invert(out);
  for (int i = 0; i < 3; ++i) CHECK(back(i).v(i) == doctest::Approx(1.0).epsilon(1e-14));
}
#endif
}  // namespace iso_tests_imu_sensor_model_test
