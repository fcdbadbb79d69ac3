// iso_absolute_position: ISO with absolute GNSS position control, no GCP (thesis case B)
//
// Estimated: EO, tie points
// Fixed:     camera IO, lever-arm (calibrated, §7.3.2)
// Observations: image points, absolute GNSS positions with lever-arm (eq 4.5.1)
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
  options->num_control = 0;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  const auto config = m::OrientationConfig::iso_absolute_position();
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

  return 0;
}
