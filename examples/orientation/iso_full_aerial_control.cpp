// iso_full_aerial_control: ISO with absolute position and attitude control (thesis FW1/FW2)
//
// Estimated: EO, tie and control points, boresight misalignment
// Fixed:     camera IO, lever-arm
// Observations: image points, GCPs, absolute GNSS positions (eq 4.5.1), absolute IMU attitudes with boresight (eq 4.5.2)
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
  const auto config = m::OrientationConfig::iso_full_aerial_control();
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
  const Eigen::Vector3d b = result->adjusted.system.boresight_delta * 180.0 / 3.141592653589793;
  const Eigen::Vector3d t = sim->truth.system.boresight_delta * 180.0 / 3.141592653589793;
  std::printf("  boresight misalignment [deg]: estimated %.4f %.4f %.4f, true %.4f %.4f %.4f\n", b.x(), b.y(), b.z(),
              t.x(), t.y(), t.z());
  return 0;
}
