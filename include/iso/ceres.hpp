#pragma once
/// \file
/// Module `ceres` (optional, target `iso::ceres`, present when Ceres is found): the Ceres Solver
/// backend. It builds the same problems as iso's own solvers from the same observation types
/// (autodiff from their templated functors, manifolds from their block descriptors).
///
/// Inside namespace iso, `ceres` names this module: Ceres itself is always spelled `::ceres`.
///
/// - `Backend<Obs...>` (backend.hpp): `iso::solve::solve(problem, iso::ceres::Backend<Obs>{options})`
///   returns the same `solve::Summary` (with the per-iteration log) as the iso backends.
///   Observation types listed in `Obs...` are differentiated by `::ceres::AutoDiffCostFunction`
///   from their templated `operator()`; others use their analytic `evaluate`.
/// - `Manifold` (manifold.hpp): the iso manifolds (SO(3) right perturbation, quaternion, SE(3),
///   fixed subsets) as `::ceres::Manifold`.
/// - `covariance<Obs...>(problem, blocks)` (covariance.hpp): Q_xx via `::ceres::Covariance`.
/// - `Jet<N>` (jet.hpp): the dual number used to instantiate iso kernels.
///
/// Example:
/// \code
///   iso::ceres::Options o;
///   o.solver.max_iterations = 20;
///   o.linear_solver = ::ceres::DENSE_SCHUR;
///   auto summary = iso::solve::solve(problem, iso::ceres::Backend<BalReprojection>{o});
/// \endcode

#include "iso/ceres/backend.hpp"
#include "iso/ceres/covariance.hpp"
#include "iso/ceres/jet.hpp"
#include "iso/ceres/manifold.hpp"
