#pragma once
// Test helper: a multi-position recording with known sensor errors. The IMU sits still at the
// rotation centre (no lever-arm accelerations) for `rest_s` seconds, then alternates motions at
// constant body angular velocity (duration `motion_s`) and static poses (`static_s`). Raw samples
// are the inverse of the true models applied to the true specific force and angular rate, plus
// white noise.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "iso/imu/gyro_model.hpp"
#include "iso/imu/imu_samples.hpp"
#include "iso/imu/sensor_model.hpp"
#include "iso/lie/so3.hpp"

namespace iso::test {

struct MultiPositionTruth {
  iso::imu::SensorModel<double> accel;
  iso::imu::GyroModel<double> gyro;
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();  // in the calibrated gyro frame
};

inline iso::imu::ImuSamples simulate_multi_position(const MultiPositionTruth& truth, int num_poses, double g,
                                                    double accel_noise, double gyro_noise, unsigned seed,
                                                    double rate_hz = 100.0, double rest_s = 30.0,
                                                    double static_s = 3.0, double motion_s = 1.5) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  iso::imu::ImuSamples s;
  const double dt = 1.0 / rate_hz;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = Eigen::Matrix3d::Identity();  // body -> NED
  const Eigen::Vector3d f_ned(0.0, 0.0, -g);
  double t = 0.0;
  auto emit = [&](const Eigen::Vector3d& w_body) {
    const Eigen::Vector3d f_body = R.transpose() * f_ned;
    Eigen::Vector3d fa = f_body;
    for (int k = 0; k < 3; ++k) fa(k) += accel_noise * n01(rng);
    Eigen::Vector3d wg = w_body + truth.gyro.rotation() * truth.gyro_bias_rad_s;
    for (int k = 0; k < 3; ++k) wg(k) += gyro_noise * n01(rng);
    s.time_s.push_back(t);
    s.accel.push_back(truth.accel.invert(fa));
    s.gyro.push_back(truth.gyro.invert(wg));
    t += dt;
  };
  const int n_rest = static_cast<int>(rest_s * rate_hz), n_static = static_cast<int>(static_s * rate_hz),
            n_motion = static_cast<int>(motion_s * rate_hz);
  for (int i = 0; i < n_rest; ++i) emit(Eigen::Vector3d::Zero());
  for (int p = 0; p < num_poses; ++p) {
    // A random rotation of 60-150 deg about a random axis.
    Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    axis.normalize();
    const double angle = (60.0 + 90.0 * 0.5 * (u(rng) + 1.0)) * M_PI / 180.0;
    const Eigen::Vector3d w = axis * angle / motion_s;
    for (int i = 0; i < n_motion; ++i) {
      emit(w);
      const Eigen::Vector3d dw = w * dt;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> E;
      iso::lie::so3_exp(dw.data(), E.data());
      R = R * E;
    }
    for (int i = 0; i < n_static; ++i) emit(Eigen::Vector3d::Zero());
  }
  return s;
}

inline MultiPositionTruth example_truth() {
  MultiPositionTruth t;
  t.accel.scale_error = Eigen::Vector3d(0.012, -0.008, 0.02);
  t.accel.th_xy = 0.004;
  t.accel.th_xz = -0.003;
  t.accel.th_yz = 0.006;
  t.accel.bias = Eigen::Vector3d(0.15, -0.27, 0.08);  // ~15, 28, 8 mg (Tab. 6.9 sizes)
  t.gyro.triad.scale_error = Eigen::Vector3d(-0.01, 0.015, 0.005);
  t.gyro.triad.th_xy = 0.003;
  t.gyro.triad.th_xz = 0.002;
  t.gyro.triad.th_yz = -0.004;
  t.gyro.accel_from_gyro_rotvec = Eigen::Vector3d(0.01, -0.02, 0.015);
  t.gyro_bias_rad_s = Eigen::Vector3d(0.002, -0.001, 0.003);
  t.gyro.triad.bias.setZero();  // the bias enters the raw data through gyro_bias_rad_s
  return t;
}

}  // namespace iso::test
