// allan_variance: Allan deviation and noise identification of a simulated gyro (thesis §6.5.2,
// stochastic errors; eq 4.9.2).
//
// Estimated: overlapping Allan deviation with 68 % confidence intervals (Greenhall-Riley EDF,
//   lag-1 ACF noise identification), angle random walk (-1/2 slope at tau = 1 s), bias instability
//   (minimum / 0.664), rate random walk (+1/2 slope at tau = 3 s), a first-order Gauss-Markov fit,
//   and the relative-attitude sigma of eq (4.9.2) for image separations of 1-10 s.
// Fixed: the sampling interval (50 Hz).
// Observations: 6 h of simulated gyro rate: white noise N = 0.3 deg/sqrt(h) (NavChip-like) + a
//   Gauss-Markov bias (sigma 10 deg/h, 100 s) + a rate random walk K = 0.3 deg/h/sqrt(s).
// Backend: none (closed-form statistics; golden-section search for the Gauss-Markov time).
#include <cmath>
#include <cstdio>
#include <random>

#include "iso/imu.hpp"

int main() {
  const double fs = 50.0, dt = 1.0 / fs, deg = M_PI / 180.0;
  const double N = 0.3 * deg / 60.0;            // rad/sqrt(s)
  const double gm_sigma = 10.0 * deg / 3600.0;  // rad/s
  const double gm_tc = 100.0;                   // s
  const double K = 0.3 * deg / 3600.0;          // rad/s/sqrt(s)
  std::mt19937_64 rng(4);
  std::normal_distribution<double> z(0.0, 1.0);
  const double phi = std::exp(-dt / gm_tc), q = gm_sigma * std::sqrt(1.0 - phi * phi);
  std::vector<double> w(static_cast<std::size_t>(6 * 3600 * fs));
  double b = 0.0, rw = 0.0;
  for (auto& v : w) {
    b = phi * b + q * z(rng);
    rw += K * std::sqrt(dt) * z(rng);
    v = N / std::sqrt(dt) * z(rng) + b + rw;
  }
  auto adev = iso::imu::allan_deviation(w, dt, iso::imu::DataKind::kRate, iso::imu::AllanKind::kOverlapping);
  if (!adev.ok()) {
    std::fprintf(stderr, "%s\n", adev.status().to_string().c_str());
    return 1;
  }
  std::printf("     tau [s]   terms alpha  ADEV [deg/h]   68%% interval [deg/h]\n");
  for (const auto& p : *adev)
    std::printf("%12.2f %7ld %5d %12.4f   %9.4f .. %9.4f\n", p.tau_s, p.num_terms, p.alpha, p.deviation / deg * 3600,
                p.min_deviation / deg * 3600, p.max_deviation / deg * 3600);
  auto noise = iso::imu::identify_noise(*adev);
  if (!noise.ok()) {
    std::fprintf(stderr, "%s\n", noise.status().to_string().c_str());
    return 1;
  }
  const auto& n = *noise;
  std::printf("\nangle random walk  %.4f deg/sqrt(h)  (true %.4f)\n", n.angle_random_walk / deg * 60.0, N / deg * 60.0);
  std::printf("bias instability   %.3f deg/h at tau = %.0f s%s\n", n.bias_instability / deg * 3600.0,
              n.bias_instability_tau_s, n.bias_instability_is_bound ? " (upper bound)" : "");
  if (n.rrw_points > 0)
    std::printf("rate random walk   %.4f deg/h/sqrt(s) (true %.4f)\n", n.rate_random_walk / deg * 3600.0, K / deg * 3600.0);
  std::printf("Gauss-Markov fit   sigma %.2f deg/h (true %.2f), Tc %.0f s (true %.0f), K %.3f deg/h/sqrt(s)\n", n.gm_sigma / deg * 3600.0,
              gm_sigma / deg * 3600.0, n.gm_correlation_time_s, gm_tc, n.gm_rate_random_walk / deg * 3600.0);
  const auto model = iso::imu::GyroStochasticModel::from_noise(n);
  std::printf("\neq (4.9.2): omega_RW = %.5f deg/sqrt(s), omega_b = %.6f deg/s, k = %.1f\n",
              model.omega_rw_deg_per_sqrt_s, model.omega_b_deg_per_s, model.kappa_factor);
  std::printf("  dt [s]  sigma omega/phi [deg]  sigma kappa [deg]\n");
  for (double d : {1.0, 2.0, 5.0, 10.0}) {
    std::printf("  %5.1f  %14.5f  %18.5f\n", d, model.relative_attitude_sigma_deg(d).value_or(-1.0),
                model.relative_attitude_sigma_deg(d, iso::imu::AttitudeAxis::kKappa).value_or(-1.0));
  }
  return std::abs(n.angle_random_walk - N) < 0.1 * N ? 0 : 1;
}
