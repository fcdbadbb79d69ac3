#pragma once
// The orientation backends of iso's programs (iso_adjust, the orientation and calibration
// examples), chosen at run time by name: the `std::variant`-at-the-edge of DESIGN.md §4, done as a
// name -> method::AnyBackend table.
//
// Compile cost: the adjustment engine is not templated on the backend (method::AnyBackend) and is
// compiled once, in the library iso_instances (method/instantiate.hpp); a backend itself is a few
// lines, so every name that io accepts is compiled in.
#include <array>
#include <string>

#include <iso/core/status.hpp>
#include <iso/method/adjustment.hpp>
#include <iso/method/image_block.hpp>
#include <iso/method/orientation.hpp>
#include <iso/solve/options.hpp>

namespace iso_examples {

/// Backend names, as in the project file's "backend" key (docs/formats.md, io::kBackendNames):
///   auto                Levenberg-Marquardt, Schur complement, the reduced camera system dense or sparse by
///                       its size and fill (solve::linear::SchurAuto; the default of projects and iso_adjust)
///   lm-schur-dense      Levenberg-Marquardt, Schur complement on the points, reduced camera system dense LDLT
///   lm-schur-sparse     the same with a sparse Cholesky of the reduced system (large blocks)
///   lm-schur-pcg        the same with preconditioned conjugate gradients on the reduced system
///   gn-schur-dense      Gauss-Newton (thesis §4.10 iteration) with the dense reduced system; checks the datum
///   lm-sparse-cholesky  Levenberg-Marquardt, sparse Cholesky of the full normal equations (no Schur)
///   lm-dense            Levenberg-Marquardt, dense LDLT of the full normal equations (small problems)
inline constexpr std::array<const char*, 7> kOrientBackends{"auto",           "lm-schur-dense",     "lm-schur-sparse",
                                                            "lm-schur-pcg",   "gn-schur-dense",     "lm-sparse-cholesky",
                                                            "lm-dense"};

/// The named backend with `options`; an unknown name is an invalid_argument listing the names.
iso::core::Result<iso::method::AnyBackend> backend(const std::string& name, const iso::solve::SolverOptions& options = {});

/// The flat configuration through the builder (method::Adjustment) with the named backend.
iso::core::Result<iso::method::OrientationResult> orient(const std::string& backend, const iso::method::ImageBlock& block,
                                                         const iso::method::OrientationConfig& config,
                                                         const iso::solve::SolverOptions& options = {});

}  // namespace iso_examples
