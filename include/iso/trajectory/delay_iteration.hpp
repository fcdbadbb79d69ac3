#pragma once
/// \file
/// The iterative re-interpolation of the navigation states at t_mark + dt (thesis §7.5, Fig. 7.23):
/// interpolate at the current dt, run an adjustment that estimates a correction of dt, re-interpolate
/// at the corrected dt, and repeat until the correction is below a tolerance.

#include <cmath>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/trajectory/trajectory.hpp"

namespace iso::trajectory {

struct DelayIterationOptions {
  double initial_delay_s = 0.0;
  double tolerance_s = 1e-5;  ///< stop when |correction| < tolerance (10 us)
  int max_iterations = 10;
  double max_abs_delay_s = 1.0;  ///< a larger estimate is reported as divergence
};

struct DelayIterationResult {
  double delay_s = 0.0;                ///< final dt = t_exposure - t_mark
  int iterations = 0;
  bool converged = false;
  std::vector<double> delay_history_s;  ///< dt after each pass (first entry: the initial value)
};

/// Runs the loop. `estimate_correction(states, delay_s)` receives the states interpolated at
/// t_mark + delay_s and returns `Result<double>`: the correction d(dt) estimated by the adjustment
/// (new dt = dt + correction). Its errors are passed through with the pass number.
template <class Estimator>
core::Result<DelayIterationResult> iterate_delay(const Trajectory& trajectory, const std::vector<double>& t_mark,
                                                 Estimator&& estimate_correction,
                                                 const DelayIterationOptions& options = {}) {
  if (!(options.tolerance_s > 0) || options.max_iterations < 1)
    return core::Status::invalid_argument("delay iteration: tolerance must be > 0 and max_iterations >= 1");
  DelayIterationResult r;
  r.delay_s = options.initial_delay_s;
  r.delay_history_s.push_back(r.delay_s);
  for (int it = 1; it <= options.max_iterations; ++it) {
    auto states = trajectory.at_events(t_mark, r.delay_s);
    if (!states.ok()) {
      auto st = states.status();
      st.with_context("delay iteration pass " + core::to_text(it) + " (dt = " + core::to_text(r.delay_s) + " s)");
      return st;
    }
    core::Result<double> corr = estimate_correction(*states, r.delay_s);
    if (!corr.ok()) {
      auto st = corr.status();
      st.with_context("delay iteration pass " + core::to_text(it));
      return st;
    }
    if (!std::isfinite(*corr))
      return core::Status::numerical_failure("delay iteration pass " + core::to_text(it) + ": correction is not finite");
    r.delay_s += *corr;
    r.iterations = it;
    r.delay_history_s.push_back(r.delay_s);
    if (std::abs(r.delay_s) > options.max_abs_delay_s)
      return core::Status::numerical_failure("delay iteration diverged: |dt| = " + core::to_text(std::abs(r.delay_s)) +
                                             " s > " + core::to_text(options.max_abs_delay_s) + " s");
    if (std::abs(*corr) < options.tolerance_s) {
      r.converged = true;
      break;
    }
  }
  return r;
}

}  // namespace iso::trajectory
