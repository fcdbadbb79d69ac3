// lie micro-benchmarks: so3_rotate value-only, with analytic Jacobians (d/dw and d/dp), and the same
// Jacobians by ceres::Jet<double, 6> (autodiff through the value kernel); Ceres' own
// AngleAxisRotatePoint for reference. Also exp/log.
#include <benchmark/benchmark.h>

#include <iso/lie.hpp>

#ifdef ISO_BENCH_HAVE_CERES
#include <ceres/jet.h>
#include <ceres/rotation.h>
#endif

namespace {
double g_w[3] = {0.3, -0.2, 1.1};
double g_p[3] = {12.0, -4.0, 150.0};
}  // namespace

static void BM_So3RotateValue(benchmark::State& state) {
  double out[3];
  for (auto _ : state) {
    benchmark::DoNotOptimize(g_w);
    benchmark::DoNotOptimize(g_p);
    iso::lie::so3_rotate(g_w, g_p, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_So3RotateValue);

static void BM_So3RotateAnalyticJacobians(benchmark::State& state) {
  double out[3], Jw[9], Jp[9];
  for (auto _ : state) {
    benchmark::DoNotOptimize(g_w);
    benchmark::DoNotOptimize(g_p);
    iso::lie::so3_rotate(g_w, g_p, out, Jw, Jp);
    benchmark::DoNotOptimize(out);
    benchmark::DoNotOptimize(Jw);
    benchmark::DoNotOptimize(Jp);
  }
}
BENCHMARK(BM_So3RotateAnalyticJacobians);

#ifdef ISO_BENCH_HAVE_CERES
static void BM_So3RotateJet(benchmark::State& state) {
  using J = ceres::Jet<double, 6>;
  J w[3], p[3], out[3];
  double Jw[9], Jp[9];
  for (auto _ : state) {
    benchmark::DoNotOptimize(g_w);
    benchmark::DoNotOptimize(g_p);
    for (int i = 0; i < 3; ++i) {
      w[i] = J(g_w[i], i);
      p[i] = J(g_p[i], 3 + i);
    }
    iso::lie::so3_rotate(w, p, out);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Jw[3 * i + j] = out[i].v[j];
        Jp[3 * i + j] = out[i].v[3 + j];
      }
    benchmark::DoNotOptimize(Jw);
    benchmark::DoNotOptimize(Jp);
  }
}
BENCHMARK(BM_So3RotateJet);

static void BM_CeresAngleAxisRotatePointJet(benchmark::State& state) {
  using J = ceres::Jet<double, 6>;
  J w[3], p[3], out[3];
  double Jw[9], Jp[9];
  for (auto _ : state) {
    benchmark::DoNotOptimize(g_w);
    benchmark::DoNotOptimize(g_p);
    for (int i = 0; i < 3; ++i) {
      w[i] = J(g_w[i], i);
      p[i] = J(g_p[i], 3 + i);
    }
    ceres::AngleAxisRotatePoint(w, p, out);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Jw[3 * i + j] = out[i].v[j];
        Jp[3 * i + j] = out[i].v[3 + j];
      }
    benchmark::DoNotOptimize(Jw);
    benchmark::DoNotOptimize(Jp);
  }
}
BENCHMARK(BM_CeresAngleAxisRotatePointJet);

static void BM_CeresAngleAxisRotatePointValue(benchmark::State& state) {
  double out[3];
  for (auto _ : state) {
    benchmark::DoNotOptimize(g_w);
    benchmark::DoNotOptimize(g_p);
    ceres::AngleAxisRotatePoint(g_w, g_p, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_CeresAngleAxisRotatePointValue);
#endif

static void BM_So3ExpLog(benchmark::State& state) {
  double R[9], w[3];
  for (auto _ : state) {
    benchmark::DoNotOptimize(g_w);
    iso::lie::so3_exp(g_w, R);
    iso::lie::so3_log(R, w);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_So3ExpLog);

static void BM_So3Plus(benchmark::State& state) {
  const double d[3] = {1e-3, -2e-3, 5e-4};
  double out[3];
  for (auto _ : state) {
    benchmark::DoNotOptimize(g_w);
    iso::lie::so3_plus(g_w, d, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_So3Plus);
