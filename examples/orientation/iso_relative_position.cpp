// iso_relative_position: ISO with relative position control and 3 GCPs under a GNSS bias (thesis cases C-D)
//
// Estimated: EO, tie and control points
// Fixed:     camera IO, lever-arm
// Observations: image points, 3 GCPs, relative GNSS positions of consecutive images (eq 4.6.1, sigma eq 4.9.1); all absolute positions carry a 0.5 m bias, which cancels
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
  options->num_control = 3;
  options->gnss_bias_m = Eigen::Vector3d(0.3, -0.2, 0.5);
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  const auto config = m::OrientationConfig::iso_relative_position();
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
