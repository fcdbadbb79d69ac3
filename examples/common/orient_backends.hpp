#pragma once
// The orientation backends compiled into iso's programs (iso_adjust, the orientation and calibration
// examples), chosen at run time by name: the `std::variant`-at-the-edge of DESIGN.md §4, done as a
// name -> function table.
//
// Compile firewall: iso is header-only, so every translation unit that calls
// `method::orient<Backend>` instantiates the whole adjustment (every observation type, the solver, the
// Schur complement), about 90 s of compile time at -O2. Each backend below is instantiated once, in
// its own .cpp (built in parallel), and every program links this small static library. An integrator
// with several programs does the same.
#include <array>
#include <string>

#include <iso/core/status.hpp>
#include <iso/method/image_block.hpp>
#include <iso/method/orientation.hpp>
#include <iso/solve/options.hpp>

namespace iso_examples {

/// Backend names, as in the project file's "backend" key (docs/formats.md, io::kBackendNames).
/// Compiled in (each ~90 s of compile time, so the four that matter for blocks):
///   auto             Levenberg-Marquardt, Schur complement, the reduced camera system dense or sparse by its
///                    size and fill (solve::linear::SchurAuto; the default of projects and iso_adjust)
///   lm-schur-dense   Levenberg-Marquardt, Schur complement on the points, reduced camera system dense LDLT
///   lm-schur-sparse  the same with a sparse Cholesky of the reduced system (large blocks)
///   gn-schur-dense   Gauss-Newton (thesis §4.10 iteration) with the dense reduced system; checks the datum
/// The other names io accepts (lm-schur-pcg, lm-sparse-cholesky, lm-dense) are library backends an
/// integrator instantiates directly; here they are an error naming the compiled ones.
inline constexpr std::array<const char*, 4> kOrientBackends{"auto", "lm-schur-dense", "lm-schur-sparse", "gn-schur-dense"};

/// `method::orient` with the named backend; an unknown name is an invalid_argument listing the names.
iso::core::Result<iso::method::OrientationResult> orient(const std::string& backend, const iso::method::ImageBlock& block,
                                                         const iso::method::OrientationConfig& config,
                                                         const iso::solve::SolverOptions& options = {});

// One per backend (one translation unit each).
iso::core::Result<iso::method::OrientationResult> orient_lm_schur_auto(const iso::method::ImageBlock&,
                                                                       const iso::method::OrientationConfig&,
                                                                       const iso::solve::SolverOptions&);
iso::core::Result<iso::method::OrientationResult> orient_lm_schur_dense(const iso::method::ImageBlock&,
                                                                        const iso::method::OrientationConfig&,
                                                                        const iso::solve::SolverOptions&);
iso::core::Result<iso::method::OrientationResult> orient_lm_schur_sparse(const iso::method::ImageBlock&,
                                                                         const iso::method::OrientationConfig&,
                                                                         const iso::solve::SolverOptions&);
iso::core::Result<iso::method::OrientationResult> orient_gn_schur_dense(const iso::method::ImageBlock&,
                                                                        const iso::method::OrientationConfig&,
                                                                        const iso::solve::SolverOptions&);

}  // namespace iso_examples
