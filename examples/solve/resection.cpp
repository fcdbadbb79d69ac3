// Spatial resection of one image: estimated are the exterior orientation, rotation R_c^m as an
// SO(3) block (angle-axis, right perturbation) and projection centre X0 (3); fixed are the interior
// orientation (c = 16 mm, principal point at 0) and 6 ground control points; observations are their
// image coordinates (sigma 3 um); backend: Gauss-Newton with a dense LDLT. Prints the adjusted
// values, s0, standard deviations (eq 4.10.10) and the correlation matrix of the six unknowns.
// Collinearity (eq 4.2.1): N = R^T (X - X0), x = -c N_x / N_z, y = -c N_y / N_z.
#include <cmath>
#include <cstdio>
#include <tuple>

#include "iso/lie/so3.hpp"
#include "iso/solve.hpp"

namespace {
struct Collinearity {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::RotationBlock, iso::core::Block<3>>;
  double X[3];      // ground point [m]
  double x, y;      // measured image coordinates [m]
  double c = 0.016; // principal distance [m]
  template <class T>
  bool operator()(const T* w, const T* X0, T* r) const {
    const T d[3] = {T(X[0]) - X0[0], T(X[1]) - X0[1], T(X[2]) - X0[2]};
    const T wi[3] = {-w[0], -w[1], -w[2]};  // R^T = R(-w)
    T N[3];
    iso::lie::so3_rotate(wi, d, N);
    r[0] = -T(c) * N[0] / N[2] - T(x);
    r[1] = -T(c) * N[1] / N[2] - T(y);
    return true;
  }
};
}  // namespace

int main() {
  const double w_true[3] = {0.02, -0.03, 0.8}, X0_true[3] = {100.0, 200.0, 150.0};
  const double gcp[6][3] = {{60, 170, 2}, {140, 165, 5}, {150, 240, 1}, {55, 235, 3}, {100, 200, 12}, {120, 180, 0}};
  const double noise[12] = {1.2e-6, -2.1e-6, 0.4e-6, 3.0e-6, -1.7e-6, 0.8e-6, 2.2e-6, -0.6e-6, -2.9e-6, 1.1e-6, 0.3e-6, -1.4e-6};
  double w[3] = {0, 0, 0.7}, X0[3] = {95, 205, 140};  // approximations
  iso::solve::Problem problem;
  for (int i = 0; i < 6; ++i) {
    Collinearity o{{gcp[i][0], gcp[i][1], gcp[i][2]}, 0, 0};
    double r[2];
    o(w_true, X0_true, r);  // simulate the measurement
    o.x = r[0] + noise[2 * i];
    o.y = r[1] + noise[2 * i + 1];
    auto wo = iso::solve::Whitened<Collinearity>::from_sigma(o, 3e-6);
    if (!wo.ok() || !problem.add_residual_block(*wo, w, X0).ok()) return 1;
  }
  iso::solve::SolverOptions opt;
  opt.max_iterations = 20;
  const auto s = iso::solve::solve(problem, iso::solve::GaussNewton<iso::solve::linear::DenseLdlt>{opt});
  if (!s.usable()) {
    std::fprintf(stderr, "resection failed: %s\n", s.status.to_string().c_str());
    return 1;
  }
  auto st = iso::solve::statistics(problem);
  auto cov = iso::solve::covariance(problem, {w, X0});
  if (!st.ok() || !cov.ok()) return 1;
  std::printf("resection: %d iterations, cost %.3e -> %.3e (%s)\n", s.iterations, s.initial_cost, s.final_cost,
              s.message.c_str());
  std::printf("s0 = %.3f (redundancy %d)\n", st->sigma0, st->redundancy);
  const Eigen::VectorXd sig = cov->sigmas(st->sigma0);
  const char* names[6] = {"dw_x [mrad]", "dw_y [mrad]", "dw_z [mrad]", "X0 [mm]", "Y0 [mm]", "Z0 [mm]"};
  const double val[6] = {w[0], w[1], w[2], X0[0], X0[1], X0[2]};
  for (int i = 0; i < 6; ++i)
    std::printf("  %-12s value %12.6f  sigma %8.3f\n", names[i], val[i], sig[i] * 1e3);
  std::printf("correlation matrix:\n");
  const Eigen::MatrixXd R = cov->correlation();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) std::printf(" %6.3f", R(i, j));
    std::printf("\n");
  }
  return 0;
}
