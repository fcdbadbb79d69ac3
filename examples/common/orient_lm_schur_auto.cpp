// One instantiation of method::orient (see orient_backends.hpp).
#include "orient_backends.hpp"

#include <iso/solve/levenberg_marquardt.hpp>
#include <iso/solve/linear.hpp>

namespace iso_examples {

iso::core::Result<iso::method::OrientationResult> orient_lm_schur_auto(const iso::method::ImageBlock& block,
                                                                       const iso::method::OrientationConfig& config,
                                                                       const iso::solve::SolverOptions& options) {
  return iso::method::orient(block, config, iso::solve::LevenbergMarquardt<iso::solve::linear::SchurAuto>{options});
}

}  // namespace iso_examples
