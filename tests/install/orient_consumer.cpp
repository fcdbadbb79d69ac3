// An integrator's program of one translation unit that adjusts a block: it includes the method and
// solve facades, simulates a small block and calls method::orient and the builder once each. Built
// against the installed package with the compiled engine (find_package(iso COMPONENTS instances),
// iso::instances): the TU then does not compile the engine (timed by timed_consumer.cmake; the
// header-only path compiles it here, about 90 s at -O2 on the CI machine).
#include <cmath>
#include <cstdio>

#include <iso/method.hpp>
#include <iso/simulation.hpp>
#include <iso/solve.hpp>

int main() {
  namespace m = iso::method;
  auto options = iso::simulation::preset("cr1");
  if (!options.ok()) return 1;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) return 1;
  sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;  // a calibrated lever-arm
  const auto lm = iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>{};
  auto flat = m::orient(sim->block, m::OrientationConfig::iso_absolute_position(), lm);
  m::Adjustment adj(sim->block, m::presets::iso_absolute_position());
  auto built = adj.solve(lm);
  if (!flat.ok() || !built.ok()) {
    std::printf("%s\n", (!flat.ok() ? flat.status() : built.status()).to_string().c_str());
    return 2;
  }
  // the same composition through both doors: the same sigma0
  if (!(std::abs(flat->sigma0 - built->sigma0) < 1e-12) || !(flat->sigma0 > 0.5 && flat->sigma0 < 2.0)) return 3;
  std::printf("iso orient consumer ok: sigma0 %.3f\n", flat->sigma0);
  return 0;
}
