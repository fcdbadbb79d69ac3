#pragma once
/// \file
/// `iso::ceres::Backend<Obs...>`: adjusts an `iso::solve::Problem` with Ceres Solver.
/// The Ceres problem is built from the same observation types: residual blocks whose type is in
/// `Obs...` get a `::ceres::AutoDiffCostFunction` over the observation's templated `operator()`
/// (Ceres' Jets); the others a cost function calling the observation's analytic `evaluate` (or
/// solve's forward-mode dual fallback). Manifolds come from the block descriptors
/// (`iso::ceres::Manifold`, with fixed subsets), constant blocks are constant, losses map to
/// Ceres' Huber / Cauchy / SoftLOne / Tukey losses (identical definitions).
/// \code
///   iso::ceres::Options o;  o.solver.max_iterations = 20;  o.linear_solver = ::ceres::DENSE_SCHUR;
///   auto summary = iso::solve::solve(problem, iso::ceres::Backend<MyObservation>{o});
///   auto summary2 = iso::solve::solve(problem, iso::ceres::Backend{o});   // no autodiff types
/// \endcode

#include <ceres/autodiff_cost_function.h>
#include <ceres/ceres.h>

#include <memory>
#include <string>
#include <tuple>
#include <typeinfo>
#include <vector>

#include "iso/solve/options.hpp"
#include "iso/solve/problem.hpp"
#include "iso/ceres/manifold.hpp"

namespace iso::ceres {

struct Options {
  solve::SolverOptions solver;  ///< iterations, tolerances, threads, trust region, Jacobi scaling
  ::ceres::LinearSolverType linear_solver = ::ceres::DENSE_SCHUR;
  ::ceres::PreconditionerType preconditioner = ::ceres::SCHUR_JACOBI;
  ::ceres::MinimizerType minimizer = ::ceres::TRUST_REGION;
  ::ceres::TrustRegionStrategyType strategy = ::ceres::LEVENBERG_MARQUARDT;
};

namespace detail {

/// Cost function over solve's type-erased evaluation (analytic or dual-number Jacobians).
class GroupCost final : public ::ceres::CostFunction {
 public:
  GroupCost(const solve::Problem& p, solve::ResidualId r) : p_(p), r_(r) {
    const auto& rb = p.residual_block(r);
    set_num_residuals(rb.num_residuals);
    for (int k = 0; k < rb.num_blocks; ++k)
      mutable_parameter_block_sizes()->push_back(
          p.parameter_block(p.block_ids()[static_cast<std::size_t>(rb.first_block + k)]).info.size);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const auto& rb = p_.residual_block(r_);
    return p_.group(rb.group).evaluate(rb.index, parameters, residuals, jacobians);
  }

 private:
  const solve::Problem& p_;
  solve::ResidualId r_;
};

template <class O, class Tuple>
struct AutoDiffOf;
template <class O, class... B>
struct AutoDiffOf<O, std::tuple<B...>> {
  using type = ::ceres::AutoDiffCostFunction<O, O::kNumResiduals, B::kSize...>;
};

template <class... Obs>
::ceres::CostFunction* make_cost(const solve::Problem& p, solve::ResidualId r) {
  const auto& rb = p.residual_block(r);
  const auto& g = p.group(rb.group);
  ::ceres::CostFunction* out = nullptr;
  (void)((g.observation_type() == typeid(Obs)
              ? (out = new typename AutoDiffOf<Obs, typename Obs::Blocks>::type(
                     new Obs(*static_cast<const Obs*>(g.observation(rb.index)))),
                 true)
              : false) ||
         ...);
  if (out == nullptr) out = new GroupCost(p, r);
  return out;
}

inline ::ceres::LossFunction* make_loss(const solve::Loss& l) {
  switch (l.kind) {
    case solve::LossKind::kHuber: return new ::ceres::HuberLoss(l.scale);
    case solve::LossKind::kCauchy: return new ::ceres::CauchyLoss(l.scale);
    case solve::LossKind::kSoftL1: return new ::ceres::SoftLOneLoss(l.scale);
    case solve::LossKind::kTukey: return new ::ceres::TukeyLoss(l.scale);
    case solve::LossKind::kNone:
    default: return nullptr;
  }
}

}  // namespace detail

/// Build the Ceres problem of `problem` into `out` (which must outlive nothing of `problem`:
/// analytic cost functions keep a reference to `problem`).
template <class... Obs>
void build_ceres_problem(const solve::Problem& problem, ::ceres::Problem& out) {
  const auto& blocks = problem.parameter_blocks();
  std::vector<char> used(blocks.size(), 0);
  for (int r = 0; r < problem.num_residual_blocks(); ++r) {
    const auto& rb = problem.residual_block(r);
    if (!rb.active) continue;
    std::vector<double*> ptrs;
    for (int k = 0; k < rb.num_blocks; ++k) {
      const int b = problem.block_ids()[static_cast<std::size_t>(rb.first_block + k)];
      ptrs.push_back(blocks[static_cast<std::size_t>(b)].data);
      if (!used[static_cast<std::size_t>(b)]) {
        used[static_cast<std::size_t>(b)] = 1;
        const auto& pb = blocks[static_cast<std::size_t>(b)];
        const bool euclid_free = pb.info.kind == core::ManifoldKind::kEuclidean && pb.fixed.empty();
        if (euclid_free || static_cast<int>(pb.fixed.size()) == pb.info.tangent_size)
          out.AddParameterBlock(pb.data, pb.info.size);
        else
          out.AddParameterBlock(pb.data, pb.info.size, new Manifold(pb.info, pb.fixed));
        if (pb.constant || static_cast<int>(pb.fixed.size()) == pb.info.tangent_size) out.SetParameterBlockConstant(pb.data);
      }
    }
    out.AddResidualBlock(detail::make_cost<Obs...>(problem, r), detail::make_loss(rb.loss), ptrs);
  }
}

template <class... Obs>
class Backend {
 public:
  Backend() = default;
  explicit Backend(Options options) : options_(std::move(options)) {}

  solve::Summary run(solve::Problem& problem) const {
    ::ceres::Problem cp;
    build_ceres_problem<Obs...>(problem, cp);
    ::ceres::Solver::Options so;
    const auto& o = options_.solver;
    so.minimizer_type = options_.minimizer;
    so.trust_region_strategy_type = options_.strategy;
    so.linear_solver_type = options_.linear_solver;
    so.preconditioner_type = options_.preconditioner;
    so.max_num_iterations = o.max_iterations;
    so.function_tolerance = o.function_tolerance;
    so.gradient_tolerance = o.gradient_tolerance;
    so.parameter_tolerance = o.parameter_tolerance;
    so.num_threads = o.num_threads;
    so.jacobi_scaling = o.jacobi_scaling;
    so.initial_trust_region_radius = o.initial_trust_region_radius;
    so.max_trust_region_radius = o.max_trust_region_radius;
    so.min_trust_region_radius = o.min_trust_region_radius;
    so.min_lm_diagonal = o.min_lm_diagonal;
    so.max_lm_diagonal = o.max_lm_diagonal;
    so.min_relative_decrease = o.min_relative_decrease;
    so.max_linear_solver_iterations = o.pcg_max_iterations;
    so.logging_type = ::ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    ::ceres::Solver::Summary cs;
    ::ceres::Solve(so, &cp, &cs);
    solve::Summary s;
    s.initial_cost = cs.initial_cost;
    s.final_cost = cs.final_cost;
    s.seconds_total = cs.total_time_in_seconds;
    s.seconds_linearize = cs.jacobian_evaluation_time_in_seconds + cs.residual_evaluation_time_in_seconds;
    s.seconds_linear_solver = cs.linear_solver_time_in_seconds;
    s.num_parameters = cs.num_effective_parameters;
    s.num_residuals = cs.num_residuals;
    s.successful_iterations = cs.num_successful_steps;
    s.iterations = cs.num_successful_steps + cs.num_unsuccessful_steps;
    for (const auto& it : cs.iterations) {
      solve::IterationLog l;
      l.iteration = it.iteration;
      l.cost = it.cost;
      l.cost_change = it.cost_change;
      l.gradient_max_norm = it.gradient_max_norm;
      l.step_norm = it.step_norm;
      l.damping = it.trust_region_radius > 0 ? 1.0 / it.trust_region_radius : 0.0;
      l.relative_decrease = it.relative_decrease;
      l.linear_iterations = it.linear_solver_iterations;
      l.step_accepted = it.step_is_successful;
      l.seconds = it.iteration_time_in_seconds;
      l.seconds_total = it.cumulative_time_in_seconds;
      s.log.push_back(l);
    }
    s.message = cs.message;
    switch (cs.termination_type) {
      case ::ceres::CONVERGENCE: s.termination = solve::Termination::kConvergence; break;
      case ::ceres::NO_CONVERGENCE:
        s.termination = solve::Termination::kNoConvergence;
        s.status = core::Status::not_converged(cs.message);
        break;
      default:
        s.termination = solve::Termination::kFailure;
        s.status = core::Status::numerical_failure("ceres: " + cs.message);
        break;
    }
    return s;
  }

  const Options& options() const noexcept { return options_; }

 private:
  Options options_;
};

Backend()->Backend<>;
Backend(Options)->Backend<>;

}  // namespace iso::ceres
