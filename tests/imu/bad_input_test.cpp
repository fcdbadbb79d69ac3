// Bad input: every status names the value (issue 8, "Bad input").
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "iso/imu.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_imu_bad_input_test {

namespace {
bool has(const iso::core::Status& s, const char* text) { return s.message().find(text) != std::string::npos; }
iso::imu::ImuSamples small_series(std::size_t n) {
  iso::imu::ImuSamples s;
  for (std::size_t i = 0; i < n; ++i) {
    s.time_s.push_back(0.01 * static_cast<double>(i));
    s.accel.emplace_back(0.0, 0.0, -9.81);
    s.gyro.emplace_back(0.0, 0.0, 0.0);
  }
  return s;
}
}  // namespace

TEST_CASE("bad input: IMU series too short, NaN sample, non-monotonic time, size mismatch") {
  auto s = small_series(2);
  auto st = iso::imu::validate_samples(s, 10);
  CHECK(!st.ok());
  CHECK(has(st, "too short: 2 samples (need at least 10)"));

  s = small_series(100);
  s.accel[37].y() = std::numeric_limits<double>::quiet_NaN();
  st = iso::imu::validate_samples(s, 10);
  CHECK(has(st, "accel sample 37 axis y is not finite"));

  s = small_series(100);
  s.gyro[5].z() = std::numeric_limits<double>::infinity();
  CHECK(has(iso::imu::validate_samples(s, 10), "gyro sample 5 axis z"));

  s = small_series(100);
  s.time_s[50] = s.time_s[49];
  st = iso::imu::validate_samples(s, 10);
  CHECK(has(st, "not strictly increasing at sample 50"));
  CHECK(has(st, "time_s[49] = 0.49"));

  s = small_series(100);
  s.gyro.pop_back();
  CHECK(has(iso::imu::validate_samples(s, 10), "gyro has 99 samples but time_s has 100"));

  // The calibration passes these on with its context.
  s = small_series(100);
  s.time_s[10] = 0.0;
  auto c = iso::imu::calibrate_multi_position(s);
  CHECK(!c.ok());
  CHECK(has(c.status(), "calibrate_multi_position"));
  CHECK(has(c.status(), "sample 10"));
}

TEST_CASE("bad input: static detection without a usable reference or with no static interval") {
  auto s = small_series(1000);  // 10 s, exactly constant
  iso::imu::StaticDetectorOptions o;
  o.init_static_s = 5.0;
  auto d = iso::imu::detect_static_intervals(s, o);
  CHECK(has(d.status(), "zero variance"));
  o.init_static_s = 50.0;
  d = iso::imu::detect_static_intervals(s, o);
  CHECK(has(d.status(), "init_static_s = 50 s is longer than the record"));
  o.init_static_s = 0.0;
  o.absolute_threshold = 0.0;
  d = iso::imu::detect_static_intervals(s, o);
  CHECK(has(d.status(), "absolute_threshold > 0 (value 0)"));
  // Continuous motion: no interval at all -> the calibration reports how many it found.
  iso::imu::ImuSamples m;
  for (int i = 0; i < 3000; ++i) {
    const double t = 0.01 * i;
    m.time_s.push_back(t);
    m.accel.emplace_back(9.81 * std::sin(3 * t), 9.81 * std::cos(3 * t), 0.01 * std::sin(50 * t));
    m.gyro.emplace_back(0.0, 0.0, 3.0);
  }
  iso::imu::MultiPositionOptions mo;
  mo.detector.init_static_s = 0.0;
  mo.detector.absolute_threshold = 1e-4;
  mo.scan_threshold_factors = false;
  auto c = iso::imu::calibrate_multi_position(m, mo);
  CHECK(c.status().code() == iso::core::StatusCode::kNotFound);
  CHECK(has(c.status(), "found 0 static intervals"));
}

TEST_CASE("bad input: Allan deviation too short, NaN, bad tau0, bad averaging factor") {
  using iso::imu::AllanKind;
  using iso::imu::DataKind;
  auto r = iso::imu::allan_deviation({1.0, 2.0}, 1.0, DataKind::kRate, AllanKind::kOverlapping);
  CHECK(has(r.status(), "too short: 2 samples"));
  std::vector<double> y(100, 1.0);
  y[42] = std::nan("");
  r = iso::imu::allan_deviation(y, 1.0, DataKind::kRate, AllanKind::kOverlapping);
  CHECK(has(r.status(), "sample 42 is not finite"));
  y[42] = 1.0;
  r = iso::imu::allan_deviation(y, -0.01, DataKind::kRate, AllanKind::kOverlapping);
  CHECK(has(r.status(), "tau0_s must be positive"));
  r = iso::imu::allan_deviation(y, 0.01, DataKind::kRate, AllanKind::kModified, {40});
  CHECK(has(r.status(), "m = 40 leaves no term"));
  r = iso::imu::allan_deviation(y, 0.01, DataKind::kRate, AllanKind::kNonOverlapping, {0});
  CHECK(has(r.status(), "m = 0"));
  auto e = iso::imu::edf_greenhall(-3, 1, 4, 1000, true, false);
  CHECK(e.status().code() == iso::core::StatusCode::kOutOfDomain);
  auto n = iso::imu::identify_noise({});
  CHECK(has(n.status(), "0 Allan points"));
}

TEST_CASE("chi-square quantiles against tabulated values") {
  // NIST/SEMATECH e-Handbook, table of the chi-square distribution.
  CHECK(iso::imu::detail::chi2_quantile(0.95, 10.0) == doctest::Approx(18.307).epsilon(1e-4));
  CHECK(iso::imu::detail::chi2_quantile(0.05, 10.0) == doctest::Approx(3.940).epsilon(1e-3));
  CHECK(iso::imu::detail::chi2_quantile(0.99, 1.0) == doctest::Approx(6.635).epsilon(1e-3));
  CHECK(iso::imu::detail::chi2_quantile(0.5, 2.0) == doctest::Approx(2.0 * std::log(2.0)).epsilon(1e-12));
  CHECK(iso::imu::detail::chi2_quantile(0.975, 100.0) == doctest::Approx(129.561).epsilon(1e-5));
  // Round trip at a non-integer EDF.
  const double x = iso::imu::detail::chi2_quantile(0.1587, 37.3);
  CHECK(iso::imu::detail::chi2_cdf(x, 37.3) == doctest::Approx(0.1587).epsilon(1e-12));
}
}  // namespace iso_tests_imu_bad_input_test
