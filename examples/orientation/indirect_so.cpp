// indirect_so: indirect sensor orientation, tie points + ground control, no aerial control (§2.6.2).
// Estimated: EO of every image, tie and control point coordinates. Fixed: camera IO (calibrated).
// Observations: image points (1 px), GCP coordinates (1 cm). Backend: iso LM + dense Schur.
// Data: simulated 'cr1' block; prints check-point differences like thesis Tab. 7.2.
#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"cr1", {}, /*calibrated_lever_arm=*/false});  // no GNSS: no lever-arm
  if (!sim) return 1;
  m::Adjustment adj(sim->block, "indirect_so");
  adj.add(m::group::ImagePoints{})    // collinearity of tie and control points
      .add(m::group::GroundControl{});  // the GCPs' surveyed coordinates
  return iso_examples::solve_and_print(adj, *sim);
}
