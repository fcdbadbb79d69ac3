// Orientation of a full-size FW1 aerial block (thesis Tab. 6.1: 467 images, 12k tie points, 188k
// image observations; simulated with known truth: block with cross strips at two heights, tie points
// every 6.15 m measured in 67 % of the images that see them) with full aerial control (GNSS
// positions, IMU attitudes, lever-arm and boresight free): iso's Levenberg-Marquardt (dense and
// sparse reduced camera system) and Ceres 2.1 (DENSE_SCHUR / SPARSE_SCHUR over the same observation
// types, analytic Jacobians) in the same run, from the same start, to convergence.
//   Fw1Iso / Fw1Ceres: the solver only (manual time = Summary::seconds_total), no covariances.
//   Fw1IsoWhole: the whole adjustment, orient() wall time, with the a-posteriori sigmas of the
//     calibration parameters, of every EO and of every object point (config.covariance); counters
//     solve_s (minimizer; of it linearize_s and linear_solver_s as the solver's summary reports them),
//     sigmas_s (covariances), other_s (problem set-up, data checks, check points).
//   Fw1CeresWhole: the same orient() call through the Ceres backend; its sigmas are computed by
//     iso's covariance code (ceres::Covariance is not used: see the note there), so compare
//     Fw1IsoWhole with Fw1Ceres (Ceres' solve alone) for the speed-up of the whole adjustment.
// Every case runs with 1 and 2 threads (/threads:N: the solver's num_threads, for iso also its
// covariances; for Ceres its solver, the sigmas of Fw1CeresWhole then iso's on as many threads).
// Counters: images, tie points, image observations, aerial observations, iterations, final cost.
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

iso::simulation::ScenarioOptions fw1_options() {
  auto o = *iso::simulation::preset("fw1");
  o.area_length_m = 802;  // 470 images (Tab. 6.1: 467)
  o.area_width_m = 430;
  o.tie_spacing_m = 6.15;        // 12180 tie points (Tab. 6.1: 12k)
  o.tie_measurement_rate = 0.67;  // 188.7k image observations, 15.5 per point (Tab. 6.1: 188k)
  o.seed = 2017;
  return o;
}
const iso::method::ImageBlock& fw1_block() {
  static const iso::method::ImageBlock block = [] {
    auto s = iso::simulation::simulate(fw1_options());
    return s.ok() ? s->block : iso::method::ImageBlock{};
  }();
  return block;
}
// The same FW1 block measured in pixels by an OpenCV camera of the same geometry (fx = fy = c /
// pixel, principal point at the sensor centre, k1 k2 p1 p2 of a 16 mm lens), adjusted through
// observation::ImagePoint<OpenCvCamera> with its analytic Jacobians.
const iso::method::ImageBlock& fw1_block_opencv() {
  static const iso::method::ImageBlock block = [] {
    auto o = fw1_options();
    auto cam = iso::method::CameraIo::of_model(iso::method::CameraModel::kOpenCv, "opencv");
    cam.width_px = 4912;
    cam.height_px = 3264;
    const double f = o.io[0] / o.pixel_mm;
    const double v[] = {f, f, 2455.5, 1631.5, -0.072, 0.081, 3.1e-4, -2.4e-4};
    const char* n[] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2"};
    for (int k = 0; k < 8; ++k) cam.io[static_cast<std::size_t>(*cam.index_of(n[k]))] = v[k];
    o.camera = cam;
    auto s = iso::simulation::simulate(o);
    return s.ok() ? s->block : iso::method::ImageBlock{};
  }();
  return block;
}

iso::method::OrientationConfig config(bool sigmas) {
  auto c = iso::method::OrientationConfig::iso_full_aerial_control();
  c.covariance = sigmas;
  c.redundancy_numbers = false;
  return c;
}

iso::solve::SolverOptions options(int threads) {
  iso::solve::SolverOptions o;
  o.max_iterations = 20;
  o.num_threads = threads;
  return o;
}

int threads(const benchmark::State& state) { return static_cast<int>(state.range(0)); }
void fw1_args(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond);
}

void block_counters(benchmark::State& state, const iso::method::ImageBlock& block) {
  std::vector<char> measured(block.points.size(), 0);
  for (const auto& m : block.measurements) measured[static_cast<std::size_t>(m.point)] = 1;
  int ties = 0;
  for (std::size_t p = 0; p < block.points.size(); ++p) ties += measured[p] && block.points[p].role == iso::method::PointRole::kTie;
  state.counters["images"] = static_cast<double>(block.images.size());
  state.counters["tie_points"] = ties;
  state.counters["image_observations"] = static_cast<double>(block.measurements.size());
  state.counters["aerial_observations"] = static_cast<double>(block.aerial.size());
}

// whole = false: time the solver only; true: the whole orient() call (with the sigmas when configured).
template <class Orient>
void run(benchmark::State& state, bool whole, Orient&& orient, const iso::method::ImageBlock& block = fw1_block()) {
  if (block.images.empty()) {
    state.SkipWithError("simulation of the FW1 block failed");
    return;
  }
  double per_it = 0, cost = 0, solve_s = 0, sigmas_s = 0, total_s = 0, linearize_s = 0, linear_solver_s = 0;
  int iterations = 0;
  bool have_sigmas = false;
  for (auto _ : state) {
    auto r = orient(block);
    if (!r.ok()) {
      state.SkipWithError(r.status().to_string().c_str());
      return;
    }
    benchmark::DoNotOptimize(r->adjusted.images.data());
    state.SetIterationTime(whole ? r->seconds : r->summary.seconds_total);
    iterations = r->summary.iterations;
    solve_s = r->summary.seconds_total;
    linearize_s = r->summary.seconds_linearize;
    linear_solver_s = r->summary.seconds_linear_solver;
    sigmas_s = r->seconds_covariance;
    total_s = r->seconds;
    per_it = iterations > 0 ? solve_s / iterations : 0;
    cost = r->summary.final_cost;
    have_sigmas = r->has_covariance;
  }
  state.counters["ms_per_iteration"] = 1e3 * per_it;
  state.counters["iterations"] = iterations;
  state.counters["final_cost"] = cost;
  state.counters["solve_s"] = solve_s;
  state.counters["linearize_s"] = linearize_s;
  state.counters["linear_solver_s"] = linear_solver_s;
  if (whole) {
    state.counters["sigmas_s"] = sigmas_s;
    state.counters["other_s"] = total_s - solve_s - sigmas_s;
    state.counters["has_sigmas"] = have_sigmas ? 1 : 0;
  }
  block_counters(state, block);
}

#ifdef ISO_BENCH_HAVE_EXAMPLE_ORIENT
void BM_Fw1Iso(benchmark::State& state, const char* backend) {
  run(state, false, [&](const iso::method::ImageBlock& b) { return iso_examples::orient(backend, b, config(false), options(threads(state))); });
}
BENCHMARK_CAPTURE(BM_Fw1Iso, lm_schur_dense, "lm-schur-dense")->Apply(fw1_args);
BENCHMARK_CAPTURE(BM_Fw1Iso, lm_schur_sparse, "lm-schur-sparse")->Apply(fw1_args);

void BM_Fw1IsoWhole(benchmark::State& state, const char* backend) {
  run(state, true, [&](const iso::method::ImageBlock& b) { return iso_examples::orient(backend, b, config(true), options(threads(state))); });
}
BENCHMARK_CAPTURE(BM_Fw1IsoWhole, lm_schur_dense, "lm-schur-dense")->Apply(fw1_args);
BENCHMARK_CAPTURE(BM_Fw1IsoWhole, lm_schur_sparse, "lm-schur-sparse")->Apply(fw1_args);

// The FW1 block with an OpenCV camera in px (compare with BM_Fw1Iso/lm_schur_dense in the same run).
void BM_Fw1IsoOpenCv(benchmark::State& state, const char* backend) {
  run(
      state, false,
      [&](const iso::method::ImageBlock& b) { return iso_examples::orient(backend, b, config(false), options(threads(state))); },
      fw1_block_opencv());
}
BENCHMARK_CAPTURE(BM_Fw1IsoOpenCv, lm_schur_dense, "lm-schur-dense")->Apply(fw1_args);
#endif

#ifdef ISO_BENCH_HAVE_CERES
iso::ceres::Options ceres_options(::ceres::LinearSolverType linear, int threads) {
  iso::ceres::Options co;
  co.solver = options(threads);
  co.linear_solver = linear;
  return co;
}
void BM_Fw1Ceres(benchmark::State& state, ::ceres::LinearSolverType linear) {
  const auto co = ceres_options(linear, threads(state));
  run(state, false, [&](const iso::method::ImageBlock& b) { return iso::method::orient(b, config(false), iso::ceres::Backend<>{co}); });
}
BENCHMARK_CAPTURE(BM_Fw1Ceres, dense_schur, ::ceres::DENSE_SCHUR)->Apply(fw1_args);
BENCHMARK_CAPTURE(BM_Fw1Ceres, sparse_schur, ::ceres::SPARSE_SCHUR)->Apply(fw1_args);

// Ceres' solve, then iso's covariances (ceres::Covariance on this block, 38k parameters with every
// point block requested, is a sparse QR of the 390k x 38k Jacobian per call: not timed here).
void BM_Fw1CeresWhole(benchmark::State& state, ::ceres::LinearSolverType linear) {
  const auto co = ceres_options(linear, threads(state));
  run(state, true, [&](const iso::method::ImageBlock& b) { return iso::method::orient(b, config(true), iso::ceres::Backend<>{co}); });
}
BENCHMARK_CAPTURE(BM_Fw1CeresWhole, dense_schur, ::ceres::DENSE_SCHUR)->Apply(fw1_args);
BENCHMARK_CAPTURE(BM_Fw1CeresWhole, sparse_schur, ::ceres::SPARSE_SCHUR)->Apply(fw1_args);
#endif

}  // namespace
