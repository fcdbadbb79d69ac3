// Image-point observations with every Jacobian (X0, w, X, camera parameters): the generic
// observation::ImagePoint<Model> with its analytic `evaluate` (the chain's d_out_d_in /
// d_out_d_params and the rotation) against the same functor through ceres::Jet (what a Ceres
// AutoDiffCostFunction does) and through solve's own forward-mode dual number (what solve did for
// it before the analytic path), for the OpenCV and the Kannala-Brandt camera; the fused thesis
// kernel (ImagePointBrown) for reference. Inputs rotate over 64 points and are consumed with
// DoNotOptimize. Ratio = Jet ns / analytic ns in the same run. The rolling-shutter image point
// (observation/rolling_shutter_image_point.hpp: three more blocks, velocity, angular rate, readout)
// with all seven Jacobians against the global-shutter one in the same run (issue target: <= 2x).
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include <iso/camera.hpp>
#include <iso/observation/image_point.hpp>
#include <iso/observation/rolling_shutter_image_point.hpp>
#include <iso/solve/observation.hpp>

#ifdef ISO_BENCH_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {
using namespace iso;

constexpr int kNumPts = 64;

// Object points below a near-nadir camera (thesis frame c looks along -z) 120 m above the ground.
std::vector<std::array<double, 3>> ground_points() {
  std::vector<std::array<double, 3>> p;
  for (int i = 0; i < kNumPts; ++i)
    p.push_back({-40.0 + 80.0 * ((i * 37) % kNumPts) / kNumPts, -30.0 + 60.0 * ((i * 11) % kNumPts) / kNumPts, 0.3 * (i % 7)});
  return p;
}
const double kX0[3] = {1.5, -2.0, 120.0};
const double kW[3] = {0.02, -0.03, 0.8};

std::vector<double> params_of(int which) {
  if (which == 0)  // opencv: k1 k2 p1 p2 k3 k4 k5 k6 s1..s4 fx fy cx cy
    return {-0.072, 0.081, 3.1e-4, -2.4e-4, -0.01, 0, 0, 0, 0, 0, 0, 0, 3313.0, 3314.2, 2469.5, 1619.4};
  return {0.021, -0.013, 0.004, -0.0011, 3313.0, 3314.2, 2469.5, 1619.4};  // kannala_brandt
}

template <class Model>
void run_analytic(benchmark::State& state, int which) {
  observation::ImagePoint<Model> o;
  o.measured = {2400.0, 1600.0};
  const auto pts = ground_points();
  const auto par = params_of(which);
  int i = 0;
  for (auto _ : state) {
    double r[2], j0[6], j1[6], j2[6], j3[2 * Model::kNumParams];
    const bool ok = o.evaluate(kX0, kW, pts[static_cast<std::size_t>(i)].data(), par.data(), r, j0, j1, j2, j3);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(j1);
    benchmark::DoNotOptimize(j3);
    benchmark::ClobberMemory();
    i = (i + 1) & (kNumPts - 1);
  }
}

// The functor of ImagePoint<Model> without its analytic evaluate: solve differentiates it with its
// own forward-mode dual number.
template <class Model>
struct FunctorOnly {
  static constexpr int kNumResiduals = 2;
  using Blocks = typename observation::ImagePoint<Model>::Blocks;
  observation::ImagePoint<Model> o;
  template <class T>
  bool operator()(const T* a, const T* b, const T* c, const T* d, T* r) const {
    return o(a, b, c, d, r);
  }
};

template <class Model>
void run_dual(benchmark::State& state, int which) {
  FunctorOnly<Model> f;
  f.o.measured = {2400.0, 1600.0};
  static_assert(!solve::kHasAnalyticJacobian<FunctorOnly<Model>>);
  const auto pts = ground_points();
  const auto par = params_of(which);
  int i = 0;
  for (auto _ : state) {
    double r[2], j0[6], j1[6], j2[6], j3[2 * Model::kNumParams];
    const double* p[4] = {kX0, kW, pts[static_cast<std::size_t>(i)].data(), par.data()};
    double* j[4] = {j0, j1, j2, j3};
    const bool ok = solve::evaluate_observation(f, p, r, j);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(j1);
    benchmark::DoNotOptimize(j3);
    benchmark::ClobberMemory();
    i = (i + 1) & (kNumPts - 1);
  }
}

#ifdef ISO_BENCH_HAVE_CERES
template <class Model>
void run_jet(benchmark::State& state, int which) {
  constexpr int kN = 9 + Model::kNumParams;
  using J = ceres::Jet<double, kN>;
  observation::ImagePoint<Model> o;
  o.measured = {2400.0, 1600.0};
  const auto pts = ground_points();
  const auto par = params_of(which);
  std::array<J, 3> x0, w;
  std::array<J, Model::kNumParams> jp;
  for (int k = 0; k < 3; ++k) {
    x0[static_cast<std::size_t>(k)] = J(kX0[k], k);
    w[static_cast<std::size_t>(k)] = J(kW[k], 3 + k);
  }
  for (int k = 0; k < Model::kNumParams; ++k) jp[static_cast<std::size_t>(k)] = J(par[static_cast<std::size_t>(k)], 9 + k);
  int i = 0;
  for (auto _ : state) {
    const auto& q = pts[static_cast<std::size_t>(i)];
    const J X[3] = {J(q[0], 6), J(q[1], 7), J(q[2], 8)};
    J r[2];
    const bool ok = o(x0.data(), w.data(), X, jp.data(), r);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
    i = (i + 1) & (kNumPts - 1);
  }
}
#endif

void BM_ImagePointOpenCv_Analytic(benchmark::State& s) { run_analytic<camera::OpenCvCamera>(s, 0); }
void BM_ImagePointOpenCv_Dual(benchmark::State& s) { run_dual<camera::OpenCvCamera>(s, 0); }
void BM_ImagePointKannalaBrandt_Analytic(benchmark::State& s) { run_analytic<camera::KannalaBrandtCamera>(s, 1); }
void BM_ImagePointKannalaBrandt_Dual(benchmark::State& s) { run_dual<camera::KannalaBrandtCamera>(s, 1); }
BENCHMARK(BM_ImagePointOpenCv_Analytic);
BENCHMARK(BM_ImagePointOpenCv_Dual);
BENCHMARK(BM_ImagePointKannalaBrandt_Analytic);
BENCHMARK(BM_ImagePointKannalaBrandt_Dual);
#ifdef ISO_BENCH_HAVE_CERES
void BM_ImagePointOpenCv_Jet(benchmark::State& s) { run_jet<camera::OpenCvCamera>(s, 0); }
void BM_ImagePointKannalaBrandt_Jet(benchmark::State& s) { run_jet<camera::KannalaBrandtCamera>(s, 1); }
BENCHMARK(BM_ImagePointOpenCv_Jet);
BENCHMARK(BM_ImagePointKannalaBrandt_Jet);
#endif

// The rolling-shutter image point with all seven Jacobians (X0, w, X, params, V, omega, tau).
template <class Model>
void run_rolling_shutter(benchmark::State& state, int which) {
  observation::RollingShutterImagePoint<Model> o;
  o.measured = {2400.0, 1600.0};
  o.row_fraction = 0.23;
  const auto pts = ground_points();
  const auto par = params_of(which);
  const double v[3] = {9.0, 1.5, -0.2}, rate[3] = {0.02, -0.05, 0.3}, tau[1] = {0.033};
  int i = 0;
  for (auto _ : state) {
    double r[2], j0[6], j1[6], j2[6], j3[2 * Model::kNumParams], j4[6], j5[6], j6[2];
    const bool ok = o.evaluate(kX0, kW, pts[static_cast<std::size_t>(i)].data(), par.data(), v, rate, tau, r, j0, j1, j2,
                               j3, j4, j5, j6);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(j1);
    benchmark::DoNotOptimize(j3);
    benchmark::DoNotOptimize(j5);
    benchmark::DoNotOptimize(j6);
    benchmark::ClobberMemory();
    i = (i + 1) & (kNumPts - 1);
  }
}
void BM_ImagePointOpenCv_RollingShutter(benchmark::State& s) { run_rolling_shutter<camera::OpenCvCamera>(s, 0); }
void BM_ImagePointKannalaBrandt_RollingShutter(benchmark::State& s) { run_rolling_shutter<camera::KannalaBrandtCamera>(s, 1); }
BENCHMARK(BM_ImagePointOpenCv_RollingShutter);
BENCHMARK(BM_ImagePointKannalaBrandt_RollingShutter);

// The fused thesis kernel with all four Jacobians (mm), for reference.
void BM_ImagePointBrownFused_Analytic(benchmark::State& state) {
  observation::ImagePointBrown o;
  o.measured_mm = {0.5, -0.4};
  const auto pts = ground_points();
  const double io[8] = {15.8352, -0.0645, 0.0609, -2.62e-4, 1.42e-6, 0.0, 3e-5, -3e-5};
  int i = 0;
  for (auto _ : state) {
    double r[2], j0[6], j1[6], j2[6], j3[16];
    const bool ok = o.evaluate(kX0, kW, pts[static_cast<std::size_t>(i)].data(), io, r, j0, j1, j2, j3);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(j1);
    benchmark::DoNotOptimize(j3);
    benchmark::ClobberMemory();
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_ImagePointBrownFused_Analytic);

}  // namespace
