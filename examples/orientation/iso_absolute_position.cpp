// iso_absolute_position: ISO with absolute GNSS position control and no GCP (thesis case B, eq 4.5.1).
// Estimated: EO, tie points. Fixed: camera IO, lever-arm (calibrated). Observations: image points,
// absolute GNSS positions with lever-arm. Backend: iso LM + dense Schur. Data: simulated 'cr1' block.
#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"cr1", [](iso::simulation::ScenarioOptions& o) { o.num_control = 0; }});
  if (!sim) return 1;
  m::Adjustment adj(sim->block, "iso_absolute_position");
  m::group::ImagePoints images;
  images.control_points = false;  // no GCP in this block: the GNSS positions give the datum
  adj.add(images)
      .add(m::group::GnssPosition{});  // eq 4.5.1: antenna = X0 + R_c^m A^c
  return iso_examples::solve_and_print(adj, *sim);
}
