// Orientation of a full-size FW1-like aerial block (thesis Tab. 6.1: 467 images, block with cross
// strips at two heights; simulated with known truth) with full aerial control (GNSS positions, IMU
// attitudes, boresight free): iso's Levenberg-Marquardt (dense and sparse reduced camera system) and
// Ceres 2.1 (DENSE_SCHUR / SPARSE_SCHUR over the same observation types, analytic Jacobians) in the
// same run. Timed: the solver only (manual time = Summary::seconds_total); counters: ms per
// iteration, iterations, final cost, images, image observations. Covariances and redundancy numbers
// are off, so both sides solve the same least-squares problem from the same start.
#include <benchmark/benchmark.h>

#include <string>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#ifdef ISO_BENCH_HAVE_EXAMPLE_ORIENT
#include "orient_backends.hpp"
#endif
#ifdef ISO_BENCH_HAVE_CERES
#include "iso/ceres.hpp"
#endif

namespace {

const iso::method::ImageBlock& fw1_block() {
  static const iso::method::ImageBlock block = [] {
    auto o = *iso::simulation::preset("fw1");
    o.area_length_m = 800;  // FW1 size: 461 images, 12023 image observations (Tab. 6.1: 467 images)
    o.area_width_m = 430;
    o.seed = 2017;
    auto s = iso::simulation::simulate(o);
    return s.ok() ? s->block : iso::method::ImageBlock{};
  }();
  return block;
}

iso::method::OrientationConfig config() {
  auto c = iso::method::OrientationConfig::iso_full_aerial_control();
  c.covariance = false;
  c.redundancy_numbers = false;
  return c;
}

iso::solve::SolverOptions options() {
  iso::solve::SolverOptions o;
  o.max_iterations = 10;
  o.num_threads = 1;
  return o;
}

template <class Orient>
void run(benchmark::State& state, Orient&& orient) {
  const auto& block = fw1_block();
  if (block.images.empty()) {
    state.SkipWithError("simulation of the FW1 block failed");
    return;
  }
  double per_it = 0, cost = 0;
  int iterations = 0;
  for (auto _ : state) {
    auto r = orient(block);
    if (!r.ok()) {
      state.SkipWithError(r.status().to_string().c_str());
      return;
    }
    benchmark::DoNotOptimize(r->adjusted.images.data());
    state.SetIterationTime(r->summary.seconds_total);
    iterations = r->summary.iterations;
    per_it = iterations > 0 ? r->summary.seconds_total / iterations : 0;
    cost = r->summary.final_cost;
  }
  state.counters["ms_per_iteration"] = 1e3 * per_it;
  state.counters["iterations"] = iterations;
  state.counters["final_cost"] = cost;
  state.counters["images"] = static_cast<double>(block.images.size());
  state.counters["image_observations"] = static_cast<double>(block.measurements.size());
}

#ifdef ISO_BENCH_HAVE_EXAMPLE_ORIENT
void BM_Fw1Iso(benchmark::State& state, const char* backend) {
  run(state, [&](const iso::method::ImageBlock& b) { return iso_examples::orient(backend, b, config(), options()); });
}
BENCHMARK_CAPTURE(BM_Fw1Iso, lm_schur_dense, "lm-schur-dense")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fw1Iso, lm_schur_sparse, "lm-schur-sparse")->UseManualTime()->Unit(benchmark::kMillisecond);
#endif

#ifdef ISO_BENCH_HAVE_CERES
void BM_Fw1Ceres(benchmark::State& state, ::ceres::LinearSolverType linear) {
  iso::ceres::Options co;
  co.solver = options();
  co.linear_solver = linear;
  run(state, [&](const iso::method::ImageBlock& b) { return iso::method::orient(b, config(), iso::ceres::Backend<>{co}); });
}
BENCHMARK_CAPTURE(BM_Fw1Ceres, dense_schur, ::ceres::DENSE_SCHUR)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fw1Ceres, sparse_schur, ::ceres::SPARSE_SCHUR)->UseManualTime()->Unit(benchmark::kMillisecond);
#endif

}  // namespace
