// iso_relative_attitude: ISO with absolute position and relative attitude control (eq 4.6.2: the
// boresight cancels; sigmas from the gyro model of eq 4.9.2). Estimated: EO, tie and control points.
// Fixed: camera IO, lever-arm; no boresight needed. Observations: image points, GCPs, GNSS positions,
// relative IMU attitudes of consecutive images. Backend: iso LM + dense Schur. Data: simulated 'fw2'.
#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"fw2"});
  if (!sim) return 1;
  m::group::ImuAttitude relative;
  relative.mode = m::ControlMode::kRelative;
  relative.gyro.angle_random_walk_rad_per_sqrt_s = 1e-4;  // eq 4.9.2
  relative.gyro.residual_drift_rad_per_s = 5e-5;
  m::Adjustment adj(sim->block, "iso_relative_attitude");
  adj.add(m::group::ImagePoints{}).add(m::group::GroundControl{}).add(m::group::GnssPosition{}).add(relative);
  return iso_examples::solve_and_print(adj, *sim);
}
