// make_demo_project: writes the Quick start's demo project (examples/data/demo) from the simulator,
// so the shipped data is reproducible: `make_demo_project examples/data/demo`.
//
// The scene: a FW1-like corridor (thesis §7.2, a fixed-wing single strip at 120 m over 900 m) with
// GNSS positions (2/2/4 cm), IMU attitude (0.014 deg), image points (1 px), 4 GCPs and 9 check points,
// a calibrated lever-arm, an unknown boresight misalignment, and one gross error in an image
// observation (18 sigma) for data snooping to find. Method: ISO with full aerial control
// (iso_full_aerial_control: EO, points and boresight estimated; IO and lever-arm fixed), Baarda data
// snooping on; backend lm-schur-dense.
#include <cstdio>
#include <string>

#include <iso/io/project.hpp>
#include <iso/simulation/block_simulator.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_demo_project OUTPUT_DIR\n");
    return 1;
  }
  auto options = iso::simulation::preset("fw1-corridor");
  if (!options.ok()) return 1;
  options->seed = 2017;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  iso::io::Project p;
  p.name = "demo: FW1-like corridor, ISO with GNSS/IMU aerial control";
  p.block = sim->block;
  p.block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;  // calibrated beforehand (§7.3.2)
  // one gross error: 18 sigma in x of the 100th tie-point observation
  for (std::size_t k = 100; k < p.block.measurements.size(); ++k) {
    auto& m = p.block.measurements[k];
    if (p.block.points[static_cast<std::size_t>(m.point)].role != iso::method::PointRole::kTie) continue;
    m.xy.x() += 18.0 * m.sigma;
    break;
  }
  p.config = iso::method::OrientationConfig::iso_full_aerial_control();
  p.config.data_snooping = true;
  p.backend = "lm-schur-dense";
  p.outputs.json = "output/report.json";
  p.outputs.report = "output/report.md";
  p.outputs.svg_dir = "output/svg";
  p.outputs.ply = "output/block.ply";
  if (auto s = iso::io::write_project(argv[1], p); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.to_string().c_str());
    return 1;
  }
  std::printf("demo project written to %s: %zu images, %zu points, %zu image observations\n", argv[1],
              p.block.images.size(), p.block.points.size(), p.block.measurements.size());
  return 0;
}
