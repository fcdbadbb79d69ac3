#pragma once
/// \file
/// Spatial distance between two object points (a scale bar, a taped or EDM distance of a
/// close-range network): residual (1, m) = |X_b - X_a| - s_observed. It gives a free or minimally
/// constrained photogrammetric network its scale (the 7th datum parameter; AICON's scale bars).
/// Blocks: X_a (3, m), X_b (3, m), any frame (the distance is frame independent for the
/// similarity frames of this library). Domain: X_a != X_b (else the residual is not evaluable;
/// why_not_evaluable names both points).

#include <cmath>
#include <tuple>

#include "iso/core/parameter_block.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::observation {

struct Distance {
  static constexpr int kNumResiduals = 1;
  using Blocks = std::tuple<core::Block<3>, core::Block<3>>;

  double observed_m = 0.0;  ///< measured distance s (m), > 0

  template <class T>
  bool operator()(const T* x_a, const T* x_b, T* r) const {
    using std::sqrt;
    const T dx = x_b[0] - x_a[0], dy = x_b[1] - x_a[1], dz = x_b[2] - x_a[2];
    const T d2 = dx * dx + dy * dy + dz * dz;
    if (!(core::value_of(d2) > 0)) return false;
    r[0] = sqrt(d2) - T(observed_m);
    return true;
  }

  /// Analytic Jacobians (1x3 each): d/dX_b = u, d/dX_a = -u with the unit vector u = (X_b - X_a)/|X_b - X_a|.
  bool evaluate(const double* x_a, const double* x_b, double* r, double* j_a, double* j_b) const {
    const double d[3] = {x_b[0] - x_a[0], x_b[1] - x_a[1], x_b[2] - x_a[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(len > 0)) return false;
    r[0] = len - observed_m;
    for (int k = 0; k < 3; ++k) {
      if (j_a != nullptr) j_a[k] = -d[k] / len;
      if (j_b != nullptr) j_b[k] = d[k] / len;
    }
    return true;
  }

  /// out_of_domain for coincident points (|X_b - X_a| = 0, or its square underflowing), naming
  /// both points; ok otherwise (solve/observation.hpp). Cold.
  [[gnu::cold]] core::Status why_not_evaluable(const double* const* parameters) const {
    const double *x_a = parameters[0], *x_b = parameters[1];
    const double d[3] = {x_b[0] - x_a[0], x_b[1] - x_a[1], x_b[2] - x_a[2]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (d2 > 0) return {};
    auto point = [](const double* x) {
      return "(" + core::to_text(x[0]) + ", " + core::to_text(x[1]) + ", " + core::to_text(x[2]) + ")";
    };
    return core::Status::out_of_domain(
        "Distance: coincident points, |X_b - X_a|^2 = " + core::to_text(d2) + " (valid: > 0; X_a = " + point(x_a) +
        " m, X_b = " + point(x_b) + " m, difference (" + core::to_text(d[0]) + ", " + core::to_text(d[1]) + ", " +
        core::to_text(d[2]) + ") m)");
  }
};

}  // namespace iso::observation
