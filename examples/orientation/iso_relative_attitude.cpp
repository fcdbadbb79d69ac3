// iso_relative_attitude: ISO with absolute position and relative attitude control (eq 4.6.2: the
// boresight cancels; sigmas from the gyro model of eq 4.9.2). Estimated: EO, tie and control points.
// Fixed: camera IO, lever-arm; no boresight needed. Observations: image points, GCPs, GNSS positions,
// relative IMU attitudes of consecutive images. Backend: iso LM + dense Schur. Data: simulated 'fw2'.
#include "example_runner.hpp"

int main() {
  iso_examples::OrientationExample e;
  e.preset = "fw2";
  e.config = iso::method::OrientationConfig::iso_relative_attitude();
  e.config.gyro.angle_random_walk_rad_per_sqrt_s = 1e-4;
  e.config.gyro.residual_drift_rad_per_s = 5e-5;
  return iso_examples::run(e);
}
