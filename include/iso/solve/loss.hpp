#pragma once
/// \file
/// Robust loss functions rho(s) of the squared (whitened) residual norm s = |r|², as in Ceres: the
/// cost of a residual block is ½ rho(s). Scale a > 0 is in whitened units (sigma = 1), so a = 3 means
/// "down-weight beyond 3 sigma".
/// - none:    rho = s
/// - Huber:   rho = s for s <= a², 2 a sqrt(s) - a² otherwise
/// - Cauchy:  rho = a² log(1 + s/a²)
/// - soft-L1: rho = 2 a² (sqrt(1 + s/a²) - 1)
/// - Tukey:   rho = a²/3 (1 - (1 - s/a²)³) for s <= a², a²/3 otherwise (redescending)
/// The solver applies Triggs' correction (Triggs et al. 2000, sec. 4.3), as Ceres does, so the
/// Gauss-Newton model uses rho', rho''.

#include <cmath>

namespace iso::solve {

/// Kind of robust loss.
enum class LossKind { kNone, kHuber, kCauchy, kSoftL1, kTukey };

/// A robust loss: kind and scale a (whitened units, > 0).
struct Loss {
  LossKind kind = LossKind::kNone;
  double scale = 1.0;

  static Loss none() { return {}; }
  static Loss huber(double a) { return {LossKind::kHuber, a}; }
  static Loss cauchy(double a) { return {LossKind::kCauchy, a}; }
  static Loss soft_l1(double a) { return {LossKind::kSoftL1, a}; }
  static Loss tukey(double a) { return {LossKind::kTukey, a}; }

  /// rho[0] = rho(s), rho[1] = rho'(s), rho[2] = rho''(s), for s >= 0.
  void evaluate(double s, double rho[3]) const {
    const double b = scale * scale;
    switch (kind) {
      case LossKind::kHuber:
        if (s > b) {
          const double r = std::sqrt(s);
          rho[0] = 2.0 * scale * r - b;
          rho[1] = scale / r;
          rho[2] = -rho[1] / (2.0 * s);
        } else {
          rho[0] = s;
          rho[1] = 1.0;
          rho[2] = 0.0;
        }
        return;
      case LossKind::kCauchy: {
        const double sum = 1.0 + s / b, inv = 1.0 / sum;
        rho[0] = b * std::log(sum);
        rho[1] = inv;
        rho[2] = -inv * inv / b;
        return;
      }
      case LossKind::kSoftL1: {
        const double sum = 1.0 + s / b, tmp = std::sqrt(sum);
        rho[0] = 2.0 * b * (tmp - 1.0);
        rho[1] = 1.0 / tmp;
        rho[2] = -0.5 / (b * sum * tmp);
        return;
      }
      case LossKind::kTukey:
        if (s <= b) {
          const double v = 1.0 - s / b;
          rho[0] = b / 3.0 * (1.0 - v * v * v);
          rho[1] = v * v;
          rho[2] = -2.0 * v / b;
        } else {
          rho[0] = b / 3.0;
          rho[1] = 0.0;
          rho[2] = 0.0;
        }
        return;
      case LossKind::kNone:
      default:
        rho[0] = s;
        rho[1] = 1.0;
        rho[2] = 0.0;
        return;
    }
  }
};

}  // namespace iso::solve
