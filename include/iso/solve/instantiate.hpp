#pragma once
/// \file
/// Explicit instantiation of the adjustment engine: include this header in exactly ONE translation
/// unit of a program, and compile every translation unit of that program with the macro
/// `ISO_SOLVE_EXTERN_TEMPLATES` defined. The other translation units then see
/// `extern template` declarations of the engine (the iteration loop, linearisation, Schur
/// elimination, reduced-system factorisations, covariance, statistics, data snooping, datum) and skip
/// compiling it: a TU that calls `solve()` or `covariance()` compiles in seconds instead of minutes
/// (measured in docs/engineering.md). Without the macro nothing changes: every TU instantiates what
/// it calls, as header-only code does.
///
/// The engine is not templated on the backend (`GaussNewton<L>` and `LevenbergMarquardt<L>` pass the
/// policy at run time), so one instantiation serves every backend and problem.
///
/// CMake: iso's build offers this as the static library `iso_solve_instances` (tests, examples and
/// benchmarks link it); an integrator's equivalent is
/// \code
///   // iso_instances.cpp, compiled once:
///   #include <iso/solve/instantiate.hpp>
///   // everywhere: target_compile_definitions(app PRIVATE ISO_SOLVE_EXTERN_TEMPLATES)
/// \endcode

#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/solve/covariance.hpp"
#include "iso/solve/data_snooping.hpp"
#include "iso/solve/datum.hpp"
#include "iso/solve/detail/minimizer.hpp"
#include "iso/solve/problem.hpp"
#include "iso/solve/statistics.hpp"

namespace iso::solve {

template struct detail::MinimizerT<void>;
template core::Result<Covariance> covariance<void>(const Problem&, const std::vector<const double*>&,
                                                   const CovarianceOptions&);
template core::Result<std::vector<Eigen::MatrixXd>> marginal_covariances<void>(const Problem&,
                                                                              const std::vector<const double*>&,
                                                                              const CovarianceOptions&);
template core::Result<Covariances> covariances<void>(const Problem&, const std::vector<const double*>&,
                                                     const std::vector<const double*>&, const CovarianceOptions&);
template core::Result<Statistics> statistics<void>(const Problem&, const StatisticsOptions&);
template core::Result<Stochastic> stochastic<void>(const Problem&, const std::vector<const double*>&,
                                                   const std::vector<const double*>&, const StochasticOptions&);
template double detail::excluded_w<void>(const Problem&, ResidualId, double);
template core::Result<Eigen::MatrixXd> similarity_null_space<void>(const std::vector<Eigen::Vector3d>&, DatumDefect);
template core::Result<Eigen::MatrixXd> s_transform<void>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                         const Eigen::VectorXd&);
template core::Result<SimilarityTransform> fit_to_datum<void>(const std::vector<Eigen::Vector3d>&,
                                                              const std::vector<Eigen::Vector3d>&, DatumDefect,
                                                              const std::vector<bool>&);

}  // namespace iso::solve
