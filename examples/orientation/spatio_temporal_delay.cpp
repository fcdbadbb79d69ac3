// spatio_temporal_delay: spatio-temporal ISO estimating the camera synchronisation delay dt (method IV, §7.5)
//
// Estimated: EO, tie and control points, boresight misalignment, velocities, body rates and the delay dt
// Fixed:     camera IO, lever-arm
// Observations: image points, GCPs, GNSS positions with velocities (eq 4.7.1), IMU attitudes with angular rates (eqs 4.7.2-4.7.4), velocity and rate observations
// Backend:   iso Levenberg-Marquardt with the dense Schur complement on the object points.
// Data:      simulated 'cr1' block (module simulation) with known truth; prints the check-point
//            differences like the thesis tables (Tabs. 7.2-7.19).
#include <cstdio>

#include <iso/method.hpp>
#include <iso/simulation.hpp>
#include <iso/solve.hpp>

int main() {
  namespace m = iso::method;
  auto options = iso::simulation::preset("cr1");
  if (!options.ok()) return 1;
  options->delay_s = 0.0062;  // the thesis' flash-pulse delay, 6.2 ms
  options->speed_mps = 10;
  options->speed_variation_mps = 4;
  options->acceleration_mps2 = 0.4;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  const auto config = m::OrientationConfig::spatio_temporal();
  auto result = m::orient(sim->block, config, iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>{});
  if (!result.ok()) {
    std::fprintf(stderr, "%s\n", result.status().to_string().c_str());
    return 2;
  }
  std::printf("%s on '%s': %zu images, %zu image observations\n", config.name.c_str(), options->name.c_str(),
              sim->block.images.size(), sim->block.measurements.size());
  std::printf("  iterations %d, sigma0 %.3f, redundancy %d\n", result->summary.iterations, result->sigma0,
              result->redundancy);
  std::printf("  check points: %s\n", m::to_string(result->checkpoints).c_str());
  std::printf("  delay dt = t_exposure - t_mark: estimated %.2f ms, true %.2f ms\n", 1e3 * result->adjusted.system.delay_s,
              1e3 * sim->truth.system.delay_s);
  return 0;
}
