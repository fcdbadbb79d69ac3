#include "iso/imu/noise_identification.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "iso/imu/gyro_stochastic_model.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_imu_noise_identification_test {

using iso::imu::AllanKind;
using iso::imu::DataKind;

namespace {
// Gyro rate samples: white noise with ARW N [rad/sqrt(s)] plus a rate random walk K [rad/s/sqrt(s)].
std::vector<double> simulate_gyro(double n_arw, double k_rrw, double rate_hz, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  const double dt = 1.0 / rate_hz;
  std::vector<double> w(n);
  double b = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    b += k_rrw * std::sqrt(dt) * z(rng);
    w[i] = n_arw / std::sqrt(dt) * z(rng) + b;
  }
  return w;
}
}  // namespace

TEST_CASE("Allan deviation of simulated white noise follows N / sqrt(tau) within its confidence interval") {
  const double N = 0.003, fs = 100.0;  // 0.003 rad/sqrt(s) = 10.3 deg/sqrt(h)
  const auto w = simulate_gyro(N, 0.0, fs, 200000, 42);
  auto c = iso::imu::allan_deviation(w, 1.0 / fs, DataKind::kRate, AllanKind::kOverlapping);
  REQUIRE(c.ok());
  int inside = 0;
  for (const auto& p : *c) {
    const double expected = N / std::sqrt(p.tau_s);
    if (expected >= p.min_deviation && expected <= p.max_deviation) ++inside;
    CHECK(p.alpha == 0);  // white FM identified at every tau
  }
  // 1-sigma intervals: about 68 % of the points contain the truth.
  CHECK(inside >= static_cast<int>(0.5 * c->size()));
  std::printf("white noise: %d of %zu 68%% intervals contain N/sqrt(tau)\n", inside, c->size());
}

TEST_CASE("noise identification recovers angle random walk and rate random walk of a simulated gyro") {
  const double N = 0.002, K = 1e-4, fs = 10.0;
  const auto w = simulate_gyro(N, K, fs, 1000000, 7);
  auto c = iso::imu::allan_deviation(w, 1.0 / fs, DataKind::kRate, AllanKind::kOverlapping);
  REQUIRE(c.ok());
  auto id = iso::imu::identify_noise(*c);
  REQUIRE_MESSAGE(id.ok(), id.status().to_string());
  std::printf("ARW %.5f (true %.5f) rad/sqrt(s) over %d points, RRW %.3e (true %.3e) over %d points, B %.3e at %.0f s\n",
              id->angle_random_walk, N, id->arw_points, id->rate_random_walk, K, id->rrw_points, id->bias_instability,
              id->bias_instability_tau_s);
  CHECK(std::abs(id->angle_random_walk - N) < 0.02 * N);
  REQUIRE(id->rrw_points > 0);
  CHECK(id->rrw_points >= 3);
  CHECK(std::abs(id->rate_random_walk - K) < 0.25 * K);  // long taus, few terms: large statistical spread
  // Minimum of N^2/tau + K^2 tau/3 at tau = sqrt(3) N / K, value sqrt(2 N K / sqrt(3)).
  const double tau_min = std::sqrt(3.0) * N / K;
  CHECK(id->bias_instability_tau_s > 0.4 * tau_min);
  CHECK(id->bias_instability_tau_s < 2.5 * tau_min);
  CHECK(id->bias_instability * iso::imu::kBiasInstabilityFactor ==
        doctest::Approx(std::sqrt(2.0 * N * K / std::sqrt(3.0))).epsilon(0.1));
}

TEST_CASE("noise identification on closed-form curves: N at tau = 1 s, K at tau = 3 s, B = min / 0.664") {
  std::vector<iso::imu::AllanPoint> c;
  const double N = 1e-3, K = 1e-6;
  for (double tau = 0.01; tau < 1e5; tau *= 2.0) {
    iso::imu::AllanPoint p;
    p.tau_s = tau;
    p.deviation = std::sqrt(N * N / tau + K * K * tau / 3.0);
    c.push_back(p);
  }
  auto id = iso::imu::identify_noise(c);
  REQUIRE(id.ok());
  CHECK(id->angle_random_walk == doctest::Approx(N).epsilon(0.01));
  CHECK(id->rate_random_walk == doctest::Approx(K).epsilon(0.02));
  double mn = 1e300;
  for (const auto& p : c) mn = std::min(mn, p.deviation);
  CHECK(id->bias_instability == doctest::Approx(mn / 0.6642824702679601).epsilon(1e-12));
  CHECK(iso::imu::kBiasInstabilityFactor == doctest::Approx(std::sqrt(2.0 * std::log(2.0) / M_PI)).epsilon(1e-15));
}

TEST_CASE("Gauss-Markov fit recovers sigma and correlation time of a simulated first-order process") {
  const double fs = 50.0, dt = 1.0 / fs, sigma = 0.01, tc = 20.0, N = 1e-3;
  std::mt19937_64 rng(99);
  std::normal_distribution<double> z(0.0, 1.0);
  const double phi = std::exp(-dt / tc), q = sigma * std::sqrt(1.0 - phi * phi);
  std::vector<double> w(600000);
  double b = 0.0;
  for (auto& v : w) {
    b = phi * b + q * z(rng);
    v = b + N / std::sqrt(dt) * z(rng);
  }
  auto c = iso::imu::allan_deviation(w, dt, DataKind::kRate, AllanKind::kOverlapping);
  REQUIRE(c.ok());
  auto id = iso::imu::identify_noise(*c);
  REQUIRE(id.ok());
  std::printf("GM fit: sigma %.4f (true %.4f), Tc %.1f s (true %.1f), N %.2e (true %.2e), rms %.3f\n", id->gm_sigma,
              sigma, id->gm_correlation_time_s, tc, id->gm_white_noise, N, id->gm_fit_rms);
  CHECK(id->gm_sigma == doctest::Approx(sigma).epsilon(0.2));
  CHECK(id->gm_correlation_time_s == doctest::Approx(tc).epsilon(0.35));
  CHECK(id->gm_white_noise == doctest::Approx(N).epsilon(0.05));
  // The closed form used by the fit: GM Allan variance -> 2/3 sigma^2 tau / Tc for tau << Tc
  // (rate random walk K^2 = 2 sigma^2 / Tc) and -> 2 sigma^2 Tc / tau for tau >> Tc.
  CHECK(iso::imu::gauss_markov_allan_variance(1e-4, 0.0, 1.0, 1.0) == doctest::Approx(2.0 / 3.0 * 1e-4).epsilon(1e-3));
  CHECK(iso::imu::gauss_markov_allan_variance(1e4, 0.0, 1.0, 1.0) == doctest::Approx(2.0 / 1e4).epsilon(1e-3));
}

TEST_CASE("gyro model eq 4.9.2: relative attitude sigma, kappa factor and units") {
  iso::imu::GyroStochasticModel m;
  m.omega_rw_deg_per_sqrt_s = 0.1;
  m.omega_b_deg_per_s = 0.01;
  auto s = m.relative_attitude_sigma_deg(4.0);
  REQUIRE(s.ok());
  CHECK(*s == doctest::Approx(std::sqrt(0.1 * 0.1 * 4.0 + 0.04 * 0.04)).epsilon(1e-14));
  auto sk = m.relative_attitude_sigma_deg(4.0, iso::imu::AttitudeAxis::kKappa);
  CHECK(*sk == doctest::Approx(std::sqrt(0.04 + 0.06 * 0.06)).epsilon(1e-14));
  CHECK(*m.relative_attitude_sigma_rad(4.0) == doctest::Approx(*s * M_PI / 180.0).epsilon(1e-14));
  CHECK(m.relative_attitude_sigma_deg(11.0).status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(m.relative_attitude_sigma_deg(-1.0).status().code() == iso::core::StatusCode::kInvalidArgument);
  // From identified coefficients in rad: NavChip-like 0.3 deg/sqrt(h) ARW and 10 deg/h instability.
  iso::imu::NoiseCoefficients nc;
  nc.angle_random_walk = 0.3 / 60.0 * M_PI / 180.0;   // rad/sqrt(s)
  nc.bias_instability = 10.0 / 3600.0 * M_PI / 180.0;  // rad/s
  const auto g = iso::imu::GyroStochasticModel::from_noise(nc);
  CHECK(g.omega_rw_deg_per_sqrt_s == doctest::Approx(0.005).epsilon(1e-12));
  CHECK(g.omega_b_deg_per_s == doctest::Approx(10.0 / 3600.0).epsilon(1e-12));
  CHECK(g.kappa_factor == 1.5);
}
}  // namespace iso_tests_imu_noise_identification_test
