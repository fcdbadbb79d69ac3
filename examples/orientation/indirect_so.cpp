// indirect_so: indirect sensor orientation (tie points + ground control, no aerial control)
//
// Estimated: EO of every image, tie and control point coordinates
// Fixed:     camera IO (calibrated)
// Observations: image points (1 px), GCP coordinates (1 cm)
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

  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  const auto config = m::OrientationConfig::indirect_so();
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
