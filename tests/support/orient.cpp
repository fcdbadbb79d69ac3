// The one instantiation of method::orient shared by the test programs (see orient.hpp).
#include "tests/support/orient.hpp"

#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/linear.hpp"

namespace iso::test {

core::Result<method::OrientationResult> orient_lm(const method::ImageBlock& block, const method::OrientationConfig& config,
                                                  const solve::SolverOptions& options) {
  return method::orient(block, config, solve::LevenbergMarquardt<solve::linear::SchurDense>{options});
}

}  // namespace iso::test
