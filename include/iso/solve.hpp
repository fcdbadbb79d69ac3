#pragma once
/// \file
/// Module `solve`: the adjustment engine (thesis §4.10, §4.11.2). It sees parameter blocks and
/// residual blocks only; it knows nothing of cameras.
///
/// - `Problem` (problem.hpp): user-owned parameter arrays with a manifold (`core::Block<Size, Kind>`:
///   Euclidean, SO(3) angle-axis with right perturbation, unit quaternion, SE(3) angle-axis +
///   translation), whole blocks constant or a subset of tangent coordinates fixed; residual blocks
///   from observation types (observation.hpp: kNumResiduals, `Blocks` tuple of descriptors, templated
///   `operator()`, optional analytic `evaluate`; without it solve differentiates the functor with
///   its own forward-mode dual number); stochastic model by the `Whitened<O>` decorator (sigma,
///   sigmas, full covariance, eq 4.10.6; sigmas whose whitening would overflow or whose weight
///   would underflow are rejected); robust losses (`Loss`: Huber, Cauchy, soft-L1, Tukey).
/// - Why not evaluable (observation.hpp, problem.hpp): an observation type may explain why it is
///   not evaluable (`why_not_evaluable`, off the hot path); `Problem::explain(id)` names the
///   residual, its type, the cause and its parameter values. A solve that fails on an evaluation
///   reports the residual in `Summary::failed_residual` (the smallest failing id, independent of
///   the thread count) and its explanation in the message; covariance, statistics and
///   `datum_report` (`DatumReport::failed_residual`) do the same.
/// - Backends, chosen at compile time (solve.hpp): `solve(problem, GaussNewton<L>{options})`,
///   `solve(problem, LevenbergMarquardt<L>{options})`, and `iso::ceres::Backend` (module ceres).
///   Linear policies L (linear.hpp): `linear::DenseLdlt`, `linear::SparseCholesky`,
///   `linear::SchurDense`, `linear::SchurSparse`, `linear::SchurPcg` (Schur complement on the
///   eliminated "point" blocks; reduced system dense, sparse or PCG with Schur-Jacobi).
///   `Summary` carries the status, the termination criterion and the per-iteration log (cost,
///   step norm, damping, times); nothing is printed. `SolverOptions::num_threads` parallelises over
///   residual blocks and eliminated blocks with a static partition: results are bit-identical for a
///   fixed thread count.
/// - Stochastic output (covariance.hpp, statistics.hpp, data_snooping.hpp): sigma0 (eq 4.10.8),
///   Qxx of requested blocks through the Schur complement (eq 4.10.11), sigmas (4.10.10),
///   correlations, Qvv diagonal and redundancy numbers (4.10.12), normalised residuals (4.10.14),
///   Baarda data snooping (4.10.15); rank defects are reported as kRankDeficient naming the
///   missing datum.
/// - Free networks (datum.hpp): the datum of inner constraints on chosen datum points by Baarda's
///   S-transformation of the cofactors of any minimal datum, and the similarity fit of the
///   coordinates onto their approximations (the free-network result of AICON-like reports).
/// - Memory (memory.hpp): the large buffers live on huge pages; freed ones are kept in a bounded
///   process-wide cache (default 512 MiB, `set_buffer_cache_limit`, `release_buffer_cache`).
/// - Dense kernels: the dense reduced system's Cholesky factorisation and inverse, and the BAL-type
///   camera-pair Schur updates, use AVX2+FMA kernels chosen at run time when the CPU has them
///   (x86-64, GCC/Clang), else Eigen's products; results differ between the two in rounding only.
/// - Compile time (instantiate.hpp): the engine is one set of templates on an unused parameter;
///   a program may compile it once (one TU includes iso/solve/instantiate.hpp, all TUs define
///   ISO_SOLVE_EXTERN_TEMPLATES) instead of in every TU that calls solve() or covariance().
///
/// Example:
/// \code
///   #include <iso/solve.hpp>
///   struct Distance {                          // observed distance between two 2D points
///     static constexpr int kNumResiduals = 1;
///     using Blocks = std::tuple<iso::core::Block<2>, iso::core::Block<2>>;
///     double d;
///     template <class T> bool operator()(const T* a, const T* b, T* r) const {
///       using std::sqrt;
///       r[0] = sqrt((a[0]-b[0])*(a[0]-b[0]) + (a[1]-b[1])*(a[1]-b[1])) - T(d);
///       return true;
///     }
///   };
///   iso::solve::Problem problem;
///   auto obs = iso::solve::Whitened<Distance>::from_sigma(Distance{10.0}, 0.001);   // sigma 1 mm
///   problem.add_residual_block(*obs, p1, p2);
///   problem.set_constant(p1).ignore();
///   auto summary = iso::solve::solve(problem, iso::solve::GaussNewton<iso::solve::linear::DenseLdlt>{});
/// \endcode

#include "iso/solve/covariance.hpp"
#include "iso/solve/data_snooping.hpp"
#include "iso/solve/datum.hpp"
#include "iso/solve/gauss_newton.hpp"
#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/linear.hpp"
#include "iso/solve/loss.hpp"
#include "iso/solve/memory.hpp"
#include "iso/solve/manifold.hpp"
#include "iso/solve/observation.hpp"
#include "iso/solve/options.hpp"
#include "iso/solve/problem.hpp"
#include "iso/solve/solve.hpp"
#include "iso/solve/statistics.hpp"
#include "iso/solve/whitened.hpp"
