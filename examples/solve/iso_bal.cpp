// iso_bal: Levenberg-Marquardt bundle adjustment of a BAL file ("Bundle Adjustment in the Large").
// Estimated: all cameras (angle-axis, translation, f, k1, k2 as one Euclidean 9-block, as Ceres'
// bundle_adjuster) and all points; nothing fixed (gauge left free, LM is damped); observations:
// image points with unit weight (cost = ½ Σ r² in pixels). Backend: iso LM with a Schur linear
// solver, or Ceres (--backend ceres) with the same model.
//
// usage: iso_bal FILE [--backend iso|ceres] [--linear dense-schur|sparse-schur|pcg-schur]
//                     [--threads N] [--max-iterations N] [--json]
// Without FILE a small simulated block is adjusted (smoke test).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bal_problem.hpp"
#include "iso/core/text.hpp"
#include "iso/solve.hpp"
#ifdef ISO_EXAMPLE_HAVE_CERES
#include "iso/ceres.hpp"
#endif

namespace {

// A whole-string decimal integer in [lo, hi]; false (with a message naming the option) otherwise.
bool parse_count(const std::string& option, const std::string& text, int lo, int hi, int* out) {
  const auto v = iso::core::parse_int(text, lo, hi);
  if (!v) {
    std::fprintf(stderr, "iso_bal: %s expects an integer in [%d, %d], got '%s' (%s)\n", option.c_str(), lo, hi,
                 text.c_str(), v.status().message().c_str());
    return false;
  }
  *out = *v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, backend = "iso", linear = "dense-schur";
  int threads = 1, iterations = 20;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "iso_bal: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--backend") backend = next();
    else if (a == "--linear") linear = next();
    else if (a == "--threads") {
      if (!parse_count(a, next(), 1, 256, &threads)) return 2;
    } else if (a == "--max-iterations") {
      if (!parse_count(a, next(), 0, 100000, &iterations)) return 2;
    }
    else if (a == "--json") json = true;
    else if (!a.empty() && a[0] != '-') file = a;
    else {
      std::fprintf(stderr, "iso_bal: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (backend != "iso" && backend != "ceres") {
    std::fprintf(stderr, "iso_bal: --backend expects iso or ceres, got '%s'\n", backend.c_str());
    return 2;
  }
  if (linear != "dense-schur" && linear != "sparse-schur" && linear != "pcg-schur") {
    std::fprintf(stderr, "iso_bal: --linear expects dense-schur, sparse-schur or pcg-schur, got '%s'\n", linear.c_str());
    return 2;
  }
  iso_examples::BalData data;
  if (file.empty()) {
    data = iso_examples::simulate_bal(8, 200, 5);
  } else {
    auto d = iso_examples::read_bal(file);
    if (!d.ok()) {
      std::fprintf(stderr, "iso_bal: %s\n", d.status().to_string().c_str());
      return 1;
    }
    data = std::move(*d);
  }
  iso::solve::Problem problem;
  if (auto s = iso_examples::build_bal_problem(data, problem); !s.ok()) {
    std::fprintf(stderr, "iso_bal: %s\n", s.to_string().c_str());
    return 1;
  }
  iso::solve::SolverOptions o;
  o.max_iterations = iterations;
  o.num_threads = threads;
  iso::solve::Summary s;
  if (backend == "iso") {
    using namespace iso::solve;
    if (linear == "dense-schur") s = solve(problem, LevenbergMarquardt<linear::SchurDense>{o});
    else if (linear == "sparse-schur") s = solve(problem, LevenbergMarquardt<linear::SchurSparse>{o});
    else if (linear == "pcg-schur") s = solve(problem, LevenbergMarquardt<linear::SchurPcg>{o});
    else {
      std::fprintf(stderr, "iso_bal: unknown --linear %s\n", linear.c_str());
      return 2;
    }
  } else if (backend == "ceres") {
#ifdef ISO_EXAMPLE_HAVE_CERES
    iso::ceres::Options co;
    co.solver = o;
    co.linear_solver = linear == "sparse-schur" ? ::ceres::SPARSE_SCHUR
                       : linear == "pcg-schur"  ? ::ceres::ITERATIVE_SCHUR
                                                : ::ceres::DENSE_SCHUR;
    s = iso::solve::solve(problem, iso::ceres::Backend<iso_examples::BalReprojection>{co});
#else
    std::fprintf(stderr, "iso_bal: built without Ceres\n");
    return 2;
#endif
  } else {
    std::fprintf(stderr, "iso_bal: unknown --backend %s\n", backend.c_str());
    return 2;
  }
  const double per_it = s.iterations > 0 ? s.seconds_total / s.iterations : 0.0;
  std::printf("iso_bal %s: %d cameras, %d points, %zu observations\n", file.empty() ? "(simulated)" : file.c_str(),
              data.num_cameras, data.num_points, data.camera_index.size());
  std::printf("backend %s, linear %s, threads %d\n", backend.c_str(), linear.c_str(), threads);
  for (const auto& l : s.log)
    std::printf("  it %3d  cost %.6e  |dx| %.3e  damping %.3e  %s  %.4f s\n", l.iteration, l.cost, l.step_norm,
                l.damping, l.step_accepted ? "ok " : "rej", l.seconds);
  std::printf("cost %.6e -> %.6e in %d iterations, %.3f s (%.2f ms per iteration): %s\n", s.initial_cost,
              s.final_cost, s.iterations, s.seconds_total, 1e3 * per_it, s.message.c_str());
  // set-up: structure, buffers and the first evaluation (the log's iteration 0)
  const double setup = s.log.empty() ? 0.0 : s.log.front().seconds_total;
  std::printf("time: %.3f s set-up (structure, buffers, first evaluation), %.3f s evaluation (residuals, Jacobians), "
              "%.3f s linear solver (Schur, factorisation, back-substitution)\n",
              setup, s.seconds_linearize, s.seconds_linear_solver);
  if (json)
    std::printf("{\"initial_cost\": %.10e, \"final_cost\": %.10e, \"iterations\": %d, \"seconds_total\": %.6f, "
                "\"seconds_per_iteration\": %.6f, \"seconds_linearize\": %.6f, \"seconds_linear_solver\": %.6f, "
                "\"seconds_setup\": %.6f, \"backend\": \"%s\", \"linear\": \"%s\", \"threads\": %d}\n",
                s.initial_cost, s.final_cost, s.iterations, s.seconds_total, per_it, s.seconds_linearize,
                s.seconds_linear_solver, setup, backend.c_str(), linear.c_str(), threads);
  return s.usable() ? 0 : 1;
}
