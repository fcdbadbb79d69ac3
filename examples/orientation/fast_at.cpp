// fast_at: Fast AT (§7.4), no tie points: the image observations of the GCPs and of the check
// points (as tie points, TopoBun §4.1; their surveyed coordinates are only compared) plus full aerial
// control with a known boresight. Estimated: EO, control and check point coordinates. Fixed: camera
// IO, lever-arm and boresight (calibrated beforehand). Observations: GCP and check point image
// points, GCP coordinates, GNSS positions, IMU attitudes. Backend: iso LM + dense Schur. Data:
// simulated 'fw2' block.
#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"fw2", {}, true, /*calibrated_boresight=*/true});
  if (!sim) return 1;
  m::group::ImagePoints images;
  images.tie_points = false;           // Fast AT: no tie points
  images.check_points_as_ties = true;  // still reported as check points
  m::Adjustment adj(sim->block, "fast_at");
  adj.add(images).add(m::group::GroundControl{}).add(m::group::GnssPosition{}).add(m::group::ImuAttitude{});
  return iso_examples::solve_and_print(adj, *sim);
}
