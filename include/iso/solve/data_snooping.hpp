#pragma once
/// \file
/// Baarda's data snooping (thesis eq 4.10.15): after an adjustment, the normalised residuals
/// w_i = v_i / σ_v,i (eq 4.10.14) are tested against a critical value c; an observation with
/// |w_i| > c is a blunder candidate.
/// - Iterative (default, the thesis' procedure): one rejection per cycle, the residual block with
///   the largest |w_i| above c is deactivated, the problem re-adjusted, repeated until no |w_i| > c.
/// - Multiple rejection (`multiple_rejection = true`): every residual block with |w_i| > c is
///   rejected in the same cycle, greedily from the largest |w|, skipping blocks that share a
///   parameter block with one already rejected in this cycle (a large blunder inflates the w of
///   its neighbours: smearing). Fewer adjustments for many blunders; additionally
///   with `readmit = true` (default) every rejected block is re-tested at the end as an excluded
///   observation, w = v / sqrt(Q_ll + A Q_xx Aᵀ) (the same statistic as the w-test with it
///   included), and re-admitted when |w| <= c; then the problem is adjusted once more.
/// Critical values: c = 3.0 (≈ 99.7 %, the thesis' choice), c = 3.29 (99.9 %, two-sided normal).
/// `a_posteriori = false` uses the a-priori s0 = 1 (Baarda's w-test, needs a correct stochastic
/// model); `true` uses ŝ0 (eq 4.10.8), as in the thesis (Pope's τ-test flavour).
/// A residual block of several components is rejected as a whole (e.g. both image coordinates).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <limits>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/solve/covariance.hpp"
#include "iso/solve/manifold.hpp"
#include "iso/solve/options.hpp"
#include "iso/solve/problem.hpp"
#include "iso/solve/solve.hpp"
#include "iso/solve/statistics.hpp"

namespace iso::solve {

namespace detail {
/// Largest normalised residual of an excluded residual block r: v / (s0 sqrt(I + A Q_xx Aᵀ)).
template <class Lazy = void>
double excluded_w(const Problem& problem, ResidualId r, double s0) {
  const auto& rb = problem.residual_block(r);
  std::vector<const double*> blocks;
  std::vector<std::vector<double>> amb(static_cast<std::size_t>(rb.num_blocks));
  std::vector<double*> ptr;
  for (int k = 0; k < rb.num_blocks; ++k) {
    const auto& pb = problem.parameter_block(problem.block_ids()[static_cast<std::size_t>(rb.first_block + k)]);
    blocks.push_back(pb.data);
    amb[static_cast<std::size_t>(k)].resize(static_cast<std::size_t>(rb.num_residuals * pb.info.size));
    ptr.push_back(amb[static_cast<std::size_t>(k)].data());
  }
  std::vector<double> v(static_cast<std::size_t>(rb.num_residuals));
  if (!problem.evaluate_residual_block(r, v.data(), ptr.data())) return std::numeric_limits<double>::infinity();
  auto cov = covariance<Lazy>(problem, blocks);
  if (!cov.ok()) return std::numeric_limits<double>::infinity();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rb.num_residuals, cov->q.rows());
  for (int k = 0; k < rb.num_blocks; ++k) {
    const auto& pb = problem.parameter_block(problem.block_ids()[static_cast<std::size_t>(rb.first_block + k)]);
    std::vector<double> P(static_cast<std::size_t>(pb.info.size * pb.info.tangent_size));
    manifold_plus_jacobian(pb.info, pb.data, P.data());
    Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Ja(ptr[static_cast<std::size_t>(k)], rb.num_residuals, pb.info.size);
    Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Pm(P.data(), pb.info.size, pb.info.tangent_size);
    A.middleCols(cov->offsets[static_cast<std::size_t>(k)], pb.info.tangent_size) = Ja * Pm;
  }
  const Eigen::MatrixXd C = Eigen::MatrixXd::Identity(rb.num_residuals, rb.num_residuals) + A * cov->q * A.transpose();
  double w = 0;
  for (int i = 0; i < rb.num_residuals; ++i) {
    const double wi = v[static_cast<std::size_t>(i)] / (s0 * std::sqrt(C(i, i)));
    if (std::abs(wi) > std::abs(w)) w = wi;
  }
  return w;
}
}  // namespace detail

struct SnoopingOptions {
  double critical_value = 3.29;
  bool a_posteriori = true;
  bool multiple_rejection = false;
  int max_rejections = 1000;
  bool readmit = true;  ///< multiple-rejection mode: re-test and re-admit rejected blocks at the end
  StatisticsOptions statistics;
};

struct Rejection {
  ResidualId residual = 0;
  int component = 0;  ///< the component with the largest |w|
  double w = 0;       ///< normalised residual when rejected
  int cycle = 0;      ///< 1-based adjustment cycle
};

struct SnoopingResult {
  std::vector<Rejection> rejected;
  std::vector<Rejection> readmitted;  ///< multiple-rejection mode: re-admitted (w when re-tested)
  Summary last_summary;   ///< of the final adjustment
  Statistics statistics;  ///< of the final adjustment
  int cycles = 0;
};

/// Adjust, test, reject, re-adjust (the problem's residual blocks are deactivated in place).
template <class Backend>
core::Result<SnoopingResult> data_snooping(Problem& problem, const Backend& backend, const SnoopingOptions& options = {}) {
  SnoopingResult out;
  for (int cycle = 1;; ++cycle) {
    out.last_summary = solve(problem, backend);
    if (!out.last_summary.usable()) {
      core::Status s = out.last_summary.status;
      return s.with_context("data_snooping cycle " + core::to_text(cycle));
    }
    auto stats = statistics(problem, options.statistics);
    if (!stats.ok()) {
      core::Status s = stats.status();
      return s.with_context("data_snooping cycle " + core::to_text(cycle));
    }
    out.statistics = std::move(*stats);
    out.cycles = cycle;
    // per residual block: max |w|
    std::vector<Rejection> cand;
    int last = -1;
    for (const auto& r : out.statistics.residuals) {
      const double w = options.a_posteriori ? r.w_a_posteriori : r.w_a_priori;
      if (!(std::abs(w) > options.critical_value)) continue;
      if (r.residual == last && !cand.empty()) {
        if (std::abs(w) > std::abs(cand.back().w)) {
          cand.back().w = w;
          cand.back().component = r.component;
        }
        continue;
      }
      cand.push_back({r.residual, r.component, w, cycle});
      last = r.residual;
    }
    if (cand.empty()) {
      if (!options.multiple_rejection || !options.readmit || out.rejected.empty() || !out.readmitted.empty()) return out;
      // re-test every rejected block as an excluded observation
      std::vector<Rejection> keep;
      for (const auto& rj : out.rejected) {
        const double w = detail::excluded_w(problem, rj.residual, options.a_posteriori ? out.statistics.sigma0 : 1.0);
        if (std::abs(w) <= options.critical_value) {
          problem.set_residual_active(rj.residual, true).ignore();
          out.readmitted.push_back({rj.residual, rj.component, w, cycle});
        } else {
          keep.push_back(rj);
        }
      }
      if (out.readmitted.empty()) return out;
      out.rejected = keep;
      continue;
    }
    std::sort(cand.begin(), cand.end(), [](const Rejection& a, const Rejection& b) { return std::abs(a.w) > std::abs(b.w); });
    if (!options.multiple_rejection) {
      cand.resize(1);
    } else {
      // greedy: the largest |w| first; a candidate sharing a parameter block with an already
      // rejected one waits for the next cycle (its w may be smeared by that blunder)
      std::vector<char> touched(static_cast<std::size_t>(problem.num_parameter_blocks()), 0);
      std::vector<Rejection> keep;
      for (const auto& c : cand) {
        const auto& rb = problem.residual_block(c.residual);
        bool free = true;
        for (int k = 0; k < rb.num_blocks; ++k) {
          const int b = problem.block_ids()[static_cast<std::size_t>(rb.first_block + k)];
          const auto& pb = problem.parameter_block(b);
          if (!pb.constant && touched[static_cast<std::size_t>(b)]) free = false;
        }
        if (!free) continue;
        for (int k = 0; k < rb.num_blocks; ++k) touched[static_cast<std::size_t>(problem.block_ids()[static_cast<std::size_t>(rb.first_block + k)])] = 1;
        keep.push_back(c);
      }
      cand = keep;
    }
    for (const auto& c : cand) {
      if (static_cast<int>(out.rejected.size()) >= options.max_rejections)
        return core::Status::not_converged("data_snooping: more than " + core::to_text(options.max_rejections) +
                                           " rejections; the stochastic model or the data are inconsistent");
      problem.set_residual_active(c.residual, false).ignore();
      out.rejected.push_back(c);
    }
  }
}

#ifdef ISO_SOLVE_EXTERN_TEMPLATES
// Compiled once in the TU that includes iso/solve/instantiate.hpp.
namespace detail {
extern template double excluded_w<void>(const Problem&, ResidualId, double);
}  // namespace detail
#endif

}  // namespace iso::solve
