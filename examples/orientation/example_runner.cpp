// The shared driver of the orientation examples (see example_runner.hpp); method::orient itself is
// instantiated once in examples/common (orient_backends.hpp).
#include "example_runner.hpp"

#include <cstdio>

#include "orient_backends.hpp"

namespace iso_examples {

int run(const OrientationExample& example) {
  auto options = iso::simulation::preset(example.preset);
  if (!options.ok()) {
    std::fprintf(stderr, "%s\n", options.status().to_string().c_str());
    return 1;
  }
  if (example.scenario) example.scenario(*options);
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  if (example.calibrated_lever_arm) sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  if (example.calibrated_boresight) sim->block.system.boresight_delta = sim->truth.system.boresight_delta;
  auto result = orient("lm-schur-dense", sim->block, example.config);
  if (!result.ok()) {
    std::fprintf(stderr, "%s\n", result.status().to_string().c_str());
    return 2;
  }
  std::printf("%s on '%s': %zu images, %zu image observations in the block\n", example.config.name.c_str(),
              options->name.c_str(), sim->block.images.size(), sim->block.measurements.size());
  std::printf("  iterations %d, sigma0 %.3f, redundancy %d\n", result->summary.iterations, result->sigma0,
              result->redundancy);
  std::printf("  check points: %s\n", iso::method::to_string(result->checkpoints).c_str());
  if (example.report) example.report(*sim, *result);
  return 0;
}

}  // namespace iso_examples
