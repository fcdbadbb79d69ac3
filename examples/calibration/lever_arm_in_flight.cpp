// lever_arm_in_flight: the lever-arm as an unknown of the adjustment (thesis §7.3.2, Tab. 7.6 cases
// I-III) and the correlations that make it weak (Tab. 7.7: with the IO and with the EO X0, Y0, Z0 and
// attitude of the block's middle image).
//
// Estimated: EO, tie points, camera c, x0, y0 and (cases I, II) the camera -> antenna lever-arm:
//   I with the static calibration as a weighted observation (1 cm), II unknown (prior 0 +- 0.5 m),
//   III not considered (0, fixed).
// Fixed: distortion, boresight (not used: no attitude control).
// Observations: image points, absolute GNSS positions (eq 4.5.1), no GCPs; check points intersected.
// Backend: iso LM + dense Schur complement (examples/common, "lm-schur-dense").
// Data: simulated 'cr1' block (reduced), true lever-arm [-433, -31, 147] mm.
#include <cstdio>

#include <iso/method/lever_arm_calibration.hpp>
#include <iso/simulation/block_simulator.hpp>

#include "orient_backends.hpp"

int main() {
  auto options = iso::simulation::preset("cr1");
  if (!options.ok()) return 1;
  options->area_length_m = 120;
  options->area_width_m = 90;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  auto& cam = sim->block.cameras[0];
  cam.free[0] = cam.free[1] = cam.free[2] = true;  // c, x0, y0 (Tab. 7.6)
  iso::method::LeverArmInFlightOptions opt;
  opt.known_lever_arm_m = sim->truth.system.lever_arm_in_c;  // "static calibration"
  auto orient = [](const iso::method::ImageBlock& b, const iso::method::OrientationConfig& c) {
    return iso_examples::orient("lm-schur-dense", b, c);
  };
  auto r = iso::method::lever_arm_in_flight_cases(sim->block, orient, opt);
  if (!r.ok()) {
    std::fprintf(stderr, "%s\n", r.status().to_string().c_str());
    return r.status().code() == iso::core::StatusCode::kInvalidArgument ? 1 : 2;
  }
  std::printf("%s", iso::method::format_lever_arm_table(*r).c_str());
  const Eigen::Vector3d t = sim->truth.system.lever_arm_in_c;
  std::printf("truth lever-arm: %.0f %.0f %.0f mm; IO c %.4f x0 %.4f y0 %.4f mm\n", 1e3 * t.x(), 1e3 * t.y(), 1e3 * t.z(),
              sim->truth.cameras[0].io[0], sim->truth.cameras[0].io[1], sim->truth.cameras[0].io[2]);
  for (const auto& n : r->notes) std::printf("note: %s\n", n.c_str());
  return 0;
}
