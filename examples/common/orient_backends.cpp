#include "orient_backends.hpp"

namespace iso_examples {

iso::core::Result<iso::method::OrientationResult> orient(const std::string& backend, const iso::method::ImageBlock& block,
                                                         const iso::method::OrientationConfig& config,
                                                         const iso::solve::SolverOptions& options) {
  if (backend == "auto") return orient_lm_schur_auto(block, config, options);
  if (backend == "lm-schur-dense") return orient_lm_schur_dense(block, config, options);
  if (backend == "lm-schur-sparse") return orient_lm_schur_sparse(block, config, options);
  if (backend == "gn-schur-dense") return orient_gn_schur_dense(block, config, options);
  std::string names;
  for (const char* n : kOrientBackends) names += std::string(names.empty() ? "" : ", ") + n;
  return iso::core::Status::invalid_argument("backend '" + backend + "' is not compiled into this program (compiled: " +
                                             names + ")");
}

}  // namespace iso_examples
