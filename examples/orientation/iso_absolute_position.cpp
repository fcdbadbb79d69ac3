// iso_absolute_position: ISO with absolute GNSS position control and no GCP (thesis case B, eq 4.5.1).
// Estimated: EO, tie points. Fixed: camera IO, lever-arm (calibrated). Observations: image points,
// absolute GNSS positions with lever-arm. Backend: iso LM + dense Schur. Data: simulated 'cr1' block.
#include "example_runner.hpp"

int main() {
  iso_examples::OrientationExample e;
  e.preset = "cr1";
  e.scenario = [](iso::simulation::ScenarioOptions& o) { o.num_control = 0; };
  e.config = iso::method::OrientationConfig::iso_absolute_position();
  return iso_examples::run(e);
}
