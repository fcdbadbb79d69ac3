#pragma once
// Shared driver of the orientation examples: simulate a block (module simulation), run
// `method::orient` with Levenberg-Marquardt + dense Schur complement, print the summary and the
// check-point table. Each example only states its method: scenario, configuration, extra output.
//
// Compile firewall: the examples call a plain function; `method::orient<Backend>` is instantiated once
// per backend in examples/common (orient_backends.hpp).
#include <functional>

#include <iso/method/orientation.hpp>
#include <iso/simulation/block_simulator.hpp>

namespace iso_examples {

struct OrientationExample {
  const char* preset = "cr1";                                              ///< simulation preset
  std::function<void(iso::simulation::ScenarioOptions&)> scenario;         ///< changes to the preset
  bool calibrated_lever_arm = true;  ///< give the adjustment the true lever-arm (calibrated, §7.3.2)
  bool calibrated_boresight = false;  ///< give it the true boresight too (calibrated beforehand, Fast AT §7.4)
  iso::method::OrientationConfig config;
  std::function<void(const iso::simulation::SimulatedBlock&, const iso::method::OrientationResult&)> report;
};

/// Runs the example; returns the process exit code (0 ok, 1 simulation error, 2 adjustment error).
int run(const OrientationExample& example);

}  // namespace iso_examples
