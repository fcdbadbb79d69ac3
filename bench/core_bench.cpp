// Core micro-benchmarks: unit conversions (a sanity floor for the harness: a few ns or less).
#include <benchmark/benchmark.h>

#include <iso/core.hpp>

static void BM_DegToRad(benchmark::State& state) {
  double x = 12.345;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    double r = iso::core::deg_to_rad(x);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DegToRad);

static void BM_WrapPi(benchmark::State& state) {
  double x = 123.456;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    double r = iso::core::wrap_pi(x);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_WrapPi);
