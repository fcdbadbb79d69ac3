// iso_full_aerial_control: ISO with absolute position and attitude control (thesis FW1/FW2, eqs
// 4.5.1-4.5.2). Estimated: EO, tie and control points, boresight misalignment. Fixed: camera IO,
// lever-arm. Observations: image points, GCPs, GNSS positions, IMU attitudes. Backend: iso LM + dense
// Schur. Data: simulated 'fw2' block; prints the recovered boresight against the truth (Tab. 7.9).
#include <cstdio>

#include "example_runner.hpp"

int main() {
  iso_examples::OrientationExample e;
  e.preset = "fw2";
  e.config = iso::method::OrientationConfig::iso_full_aerial_control();
  e.report = [](const iso::simulation::SimulatedBlock& sim, const iso::method::OrientationResult& r) {
    const Eigen::Vector3d b = r.adjusted.system.boresight_delta * (180.0 / 3.141592653589793);
    const Eigen::Vector3d t = sim.truth.system.boresight_delta * (180.0 / 3.141592653589793);
    std::printf("  boresight misalignment [deg]: estimated %.4f %.4f %.4f, true %.4f %.4f %.4f\n", b.x(), b.y(),
                b.z(), t.x(), t.y(), t.z());
  };
  return iso_examples::run(e);
}
