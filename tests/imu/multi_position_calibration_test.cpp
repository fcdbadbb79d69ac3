#include "iso/imu/multi_position_calibration.hpp"

#include <doctest/doctest.h>

#include <cstdio>

#include "tests/imu/imu_simulation.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_imu_multi_position_calibration_test {

namespace {
// |estimate - truth| <= k sigma for each of the 9 parameters (and sigma small).
void check_within(const Eigen::Matrix<double, 9, 1>& est, const Eigen::Matrix<double, 9, 1>& truth,
                  const Eigen::Matrix<double, 9, 1>& sigma, double k, const char* what) {
  for (int i = 0; i < 9; ++i) {
    CAPTURE(what);
    CAPTURE(i);
    CAPTURE(est(i));
    CAPTURE(truth(i));
    CAPTURE(sigma(i));
    CHECK(std::abs(est(i) - truth(i)) <= k * sigma(i) + 1e-12);
  }
}
Eigen::Matrix<double, 9, 1> gyro_params(const iso::imu::GyroModel<double>& g) {
  Eigen::Matrix<double, 9, 1> p;
  p << g.triad.scale_error, g.triad.th_xy, g.triad.th_xz, g.triad.th_yz, g.accel_from_gyro_rotvec;
  return p;
}
}  // namespace

TEST_CASE("multi-position: noise-free simulation recovers accelerometer and gyro models exactly") {
  const auto truth = iso::test::example_truth();
  const double g = 9.80665;
  const auto s = iso::test::simulate_multi_position(truth, 24, g, 0.0, 0.0, 1);
  iso::imu::MultiPositionOptions opt;
  opt.gravity_mps2 = g;
  opt.detector.init_static_s = 0.0;
  opt.detector.absolute_threshold = 1e-8;  // noise-free: any motion is far above
  opt.scan_threshold_factors = false;
  auto res = iso::imu::calibrate_multi_position(s, opt);
  REQUIRE_MESSAGE(res.ok(), res.status().to_string());
  CHECK(res->detection.intervals.size() == 25);
  const Eigen::Matrix<double, 9, 1> da = res->accel.model.to_vector() - truth.accel.to_vector();
  CHECK(da.cwiseAbs().maxCoeff() < 1e-9);
  const Eigen::Matrix<double, 9, 1> dg = gyro_params(res->gyro.model) - gyro_params(truth.gyro);
  // Discrete integration of piecewise-constant rates: exact up to the sampling at the motion edges.
  CHECK(dg.cwiseAbs().maxCoeff() < 2e-4);
  // Bias from the initial rest: a raw sample at rest calibrates to zero rate, and the raw bias
  // T^-1 (R^T b_true) of the simulation is removed.
  CHECK(res->gyro.model.apply(s.gyro.front()).norm() < 1e-9);
  const Eigen::Vector3d raw_bias = truth.gyro.invert(truth.gyro.rotation() * truth.gyro_bias_rad_s);
  CHECK((raw_bias - s.gyro.front()).norm() < 1e-12);
  CHECK(res->norm_calibrated.std < 1e-9);
}

TEST_CASE("multi-position: noisy simulation recovers the models within 4 sigma (fixed seeds)") {
  const auto truth = iso::test::example_truth();
  const double g = 9.80665;
  for (unsigned seed : {7u, 11u, 23u}) {
    const auto s = iso::test::simulate_multi_position(truth, 30, g, 0.02, 0.002, seed);
    iso::imu::MultiPositionOptions opt;
    opt.gravity_mps2 = g;
    opt.detector.init_static_s = 20.0;
    auto res = iso::imu::calibrate_multi_position(s, opt);
    REQUIRE_MESSAGE(res.ok(), res.status().to_string());
    const auto& c = *res;
    std::printf("seed %u: %zu intervals, factor %.0f, accel s0 %.2e m/s^2, gyro s0 %.2e; |f| std %.4f -> %.5f m/s^2\n",
                seed, c.detection.intervals.size(), c.threshold_factor, c.accel.s0, c.gyro.s0, c.norm_initial.std,
                c.norm_calibrated.std);
    CHECK(c.detection.intervals.size() == 31);
    check_within(c.accel.model.to_vector(), truth.accel.to_vector(), c.accel.sigmas(), 4.0, "accelerometer");
    check_within(gyro_params(c.gyro.model), gyro_params(truth.gyro), c.gyro.sigmas(), 4.0, "gyroscope");
    CHECK(c.accel.sigmas().tail<3>().maxCoeff() < 0.005);  // biases to better than 0.5 mg
    CHECK(c.norm_calibrated.std < 0.2 * c.norm_initial.std);
  }
}

TEST_CASE("multi-position: too few static intervals, coplanar poses and missing gyro give statuses") {
  const auto truth = iso::test::example_truth();
  const auto s = iso::test::simulate_multi_position(truth, 6, 9.81, 0.01, 0.001, 3);
  iso::imu::MultiPositionOptions opt;
  opt.detector.init_static_s = 20.0;
  auto res = iso::imu::calibrate_multi_position(s, opt);
  REQUIRE(!res.ok());
  CHECK(res.status().code() == iso::core::StatusCode::kNotFound);
  CHECK(res.status().message().find("found 7 static intervals") != std::string::npos);
  CHECK(res.status().message().find("need at least 10") != std::string::npos);

  // No motion at all: one static interval only.
  iso::imu::ImuSamples still;
  for (int i = 0; i < 6000; ++i) {
    still.time_s.push_back(0.01 * i);
    still.accel.emplace_back(0.001 * std::sin(i * 1.3), 0.001 * std::cos(i * 0.7), -9.81);
    still.gyro.emplace_back(0.0, 0.0, 0.0);
  }
  auto r2 = iso::imu::calibrate_multi_position(still, opt);
  CHECK(r2.status().message().find("found 1 static intervals") != std::string::npos);

  // Coplanar orientations: rotations about z only keep gravity along z -> all means on a line.
  std::vector<iso::imu::StaticInterval> line(12);
  for (std::size_t k = 0; k < line.size(); ++k) line[k].mean_accel = Eigen::Vector3d(0.0, 0.0, k % 2 ? -9.8 : 9.8);
  auto r3 = iso::imu::calibrate_accelerometer(line, 9.8);
  CHECK(r3.status().code() == iso::core::StatusCode::kRankDeficient);

  iso::imu::ImuSamples no_gyro = s;
  no_gyro.gyro.clear();
  auto r4 = iso::imu::calibrate_multi_position(no_gyro, opt);
  CHECK(r4.status().message().find("gyro has 0 samples") != std::string::npos);
}
}  // namespace iso_tests_imu_multi_position_calibration_test
