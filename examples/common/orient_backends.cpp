#include "orient_backends.hpp"

namespace iso_examples {

iso::core::Result<iso::method::OrientationResult> orient(const std::string& backend, const iso::method::ImageBlock& block,
                                                         const iso::method::OrientationConfig& config,
                                                         const iso::solve::SolverOptions& options) {
  if (backend == "lm-schur-dense") return orient_lm_schur_dense(block, config, options);
  if (backend == "lm-schur-sparse") return orient_lm_schur_sparse(block, config, options);
  if (backend == "lm-schur-pcg") return orient_lm_schur_pcg(block, config, options);
  if (backend == "gn-schur-dense") return orient_gn_schur_dense(block, config, options);
  if (backend == "lm-sparse-cholesky") return orient_lm_sparse_cholesky(block, config, options);
  if (backend == "lm-dense") return orient_lm_dense(block, config, options);
  std::string names;
  for (const char* n : kOrientBackends) names += std::string(names.empty() ? "" : ", ") + n;
  return iso::core::Status::invalid_argument("unknown backend '" + backend + "' (valid: " + names + ")");
}

}  // namespace iso_examples
