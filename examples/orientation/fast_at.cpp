// fast_at: Fast AT, no tie points: only image observations of the GCPs plus full aerial control (§7.4).
// Estimated: EO, control point coordinates, boresight misalignment. Fixed: camera IO, lever-arm.
// Observations: GCP image points, GCP coordinates, GNSS positions, IMU attitudes. Backend: iso LM +
// dense Schur. Data: simulated 'fw2' block.
#include "example_runner.hpp"

int main() {
  iso_examples::OrientationExample e;
  e.preset = "fw2";
  e.config = iso::method::OrientationConfig::fast_at();
  return iso_examples::run(e);
}
