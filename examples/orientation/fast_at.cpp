// fast_at: Fast AT: no tie points, only image observations of GCPs plus full aerial control
//
// Estimated: EO, control point coordinates, boresight misalignment
// Fixed:     camera IO, lever-arm
// Observations: image points of GCPs only, GCP coordinates, absolute GNSS positions and IMU attitudes
// Backend:   iso Levenberg-Marquardt with the dense Schur complement on the object points.
// Data:      simulated 'fw2' block (module simulation) with known truth; prints the check-point
//            differences like the thesis tables (Tabs. 7.2-7.19).
#include <cstdio>

#include <iso/method.hpp>
#include <iso/simulation.hpp>
#include <iso/solve.hpp>

int main() {
  namespace m = iso::method;
  auto options = iso::simulation::preset("fw2");
  if (!options.ok()) return 1;

  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  const auto config = m::OrientationConfig::fast_at();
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
