// direct_georeferencing: DiSO, no adjustment (thesis §2.6.3, Tab. 7.13).
//
// Estimated: nothing is adjusted; EO follow from GNSS/IMU and the system calibration, then the check
//            points are intersected from those EO.
// Fixed:     camera IO, lever-arm and boresight (from a previous calibration: here the simulation's truth).
// Observations: GNSS positions and IMU attitudes per image; image points of the check points.
// Backend:   none (forward intersection only).
#include <cstdio>

#include <iso/method.hpp>
#include <iso/simulation.hpp>

int main() {
  auto options = iso::simulation::preset("fw2");
  if (!options.ok()) return 1;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  sim->block.system = sim->truth.system;  // calibrated lever-arm, boresight, delay
  auto result = iso::method::direct_georeferencing(sim->block);
  if (!result.ok()) {
    std::fprintf(stderr, "%s\n", result.status().to_string().c_str());
    return 2;
  }
  std::printf("DiSO on '%s': %zu images\n", options->name.c_str(), sim->block.images.size());
  std::printf("  check points: %s\n", iso::method::to_string(result->checkpoints).c_str());
  for (const auto& n : result->notes) std::printf("  note: %s\n", n.c_str());
  return 0;
}
