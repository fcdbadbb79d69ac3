// fast_at: Fast AT (§7.4), no tie points: the image observations of the GCPs and of the check
// points (as tie points, TopoBun §4.1; their surveyed coordinates are only compared) plus full aerial
// control with a known boresight. Estimated: EO, control and check point coordinates. Fixed: camera
// IO, lever-arm and boresight (calibrated beforehand). Observations: GCP and check point image
// points, GCP coordinates, GNSS positions, IMU attitudes. Backend: iso LM + dense Schur. Data:
// simulated 'fw2' block.
#include "example_runner.hpp"

int main() {
  iso_examples::OrientationExample e;
  e.preset = "fw2";
  e.calibrated_boresight = true;
  e.config = iso::method::OrientationConfig::fast_at();
  e.config.check_points_as_ties = true;
  return iso_examples::run(e);
}
