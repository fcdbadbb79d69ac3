// BAL-style bundle adjustment with each backend, chosen by one line (`using Backend = ...`).
// Estimated: every camera (angle-axis, translation, f, k1, k2) and every point; fixed: nothing
// (LM handles the free gauge); observations: image points with unit weight. Data: a simulated block
// (8 cameras, 150 points, 0.5 px noise), or the BAL file given as the first argument.
#include <cstdio>

#include "bal_problem.hpp"
#include "iso/solve.hpp"
#ifdef ISO_EXAMPLE_HAVE_CERES
#include "iso/ceres.hpp"
#endif

template <class Backend>
int run(const char* name, iso_examples::BalData data, const Backend& backend) {
  iso::solve::Problem problem;
  if (auto s = iso_examples::build_bal_problem(data, problem); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.to_string().c_str());
    return 1;
  }
  const iso::solve::Summary s = iso::solve::solve(problem, backend);  // <- the one line
  std::printf("%-28s cost %.6e -> %.6e  %2d iterations  %.3f s  (%s)\n", name, s.initial_cost, s.final_cost,
              s.iterations, s.seconds_total, s.message.c_str());
  return s.usable() ? 0 : 1;
}

int main(int argc, char** argv) {
  iso_examples::BalData data = iso_examples::simulate_bal(8, 150, 2);
  if (argc > 1) {
    auto d = iso_examples::read_bal(argv[1]);
    if (!d.ok()) {
      std::fprintf(stderr, "%s\n", d.status().to_string().c_str());
      return 1;
    }
    data = *d;
  }
  iso::solve::SolverOptions o;
  o.max_iterations = 30;
  o.num_threads = 2;
  using namespace iso::solve;
  int rc = 0;
  rc |= run("iso LM dense Schur", data, LevenbergMarquardt<linear::SchurDense>{o});
  rc |= run("iso LM sparse Schur", data, LevenbergMarquardt<linear::SchurSparse>{o});
  rc |= run("iso LM PCG Schur-Jacobi", data, LevenbergMarquardt<linear::SchurPcg>{o});
  rc |= run("iso LM sparse Cholesky", data, LevenbergMarquardt<linear::SparseCholesky>{o});
#ifdef ISO_EXAMPLE_HAVE_CERES
  iso::ceres::Options co;
  co.solver = o;
  co.linear_solver = ::ceres::DENSE_SCHUR;
  rc |= run("Ceres LM DENSE_SCHUR", data, iso::ceres::Backend<iso_examples::BalReprojection>{co});
#endif
  return rc;
}
