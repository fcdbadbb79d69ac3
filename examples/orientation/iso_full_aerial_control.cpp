// iso_full_aerial_control: ISO with absolute position and attitude control (thesis FW1/FW2, eqs
// 4.5.1-4.5.2). Estimated: EO, tie and control points, boresight misalignment. Fixed: camera IO,
// lever-arm. Observations: image points, GCPs, GNSS positions, IMU attitudes. Backend: iso LM + dense
// Schur. Data: simulated 'fw2' block; prints the recovered boresight against the truth (Tab. 7.9).
#include <cstdio>

#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"fw2"});
  if (!sim) return 1;
  m::Adjustment adj(sim->block, "iso_full_aerial_control");
  adj.add(m::group::ImagePoints{})
      .add(m::group::GroundControl{})
      .add(m::group::GnssPosition{})   // eq 4.5.1 with the lever-arm
      .add(m::group::ImuAttitude{});   // eq 4.5.2 with the boresight
  adj.unknowns().free_boresight = true;
  return iso_examples::solve_and_print(adj, *sim, [&](const m::OrientationResult& r) {
    const Eigen::Vector3d b = r.adjusted.system.boresight_delta * (180.0 / 3.141592653589793);
    const Eigen::Vector3d t = sim->truth.system.boresight_delta * (180.0 / 3.141592653589793);
    std::printf("  boresight misalignment [deg]: estimated %.4f %.4f %.4f, true %.4f %.4f %.4f\n", b.x(), b.y(),
                b.z(), t.x(), t.y(), t.z());
  });
}
