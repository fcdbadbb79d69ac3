// indirect_so: indirect sensor orientation, tie points + ground control, no aerial control (§2.6.2).
// Estimated: EO of every image, tie and control point coordinates. Fixed: camera IO (calibrated).
// Observations: image points (1 px), GCP coordinates (1 cm). Backend: iso LM + dense Schur.
// Data: simulated 'cr1' block; prints check-point differences like thesis Tab. 7.2.
#include "example_runner.hpp"

int main() {
  iso_examples::OrientationExample e;
  e.preset = "cr1";
  e.calibrated_lever_arm = false;  // no GNSS: the lever-arm plays no role
  e.config = iso::method::OrientationConfig::indirect_so();
  return iso_examples::run(e);
}
