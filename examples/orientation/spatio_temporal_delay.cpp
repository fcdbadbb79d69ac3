// spatio_temporal_delay: spatio-temporal ISO estimating the camera synchronisation delay
// dt = t_exposure - t_mark (method IV of §7.5: position + velocity, attitude + angular rates).
// Estimated: EO, tie and control points, boresight misalignment, velocities, body rates, dt.
// Fixed: camera IO, lever-arm. Observations: image points, GCPs, GNSS positions with velocities
// (eq 4.7.1), IMU attitudes with angular rates (eqs 4.7.2-4.7.4). Backend: iso LM + dense Schur.
// Data: simulated 'cr1' block flown with varying speed and the thesis' 6.2 ms delay.
#include <cstdio>

#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"cr1", [](iso::simulation::ScenarioOptions& o) {
                                       o.delay_s = 0.0062;
                                       o.speed_mps = 10;
                                       o.speed_variation_mps = 4;
                                       o.acceleration_mps2 = 0.4;
                                     }});
  if (!sim) return 1;
  m::group::GnssPosition position;
  position.spatio_temporal = true;  // eq 4.7.1: X_GNSS(t + dt) with the velocity
  m::group::ImuAttitude attitude;
  attitude.spatio_temporal = true;  // eqs 4.7.2-4.7.4 with the body rates
  m::Adjustment adj(sim->block, "spatio_temporal");
  adj.add(m::group::ImagePoints{}).add(m::group::GroundControl{}).add(position).add(attitude);
  adj.unknowns().free_boresight = true;  // dt is free: a group is spatio-temporal
  return iso_examples::solve_and_print(adj, *sim, [&](const m::OrientationResult& r) {
    std::printf("  delay dt: estimated %.2f ms, true %.2f ms\n", 1e3 * r.adjusted.system.delay_s,
                1e3 * sim->truth.system.delay_s);
  });
}
