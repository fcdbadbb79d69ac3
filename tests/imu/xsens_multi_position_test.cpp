// Real data: the IMU-TK Xsens multi-position recording (raw 16-bit counts, ~100 Hz, 51175 samples),
// calibrated with the IMU-TK reference settings (gravity 9.81744 m/s^2, initial rest 50 s, gyro
// scale 1/6258 rad/s per count, zero at 32768 counts). No published calibration is shipped with the
// data, so the test checks what the calibration must achieve: the norm of the calibrated specific
// force at the static poses equals g (Fig. 6.19), the gravity directions predicted by the
// calibrated gyros match the next pose, and the parameters are physically plausible.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "iso/imu/levelling.hpp"
#include "iso/imu/multi_position_calibration.hpp"
#include "tests/imu/stable32_reader.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_imu_xsens_multi_position_test {

namespace {
bool load_triads(const std::string& path, std::vector<double>& t, std::vector<Eigen::Vector3d>& v) {
  const std::string text = iso::test::gunzip_to_string(path);
  std::istringstream is(text);
  double a, x, y, z;
  while (is >> a >> x >> y >> z) {
    t.push_back(a);
    v.emplace_back(x, y, z);
  }
  return !t.empty();
}
}  // namespace

TEST_CASE("Xsens multi-position recording: accelerometer norm spread before and after calibration") {
  iso::imu::ImuSamples s;
  std::vector<double> tg;
  REQUIRE(load_triads(ISO_REQUIRE_DATA("imu_tk_xsens_multiposition/xsens_acc.mat.gz"), s.time_s, s.accel));
  REQUIRE(load_triads(ISO_REQUIRE_DATA("imu_tk_xsens_multiposition/xsens_gyro.mat.gz"), tg, s.gyro));
  REQUIRE(s.size() == 51175);
  REQUIRE(tg.size() == s.size());
  CHECK(tg.back() == s.time_s.back());

  iso::imu::MultiPositionOptions opt;
  opt.gravity_mps2 = 9.81744;
  opt.detector.init_static_s = 50.0;
  opt.initial_gyro.scale_error = Eigen::Vector3d::Constant(1.0 / 6258.0 - 1.0);
  auto res = iso::imu::calibrate_multi_position(s, opt);
  REQUIRE_MESSAGE(res.ok(), res.status().to_string());
  const auto& c = *res;
  const auto& a = c.accel.model;
  const auto sa = c.accel.sigmas();
  std::printf("Xsens: %zu static intervals (threshold factor %.0f), accel s0 %.4f m/s^2, gyro s0 %.5f\n",
              c.detection.intervals.size(), c.threshold_factor, c.accel.s0, c.gyro.s0);
  std::printf("  accel 1+S = %.6e %.6e %.6e (m/s^2 per count)\n", 1 + a.scale_error.x(), 1 + a.scale_error.y(),
              1 + a.scale_error.z());
  std::printf("  accel th_xy %.5f th_xz %.5f th_yz %.5f rad (sigma %.5f %.5f %.5f)\n", a.th_xy, a.th_xz, a.th_yz, sa(3),
              sa(4), sa(5));
  std::printf("  accel zero (counts) %.1f %.1f %.1f\n", -a.bias.x() / (1 + a.scale_error.x()), 0.0, 0.0);
  const auto& gm = c.gyro.model;
  std::printf("  gyro 1+S = %.6e %.6e %.6e, th %.5f %.5f %.5f, rot %.5f %.5f %.5f rad\n", 1 + gm.triad.scale_error.x(),
              1 + gm.triad.scale_error.y(), 1 + gm.triad.scale_error.z(), gm.triad.th_xy, gm.triad.th_xz,
              gm.triad.th_yz, gm.accel_from_gyro_rotvec.x(), gm.accel_from_gyro_rotvec.y(), gm.accel_from_gyro_rotvec.z());

  // "Before": the nominal conversion of a datasheet-style sensor: zero at 32768 counts and one scale
  // factor g / (mean raw norm), i.e. no per-axis calibration.
  double raw_norm = 0.0;
  for (const auto& iv : c.detection.intervals) raw_norm += (iv.mean_accel - Eigen::Vector3d::Constant(32768)).norm();
  raw_norm /= static_cast<double>(c.detection.intervals.size());
  iso::imu::SensorModel<double> nominal;
  const double k = opt.gravity_mps2 / raw_norm;
  nominal.scale_error = Eigen::Vector3d::Constant(k - 1.0);
  nominal.bias = Eigen::Vector3d::Constant(-k * 32768.0);
  const auto before = iso::imu::norm_spread(c.detection.intervals, nominal);
  const auto after = c.norm_calibrated;
  std::printf("  |f| before: mean %.4f std %.4f min %.4f max %.4f range %.4f m/s^2\n", before.mean, before.std,
              before.min, before.max, before.range());
  std::printf("  |f| sphere: mean %.4f std %.4f range %.4f m/s^2\n", c.norm_initial.mean, c.norm_initial.std,
              c.norm_initial.range());
  std::printf("  |f| after : mean %.5f std %.5f min %.5f max %.5f range %.5f m/s^2\n", after.mean, after.std, after.min,
              after.max, after.range());
  CHECK(c.detection.intervals.size() >= 20);
  CHECK(before.std > 0.03);            // nominal conversion: tens of mm/s^2 of spread ...
  CHECK(after.std < 0.2 * before.std); // ... calibration removes most of it
  CHECK(after.std < 0.01);
  CHECK(iso::test::rel_near(after.mean, 9.81744, 1e-3));
  CHECK(c.gyro_calibrated);
  CHECK(c.gyro.s0 < 0.01);  // gravity directions predicted by the gyros within ~0.5 deg
  // The nominal gyro scale (IMU-TK's starting value 1/6258 rad/s per count, no misalignment) predicts
  // the gravity directions much worse than the estimate.
  auto nominal_gyro = iso::imu::calibrate_gyroscope(s, c.detection.intervals, a, opt.initial_gyro, 0);
  REQUIRE(nominal_gyro.ok());
  std::printf("  gyro s0 at the nominal scale %.5f, calibrated %.5f\n", nominal_gyro->s0, c.gyro.s0);
  CHECK(c.gyro.s0 < 0.2 * nominal_gyro->s0);

  // Eq (6.5.3): tilt caused by a residual bias. The largest bias sigma of this calibration and the
  // thesis' 28 mg example (Tab. 6.9 -> 1.6 deg).
  const double g0 = 9.80665;
  auto tilt28 = iso::imu::tilt_error_from_bias(0.028 * g0, g0);
  REQUIRE(tilt28.ok());
  std::printf("  tilt from 28 mg bias: %.3f deg; from the bias sigma %.2e m/s^2: %.4f deg\n", *tilt28 * 180 / M_PI,
              sa.tail<3>().maxCoeff(), *iso::imu::tilt_error_from_bias(sa.tail<3>().maxCoeff(), 9.81744) * 180 / M_PI);
  CHECK(iso::test::rel_near(*tilt28 * 180.0 / M_PI, 1.6045, 1e-4));
}
}  // namespace iso_tests_imu_xsens_multi_position_test
