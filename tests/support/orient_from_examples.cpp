// iso::test::orient_lm when the examples are built: forwards to the LM + dense Schur instantiation
// the programs already compile (examples/common), so the dev build compiles that backend once.
#include "orient_backends.hpp"
#include "tests/support/orient.hpp"

namespace iso::test {

core::Result<method::OrientationResult> orient_lm(const method::ImageBlock& block, const method::OrientationConfig& config,
                                                  const solve::SolverOptions& options) {
  return iso_examples::orient("lm-schur-dense", block, config, options);
}

}  // namespace iso::test
