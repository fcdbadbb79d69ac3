#include <doctest/doctest.h>

#include <array>
#include <cmath>

#include "iso/lie/so3.hpp"
#include "iso/observation/absolute_attitude.hpp"
#include "iso/observation/spatio_temporal.hpp"
#include "iso/observation/stochastic.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_observation_aerial_attitude_test {

namespace obs = iso::observation;

namespace {
std::array<double, 9> exp9(const double* w) {
  std::array<double, 9> R{};
  iso::lie::so3_exp(w, R.data());
  return R;
}
std::array<double, 9> mul(const std::array<double, 9>& a, const std::array<double, 9>& b) {
  std::array<double, 9> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}
const double kBoresight[3] = {-0.021 * 0.0174533, 0.635 * 0.0174533, 0.942 * 0.0174533};  // Tab. 7.9, rad
}  // namespace

TEST_CASE("absolute attitude: eq 4.5.2 with the boresight, an IMU error shows in the body frame") {
  const double w[3] = {0.02, -0.03, 2.0};
  const auto imu = mul(exp9(w), exp9(kBoresight));  // R_b^m = R_c^m R_b^c
  obs::AbsoluteAttitude o;
  o.observed_m_from_b = imu;
  double r[3];
  REQUIRE(o(w, kBoresight, r));
  for (double v : r) CHECK(std::abs(v) < 1e-12);
  // an IMU attitude rotated by 1 mrad about its own x axis: residual (-1e-3, 0, 0)
  const double e[3] = {1e-3, 0, 0};
  o.observed_m_from_b = mul(imu, exp9(e));
  REQUIRE(o(w, kBoresight, r));
  CHECK(r[0] == doctest::Approx(-1e-3).epsilon(1e-9));
  CHECK(std::abs(r[1]) < 1e-12);
  // without the boresight block (zero) the residual is the boresight itself (about 1.14 deg)
  const double zero[3] = {0, 0, 0};
  o.observed_m_from_b = imu;
  REQUIRE(o(w, zero, r));
  CHECK(std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) ==
        doctest::Approx(std::sqrt(kBoresight[0] * kBoresight[0] + kBoresight[1] * kBoresight[1] +
                                  kBoresight[2] * kBoresight[2])).epsilon(1e-9));
}

TEST_CASE("relative attitude: eq 4.6.2, the boresight cancels") {
  const double wi[3] = {0.02, -0.03, 2.0}, wj[3] = {0.01, -0.01, 2.05};
  for (double scale : {0.0, 1.0, 5.0}) {
    const double b[3] = {kBoresight[0] * scale, kBoresight[1] * scale, kBoresight[2] * scale};
    const auto imu_i = mul(exp9(wi), exp9(b));
    const auto imu_j = mul(exp9(wj), exp9(b));
    const auto o = obs::RelativeAttitude::from_imu(imu_i, imu_j);
    double r[3];
    REQUIRE(o(wi, wj, r));
    for (double v : r) CHECK(std::abs(v) < 1e-12);
  }
}

TEST_CASE("spatio-temporal: eqs 4.7.1-4.7.4 are exact for constant velocity and body rate") {
  // Truth: camera exposure at t_exp; marks registered at t_mark = t_exp - dt.
  const double dt = 0.0062;
  const double v[3] = {15.0, -4.0, 0.3};        // m/s
  const double omega[3] = {0.05, -0.02, 0.15};  // rad/s body rates
  const double x0[3] = {500, 600, 150}, w[3] = {0.01, 0.02, 0.7}, lever[3] = {-0.433, -0.031, 0.147};
  const double shift[3] = {0.02, 0.01, -0.05};
  double ra[3];
  iso::lie::so3_rotate(w, lever, ra);
  obs::SpatioTemporalPosition p;
  for (int i = 0; i < 3; ++i) p.observed_in_m[i] = x0[i] + ra[i] + shift[i] - v[i] * dt;  // antenna at the mark
  const double dt_block[1] = {dt};
  double r[3];
  REQUIRE(p(x0, w, lever, shift, v, dt_block, r));
  for (double e : r) CHECK(std::abs(e) < 1e-9);
  // attitude: R_b^m(t_mark) = R_b^m(t_exp) exp(-[omega] dt)
  const double back[3] = {-omega[0] * dt, -omega[1] * dt, -omega[2] * dt};
  obs::SpatioTemporalAttitude a;
  a.observed_m_from_b = mul(mul(exp9(w), exp9(kBoresight)), exp9(back));
  REQUIRE(a(w, kBoresight, omega, dt_block, r));
  for (double e : r) CHECK(std::abs(e) < 1e-12);
  // with dt = 0 the model sees the motion during dt as an attitude error of |omega| dt
  const double dt0[1] = {0.0};
  REQUIRE(a(w, kBoresight, omega, dt0, r));
  CHECK(std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) ==
        doctest::Approx(dt * std::sqrt(omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2])).epsilon(1e-6));
}

TEST_CASE("relative spatio-temporal: eqs 4.8.1-4.8.2 vanish on consistent data") {
  const double dt = -0.015;
  const double x0i[3] = {0, 0, 100}, wi[3] = {0.01, 0.0, 0.3}, vi[3] = {12, 1, 0}, oi[3] = {0.01, 0.02, 0.1};
  const double x0j[3] = {24, 2, 101}, wj[3] = {0.02, -0.01, 0.35}, vj[3] = {13, 0.5, 0.2}, oj[3] = {-0.02, 0.01, 0.12};
  const double lever[3] = {0.1, 0.2, -0.3}, dtb[1] = {dt};
  double ai[3], aj[3];
  iso::lie::so3_rotate(wi, lever, ai);
  iso::lie::so3_rotate(wj, lever, aj);
  obs::RelativeSpatioTemporalPosition p;
  for (int k = 0; k < 3; ++k)
    p.observed_delta_in_m[k] = (x0j[k] + aj[k] - vj[k] * dt) - (x0i[k] + ai[k] - vi[k] * dt);
  double r[3];
  REQUIRE(p(x0i, wi, x0j, wj, lever, vi, vj, dtb, r));
  for (double e : r) CHECK(std::abs(e) < 1e-9);
  const double bi[3] = {-oi[0] * dt, -oi[1] * dt, -oi[2] * dt}, bj[3] = {-oj[0] * dt, -oj[1] * dt, -oj[2] * dt};
  const auto mi = mul(mul(exp9(wi), exp9(kBoresight)), exp9(bi));
  const auto mj = mul(mul(exp9(wj), exp9(kBoresight)), exp9(bj));
  obs::RelativeSpatioTemporalAttitude a;
  a.observed_rel_in_m = obs::RelativeAttitude::from_imu(mi, mj).observed_rel_in_m;
  REQUIRE(a(wi, wj, kBoresight, oi, oj, dtb, r));
  for (double e : r) CHECK(std::abs(e) < 1e-12);
}

TEST_CASE("stochastic models: eqs 4.9.1-4.9.3 by hand") {
  const auto s = obs::relative_position_sigma({0.03, 0.04, 0.05}, {0.04, 0.03, 0.12});
  CHECK(s[0] == doctest::Approx(0.05));
  CHECK(s[2] == doctest::Approx(0.13));
  obs::GyroRelativeModel g;
  g.angle_random_walk_rad_per_sqrt_s = 0.01;
  g.residual_drift_rad_per_s = 0.001;
  auto a = obs::relative_attitude_sigma(g, 4.0);
  REQUIRE(a.ok());
  CHECK((*a)[0] == doctest::Approx(std::sqrt(0.0004 + 0.000016)));
  CHECK((*a)[1] == doctest::Approx((*a)[0]));
  CHECK((*a)[2] == doctest::Approx(std::sqrt(0.0004 + 0.000036)));  // k = 1.5 on the drift
  auto too_far = obs::relative_attitude_sigma(g, 12.0);
  REQUIRE_FALSE(too_far.ok());
  CHECK(too_far.status().message().find("12") != std::string::npos);
  CHECK_FALSE(obs::relative_attitude_sigma(g, 0.0).ok());
  g.residual_drift_rad_per_s = -1;
  CHECK_FALSE(obs::relative_attitude_sigma(g, 1.0).ok());
  obs::AngularRateNoise n{3e-4, 4e-4, 0, 0};
  CHECK(obs::angular_rate_sigma(n) == doctest::Approx(5e-4));
}
}  // namespace iso_tests_observation_aerial_attitude_test
