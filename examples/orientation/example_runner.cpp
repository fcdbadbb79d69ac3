// Shared helpers of the orientation examples (see example_runner.hpp).
#include "example_runner.hpp"

#include <cstdio>

#include "orient_backends.hpp"

namespace iso_examples {

std::optional<iso::simulation::SimulatedBlock> simulate(const Simulation& s) {
  auto options = iso::simulation::preset(s.preset);
  if (!options.ok()) {
    std::fprintf(stderr, "%s\n", options.status().to_string().c_str());
    return std::nullopt;
  }
  if (s.scenario) s.scenario(*options);
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return std::nullopt;
  }
  if (s.calibrated_lever_arm) sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  if (s.calibrated_boresight) sim->block.system.boresight_delta = sim->truth.system.boresight_delta;
  return std::move(*sim);
}

int solve_and_print(iso::method::Adjustment& adjustment, const iso::simulation::SimulatedBlock& sim,
                    const std::function<void(const iso::method::OrientationResult&)>& report) {
  auto result = adjustment.solve(*backend("lm-schur-dense"));
  if (!result.ok()) {
    std::fprintf(stderr, "%s\n", result.status().to_string().c_str());
    return 2;
  }
  std::printf("%s: %zu images, %zu image observations in the block\n", adjustment.name().c_str(),
              sim.block.images.size(), sim.block.measurements.size());
  std::printf("  iterations %d, sigma0 %.3f, redundancy %d\n", result->summary.iterations, result->sigma0,
              result->redundancy);
  for (const auto& g : result->groups) {
    std::printf("  group %-34s n = %5d  RMS", g.name.c_str(), g.count);
    for (int c = 0; c < g.rms.size(); ++c) std::printf(" %.4g", g.rms[c]);
    std::printf(" %s\n", g.unit.c_str());
  }
  std::printf("  check points: %s\n", iso::method::to_string(result->checkpoints).c_str());
  if (report) report(*result);
  return 0;
}

}  // namespace iso_examples
