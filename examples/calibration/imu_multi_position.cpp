// imu_multi_position: multi-position IMU calibration without a rotation table (thesis §6.5.2).
//
// Estimated: accelerometer model of eq (6.5.1) (scale factors Sx,Sy,Sz, non-orthogonality th_xy,
//   th_xz, th_yz, biases bx,by,bz) from |f| = g at every static pose (eq 6.5.2); gyroscope scale
//   factors, non-orthogonality and gyro-to-accelerometer rotation from the gravity direction
//   predicted by integrating the rates between consecutive poses.
// Fixed: local gravity |g|; gyro bias = mean of the initial rest.
// Observations: a simulated 100 Hz raw log (30 s rest, then 30 hand-placed static poses of 3 s with
//   1.5 s rotations between them), white noise 0.02 m/s^2 and 0.002 rad/s per sample; static
//   intervals detected automatically.
// Backend: the module's small dense Levenberg-Marquardt (9 parameters per triad, Eigen).
#include <cmath>
#include <cstdio>
#include <random>

#include "iso/imu.hpp"
#include "iso/lie/so3.hpp"

int main() {
  using iso::imu::SensorModel;
  const double g = 9.80665;
  // True errors (sizes of a MEMS IMU, Tab. 6.9: biases of 10-30 mg).
  SensorModel<double> acc_true;
  acc_true.scale_error = Eigen::Vector3d(0.012, -0.008, 0.02);
  acc_true.th_xy = 0.004;
  acc_true.th_xz = -0.003;
  acc_true.th_yz = 0.006;
  acc_true.bias = Eigen::Vector3d(0.066, 0.159, -0.051);  // 6.8, 16.2, -5.2 mg
  iso::imu::GyroModel<double> gyr_true;
  gyr_true.triad.scale_error = Eigen::Vector3d(-0.01, 0.015, 0.005);
  gyr_true.triad.th_xy = 0.003;
  gyr_true.triad.th_xz = 0.002;
  gyr_true.triad.th_yz = -0.004;
  gyr_true.accel_from_gyro_rotvec = Eigen::Vector3d(0.01, -0.02, 0.015);
  const Eigen::Vector3d gyro_bias(0.002, -0.001, 0.003);

  // Simulate the raw log.
  std::mt19937 rng(2017);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  iso::imu::ImuSamples log;
  const double dt = 0.01;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = Eigen::Matrix3d::Identity();  // body -> NED
  double t = 0.0;
  auto emit = [&](const Eigen::Vector3d& w) {
    Eigen::Vector3d f = R.transpose() * Eigen::Vector3d(0.0, 0.0, -g);
    Eigen::Vector3d wg = w + gyr_true.rotation() * gyro_bias;
    for (int k = 0; k < 3; ++k) {
      f(k) += 0.02 * n01(rng);
      wg(k) += 0.002 * n01(rng);
    }
    log.time_s.push_back(t);
    log.accel.push_back(acc_true.invert(f));
    log.gyro.push_back(gyr_true.invert(wg));
    t += dt;
  };
  for (int i = 0; i < 3000; ++i) emit(Eigen::Vector3d::Zero());
  for (int p = 0; p < 30; ++p) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d w = axis * (1.0 + 1.5 * 0.5 * (u(rng) + 1.0)) / 1.5;  // 57-143 deg in 1.5 s
    for (int i = 0; i < 150; ++i) {
      emit(w);
      const Eigen::Vector3d dw = w * dt;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> E;
      iso::lie::so3_exp(dw.data(), E.data());
      R = R * E;
    }
    for (int i = 0; i < 300; ++i) emit(Eigen::Vector3d::Zero());
  }

  iso::imu::MultiPositionOptions opt;
  opt.gravity_mps2 = g;
  opt.detector.init_static_s = 20.0;
  auto cal = iso::imu::calibrate_multi_position(log, opt);
  if (!cal.ok()) {
    std::fprintf(stderr, "calibration failed: %s\n", cal.status().to_string().c_str());
    return 1;
  }
  const auto& c = *cal;
  std::printf("static intervals detected: %zu (threshold factor %.0f x initial-rest variance)\n",
              c.detection.intervals.size(), c.threshold_factor);
  const char* names[9] = {"Sx", "Sy", "Sz", "th_xy [rad]", "th_xz [rad]", "th_yz [rad]", "bx [m/s2]", "by [m/s2]",
                          "bz [m/s2]"};
  const auto pa = c.accel.model.to_vector(), ta = acc_true.to_vector();
  const auto sa = c.accel.sigmas();
  std::printf("\naccelerometer (eq 6.5.1)   estimated      sigma        true\n");
  for (int i = 0; i < 9; ++i) std::printf("  %-12s %13.6f %11.6f %11.6f\n", names[i], pa(i), sa(i), ta(i));
  const auto& gm = c.gyro.model;
  Eigen::Matrix<double, 9, 1> pg, tg;
  pg << gm.triad.scale_error, gm.triad.th_xy, gm.triad.th_xz, gm.triad.th_yz, gm.accel_from_gyro_rotvec;
  tg << gyr_true.triad.scale_error, gyr_true.triad.th_xy, gyr_true.triad.th_xz, gyr_true.triad.th_yz,
      gyr_true.accel_from_gyro_rotvec;
  const auto sg = c.gyro.sigmas();
  const char* gnames[9] = {"Sx", "Sy", "Sz", "th_xy [rad]", "th_xz [rad]", "th_yz [rad]", "rot x [rad]", "rot y [rad]",
                           "rot z [rad]"};
  std::printf("\ngyroscope                  estimated      sigma        true\n");
  for (int i = 0; i < 9; ++i) std::printf("  %-12s %13.6f %11.6f %11.6f\n", gnames[i], pg(i), sg(i), tg(i));
  std::printf("\n|f| over the static poses (Fig. 6.19), g = %.5f m/s^2\n", g);
  const auto raw = iso::imu::norm_spread(c.detection.intervals, SensorModel<double>::identity());
  std::printf("  uncalibrated : mean %.5f  std %.5f  max-min %.5f m/s^2\n", raw.mean, raw.std, raw.range());
  std::printf("  calibrated   : mean %.5f  std %.5f  max-min %.5f m/s^2\n", c.norm_calibrated.mean,
              c.norm_calibrated.std, c.norm_calibrated.range());
  const double bmax = c.accel.model.bias.cwiseAbs().maxCoeff();
  std::printf("\nlevelling error an uncorrected bias of %.1f mg would cause (eq 6.5.3): %.3f deg\n", bmax / g * 1e3,
              iso::imu::tilt_error_from_bias(bmax, g).value_or(0.0) * 180.0 / M_PI);
  return c.norm_calibrated.std < raw.std ? 0 : 1;
}
