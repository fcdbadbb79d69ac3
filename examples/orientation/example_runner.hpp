#pragma once
// Shared helpers of the orientation examples: simulate a block (module simulation) and print the
// result of an adjustment (summary, groups, check points). Each example composes its method itself:
// the observation groups and unknowns of method::Adjustment (adjustment.hpp), listed in its main().
#include <functional>
#include <optional>

#include <iso/method/adjustment.hpp>
#include <iso/simulation/block_simulator.hpp>

namespace iso_examples {

/// What the simulation hands to the adjustment.
struct Simulation {
  const char* preset = "cr1";                                       ///< simulation preset
  std::function<void(iso::simulation::ScenarioOptions&)> scenario{};  ///< changes to the preset
  bool calibrated_lever_arm = true;   ///< give the block the true lever-arm (calibrated, §7.3.2)
  bool calibrated_boresight = false;  ///< give it the true boresight too (calibrated beforehand, Fast AT §7.4)
};

/// The simulated block (errors printed; nullopt then).
std::optional<iso::simulation::SimulatedBlock> simulate(const Simulation& s);

/// Solves `adjustment` with Levenberg-Marquardt + dense Schur complement and prints the summary,
/// the residual RMS per group and the check points, then `report`. Returns the process exit code
/// (0 ok, 2 adjustment error).
int solve_and_print(iso::method::Adjustment& adjustment, const iso::simulation::SimulatedBlock& sim,
                    const std::function<void(const iso::method::OrientationResult&)>& report = {});

}  // namespace iso_examples
