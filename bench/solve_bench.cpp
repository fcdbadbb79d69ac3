// Solver benchmarks: LM on a BAL problem with the iso backend (dense / sparse / PCG Schur, 1 and 2
// threads) and with the Ceres backend in the same run; counters report ms per iteration.
// Data: ISO_BAL_FILE (environment) or ../shared/data/bal/problem-49-7776-pre.txt relative to the
// working directory; without it a simulated block is used (CI smoke).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "../examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"
#ifdef ISO_BENCH_HAVE_CERES
#include "iso/ceres.hpp"
#endif

namespace {
const iso_examples::BalData& bal_data() {
  static const iso_examples::BalData data = [] {
    std::string path;
    if (const char* env = std::getenv("ISO_BAL_FILE")) path = env;
    for (const char* p : {"../shared/data/bal/problem-49-7776-pre.txt", "../../shared/data/bal/problem-49-7776-pre.txt",
                          "../../../shared/data/bal/problem-49-7776-pre.txt"})
      if (path.empty() && std::filesystem::exists(p)) path = p;
    if (!path.empty()) {
      auto d = iso_examples::read_bal(path);
      if (d.ok()) return *d;
    }
    return iso_examples::simulate_bal(10, 500, 1);
  }();
  return data;
}

template <class Backend>
void run(benchmark::State& state, const Backend& backend) {
  double per_it = 0, cost = 0;
  for (auto _ : state) {
    state.PauseTiming();
    iso_examples::BalData d = bal_data();
    iso::solve::Problem p;
    (void)iso_examples::build_bal_problem(d, p);
    state.ResumeTiming();
    const auto s = iso::solve::solve(p, backend);
    benchmark::DoNotOptimize(d.points.data());
    per_it = s.iterations > 0 ? s.seconds_total / s.iterations : 0;
    cost = s.final_cost;
  }
  state.counters["ms_per_iteration"] = 1e3 * per_it;
  state.counters["final_cost"] = cost;
}

iso::solve::SolverOptions opts(int threads) {
  iso::solve::SolverOptions o;
  o.max_iterations = 5;
  o.num_threads = threads;
  return o;
}

template <class L>
void BM_SolveBalIso(benchmark::State& state) {
  run(state, iso::solve::LevenbergMarquardt<L>{opts(static_cast<int>(state.range(0)))});
}
BENCHMARK_TEMPLATE(BM_SolveBalIso, iso::solve::linear::SchurDense)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_SolveBalIso, iso::solve::linear::SchurSparse)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_SolveBalIso, iso::solve::linear::SchurPcg)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef ISO_BENCH_HAVE_CERES
void BM_SolveBalCeres(benchmark::State& state) {
  iso::ceres::Options o;
  o.solver = opts(static_cast<int>(state.range(0)));
  o.linear_solver = ::ceres::DENSE_SCHUR;
  run(state, iso::ceres::Backend<iso_examples::BalReprojection>{o});
}
BENCHMARK(BM_SolveBalCeres)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif
}  // namespace
