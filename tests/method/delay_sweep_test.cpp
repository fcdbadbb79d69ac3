// Delay sweep (thesis §7.5.5, Tab. 7.18, Fig. 7.27): a synchronisation delay dt = -20 .. +20 ms
// injected in a simulated multicopter block (cr1 stretched to 200 m strips at 12 m/s) is recovered
// by one spatio-temporal ISO adjustment with method IV (absolute position with velocity, eq 4.7.1,
// and attitude with angular rates, eqs 4.7.2-4.7.4, GCPs, lever-arm known) within 1 ms and within
// 4 of its a-posteriori sigmas when the ground speed varies with the wind (§7.5.1).
//
// Measured here (Release, one orient per case): sigma_dt 0.36-0.45 ms with 84 images, so the
// thesis' "about 1 ms" is ~2.5 sigma: most noise realisations meet it, not all (a 240 m variant,
// seed 4, missed by 0.008 ms at 2.7 sigma). The seeds are the first five, not chosen.
//
// Constant speed (the thesis: varying speed separates dt from the along-track lever-arm), found:
// - lever-arm known (fixed): constant speed recovers dt as well as the wind (same sigma); the
//   varying speed is not needed then.
// - lever-arm free, method II (P, A, V): V dt and the along-track lever-arm A_x are the same
//   along-track shift of every image: rho(dt, A_x) = 1.000, sigma_dt ~ 19 ms, dt is lost; with
//   wind rho ~ 0.93 and sigma ~ 1.0-1.3 ms.
// - lever-arm free, method IV: the angular rates alone determine dt (sigma ~ 1.5 ms, rho ~ 0.96
//   at constant speed); the wind improves it to ~ 0.8-1.0 ms (rho ~ 0.89).
// orient comes from tests/support (one instantiation).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_delay_sweep_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
struct Setup {
  double dt = 0.0;
  bool wind = true;             ///< strip speeds 12 +- 4 m/s and +-0.4 m/s^2 along track; else a constant 12 m/s
  bool free_lever_arm = false;  ///< else fixed at its calibrated value (§7.5.1)
  bool angular_rates = true;    ///< method IV; false: method II (P, A, V)
  unsigned seed = 1;
  double strip_length_m = 200;
};
struct Estimate {
  double dt = 0, sigma = 0, rho_lever_x = 0, sigma0 = 0, speed_std = 0;
};

Estimate run(const Setup& u) {
  auto o = *sim::preset("cr1");
  o.seed = u.seed;
  o.delay_s = u.dt;
  o.area_length_m = u.strip_length_m;
  o.speed_mps = 12;
  o.speed_variation_mps = u.wind ? 4.0 : 0.0;
  o.acceleration_mps2 = u.wind ? 0.4 : 0.0;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  auto c = m::OrientationConfig::spatio_temporal();  // P + V (eq 4.7.1), A + Ar (eqs 4.7.2-4.7.4)
  c.use_velocity = true;
  c.use_angular_rate = u.angular_rates;
  c.free_lever_arm = u.free_lever_arm;
  c.correlation_threshold = 0.0;   // report every correlation
  c.redundancy_numbers = false;    // not needed here (time)
  auto r = iso::test::orient_lm(s->block, c);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK(r->summary.usable());
  Estimate e;
  e.dt = r->adjusted.system.delay_s;
  e.sigma0 = r->sigma0;
  bool found = false;
  for (const auto& p : r->parameters)
    if (p.name == "delay_s") {
      CHECK(p.free);
      e.sigma = p.sigma;
      found = true;
    }
  REQUIRE(found);
  for (const auto& q : r->correlations)
    if ((q.a == "delay_s" && q.b == "lever_arm_x_m") || (q.a == "lever_arm_x_m" && q.b == "delay_s")) e.rho_lever_x = q.rho;
  double sum = 0, sum2 = 0;  // ground speed at the events
  for (const auto& a : s->truth.aerial) {
    const double v = a.velocity_in_m.head<2>().norm();
    sum += v, sum2 += v * v;
  }
  const double n = static_cast<double>(s->truth.aerial.size());
  e.speed_std = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  MESSAGE("dt " << 1e3 * u.dt << " ms, seed " << u.seed << ", " << std::string(u.wind ? "wind" : "constant speed")
                << std::string(u.free_lever_arm ? ", free lever-arm" : ", lever-arm fixed")
                << std::string(u.angular_rates ? ", method IV" : ", method II") << ": dt_hat " << 1e3 * e.dt << " +- "
                << 1e3 * e.sigma << " ms, error " << 1e3 * (e.dt - u.dt) << " ms, rho(dt, A_x) " << e.rho_lever_x
                << ", sigma0 " << e.sigma0 << ", ground speed std " << e.speed_std << " m/s");
  return e;
}
}  // namespace

TEST_CASE("delay sweep: method IV recovers dt from -20 to +20 ms within 1 ms with varying ground speed") {
  const double dts[] = {-0.020, -0.010, 0.0, 0.010, 0.020};
  double ss = 0, sigma_sum = 0;
  for (int k = 0; k < 5; ++k) {
    Setup u;
    u.dt = dts[k];
    u.seed = static_cast<unsigned>(k + 1);  // independent noise per case
    const Estimate e = run(u);
    const double err = e.dt - u.dt;
    CHECK(e.speed_std > 1.0);  // the wind varies the ground speed
    CHECK(e.sigma > 1e-4);
    CHECK(e.sigma < 0.8e-3);
    CHECK(std::abs(err) < 1e-3);
    CHECK(std::abs(err) < 4 * e.sigma);
    CHECK(e.sigma0 == doctest::Approx(1.0).epsilon(0.1));
    ss += err * err;
    sigma_sum += e.sigma;
  }
  // the reported sigma matches the scatter of the five independent errors (5 samples: a loose band)
  const double ratio = std::sqrt(ss / 5) / (sigma_sum / 5);
  MESSAGE("RMS error / mean sigma = " << ratio);
  CHECK(ratio > 0.3);
  CHECK(ratio < 2.0);
}

TEST_CASE("delay sweep: estimated against injected dt in 5 ms steps is a line of slope 1 (Fig. 7.27)") {
  // one noise realisation, dt from -20 to +20 ms: the estimation error must not depend on dt (the
  // first-order model of eq 4.7.1 holds over the range)
  std::vector<double> x, y;
  double sigma = 0;
  for (int k = -4; k <= 4; ++k) {
    Setup u;
    u.dt = 0.005 * k;
    u.seed = 9;
    u.strip_length_m = 160;  // the cr1 size: 63 images
    const Estimate e = run(u);
    x.push_back(u.dt);
    y.push_back(e.dt);
    sigma = e.sigma;
    CHECK(std::abs(e.dt - u.dt) < 4 * e.sigma);
  }
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k], my += y[k];
  mx /= static_cast<double>(x.size()), my /= static_cast<double>(x.size());
  double sxy = 0, sxx = 0, spread_min = 1, spread_max = -1;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
    spread_min = std::min(spread_min, y[k] - x[k]), spread_max = std::max(spread_max, y[k] - x[k]);
  }
  const double slope = sxy / sxx;
  MESSAGE("slope " << slope << ", offset " << 1e3 * (my - slope * mx) << " ms, error spread " << 1e3 * (spread_max - spread_min)
                   << " ms");
  CHECK(slope == doctest::Approx(1.0).epsilon(0.005));
  CHECK(spread_max - spread_min < 0.1e-3);
  CHECK(std::abs(my - slope * mx) < 4 * sigma);  // the offset is this realisation's noise (0.8 ms, 1.8 sigma)
}

TEST_CASE("delay sweep: at constant ground speed dt is recovered with a known lever-arm, not against a free one") {
  Setup u;
  u.dt = 0.020;
  // lever-arm fixed: the speed variation is not needed
  u.wind = false;
  const Estimate fixed_const = run(u);
  u.wind = true;
  const Estimate fixed_wind = run(u);
  CHECK(fixed_const.speed_std < 0.05);
  CHECK(std::abs(fixed_const.dt - u.dt) < 1e-3);
  CHECK(std::abs(fixed_const.dt - u.dt) < 4 * fixed_const.sigma);
  CHECK(fixed_const.sigma / fixed_wind.sigma > 0.7);
  CHECK(fixed_const.sigma / fixed_wind.sigma < 1.4);
  // lever-arm free, method II: V dt is indistinguishable from the along-track lever-arm
  u.free_lever_arm = true;
  u.angular_rates = false;
  u.wind = false;
  const Estimate ii_const = run(u);
  u.wind = true;
  const Estimate ii_wind = run(u);
  CHECK(std::abs(ii_const.rho_lever_x) > 0.99);
  CHECK(ii_const.sigma > 10e-3);  // dt lost
  CHECK(std::abs(ii_wind.rho_lever_x) < 0.95);
  CHECK(ii_wind.sigma < 2e-3);
  CHECK(std::abs(ii_wind.dt - u.dt) < 4 * ii_wind.sigma);
  // lever-arm free, method IV: the angular rates separate dt at constant speed, the wind helps more
  u.angular_rates = true;
  u.wind = false;
  const Estimate iv_const = run(u);
  u.wind = true;
  const Estimate iv_wind = run(u);
  CHECK(iv_const.sigma < 0.2 * ii_const.sigma);
  CHECK(iv_const.sigma > 2.5 * fixed_const.sigma);
  CHECK(std::abs(iv_const.rho_lever_x) > 0.95);
  CHECK(std::abs(iv_const.dt - u.dt) < 4 * iv_const.sigma);
  CHECK(iv_wind.sigma < 0.8 * iv_const.sigma);
  CHECK(std::abs(iv_wind.rho_lever_x) < std::abs(iv_const.rho_lever_x));
  CHECK(std::abs(iv_wind.dt - u.dt) < 4 * iv_wind.sigma);
}
}  // namespace iso_tests_method_delay_sweep_test
