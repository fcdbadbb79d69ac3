// Dense kernels of the reduced camera system (solve/detail/dense_factor.hpp, dense_kernel.hpp):
// the blocked Cholesky factorisation and the inverse from it, 1 thread, in the same run with the
// widest SIMD product kernel the CPU has (kernel:0; counter simd = 2 for AVX-512F, 1 for
// AVX2+FMA), with Eigen's products (kernel:1, simd = 0) and with AVX2+FMA forced (kernel:2).
// Sizes: n = 441 (BAL ladybug-49: 49 cameras of 9) and n = 2830 (the FW1 aerial block). Counter
// gflops: n³/3 (factorisation) or 2n³/3 (inverse) per second. The SPD matrix is A = B Bᵀ + n I
// with a fixed pseudo-random B; the copy into the work buffer is outside the timing.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "iso/solve/detail/dense_factor.hpp"

namespace {

using iso::solve::detail::DenseKernel;

const Eigen::MatrixXd& spd(Eigen::Index n) {
  static Eigen::MatrixXd a441, a2830;
  Eigen::MatrixXd& a = n == 441 ? a441 : a2830;
  if (a.rows() != n) {
    Eigen::MatrixXd b(n, n);
    unsigned s = 12345u;
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = 0; i < n; ++i) {
        s = s * 1664525u + 1013904223u;
        b(i, j) = static_cast<double>(s >> 8) / static_cast<double>(1u << 24) - 0.5;
      }
    a = b * b.transpose();
    a.diagonal().array() += static_cast<double>(n);
  }
  return a;
}

void kernel_from(const benchmark::State& state) {
  const auto k = state.range(1);
  iso::solve::detail::set_dense_kernel(k == 0 ? DenseKernel::kAuto : k == 1 ? DenseKernel::kEigen : DenseKernel::kAvx2);
}

void BM_DenseCholesky(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const Eigen::MatrixXd& a = spd(n);
  Eigen::MatrixXd l(n, n);
  kernel_from(state);
  bool ok = true;
  for (auto _ : state) {
    state.PauseTiming();
    l = a;
    state.ResumeTiming();
    ok = iso::solve::detail::dense_cholesky(l.data(), n, 1) && ok;
    benchmark::DoNotOptimize(l.data());
    benchmark::ClobberMemory();
  }
  const int simd = iso::solve::detail::dense_kernel_level();
  iso::solve::detail::set_dense_kernel(DenseKernel::kAuto);
  if (!ok) state.SkipWithError("factorisation failed");
  state.counters["simd"] = simd;
  state.counters["gflops"] = benchmark::Counter(static_cast<double>(n) * n * n / 3e9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DenseCholesky)->ArgNames({"n", "kernel"})->ArgsProduct({{441, 2830}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

void BM_DenseInverse(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  Eigen::MatrixXd l = spd(n), x = Eigen::MatrixXd::Zero(n, n);  // touched before the timing (fresh pages fault)
  kernel_from(state);
  const bool ok = iso::solve::detail::dense_cholesky(l.data(), n, 1);
  for (auto _ : state) {
    iso::solve::detail::dense_inverse_from_cholesky(l.data(), n, x.data(), 1);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  const int simd = iso::solve::detail::dense_kernel_level();
  iso::solve::detail::set_dense_kernel(DenseKernel::kAuto);
  if (!ok) state.SkipWithError("factorisation failed");
  state.counters["simd"] = simd;
  state.counters["gflops"] = benchmark::Counter(2.0 * static_cast<double>(n) * n * n / 3e9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DenseInverse)->ArgNames({"n", "kernel"})->ArgsProduct({{441, 2830}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

}  // namespace
