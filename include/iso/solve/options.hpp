#pragma once
/// \file
/// Options, per-iteration log and summary shared by the iso backends (Gauss-Newton, LM) and the
/// Ceres backend. Costs are F = ½ Σ rho(|W r|²) (= ½ vᵀ P v without robust loss, eq 4.10.1).
///
/// Convergence (§4.10): the iteration stops when any of these holds
/// - maximal correction: max_i |δx_i| <= parameter_tolerance (|x| + parameter_tolerance)
///   ("the maximal correction |δx| of eq 4.10.3 is smaller than the criterion"),
/// - relative cost decrease: |ΔF| / F <= function_tolerance,
/// - gradient: max_i |g_i| <= gradient_tolerance (g = Jᵀ W r in the tangent space),
/// or stops without convergence at max_iterations (kNoConvergence).

#include <functional>
#include <string>
#include <vector>

#include "iso/core/status.hpp"

namespace iso::solve {

/// One line of the iteration log (iteration 0 is the initial state).
struct IterationLog {
  int iteration = 0;
  double cost = 0.0;            ///< after the iteration (the accepted state)
  double cost_change = 0.0;     ///< old - new of the candidate step (negative: rejected)
  double gradient_max_norm = 0.0;
  double step_norm = 0.0;       ///< |δx| (2-norm, tangent space)
  double max_correction = 0.0;  ///< max |δx_i|
  double damping = 0.0;         ///< LM: 1 / radius; GN: step length factor
  double relative_decrease = 0.0;
  int linear_iterations = 0;    ///< PCG iterations (1 for direct solvers)
  bool step_accepted = true;
  double seconds = 0.0;         ///< wall time of this iteration
  double seconds_total = 0.0;   ///< since the start of solve()
};

struct SolverOptions {
  int max_iterations = 50;            ///< steps (accepted or rejected), as Ceres' max_num_iterations
  double function_tolerance = 1e-6;   ///< relative cost decrease
  double gradient_tolerance = 1e-10;  ///< max-norm of the gradient
  double parameter_tolerance = 1e-8;  ///< relative maximal correction
  int num_threads = 1;                ///< threads over residual blocks / eliminated blocks (>= 1)
  /// LM: scale columns by 1/(1 + |J_col|), the scale set at the first linearisation and kept (as Ceres)
  bool jacobi_scaling = true;
  // Levenberg-Marquardt (trust region, Ceres' strategy): (JᵀJ + diag(JᵀJ)/radius) δx = -g
  double initial_trust_region_radius = 1e4;
  double max_trust_region_radius = 1e16;
  double min_trust_region_radius = 1e-32;
  double min_lm_diagonal = 1e-6;
  double max_lm_diagonal = 1e32;
  double min_relative_decrease = 1e-3;  ///< accept a step when actual/predicted decrease > this
  // Gauss-Newton: step halving when the cost increases
  int max_step_halvings = 8;
  // PCG (linear::SchurPcg)
  int pcg_max_iterations = 500;
  double pcg_relative_tolerance = 1e-9;
  /// Check the rank of the normal equations before iterating (Gauss-Newton only; LM is damped):
  /// a rank defect returns kRankDeficient naming the missing datum.
  bool check_datum = true;
  /// Called after every iteration with its log line (iteration 0 = the initial state), e.g. for a
  /// progress line on stderr. The iso backends call it; the Ceres backend fills the log afterwards.
  std::function<void(const IterationLog&)> iteration_callback;
};

enum class Termination { kConvergence, kNoConvergence, kFailure };

struct Summary {
  core::Status status;  ///< ok, kNotConverged (iteration limit), kRankDeficient, kNumericalFailure, ...
  Termination termination = Termination::kFailure;
  std::string message;  ///< which criterion stopped the iteration
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;   ///< steps taken (accepted + rejected)
  int successful_iterations = 0;
  double seconds_total = 0.0;
  double seconds_linearize = 0.0;  ///< residual + Jacobian evaluation
  double seconds_linear_solver = 0.0;  ///< normal equations (Schur complement, factorisation, back-substitution)
  int num_parameters = 0;   ///< tangent size of the variable blocks (n - fixed coordinates)
  int num_residuals = 0;    ///< active scalar residuals
  /// The residual block (ResidualId) whose evaluation ended the solve, -1 when none: not evaluable
  /// or not finite at the initial values, after an accepted step or at the kept values (the
  /// smallest such id, the same for every thread count; an overflowing cost: the largest term), or
  /// at every candidate of the last step (Gauss-Newton: the step and all its halvings; LM: the
  /// trust region collapsed). `message` then explains it (Problem::explain): the observation type,
  /// the cause with its value, the parameter values. The iso backends fill it; Ceres leaves -1.
  int failed_residual = -1;
  std::vector<IterationLog> log;
  /// Usable result: converged or iteration limit (not a failure).
  bool usable() const noexcept { return termination != Termination::kFailure; }
};

}  // namespace iso::solve
