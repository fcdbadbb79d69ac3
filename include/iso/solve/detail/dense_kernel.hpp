#pragma once
// General matrix product C += alpha op(A) op(B) on column-major storage (op = identity or
// transpose), the level-3 work of the dense reduced camera system (dense_factor.hpp).
//
// For double on x86-64 with GCC or Clang, a packed SIMD kernel chosen at run time from what the
// CPU has: AVX-512F (16 x 12 register tiles), else AVX2+FMA (8 x 6), each compiled with a
// function-level `target` attribute (the library's users compile for the baseline ISA, so
// Eigen's own kernels use SSE2 only, 4 flops per cycle at best; AVX2+FMA allows 16, AVX-512 32 on
// CPUs with full-width units). Otherwise (other scalars, compilers, CPUs) Eigen's product.
// Blocking (GemmAvx2 / GemmAvx512): C in micro-tiles of kMr x kNr accumulated in registers over
// kKc-long slices of the inner dimension (A slices of kMc rows and B slices of kNc columns packed
// contiguously, zero-padded at the edges). The order of the additions into each element of C
// depends only on (m, n, k), never on the thread that runs the call, so the callers' fixed tiles
// stay bit-identical for every thread count; the kernels round differently, so results are
// identical only for the same kernel (same CPU).
// Private to module solve.
#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ISO_SOLVE_HAVE_AVX2_KERNEL 1
#include <immintrin.h>
#endif

namespace iso::solve::detail {

enum class GemmOp { kN, kT };  ///< op(M) = M or Mᵀ

/// Which kernel `gemm` uses for double: kAuto (the widest the CPU has: AVX-512F, AVX2+FMA), kAvx2
/// (AVX2+FMA even when AVX-512 is there; Eigen without AVX2) or kEigen (tests and benchmarks
/// compare them).
enum class DenseKernel { kAuto, kEigen, kAvx2 };
inline std::atomic<int>& dense_kernel_setting() {
  static std::atomic<int> k{static_cast<int>(DenseKernel::kAuto)};
  return k;
}
inline void set_dense_kernel(DenseKernel k) { dense_kernel_setting().store(static_cast<int>(k)); }

/// The SIMD level `gemm` runs for double: 0 Eigen, 1 AVX2+FMA, 2 AVX-512F (CPU support and the
/// setting).
inline int dense_kernel_level() {
#ifdef ISO_SOLVE_HAVE_AVX2_KERNEL
  static const int cpu = [] {
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return 0;
    return __builtin_cpu_supports("avx512f") ? 2 : 1;
  }();
  const int setting = dense_kernel_setting().load(std::memory_order_relaxed);
  if (setting == static_cast<int>(DenseKernel::kEigen)) return 0;
  if (setting == static_cast<int>(DenseKernel::kAvx2)) return std::min(cpu, 1);
  return cpu;
#else
  return 0;
#endif
}
/// True when `gemm` runs a SIMD kernel for double (AVX2+FMA or AVX-512F).
inline bool dense_kernel_simd() { return dense_kernel_level() > 0; }

/// C (m x n, leading dimension ldc) += alpha op(A) op(B) with op(A) m x k and op(B) k x n, by
/// Eigen's product (any scalar).
template <class Scalar>
void gemm_eigen(Eigen::Index m, Eigen::Index n, Eigen::Index k, Scalar alpha, const Scalar* a, Eigen::Index lda,
                GemmOp opa, const Scalar* b, Eigen::Index ldb, GemmOp opb, Scalar* c, Eigen::Index ldc) {
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using CMap = Eigen::Map<const Mat, 0, Eigen::OuterStride<>>;
  Eigen::Map<Mat, 0, Eigen::OuterStride<>> C(c, m, n, Eigen::OuterStride<>(ldc));
  const CMap A(a, opa == GemmOp::kN ? m : k, opa == GemmOp::kN ? k : m, Eigen::OuterStride<>(lda));
  const CMap B(b, opb == GemmOp::kN ? k : n, opb == GemmOp::kN ? n : k, Eigen::OuterStride<>(ldb));
  if (opa == GemmOp::kN && opb == GemmOp::kN) C.noalias() += alpha * A * B;
  else if (opa == GemmOp::kN) C.noalias() += alpha * A * B.transpose();
  else if (opb == GemmOp::kN) C.noalias() += alpha * A.transpose() * B;
  else C.noalias() += alpha * A.transpose() * B.transpose();
}

#ifdef ISO_SOLVE_HAVE_AVX2_KERNEL
// c (mr x nr valid of an 8 x 6 tile) += alpha * Σ_p a_p b_pᵀ over kc packed steps. The six column
// steps are written out: twelve named accumulators stay in registers.
__attribute__((target("avx2,fma"))) inline void gemm_tile_avx2(Eigen::Index kc, const double* a, const double* b,
                                                                double* c, Eigen::Index ldc, double alpha,
                                                                Eigen::Index mr, Eigen::Index nr) {
  __m256d c00 = _mm256_setzero_pd(), c01 = _mm256_setzero_pd(), c02 = _mm256_setzero_pd();
  __m256d c03 = _mm256_setzero_pd(), c04 = _mm256_setzero_pd(), c05 = _mm256_setzero_pd();
  __m256d c10 = _mm256_setzero_pd(), c11 = _mm256_setzero_pd(), c12 = _mm256_setzero_pd();
  __m256d c13 = _mm256_setzero_pd(), c14 = _mm256_setzero_pd(), c15 = _mm256_setzero_pd();
  for (Eigen::Index p = 0; p < kc; ++p, a += 8, b += 6) {
    const __m256d a0 = _mm256_loadu_pd(a), a1 = _mm256_loadu_pd(a + 4);
    __m256d bj = _mm256_broadcast_sd(b);
    c00 = _mm256_fmadd_pd(a0, bj, c00);
    c10 = _mm256_fmadd_pd(a1, bj, c10);
    bj = _mm256_broadcast_sd(b + 1);
    c01 = _mm256_fmadd_pd(a0, bj, c01);
    c11 = _mm256_fmadd_pd(a1, bj, c11);
    bj = _mm256_broadcast_sd(b + 2);
    c02 = _mm256_fmadd_pd(a0, bj, c02);
    c12 = _mm256_fmadd_pd(a1, bj, c12);
    bj = _mm256_broadcast_sd(b + 3);
    c03 = _mm256_fmadd_pd(a0, bj, c03);
    c13 = _mm256_fmadd_pd(a1, bj, c13);
    bj = _mm256_broadcast_sd(b + 4);
    c04 = _mm256_fmadd_pd(a0, bj, c04);
    c14 = _mm256_fmadd_pd(a1, bj, c14);
    bj = _mm256_broadcast_sd(b + 5);
    c05 = _mm256_fmadd_pd(a0, bj, c05);
    c15 = _mm256_fmadd_pd(a1, bj, c15);
  }
  const __m256d al = _mm256_set1_pd(alpha);
  const __m256d lo[6] = {c00, c01, c02, c03, c04, c05}, hi[6] = {c10, c11, c12, c13, c14, c15};
  if (mr == 8 && nr == 6) {
    for (int j = 0; j < 6; ++j) {
      double* cj = c + j * ldc;
      _mm256_storeu_pd(cj, _mm256_fmadd_pd(al, lo[j], _mm256_loadu_pd(cj)));
      _mm256_storeu_pd(cj + 4, _mm256_fmadd_pd(al, hi[j], _mm256_loadu_pd(cj + 4)));
    }
    return;
  }
  alignas(32) double t[8 * 6];
  for (int j = 0; j < 6; ++j) {
    _mm256_store_pd(t + j * 8, lo[j]);
    _mm256_store_pd(t + j * 8 + 4, hi[j]);
  }
  for (Eigen::Index j = 0; j < nr; ++j)
    for (Eigen::Index i = 0; i < mr; ++i) c[i + j * ldc] = std::fma(alpha, t[i + j * 8], c[i + j * ldc]);
}

// dst[p W + l] = src[l lane_step + p p_step] for p < kc and l < lanes, zeros in the lanes from
// `lanes` to W: the general case of the packs below, one element at a time.
template <Eigen::Index W>
inline void gemm_pack_lanes(double* dst, const double* src, Eigen::Index lanes, Eigen::Index lane_step,
                            Eigen::Index p_step, Eigen::Index kc) {
  for (Eigen::Index p = 0; p < kc; ++p, dst += W, src += p_step) {
    Eigen::Index l = 0;
    for (; l < lanes; ++l) dst[l] = src[l * lane_step];
    for (; l < W; ++l) dst[l] = 0.0;
  }
}

// Packs `lanes` (<= W) rows of a k-major panel: dst[p W + l] = src[l lane_step + p p_step] for
// p < kc, zeros in the lanes from `lanes` to W.
template <Eigen::Index W>
__attribute__((target("avx2,fma"))) inline void gemm_pack_avx2(double* dst, const double* src, Eigen::Index lanes,
                                                                Eigen::Index lane_step, Eigen::Index p_step,
                                                                Eigen::Index kc) {
  if (lanes == W && lane_step == 1) {  // the lanes are adjacent: vector copies
    for (Eigen::Index p = 0; p < kc; ++p, dst += W, src += p_step) {
      _mm256_storeu_pd(dst, _mm256_loadu_pd(src));
      if constexpr (W == 8) _mm256_storeu_pd(dst + 4, _mm256_loadu_pd(src + 4));
      else _mm_storeu_pd(dst + 4, _mm_loadu_pd(src + 4));
    }
    return;
  }
  gemm_pack_lanes<W>(dst, src, lanes, lane_step, p_step, kc);
}

// c (mr x nr valid of a 16 x 12 tile) += alpha * Σ_p a_p b_pᵀ over kc packed steps: 24 named
// accumulators (two 8-double vectors per column), the partial edge tiles by masked loads/stores.
__attribute__((target("avx512f"))) inline void gemm_tile_avx512(Eigen::Index kc, const double* a, const double* b,
                                                                 double* c, Eigen::Index ldc, double alpha,
                                                                 Eigen::Index mr, Eigen::Index nr) {
  __m512d c00 = _mm512_setzero_pd(), c01 = _mm512_setzero_pd(), c02 = _mm512_setzero_pd(), c03 = _mm512_setzero_pd();
  __m512d c04 = _mm512_setzero_pd(), c05 = _mm512_setzero_pd(), c06 = _mm512_setzero_pd(), c07 = _mm512_setzero_pd();
  __m512d c08 = _mm512_setzero_pd(), c09 = _mm512_setzero_pd(), c0a = _mm512_setzero_pd(), c0b = _mm512_setzero_pd();
  __m512d c10 = _mm512_setzero_pd(), c11 = _mm512_setzero_pd(), c12 = _mm512_setzero_pd(), c13 = _mm512_setzero_pd();
  __m512d c14 = _mm512_setzero_pd(), c15 = _mm512_setzero_pd(), c16 = _mm512_setzero_pd(), c17 = _mm512_setzero_pd();
  __m512d c18 = _mm512_setzero_pd(), c19 = _mm512_setzero_pd(), c1a = _mm512_setzero_pd(), c1b = _mm512_setzero_pd();
  for (Eigen::Index p = 0; p < kc; ++p, a += 16, b += 12) {
    const __m512d a0 = _mm512_loadu_pd(a), a1 = _mm512_loadu_pd(a + 8);
    __m512d bj = _mm512_set1_pd(b[0]);
    c00 = _mm512_fmadd_pd(a0, bj, c00);
    c10 = _mm512_fmadd_pd(a1, bj, c10);
    bj = _mm512_set1_pd(b[1]);
    c01 = _mm512_fmadd_pd(a0, bj, c01);
    c11 = _mm512_fmadd_pd(a1, bj, c11);
    bj = _mm512_set1_pd(b[2]);
    c02 = _mm512_fmadd_pd(a0, bj, c02);
    c12 = _mm512_fmadd_pd(a1, bj, c12);
    bj = _mm512_set1_pd(b[3]);
    c03 = _mm512_fmadd_pd(a0, bj, c03);
    c13 = _mm512_fmadd_pd(a1, bj, c13);
    bj = _mm512_set1_pd(b[4]);
    c04 = _mm512_fmadd_pd(a0, bj, c04);
    c14 = _mm512_fmadd_pd(a1, bj, c14);
    bj = _mm512_set1_pd(b[5]);
    c05 = _mm512_fmadd_pd(a0, bj, c05);
    c15 = _mm512_fmadd_pd(a1, bj, c15);
    bj = _mm512_set1_pd(b[6]);
    c06 = _mm512_fmadd_pd(a0, bj, c06);
    c16 = _mm512_fmadd_pd(a1, bj, c16);
    bj = _mm512_set1_pd(b[7]);
    c07 = _mm512_fmadd_pd(a0, bj, c07);
    c17 = _mm512_fmadd_pd(a1, bj, c17);
    bj = _mm512_set1_pd(b[8]);
    c08 = _mm512_fmadd_pd(a0, bj, c08);
    c18 = _mm512_fmadd_pd(a1, bj, c18);
    bj = _mm512_set1_pd(b[9]);
    c09 = _mm512_fmadd_pd(a0, bj, c09);
    c19 = _mm512_fmadd_pd(a1, bj, c19);
    bj = _mm512_set1_pd(b[10]);
    c0a = _mm512_fmadd_pd(a0, bj, c0a);
    c1a = _mm512_fmadd_pd(a1, bj, c1a);
    bj = _mm512_set1_pd(b[11]);
    c0b = _mm512_fmadd_pd(a0, bj, c0b);
    c1b = _mm512_fmadd_pd(a1, bj, c1b);
  }
  const __m512d al = _mm512_set1_pd(alpha);
  const __m512d lo[12] = {c00, c01, c02, c03, c04, c05, c06, c07, c08, c09, c0a, c0b};
  const __m512d hi[12] = {c10, c11, c12, c13, c14, c15, c16, c17, c18, c19, c1a, c1b};
  if (mr == 16 && nr == 12) {
    for (int j = 0; j < 12; ++j) {
      double* cj = c + j * ldc;
      _mm512_storeu_pd(cj, _mm512_fmadd_pd(al, lo[j], _mm512_loadu_pd(cj)));
      _mm512_storeu_pd(cj + 8, _mm512_fmadd_pd(al, hi[j], _mm512_loadu_pd(cj + 8)));
    }
    return;
  }
  const auto m0 = static_cast<__mmask8>((1u << std::min<Eigen::Index>(mr, 8)) - 1u);
  const auto m1 = static_cast<__mmask8>((1u << std::max<Eigen::Index>(mr - 8, 0)) - 1u);
  for (Eigen::Index j = 0; j < nr; ++j) {
    double* cj = c + j * ldc;
    _mm512_mask_storeu_pd(cj, m0, _mm512_fmadd_pd(al, lo[j], _mm512_maskz_loadu_pd(m0, cj)));
    if (m1 != 0) _mm512_mask_storeu_pd(cj + 8, m1, _mm512_fmadd_pd(al, hi[j], _mm512_maskz_loadu_pd(m1, cj + 8)));
  }
}

// Packs `lanes` (<= W) rows of a k-major panel: dst[p W + l] = src[l lane_step + p p_step] for
// p < kc, zeros in the lanes from `lanes` to W (W = 12 or 16).
template <Eigen::Index W>
__attribute__((target("avx512f"))) inline void gemm_pack_avx512(double* dst, const double* src, Eigen::Index lanes,
                                                                 Eigen::Index lane_step, Eigen::Index p_step,
                                                                 Eigen::Index kc) {
  if (lanes == W && lane_step == 1) {  // the lanes are adjacent: vector copies
    for (Eigen::Index p = 0; p < kc; ++p, dst += W, src += p_step) {
      _mm512_storeu_pd(dst, _mm512_loadu_pd(src));
      if constexpr (W == 16) _mm512_storeu_pd(dst + 8, _mm512_loadu_pd(src + 8));
      else _mm256_storeu_pd(dst + 8, _mm256_loadu_pd(src + 8));
    }
    return;
  }
  gemm_pack_lanes<W>(dst, src, lanes, lane_step, p_step, kc);
}

/// A packed kernel: register tile kMr x kNr, k slices of kKc, A slices of kMc rows (in L2), B
/// slices of kNc columns (the B micro-panel, kKc x kNr, stays in L1 while the A micro-panels of a
/// slice stream past it); its tile and the packs of A and B panels.
using GemmTileFn = void (*)(Eigen::Index, const double*, const double*, double*, Eigen::Index, double, Eigen::Index,
                            Eigen::Index);
using GemmPackFn = void (*)(double*, const double*, Eigen::Index, Eigen::Index, Eigen::Index, Eigen::Index);
template <Eigen::Index Mr, Eigen::Index Nr, Eigen::Index Kc, Eigen::Index Mc, Eigen::Index Nc, GemmTileFn Tile,
          GemmPackFn PackA, GemmPackFn PackB>
struct GemmKernel {
  static constexpr Eigen::Index kMr = Mr, kNr = Nr, kKc = Kc, kMc = Mc, kNc = Nc;
  static constexpr GemmTileFn tile = Tile;
  static constexpr GemmPackFn pack_a = PackA, pack_b = PackB;
};
using GemmAvx2 = GemmKernel<8, 6, 256, 128, 512, gemm_tile_avx2, gemm_pack_avx2<8>, gemm_pack_avx2<6>>;
using GemmAvx512 = GemmKernel<16, 12, 192, 144, 528, gemm_tile_avx512, gemm_pack_avx512<16>, gemm_pack_avx512<12>>;

// The packed product with kernel K: slices of B (kc x nb, column panels of kNr, k-major) and of A
// (mb x kc, row panels of kMr, k-major), then every register tile of C. Compiled for the baseline
// ISA: the tiles and packs are calls into their target.
template <class K>
void gemm_packed(Eigen::Index m, Eigen::Index n, Eigen::Index k, double alpha, const double* a, Eigen::Index lda,
                 GemmOp opa, const double* b, Eigen::Index ldb, GemmOp opb, double* c, Eigen::Index ldc) {
  using Index = Eigen::Index;
  constexpr Index MR = K::kMr, NR = K::kNr;
  thread_local std::vector<double> ap, bp;  // per thread: the pool's workers reuse theirs
  // element (i, p) of op(A) at a + i as_i + p as_p; (p, j) of op(B) at b + j bs_j + p bs_p
  const Index as_i = opa == GemmOp::kN ? 1 : lda, as_p = opa == GemmOp::kN ? lda : 1;
  const Index bs_j = opb == GemmOp::kN ? ldb : 1, bs_p = opb == GemmOp::kN ? 1 : ldb;
  for (Index j0 = 0; j0 < n; j0 += K::kNc) {
    const Index nb = std::min(K::kNc, n - j0), npan = (nb + NR - 1) / NR;
    for (Index p0 = 0; p0 < k; p0 += K::kKc) {
      const Index kc = std::min(K::kKc, k - p0);
      if (bp.size() < static_cast<std::size_t>(npan * NR * kc)) bp.resize(static_cast<std::size_t>(npan * NR * kc));
      for (Index jp = 0; jp < npan; ++jp) {
        const Index jc = j0 + jp * NR;
        K::pack_b(bp.data() + jp * NR * kc, b + jc * bs_j + p0 * bs_p, std::min(NR, nb - jp * NR), bs_j, bs_p, kc);
      }
      for (Index i0 = 0; i0 < m; i0 += K::kMc) {
        const Index mb = std::min(K::kMc, m - i0), mpan = (mb + MR - 1) / MR;
        if (ap.size() < static_cast<std::size_t>(mpan * MR * kc)) ap.resize(static_cast<std::size_t>(mpan * MR * kc));
        for (Index ip = 0; ip < mpan; ++ip) {
          const Index ic = i0 + ip * MR;
          K::pack_a(ap.data() + ip * MR * kc, a + ic * as_i + p0 * as_p, std::min(MR, mb - ip * MR), as_i, as_p, kc);
        }
        for (Index jp = 0; jp < npan; ++jp)
          for (Index ip = 0; ip < mpan; ++ip)
            K::tile(kc, ap.data() + ip * MR * kc, bp.data() + jp * NR * kc, c + (i0 + ip * MR) + (j0 + jp * NR) * ldc, ldc,
                    alpha, std::min(MR, mb - ip * MR), std::min(NR, nb - jp * NR));
      }
    }
  }
}

// One camera pair of a point in the Schur complement of a BAL-type block (2 residual rows, camera
// blocks of 9): X = P Fb, B += Faᵀ X with P 2 x 2, Fa and Fb 2 x 9, all row-major, and B a 9 x 9
// row-major block of S with row stride `stride` (ReducedSystem::eliminate_single; the same sums as
// its Eigen path, in 4-wide vectors with fused multiply-adds).
__attribute__((target("avx2,fma"))) inline void schur_pair_2x9_avx2(const double* P, const double* fa, const double* fb,
                                                                     double* B, Eigen::Index stride) {
  const __m256d p00 = _mm256_set1_pd(P[0]), p01 = _mm256_set1_pd(P[1]), p10 = _mm256_set1_pd(P[2]),
                p11 = _mm256_set1_pd(P[3]);
  const __m256d f0a = _mm256_loadu_pd(fb), f0b = _mm256_loadu_pd(fb + 4), f1a = _mm256_loadu_pd(fb + 9),
                f1b = _mm256_loadu_pd(fb + 13);
  const __m256d x0a = _mm256_fmadd_pd(p01, f1a, _mm256_mul_pd(p00, f0a));
  const __m256d x0b = _mm256_fmadd_pd(p01, f1b, _mm256_mul_pd(p00, f0b));
  const __m256d x1a = _mm256_fmadd_pd(p11, f1a, _mm256_mul_pd(p10, f0a));
  const __m256d x1b = _mm256_fmadd_pd(p11, f1b, _mm256_mul_pd(p10, f0b));
  const double x08 = std::fma(P[1], fb[17], P[0] * fb[8]), x18 = std::fma(P[3], fb[17], P[2] * fb[8]);
  for (int r = 0; r < 9; ++r) {
    double* br = B + r * stride;
    const __m256d a0 = _mm256_set1_pd(fa[r]), a1 = _mm256_set1_pd(fa[9 + r]);
    _mm256_storeu_pd(br, _mm256_fmadd_pd(a1, x1a, _mm256_fmadd_pd(a0, x0a, _mm256_loadu_pd(br))));
    _mm256_storeu_pd(br + 4, _mm256_fmadd_pd(a1, x1b, _mm256_fmadd_pd(a0, x0b, _mm256_loadu_pd(br + 4))));
    br[8] = std::fma(fa[9 + r], x18, std::fma(fa[r], x08, br[8]));
  }
}
// The same pair update with 8-wide vectors (AVX-512F): one vector and one scalar per row of 9.
__attribute__((target("avx512f"))) inline void schur_pair_2x9_avx512(const double* P, const double* fa, const double* fb,
                                                                     double* B, Eigen::Index stride) {
  const __m512d p00 = _mm512_set1_pd(P[0]), p01 = _mm512_set1_pd(P[1]), p10 = _mm512_set1_pd(P[2]),
                p11 = _mm512_set1_pd(P[3]);
  const __m512d f0 = _mm512_loadu_pd(fb), f1 = _mm512_loadu_pd(fb + 9);
  const __m512d x0 = _mm512_fmadd_pd(p01, f1, _mm512_mul_pd(p00, f0));
  const __m512d x1 = _mm512_fmadd_pd(p11, f1, _mm512_mul_pd(p10, f0));
  const double x08 = std::fma(P[1], fb[17], P[0] * fb[8]), x18 = std::fma(P[3], fb[17], P[2] * fb[8]);
  for (int r = 0; r < 9; ++r) {
    double* br = B + r * stride;
    const __m512d a0 = _mm512_set1_pd(fa[r]), a1 = _mm512_set1_pd(fa[9 + r]);
    _mm512_storeu_pd(br, _mm512_fmadd_pd(a1, x1, _mm512_fmadd_pd(a0, x0, _mm512_loadu_pd(br))));
    br[8] = std::fma(fa[9 + r], x18, std::fma(fa[r], x08, br[8]));
  }
}
#endif

/// C (m x n at `c`, leading dimension ldc) += alpha op(A) op(B), op(A) m x k and op(B) k x n, all
/// column-major (A: lda, B: ldb). C must not overlap A or B. Double: the widest SIMD kernel
/// available (see above), else Eigen's product.
template <class Scalar>
void gemm(Eigen::Index m, Eigen::Index n, Eigen::Index k, Scalar alpha, const Scalar* a, Eigen::Index lda, GemmOp opa,
          const Scalar* b, Eigen::Index ldb, GemmOp opb, Scalar* c, Eigen::Index ldc) {
  if (m <= 0 || n <= 0 || k <= 0) return;
#ifdef ISO_SOLVE_HAVE_AVX2_KERNEL
  if constexpr (std::is_same_v<Scalar, double>) {
    const int level = dense_kernel_level();
    if (level == 2) {
      gemm_packed<GemmAvx512>(m, n, k, alpha, a, lda, opa, b, ldb, opb, c, ldc);
      return;
    }
    if (level == 1) {
      gemm_packed<GemmAvx2>(m, n, k, alpha, a, lda, opa, b, ldb, opb, c, ldc);
      return;
    }
  }
#endif
  gemm_eigen(m, n, k, alpha, a, lda, opa, b, ldb, opb, c, ldc);
}

}  // namespace iso::solve::detail
