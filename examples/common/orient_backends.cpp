// The name -> backend table (see orient_backends.hpp).
#include "orient_backends.hpp"

#include <iso/solve/gauss_newton.hpp>
#include <iso/solve/levenberg_marquardt.hpp>
#include <iso/solve/linear.hpp>

namespace iso_examples {

iso::core::Result<iso::method::AnyBackend> backend(const std::string& name, const iso::solve::SolverOptions& options) {
  namespace s = iso::solve;
  if (name == "auto") return iso::method::AnyBackend(s::LevenbergMarquardt<s::linear::SchurAuto>{options});
  if (name == "lm-schur-dense") return iso::method::AnyBackend(s::LevenbergMarquardt<s::linear::SchurDense>{options});
  if (name == "lm-schur-sparse") return iso::method::AnyBackend(s::LevenbergMarquardt<s::linear::SchurSparse>{options});
  if (name == "lm-schur-pcg") return iso::method::AnyBackend(s::LevenbergMarquardt<s::linear::SchurPcg>{options});
  if (name == "gn-schur-dense") return iso::method::AnyBackend(s::GaussNewton<s::linear::SchurDense>{options});
  if (name == "lm-sparse-cholesky") return iso::method::AnyBackend(s::LevenbergMarquardt<s::linear::SparseCholesky>{options});
  if (name == "lm-dense") return iso::method::AnyBackend(s::LevenbergMarquardt<s::linear::DenseLdlt>{options});
  std::string names;
  for (const char* n : kOrientBackends) names += std::string(names.empty() ? "" : ", ") + n;
  return iso::core::Status::invalid_argument("unknown backend '" + name + "' (valid: " + names + ")");
}

iso::core::Result<iso::method::OrientationResult> orient(const std::string& name, const iso::method::ImageBlock& block,
                                                         const iso::method::OrientationConfig& config,
                                                         const iso::solve::SolverOptions& options) {
  auto b = backend(name, options);
  if (!b.ok()) return b.status();
  return iso::method::Adjustment(block, config).solve(*b);
}

}  // namespace iso_examples
