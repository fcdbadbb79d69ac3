// spatio_temporal_delay: spatio-temporal ISO estimating the camera synchronisation delay
// dt = t_exposure - t_mark (method IV of §7.5: position + velocity, attitude + angular rates).
// Estimated: EO, tie and control points, boresight misalignment, velocities, body rates, dt.
// Fixed: camera IO, lever-arm. Observations: image points, GCPs, GNSS positions with velocities
// (eq 4.7.1), IMU attitudes with angular rates (eqs 4.7.2-4.7.4). Backend: iso LM + dense Schur.
// Data: simulated 'cr1' block flown with varying speed and the thesis' 6.2 ms delay.
#include <cstdio>

#include "example_runner.hpp"

int main() {
  iso_examples::OrientationExample e;
  e.preset = "cr1";
  e.scenario = [](iso::simulation::ScenarioOptions& o) {
    o.delay_s = 0.0062;
    o.speed_mps = 10;
    o.speed_variation_mps = 4;
    o.acceleration_mps2 = 0.4;
  };
  e.config = iso::method::OrientationConfig::spatio_temporal();
  e.report = [](const iso::simulation::SimulatedBlock& sim, const iso::method::OrientationResult& r) {
    std::printf("  delay dt: estimated %.2f ms, true %.2f ms\n", 1e3 * r.adjusted.system.delay_s,
                1e3 * sim.truth.system.delay_s);
  };
  return iso_examples::run(e);
}
