// Allan deviation on a 1e6-sample gyro rate series (octave averaging factors): non-overlapping vs
// overlapping vs modified, without and with confidence intervals (noise identification + EDF).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "iso/imu/allan_variance.hpp"

namespace {
const std::vector<double>& series() {
  static const std::vector<double> w = [] {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> z(0.0, 1.0);
    std::vector<double> v(1000000);
    double b = 0.0;
    for (auto& x : v) {
      b += 1e-5 * z(rng);
      x = 0.01 * z(rng) + b;
    }
    return v;
  }();
  return w;
}

void run(benchmark::State& state, iso::imu::AllanKind kind, bool ci) {
  const auto& w = series();
  iso::imu::AllanOptions opt;
  opt.confidence_intervals = ci;
  for (auto _ : state) {
    auto r = iso::imu::allan_deviation(w, 0.01, iso::imu::DataKind::kRate, kind, {}, opt);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(w.size()));
}
}  // namespace

static void BM_AllanNonOverlapping_1e6(benchmark::State& s) { run(s, iso::imu::AllanKind::kNonOverlapping, false); }
static void BM_AllanOverlapping_1e6(benchmark::State& s) { run(s, iso::imu::AllanKind::kOverlapping, false); }
static void BM_AllanModified_1e6(benchmark::State& s) { run(s, iso::imu::AllanKind::kModified, false); }
static void BM_AllanOverlappingWithCI_1e6(benchmark::State& s) { run(s, iso::imu::AllanKind::kOverlapping, true); }
BENCHMARK(BM_AllanNonOverlapping_1e6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllanOverlapping_1e6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllanModified_1e6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllanOverlappingWithCI_1e6)->Unit(benchmark::kMillisecond);
