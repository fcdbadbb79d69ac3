// iso_relative_position: ISO with relative position control and 3 GCPs while every GNSS position
// carries a (0.3, -0.2, 0.5) m bias (thesis cases C-D, eqs 4.6.1 and 4.9.1): the bias cancels.
// Estimated: EO, tie and control points. Fixed: camera IO, lever-arm. Observations: image points,
// 3 GCPs, relative GNSS positions of consecutive images. Backend: iso LM + dense Schur.
#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"cr1", [](iso::simulation::ScenarioOptions& o) {
                                       o.num_control = 3;
                                       o.gnss_bias_m = Eigen::Vector3d(0.3, -0.2, 0.5);
                                     }});
  if (!sim) return 1;
  m::Adjustment adj(sim->block, "iso_relative_position");
  m::group::GnssPosition relative;
  relative.mode = m::ControlMode::kRelative;  // eq 4.6.1 between consecutive images of a strip
  adj.add(m::group::ImagePoints{}).add(m::group::GroundControl{}).add(relative);
  return iso_examples::solve_and_print(adj, *sim);
}
