#pragma once
// The normal equations N δx = -g with Schur elimination of the e blocks (when there are any) and the
// reduced system S solved dense, sparse or by PCG. Private to module solve.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#ifdef ISO_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/solve/detail/buffer.hpp"
#include "iso/solve/detail/dense_factor.hpp"
#include "iso/solve/detail/dense_kernel.hpp"
#include "iso/solve/detail/normal_equations.hpp"
#include "iso/solve/detail/parallel.hpp"
#include "iso/solve/linear.hpp"

namespace iso::solve::detail {

template <class Lazy = void>
class ReducedSystemT {
 public:
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  ReducedSystemT(const Structure& st, linear::ReducedSolver solver) : st_(st), solver_(solver) {
    s_.assign(static_cast<std::size_t>(st.s_size), 0.0);
    const int ne = st.num_vars - st.num_f;
    detect_single_slot();
#ifdef ISO_HAVE_CHOLMOD
    ldlt_.cholmod().print = 0;  // a library does not print (CHOLMOD warns on stdout by default)
#endif
    if (!single_slot_) w_.assign(static_cast<std::size_t>(st.w_size), 0.0);
    e_bad_.assign(static_cast<std::size_t>(ne), 0);
    vinv_off_.resize(static_cast<std::size_t>(ne));
    Idx o = 0;
    for (int j = 0; j < ne; ++j) {
      vinv_off_[static_cast<std::size_t>(j)] = o;
      const int t = st.tsize[static_cast<std::size_t>(st.num_f + j)];
      o += static_cast<Idx>(t) * t;
    }
    vinv_.assign(static_cast<std::size_t>(o), 0.0);
    ge_.assign(static_cast<std::size_t>(st.n_dim - st.nf_dim), 0.0);
  }
  ReducedSystemT(const ReducedSystemT&) = delete;
  ReducedSystemT& operator=(const ReducedSystemT&) = delete;

  /// Build S and the reduced gradient for N + diag(D) from the linearisation.
  void build(const Linearization& lin, const Eigen::Ref<const Vec>& D, int threads) {
    const int ne = st_.num_vars - st_.num_f;
    const int nt = std::max(1, threads);
    threads_ = nt;  // the dense factorisation, solves and selected inversion use as many
    s_factored_ = false;
    bufs_.resize(static_cast<std::size_t>(nt - 1));
    for (auto& b : bufs_)
      if (b.size() != s_.size()) b.assign(s_.size(), 0.0);
    // S and the per-thread accumulators zeroed where S is stored (dense: the upper blocks only)
    for_stored(nt, [&](Idx b, Idx e) {
      std::fill(s_.begin() + b, s_.begin() + e, 0.0);
      for (auto& bb : bufs_) std::fill(bb.begin() + b, bb.begin() + e, 0.0);
    });
    std::vector<Vec> gf(static_cast<std::size_t>(nt), Vec::Zero(st_.nf_dim));
    std::vector<Vec> gred(static_cast<std::size_t>(nt), Vec::Zero(st_.nf_dim));
    auto buf = [&](int t) { return t == 0 ? s_.data() : bufs_[static_cast<std::size_t>(t - 1)].data(); };
    std::fill(e_bad_.begin(), e_bad_.end(), 0);
    lin_ = &lin;
    const bool fixed239 = st_.uniform_rows == 2 && st_.uniform_e == 3 && st_.uniform_f == 9;
    const bool fixed236 = st_.uniform_rows == 2 && st_.uniform_e == 3 && st_.uniform_f == 6;
    // aerial blocks: image points on X0 and w (two 3-blocks per residual), points of 3
    const bool fixed233 = st_.uniform_rows == 2 && st_.uniform_e == 3 && st_.uniform_f == 3;
    auto eliminate_range = [&](int t, int b, int e) {
      if (single_slot_ && fixed239)
        eliminate_single<2, 3, 9>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)], gred[static_cast<std::size_t>(t)]);
      else if (single_slot_ && fixed236)
        eliminate_single<2, 3, 6>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)], gred[static_cast<std::size_t>(t)]);
      else if (single_slot_)
        eliminate_single<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)],
                                                                         gred[static_cast<std::size_t>(t)]);
      else if (fixed239)
        eliminate<2, 3, 9>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)], gred[static_cast<std::size_t>(t)]);
      else if (fixed236)
        eliminate<2, 3, 6>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)], gred[static_cast<std::size_t>(t)]);
      else if (fixed233)
        eliminate<2, 3, 3>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)], gred[static_cast<std::size_t>(t)]);
      else if (st_.uniform_e == 3 && st_.uniform_f == 3)  // aerial blocks with 3-row control-point residuals
        eliminate<Eigen::Dynamic, 3, 3>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)], gred[static_cast<std::size_t>(t)]);
      else if (st_.uniform_e == 3)  // points, mixed kept blocks
        eliminate<Eigen::Dynamic, 3, Eigen::Dynamic>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)],
                                                     gred[static_cast<std::size_t>(t)]);
      else
        eliminate<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>(lin, D, b, e, buf(t), gf[static_cast<std::size_t>(t)],
                                                                  gred[static_cast<std::size_t>(t)]);
    };
    // single-slot: ranges of equal Schur work (the points differ in their number of rays; the
    // ranges are fixed for a thread count, so the result is deterministic)
    if (single_slot_ && nt > 1) parallel_for_weighted(nt, e_cost_, eliminate_range);
    else parallel_for(nt, ne, eliminate_range);
    const int nfree = static_cast<int>(st_.free_res.size());
    if (nfree > 0) {
      parallel_for(nt, nfree, [&](int t, int b, int e) {
        for (int k = b; k < e; ++k)
          add_ff<Eigen::Dynamic, Eigen::Dynamic>(lin, st_.free_res[static_cast<std::size_t>(k)], buf(t), gf[static_cast<std::size_t>(t)]);
      });
    }
    if (!bufs_.empty())
      for_stored(nt, [&](Idx b, Idx e) {
        for (const auto& bb : bufs_)  // in thread order, as every element: the same sums for any split
          for (Idx i = b; i < e; ++i) s_[static_cast<std::size_t>(i)] += bb[static_cast<std::size_t>(i)];
      });
    g_f_ = Vec::Zero(st_.nf_dim);
    rhs_ = Vec::Zero(st_.nf_dim);
    for (int t = 0; t < nt; ++t) {
      g_f_ += gf[static_cast<std::size_t>(t)];
      rhs_ += gred[static_cast<std::size_t>(t)];
    }
    rhs_ += g_f_;  // reduced gradient g_f - W V⁻¹ g_e
    // diagonal of the f blocks
    for (int a = 0; a < st_.num_f; ++a) {
      const int ta = st_.tsize[static_cast<std::size_t>(a)], off = st_.offset[static_cast<std::size_t>(a)];
      double* B = s_.data() + st_.diag_off[static_cast<std::size_t>(a)];
      const Idx stride = st_.stride(a);
      for (int i = 0; i < ta; ++i) B[i * stride + i] += D[off + i];
      // the single-slot kernel accumulates the upper triangle of a diagonal block only
      for (int i = 0; i < ta; ++i)
        for (int k = 0; k < i; ++k) B[i * stride + k] = B[k * stride + i];
    }
  }

  /// Frees the per-thread accumulators of S (kept by `build` for the next iteration): after the
  /// only build of a covariance computation, their huge-page mappings go back to the buffer cache,
  /// where the factor and the inverse pick them up instead of fresh memory.
  void release_accumulators() { std::vector<BigVector<double>>().swap(bufs_); }

  /// Index of an e block whose N_ee is singular, or -1.
  int bad_e_block() const {
    for (std::size_t j = 0; j < e_bad_.size(); ++j)
      if (e_bad_[j]) return static_cast<int>(j);
    return -1;
  }

  /// Factorise S (dense LLT or sparse LDLT). PCG: no-op. Afterwards min_relative_pivot() tells how
  /// close S came to singular.
  core::Status factorize() {
    min_rel_pivot_ = 1.0;
    min_rel_pivot_index_ = -1;
    if (st_.nf_dim == 0 || solver_ == linear::ReducedSolver::kPcg) return {};
    const Idx n = st_.nf_dim;
    diag_s(sdiag_);
    if (solver_ == linear::ReducedSolver::kDense) {
      // in place: S is not needed after its factorisation (the next step builds it again), so the
      // factor needs no second n² buffer (64 MB for FW1) nor a copy per iteration; reads the lower
      // triangle (= the stored upper blocks, transposed). dense_s() is unavailable from here on.
      s_factored_ = true;
      if (!dense_cholesky(s_.data(), n, threads_)) {  // blocked, parallel (dense_factor.hpp)
        min_rel_pivot_ = 0.0;
        return core::Status::rank_deficient("reduced normal equations are not positive definite");
      }
      for (Idx i = 0; i < n; ++i) {
        const double l = s_[static_cast<std::size_t>(i * n + i)];
        note_pivot(i, l * l);
      }
      return {};
    }
    if (!sparse_ready_) {
      std::vector<Eigen::Triplet<double>> trip;
      for (const auto& pr : st_.pairs) {
        const int ta = st_.tsize[static_cast<std::size_t>(pr.a)], tb = st_.tsize[static_cast<std::size_t>(pr.b)];
        const int oa = st_.offset[static_cast<std::size_t>(pr.a)], ob = st_.offset[static_cast<std::size_t>(pr.b)];
        for (int i = 0; i < ta; ++i)
          for (int j = 0; j < tb; ++j) {
            const int row = ob + j, col = oa + i;  // transposed: lower triangle
            if (row < col) continue;
            trip.emplace_back(row, col, static_cast<double>(pr.off + static_cast<Idx>(i) * tb + j) + 0.25);
          }
      }
      sp_.resize(st_.nf_dim, st_.nf_dim);
      sp_.setFromTriplets(trip.begin(), trip.end());
      sp_.makeCompressed();
      sp_map_.resize(static_cast<std::size_t>(sp_.nonZeros()));
      for (Idx k = 0; k < sp_.nonZeros(); ++k) sp_map_[static_cast<std::size_t>(k)] = static_cast<Idx>(sp_.valuePtr()[k]);
      fill_sparse();
      ldlt_.analyzePattern(sp_);
      sparse_ready_ = true;
    } else {
      fill_sparse();
    }
    ldlt_.factorize(sp_);
#ifdef ISO_HAVE_CHOLMOD
    // CHOLMOD stops at the first non-positive pivot (no relative pivot threshold as below)
    if (ldlt_.info() != Eigen::Success) {
      min_rel_pivot_ = 0.0;
      return core::Status::rank_deficient("reduced normal equations are not positive definite (CHOLMOD supernodal Cholesky failed)");
    }
    {  // the diagonal of the supernodal factor P S Pᵀ = L Lᵀ: column k of supernode sn at (k - k0, k - k0)
      const cholmod_factor* f = ldlt_.factor();
      const auto* super = static_cast<const int*>(f->super);
      const auto* pi = static_cast<const int*>(f->pi);
      const auto* px = static_cast<const int*>(f->px);
      const auto* Lx = static_cast<const double*>(f->x);
      const auto* perm = static_cast<const int*>(f->Perm);
      for (int sn = 0; sn < static_cast<int>(f->nsuper); ++sn) {
        const int nsrow = pi[sn + 1] - pi[sn];
        for (int k = super[sn]; k < super[sn + 1]; ++k) {
          const double l = Lx[px[sn] + static_cast<Idx>(k - super[sn]) * nsrow + (k - super[sn])];
          note_pivot(perm != nullptr ? perm[k] : k, l * l);
        }
      }
    }
#else
    if (ldlt_.info() != Eigen::Success) {
      min_rel_pivot_ = 0.0;
      return core::Status::rank_deficient("sparse factorisation of the reduced system failed");
    }
    {  // P S Pᵀ = L D Lᵀ: the pivot of old index i is D at Pinv(i)
      const Vec d = ldlt_.vectorD();
      const auto& pinv = ldlt_.permutationPinv().indices();
      for (Idx i = 0; i < n; ++i) note_pivot(i, d[pinv.size() == n ? pinv[i] : i]);
    }
    if (min_rel_pivot_ <= 1e-14) return core::Status::rank_deficient("reduced normal equations are not positive definite");
#endif
    return {};
  }

  /// Smallest relative pivot ρ_i = pivot_i / S_ii of the last factorize() (dense: L_ii² of S = L Lᵀ;
  /// sparse: of the permuted factor), i.e. the pivots of the Jacobi-scaled S D⁻½ S D⁻½, in (0, 1]
  /// for a positive definite S, 0 after a failed factorisation, 1 without one (PCG). ρ_i bounds the
  /// smallest eigenvalue of the scaled S from above, so a rank defect shows as ρ_min ~ 1e-13; a
  /// healthy network has ρ_min well above 1e-8 (the datum check runs its rank analysis only below).
  double min_relative_pivot() const noexcept { return min_rel_pivot_; }
  /// An upper bound of the smallest eigenvalue of the Jacobi-scaled S̃ = D⁻½ S D⁻½ (D = diag S of
  /// the last factorize()), by block inverse iteration with the factor: X (n x 4, a fixed
  /// pseudo-random start) orthonormalised, X <- S̃⁻¹ X three times, then 1 / λ_max(Xᵀ S̃⁻¹ X) (a
  /// Rayleigh quotient of S̃⁻¹, so never below λ_min; a direction with eigenvalue λ grows by 1/λ
  /// per step, so a near-null one dominates after the first). The pivots alone miss near defects
  /// whose null vector barely touches the unknowns eliminated last (a pivot is λ_min / v_k²).
  /// Cost: 16 solves with the factor, in blocks of 4. Precondition: a successful factorize();
  /// PCG (no factor): 1.
  double min_scaled_eigenvalue_estimate() const {
    const Idx n = st_.nf_dim;
    if (n == 0 || solver_ == linear::ReducedSolver::kPcg || sdiag_.size() != n) return 1.0;
    const Idx m = std::min<Idx>(n, 4);
    const Vec sq = sdiag_.cwiseMax(0.0).cwiseSqrt();  // S̃⁻¹ x = D^½ S⁻¹ D^½ x
    Eigen::MatrixXd X(n, m);
    std::mt19937 rng(0x15053u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Idx c = 0; c < m; ++c)
      for (Idx i = 0; i < n; ++i) X(i, c) = u(rng);
    auto apply = [&](const Eigen::MatrixXd& A) -> Eigen::MatrixXd {
      Eigen::MatrixXd B = sq.asDiagonal() * A;
      B = solve_reduced(B);
      return sq.asDiagonal() * B;
    };
    auto orthonormalise = [&](Eigen::MatrixXd& A) {
      Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
      A = qr.householderQ() * Eigen::MatrixXd::Identity(n, m);
    };
    orthonormalise(X);
    for (int it = 0; it < 3; ++it) {
      X = apply(X);
      if (!X.allFinite()) return 0.0;
      orthonormalise(X);
    }
    const Eigen::MatrixXd Y = apply(X);
    const Eigen::MatrixXd H = X.transpose() * Y;
    const double top = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (H + H.transpose()), Eigen::EigenvaluesOnly)
                           .eigenvalues()
                           .maxCoeff();
    return top > 0 && std::isfinite(top) ? 1.0 / top : 0.0;
  }

  /// Unknown (reduced-system coordinate) of min_relative_pivot(), -1 when none.
  Idx min_relative_pivot_index() const noexcept { return min_rel_pivot_index_; }

  /// diag(S) (stored S, before a dense factorisation overwrites it).
  void diag_s(Vec& d) const {
    const Idx n = st_.nf_dim;
    d.resize(n);
    if (st_.dense) {
      for (Idx i = 0; i < n; ++i) d[i] = s_[static_cast<std::size_t>(i * n + i)];
      return;
    }
    for (int a = 0; a < st_.num_f; ++a) {
      const int t = st_.tsize[static_cast<std::size_t>(a)], o = st_.offset[static_cast<std::size_t>(a)];
      for (int r = 0; r < t; ++r) d[o + r] = s_[static_cast<std::size_t>(st_.diag_off[static_cast<std::size_t>(a)] + static_cast<Idx>(r) * t + r)];
    }
  }

  /// S as a sparse symmetric matrix, lower triangle, from the stored blocks (for the rank analysis of
  /// large systems). Precondition: has_s().
  Eigen::SparseMatrix<double> sparse_s_lower() const {
    const Idx n = st_.nf_dim;
    std::vector<Eigen::Triplet<double>> trip;
    if (st_.dense) {
      for (Idx c = 0; c < n; ++c)
        for (Idx r = c; r < n; ++r) {
          const double v = s_[static_cast<std::size_t>(c * n + r)];
          if (v != 0.0) trip.emplace_back(static_cast<int>(r), static_cast<int>(c), v);
        }
    } else {
      for (const auto& pr : st_.pairs) {
        const int ta = st_.tsize[static_cast<std::size_t>(pr.a)], tb = st_.tsize[static_cast<std::size_t>(pr.b)];
        const int oa = st_.offset[static_cast<std::size_t>(pr.a)], ob = st_.offset[static_cast<std::size_t>(pr.b)];
        for (int i = 0; i < ta; ++i)
          for (int j = 0; j < tb; ++j) {
            const int row = ob + j, col = oa + i;
            if (row < col) continue;
            trip.emplace_back(row, col, s_[static_cast<std::size_t>(pr.off + static_cast<Idx>(i) * tb + j)]);
          }
      }
    }
    Eigen::SparseMatrix<double> S(n, n);
    S.setFromTriplets(trip.begin(), trip.end());
    return S;
  }

  /// Solve S X = B with the factorisation (dense / sparse) or PCG column by column.
  Eigen::MatrixXd solve_reduced(const Eigen::MatrixXd& B, int* iterations = nullptr, int max_it = 500,
                                double tol = 1e-9) const {
    if (st_.nf_dim == 0) return Eigen::MatrixXd(0, B.cols());
    if (solver_ == linear::ReducedSolver::kDense) {
      Eigen::MatrixXd X = B;
      dense_cholesky_solve_in_place(s_.data(), st_.nf_dim, X, threads_);
      return X;
    }
    if (solver_ == linear::ReducedSolver::kSparse) return ldlt_.solve(B);
    Eigen::MatrixXd X(B.rows(), B.cols());
    int it_total = 0;
    for (Idx c = 0; c < B.cols(); ++c) {
      int it = 0;
      X.col(c) = pcg(B.col(c), max_it, tol, it);
      it_total += it;
    }
    if (iterations) *iterations = it_total;
    return X;
  }

  /// Full step: dx = -(N + D)⁻¹ g (tangent, current scaling). Precondition: build + factorize.
  Vec solve_step(int threads, int& linear_iterations, int max_it, double tol) const {
    Vec dx;
    solve_step(dx, threads, linear_iterations, max_it, tol);
    return dx;
  }
  /// As above into `dx` (resized to n only when its size differs: no allocation per iteration).
  void solve_step(Vec& dx, int threads, int& linear_iterations, int max_it, double tol) const {
    if (dx.size() != st_.n_dim) dx.resize(st_.n_dim);
    linear_iterations = 1;
    if (st_.nf_dim > 0) {
      if (solver_ == linear::ReducedSolver::kDense) {
        auto head = dx.head(st_.nf_dim);
        head = -rhs_;
        dense_cholesky_solve_in_place(s_.data(), st_.nf_dim, head, threads_);
      } else {
        Eigen::MatrixXd b = -rhs_;
        dx.head(st_.nf_dim) = solve_reduced(b, &linear_iterations, max_it, tol).col(0);
      }
    }
    back_substitute(dx, threads);
  }

  /// dx_e = -V⁻¹ (g_e + Wᵀ dx_f) for every e block.
  void back_substitute(Vec& dx, int threads) const {
    const int ne = st_.num_vars - st_.num_f;
    if (single_slot_) {
      const bool fixed239 = st_.uniform_rows == 2 && st_.uniform_e == 3 && st_.uniform_f == 9;
      const bool fixed236 = st_.uniform_rows == 2 && st_.uniform_e == 3 && st_.uniform_f == 6;
      parallel_chunks(threads, ne, kPointGrain, [&](int, int b, int e) {
        if (fixed239) back_substitute_single<2, 3, 9>(dx, b, e);
        else if (fixed236) back_substitute_single<2, 3, 6>(dx, b, e);
        else back_substitute_single<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>(dx, b, e);
      });
      return;
    }
    const bool fixed33 = st_.uniform_e == 3 && st_.uniform_f == 3;
    parallel_chunks(threads, ne, kPointGrain, [&](int, int b, int e) {
      if (fixed33) back_substitute_general<3, 3>(dx, b, e);
      else back_substitute_general<Eigen::Dynamic, Eigen::Dynamic>(dx, b, e);
    });
  }

  // A dense n x n inverse X of S, written into the storage of S's pattern (the full matrix when
  // S is stored dense, else the row-major blocks of the pattern pairs).
  void scatter_on_pattern(const Eigen::MatrixXd& X, BigVector<double>& out) const {
    const Idx n = st_.nf_dim;
    if (st_.dense) {
      Eigen::Map<Eigen::MatrixXd>(out.data(), n, n) = X;
      return;
    }
    for (const auto& pr : st_.pairs) {
      const int ta = st_.tsize[static_cast<std::size_t>(pr.a)], tb = st_.tsize[static_cast<std::size_t>(pr.b)];
      Eigen::Map<RowMat>(out.data() + pr.off, ta, tb) =
          X.block(st_.offset[static_cast<std::size_t>(pr.a)], st_.offset[static_cast<std::size_t>(pr.b)], ta, tb);
    }
  }

  /// S⁻¹ on the stored block pattern of S (the layout of the S buffer: every block of st.pairs, or
  /// the full matrix in dense mode), from the factorisation of the last factorize(). Sparse: the
  /// Takahashi recurrence on the Cholesky factor L (its entries only, never the dense inverse):
  /// with P S Pᵀ = L D Lᵀ (L unit lower) and Z = (P S Pᵀ)⁻¹, for j = n-1 .. 0 and R_j the rows of
  /// column j of L below the diagonal,
  ///   Z_ij = -Σ_{k∈R_j} Z_ik L_kj  (i ∈ R_j),   Z_jj = 1/d_j - Σ_{k∈R_j} L_kj Z_kj,
  /// where every Z_ik needed lies in the pattern of L (the rows of a column form a clique of the
  /// filled graph). Cost of the order of the factorisation (CHOLMOD: per supernode, dense blocks).
  /// Dense: the same recurrence by column blocks (the full inverse).
  BigVector<double> inverse_on_pattern() const {
    BigVector<double> out(s_.size(), 0.0);  // huge pages (64 MB for FW1's n = 2830), reused from the buffer cache
    const Idx n = st_.nf_dim;
    if (n == 0) return out;
    if (solver_ == linear::ReducedSolver::kDense) {
      // the same recurrence on the dense factor S = L Lᵀ, by column blocks (dense_factor.hpp; the
      // full inverse), straight into `out` when S is stored dense
      if (st_.dense) {
        dense_inverse_from_cholesky(s_.data(), n, out.data(), threads_);
        return out;
      }
      Eigen::MatrixXd X(n, n);
      dense_inverse_from_cholesky(s_.data(), n, X.data(), threads_);
      scatter_on_pattern(X, out);
      return out;
    }
    if (solver_ == linear::ReducedSolver::kPcg) {
      Eigen::MatrixXd X = solve_reduced(Eigen::MatrixXd::Identity(n, n));
      scatter_on_pattern(X, out);
      return out;
    }
#ifdef ISO_HAVE_CHOLMOD
    // Supernodal form of the recurrence on CHOLMOD's factor (P S Pᵀ = L Lᵀ, supernodes of columns
    // D with rows R below): U = L_RD L_DD⁻¹, Z_RD = -Z_RR U, Z_DD = L_DD⁻ᵀ L_DD⁻¹ - Uᵀ Z_RD; Z_RR
    // is gathered from the supernodes of later columns (R is a clique of the filled graph).
    const cholmod_factor* f = const_cast<CholmodFactor&>(ldlt_).factor();
    const int ns = static_cast<int>(f->nsuper);
    const auto* super = static_cast<const int*>(f->super);
    const auto* pi = static_cast<const int*>(f->pi);
    const auto* px = static_cast<const int*>(f->px);
    const auto* Ls = static_cast<const int*>(f->s);
    const auto* Lx = static_cast<const double*>(f->x);
    const auto* perm = static_cast<const int*>(f->Perm);
    std::vector<double> Z(f->xsize, 0.0);
    std::vector<int> col_super(static_cast<std::size_t>(n)), map(static_cast<std::size_t>(n), -1);
    std::vector<Idx> new_of(static_cast<std::size_t>(n));
    for (Idx k = 0; k < n; ++k) new_of[static_cast<std::size_t>(perm[k])] = k;
    for (int sn = 0; sn < ns; ++sn)
      for (int k = super[sn]; k < super[sn + 1]; ++k) col_super[static_cast<std::size_t>(k)] = sn;
    using Mat = Eigen::MatrixXd;
    using CMap = Eigen::Map<const Mat, 0, Eigen::OuterStride<>>;
    using ZMap = Eigen::Map<Mat, 0, Eigen::OuterStride<>>;
    Mat Zrr, U, Zrd, Wi;
    for (int sn = ns - 1; sn >= 0; --sn) {
      const int nc = super[sn + 1] - super[sn], nsrow = pi[sn + 1] - pi[sn], nr = nsrow - nc;
      const int* rows = Ls + pi[sn];
      const CMap Lb(Lx + px[sn], nsrow, nc, Eigen::OuterStride<>(nsrow));
      Wi = Lb.topRows(nc).template triangularView<Eigen::Lower>().solve(Mat::Identity(nc, nc));
      ZMap Zb(Z.data() + px[sn], nsrow, nc, Eigen::OuterStride<>(nsrow));
      if (nr == 0) {
        Zb.topRows(nc).noalias() = Wi.transpose() * Wi;
        continue;
      }
      U.noalias() = Lb.bottomRows(nr) * Wi;
      Zrr.resize(nr, nr);
      for (int t = 0; t < nr;) {
        const int s2 = col_super[static_cast<std::size_t>(rows[nc + t])];
        const int nsrow2 = pi[s2 + 1] - pi[s2];
        const int* rows2 = Ls + pi[s2];
        for (int q = 0; q < nsrow2; ++q) map[static_cast<std::size_t>(rows2[q])] = q;
        for (; t < nr && col_super[static_cast<std::size_t>(rows[nc + t])] == s2; ++t) {
          const double* zc = Z.data() + px[s2] + static_cast<Idx>(rows[nc + t] - super[s2]) * nsrow2;
          for (int u = t; u < nr; ++u) Zrr(u, t) = Zrr(t, u) = zc[map[static_cast<std::size_t>(rows[nc + u])]];
        }
        for (int q = 0; q < nsrow2; ++q) map[static_cast<std::size_t>(rows2[q])] = -1;
      }
      Zrd.noalias() = -Zrr * U;
      Zb.bottomRows(nr) = Zrd;
      Zb.topRows(nc).noalias() = Wi.transpose() * Wi;
      Zb.topRows(nc).noalias() -= U.transpose() * Zrd;
    }
    auto zat = [&](Idx r, Idx c) -> double {  // Z of the permuted indices of S entry (r, c)
      Idx i = new_of[static_cast<std::size_t>(r)], k = new_of[static_cast<std::size_t>(c)];
      if (i < k) std::swap(i, k);
      const int sn = col_super[static_cast<std::size_t>(k)], nsrow = pi[sn + 1] - pi[sn];
      const int* b = Ls + pi[sn] + (k - super[sn]);  // rows of the supernode, sorted, from row k on
      const int* e = Ls + pi[sn + 1];
      const int* it = std::lower_bound(b, e, static_cast<int>(i));
      return it != e && *it == i ? Z[static_cast<std::size_t>(px[sn] + (k - super[sn]) * nsrow + (it - (Ls + pi[sn])))] : 0.0;
    };
#else
    // unit lower factor, strictly lower CSC (rows sorted), d, and the permutation new_of[old]
    std::vector<Idx> cp, ri;
    std::vector<double> lx, d;
    std::vector<Idx> new_of(static_cast<std::size_t>(n));
    unit_factor(cp, ri, lx, d, new_of);
    std::vector<double> z(lx.size(), 0.0), zd(static_cast<std::size_t>(n), 0.0), sacc;
    std::vector<Idx> pos(static_cast<std::size_t>(n), -1);
    for (Idx j = n - 1; j >= 0; --j) {
      const Idx p0 = cp[static_cast<std::size_t>(j)], p1 = cp[static_cast<std::size_t>(j) + 1], m = p1 - p0;
      for (Idx t = 0; t < m; ++t) pos[static_cast<std::size_t>(ri[static_cast<std::size_t>(p0 + t)])] = t;
      sacc.assign(static_cast<std::size_t>(m), 0.0);
      for (Idx tk = 0; tk < m; ++tk) {  // column k of Z restricted to the rows R_j
        const Idx k = ri[static_cast<std::size_t>(p0 + tk)];
        const double lk = lx[static_cast<std::size_t>(p0 + tk)];
        sacc[static_cast<std::size_t>(tk)] += zd[static_cast<std::size_t>(k)] * lk;
        for (Idx q = cp[static_cast<std::size_t>(k)]; q < cp[static_cast<std::size_t>(k) + 1]; ++q) {
          const Idx ti = pos[static_cast<std::size_t>(ri[static_cast<std::size_t>(q)])];
          if (ti < 0) continue;
          sacc[static_cast<std::size_t>(ti)] += z[static_cast<std::size_t>(q)] * lk;                                      // Z_ik L_kj, i > k
          sacc[static_cast<std::size_t>(tk)] += z[static_cast<std::size_t>(q)] * lx[static_cast<std::size_t>(p0 + ti)];  // Z_ki L_ij
        }
      }
      double djj = 1.0 / d[static_cast<std::size_t>(j)];
      for (Idx t = 0; t < m; ++t) {
        z[static_cast<std::size_t>(p0 + t)] = -sacc[static_cast<std::size_t>(t)];
        djj += sacc[static_cast<std::size_t>(t)] * lx[static_cast<std::size_t>(p0 + t)];
      }
      zd[static_cast<std::size_t>(j)] = djj;
      for (Idx t = 0; t < m; ++t) pos[static_cast<std::size_t>(ri[static_cast<std::size_t>(p0 + t)])] = -1;
    }
    auto zat = [&](Idx r, Idx c) -> double {  // Z of the permuted indices of S entry (r, c)
      Idx i = new_of[static_cast<std::size_t>(r)], k = new_of[static_cast<std::size_t>(c)];
      if (i == k) return zd[static_cast<std::size_t>(i)];
      if (i < k) std::swap(i, k);
      const auto b = ri.begin() + cp[static_cast<std::size_t>(k)], e = ri.begin() + cp[static_cast<std::size_t>(k) + 1];
      const auto it = std::lower_bound(b, e, i);
      return it != e && *it == i ? z[static_cast<std::size_t>(it - ri.begin())] : 0.0;  // off the pattern of L: S_rc = 0 there too
    };
#endif
    for (const auto& pr : st_.pairs) {
      const int ta = st_.tsize[static_cast<std::size_t>(pr.a)], tb = st_.tsize[static_cast<std::size_t>(pr.b)];
      const int oa = st_.offset[static_cast<std::size_t>(pr.a)], ob = st_.offset[static_cast<std::size_t>(pr.b)];
      for (int r = 0; r < ta; ++r)
        for (int c = 0; c < tb; ++c) out[static_cast<std::size_t>(pr.off + static_cast<Idx>(r) * tb + c)] = zat(oa + r, ob + c);
    }
    return out;
  }

  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> vinv(int j) const {
    const int te = st_.tsize[static_cast<std::size_t>(st_.num_f + j)];
    return {vinv_.data() + vinv_off_[static_cast<std::size_t>(j)], te, te};
  }
  /// The stored W block of neighbour entry p (row-major tsize(a) x te), or nullptr when W is not
  /// stored (single-slot structure: use w_block).
  const double* w_data(int p) const { return single_slot_ ? nullptr : w_.data() + st_.w_offset[static_cast<std::size_t>(p)]; }
  /// W block (f var a at nb position p of e block j): ta x te, row-major (a copy: when every
  /// residual of an e block has one f block, W = Fᵀ E is recomputed from the Jacobians, not stored).
  RowMat w_block(int p) const {
    const int a = st_.e_nb[static_cast<std::size_t>(p)];
    int j = static_cast<int>(std::upper_bound(st_.e_nb_begin.begin(), st_.e_nb_begin.end(), p) - st_.e_nb_begin.begin()) - 1;
    const int te = st_.tsize[static_cast<std::size_t>(st_.num_f + j)], ta = st_.tsize[static_cast<std::size_t>(a)];
    if (!single_slot_) return RowMat::ConstMapType(w_.data() + st_.w_offset[static_cast<std::size_t>(p)], ta, te);
    const int i = nb_res_[static_cast<std::size_t>(p)], m = rows_of(i);
    const double* jac = lin_->jacobian_values().data();
    RowMat::ConstMapType F(jac + st_.slot_jac[static_cast<std::size_t>(f_slot_[static_cast<std::size_t>(i)])], m, ta);
    RowMat::ConstMapType E(jac + st_.slot_jac[static_cast<std::size_t>(st_.res_e_slot[static_cast<std::size_t>(i)])], m, te);
    return F.transpose() * E;
  }
  const Vec& gradient_f() const noexcept { return g_f_; }
  Eigen::Map<const Vec> gradient_e() const { return {ge_.data(), static_cast<Idx>(ge_.size())}; }
  linear::ReducedSolver solver() const noexcept { return solver_; }
  /// False after a dense factorize(), which overwrites S with its factor, until the next build.
  bool has_s() const noexcept { return !s_factored_; }
  /// S as a dense symmetric matrix (for rank analysis; copies). Precondition: has_s().
  Eigen::MatrixXd dense_s() const {
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(st_.nf_dim, st_.nf_dim);
    if (st_.dense) {
      S = Eigen::Map<const Eigen::MatrixXd>(s_.data(), st_.nf_dim, st_.nf_dim);
      S.triangularView<Eigen::StrictlyUpper>() = S.transpose();
      return S;
    }
    for (const auto& pr : st_.pairs) {
      const int ta = st_.tsize[static_cast<std::size_t>(pr.a)], tb = st_.tsize[static_cast<std::size_t>(pr.b)];
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> B(s_.data() + pr.off, ta, tb);
      S.block(st_.offset[static_cast<std::size_t>(pr.a)], st_.offset[static_cast<std::size_t>(pr.b)], ta, tb) = B;
      if (pr.a != pr.b) S.block(st_.offset[static_cast<std::size_t>(pr.b)], st_.offset[static_cast<std::size_t>(pr.a)], tb, ta) = B.transpose();
    }
    return S;
  }

 private:

  // fn(b, e) on disjoint index ranges [b, e) of s_ that cover the stored part of S, in parallel
  // when S is large: for a dense S the upper blocks of its row-major rows (columns from the row
  // block's offset on: half the n² entries), else the whole block storage.
  template <class Fn>
  void for_stored(int threads, Fn&& fn) const {
    const Idx len = static_cast<Idx>(s_.size());
    const int nt = len >= (Idx{1} << 18) ? threads : 1;  // below 2 MB one thread (no hand-over)
    if (st_.dense) {
      const Idx n = st_.nf_dim;
      parallel_chunks(nt, st_.num_f, 8, [&](int, int a0, int a1) {
        for (int a = a0; a < a1; ++a) {
          const Idx o = st_.offset[static_cast<std::size_t>(a)], t = st_.tsize[static_cast<std::size_t>(a)];
          for (Idx r = o; r < o + t; ++r) fn(r * n + o, r * n + n);
        }
      });
      return;
    }
    constexpr Idx kGrain = Idx{1} << 16;
    parallel_chunks(nt, static_cast<int>((len + kGrain - 1) / kGrain), 1,
                    [&](int c, int, int) { fn(c * kGrain, std::min(len, (c + 1) * kGrain)); });
  }

  int rows_of(int i) const {
    return (i + 1 < static_cast<int>(st_.row.size()) ? st_.row[static_cast<std::size_t>(i) + 1] : st_.num_rows) -
           st_.row[static_cast<std::size_t>(i)];
  }

  // Single-slot structure (BAL, image points with one pose block): every residual of an e block
  // has exactly one f block and the f blocks of one e block are distinct. Then per e block the
  // Schur complement is S_ab += F_aᵀ (δ_ab I - E_a V⁻¹ E_bᵀ) F_b over pairs of its residuals; the
  // F_aᵀ F_a terms, W = Fᵀ E and T = W V⁻¹ need not be formed or stored.
  void detect_single_slot() {
    const int ne = st_.num_vars - st_.num_f;
    const int nr = static_cast<int>(st_.res_id.size());
    single_slot_ = ne > 0;
    f_slot_.assign(static_cast<std::size_t>(nr), -1);
    for (int i = 0; i < nr && single_slot_; ++i) {
      if (st_.res_e_slot[static_cast<std::size_t>(i)] < 0) continue;
      int nf = 0;
      for (int s = st_.slot_begin[static_cast<std::size_t>(i)]; s < st_.slot_begin[static_cast<std::size_t>(i) + 1]; ++s) {
        const int v = st_.slot_var[static_cast<std::size_t>(s)];
        if (v >= 0 && v < st_.num_f) {
          ++nf;
          f_slot_[static_cast<std::size_t>(i)] = s;
        }
      }
      single_slot_ = nf == 1;
    }
    for (int j = 0; j < ne && single_slot_; ++j)
      single_slot_ = st_.e_res_begin[static_cast<std::size_t>(j) + 1] - st_.e_res_begin[static_cast<std::size_t>(j)] ==
                     st_.e_nb_begin[static_cast<std::size_t>(j) + 1] - st_.e_nb_begin[static_cast<std::size_t>(j)];
    if (!single_slot_) {
      f_slot_.clear();
      return;
    }
    e_cost_.assign(static_cast<std::size_t>(ne) + 1, 0);
    for (int j = 0; j < ne; ++j) {
      const long long n = st_.e_nb_begin[static_cast<std::size_t>(j) + 1] - st_.e_nb_begin[static_cast<std::size_t>(j)];
      e_cost_[static_cast<std::size_t>(j) + 1] = e_cost_[static_cast<std::size_t>(j)] + n * (n + 1) / 2 + 2 * n + 4;
    }
    nb_res_.assign(st_.e_nb.size(), -1);
    for (int j = 0; j < ne; ++j)
      for (int q = st_.e_res_begin[static_cast<std::size_t>(j)]; q < st_.e_res_begin[static_cast<std::size_t>(j) + 1]; ++q) {
        const int i = st_.e_res[static_cast<std::size_t>(q)];
        const int pos = st_.e_slot_pos[static_cast<std::size_t>(f_slot_[static_cast<std::size_t>(i)])];
        nb_res_[static_cast<std::size_t>(st_.e_nb_begin[static_cast<std::size_t>(j)] + pos)] = i;
      }
  }

  template <int kE, int kF>
  void back_substitute_general(Vec& dx, int jb, int je) const {
    using VecE = Eigen::Matrix<double, kE, 1>;
    using MatW = Eigen::Matrix<double, kF, kE, Eigen::RowMajor>;
    using MatV = Eigen::Matrix<double, kE, kE, Eigen::RowMajor>;
    for (int j = jb; j < je; ++j) {
      const int v = st_.num_f + j, te = st_.tsize[static_cast<std::size_t>(v)], off = st_.offset[static_cast<std::size_t>(v)];
      VecE acc = Eigen::Map<const VecE>(ge_.data() + (off - st_.nf_dim), te);
      for (int p = st_.e_nb_begin[static_cast<std::size_t>(j)]; p < st_.e_nb_begin[static_cast<std::size_t>(j) + 1]; ++p) {
        const int a = st_.e_nb[static_cast<std::size_t>(p)], ta = st_.tsize[static_cast<std::size_t>(a)];
        Eigen::Map<const MatW> W(w_.data() + st_.w_offset[static_cast<std::size_t>(p)], ta, te);
        acc.noalias() += W.transpose().lazyProduct(Eigen::Map<const Eigen::Matrix<double, kF, 1>>(dx.data() + st_.offset[static_cast<std::size_t>(a)], ta));
      }
      Eigen::Map<VecE>(dx.data() + off, te).noalias() =
          -(Eigen::Map<const MatV>(vinv_.data() + vinv_off_[static_cast<std::size_t>(j)], te, te).lazyProduct(acc));
    }
  }

#ifndef ISO_HAVE_CHOLMOD
  // SimplicialLDLT's factor as P S Pᵀ = L D Lᵀ: L unit lower, strictly lower CSC with sorted rows,
  // new_of[old index] = permuted index.
  void unit_factor(std::vector<Idx>& cp, std::vector<Idx>& ri, std::vector<double>& lx, std::vector<double>& d,
                   std::vector<Idx>& new_of) const {
    const Idx n = st_.nf_dim;
    cp.assign(static_cast<std::size_t>(n) + 1, 0);
    d.assign(static_cast<std::size_t>(n), 0.0);
    ri.clear();
    lx.clear();
    const auto& L = ldlt_.matrixL().nestedExpression();
    const auto& P = ldlt_.permutationP();
    for (Idx k = 0; k < n; ++k) new_of[static_cast<std::size_t>(k)] = P.indices()[k];
    std::vector<std::pair<Idx, double>> col;
    for (Idx j = 0; j < n; ++j) {
      col.clear();
      for (typename Eigen::SparseMatrix<double>::InnerIterator it(L, j); it; ++it)
        if (it.row() > j) col.emplace_back(it.row(), it.value());
      std::sort(col.begin(), col.end());
      for (const auto& [r, v] : col) {
        ri.push_back(r);
        lx.push_back(v);
      }
      cp[static_cast<std::size_t>(j) + 1] = static_cast<Idx>(ri.size());
    }
    const Vec dd = ldlt_.vectorD();
    for (Idx j = 0; j < n; ++j) d[static_cast<std::size_t>(j)] = dd[j];
  }
#endif

  // Single-slot back-substitution dx_e = -V⁻¹ (g_e + Σ E_kᵀ F_k dx_f) (Wᵀ dx_f from the Jacobians).
  template <int kR, int kE, int kF>
  void back_substitute_single(Vec& dx, int jb, int je) const {
    using MatE = Eigen::Matrix<double, kR, kE, Eigen::RowMajor>;
    using MatF = Eigen::Matrix<double, kR, kF, Eigen::RowMajor>;
    using MatV = Eigen::Matrix<double, kE, kE, Eigen::RowMajor>;
    using VecE = Eigen::Matrix<double, kE, 1>;
    using VecR = Eigen::Matrix<double, kR, 1>;
    const double* jac = lin_->jacobian_values().data();
    for (int j = jb; j < je; ++j) {
      const int v = st_.num_f + j, te = st_.tsize[static_cast<std::size_t>(v)], off = st_.offset[static_cast<std::size_t>(v)];
      VecE acc = Eigen::Map<const VecE>(ge_.data() + (off - st_.nf_dim), te);
      for (int q = st_.e_res_begin[static_cast<std::size_t>(j)]; q < st_.e_res_begin[static_cast<std::size_t>(j) + 1]; ++q) {
        const int i = st_.e_res[static_cast<std::size_t>(q)];
        const int m = rows_of(i), se = st_.res_e_slot[static_cast<std::size_t>(i)], sf = f_slot_[static_cast<std::size_t>(i)];
        const int a = st_.slot_var[static_cast<std::size_t>(sf)], ta = st_.tsize[static_cast<std::size_t>(a)];
        Eigen::Map<const MatF> F(jac + st_.slot_jac[static_cast<std::size_t>(sf)], m, ta);
        Eigen::Map<const MatE> E(jac + st_.slot_jac[static_cast<std::size_t>(se)], m, te);
        const VecR y = F.lazyProduct(Eigen::Map<const Eigen::Matrix<double, kF, 1>>(dx.data() + st_.offset[static_cast<std::size_t>(a)], ta));
        acc.noalias() += E.transpose().lazyProduct(y);
      }
      Eigen::Map<Eigen::Matrix<double, kE, 1>>(dx.data() + off, te).noalias() =
          -(Eigen::Map<const MatV>(vinv_.data() + vinv_off_[static_cast<std::size_t>(j)], te, te).lazyProduct(acc));
    }
  }

  // X = P F (P: m x m, F: m x tf, row-major) row by row as in add_at_x (vectorised even head).
  template <int kR, int kF, class Pm, class Fm, class Xm>
  static void p_times_f(const Pm& p, const Fm& f, Xm& x) {
    if constexpr (kR != Eigen::Dynamic && kF != Eigen::Dynamic) {
      constexpr int kV = kF - kF % 2;
      for (int i = 0; i < kR; ++i) {
        if constexpr (kV > 0) {
          Eigen::Matrix<double, 1, kV> acc = p(i, 0) * f.row(0).template head<kV>();
          for (int l = 1; l < kR; ++l) acc += p(i, l) * f.row(l).template head<kV>();
          x.row(i).template head<kV>() = acc;
        }
        if constexpr (kF % 2 != 0) {
          double t = p(i, 0) * f(0, kF - 1);
          for (int l = 1; l < kR; ++l) t += p(i, l) * f(l, kF - 1);
          x(i, kF - 1) = t;
        }
      }
    } else {
      x.noalias() = p.lazyProduct(f);
    }
  }

  // B += Aᵀ X (A: m x ta, X: m x tb, row-major) as row updates B_r += Σ_k A_kr X_k, which vectorise
  // along the contiguous rows (the coefficient-wise lazy product does not).
  template <int kR, int kF, class A, class X, class Bm>
  static void add_at_x(const A& a, const X& x, Bm& b) {
    if constexpr (kR != Eigen::Dynamic && kF != Eigen::Dynamic) {
      // an odd fixed row (9) is not vectorised by Eigen: the even head is (SSE2 pairs), the last
      // column is scalar
      constexpr int kV = kF - kF % 2;
      for (int r = 0; r < kF; ++r) {
        double* br = &b(r, 0);
        if constexpr (kV > 0) {
          Eigen::Map<Eigen::Matrix<double, 1, kV>> bv(br);
          Eigen::Matrix<double, 1, kV> acc = a(0, r) * x.row(0).template head<kV>();
          for (int k = 1; k < kR; ++k) acc += a(k, r) * x.row(k).template head<kV>();
          bv += acc;
        }
        if constexpr (kF % 2 != 0) {
          double t = a(0, r) * x(0, kF - 1);
          for (int k = 1; k < kR; ++k) t += a(k, r) * x(k, kF - 1);
          br[kF - 1] += t;
        }
      }
    } else {
      b.noalias() += a.transpose() * x;
    }
  }

  // Prefetch of the Jacobian blocks and residuals of e block j (single-slot), one e block ahead of
  // the elimination: the Jacobian (6 MB for ladybug-49) was written by the evaluation and is read
  // here once, and the first load of every point's blocks had waited for memory (18 % of the
  // per-point kernel's samples on one load).
  void prefetch_e_block(const double* jac, const double* res, int j) const {
#if defined(__GNUC__) || defined(__clang__)
    const auto lines = [](const double* p, int doubles) {
      for (int k = 0; k < doubles; k += 8) __builtin_prefetch(p + k);
      __builtin_prefetch(p + doubles - 1);
    };
    const int te = st_.tsize[static_cast<std::size_t>(st_.num_f + j)];
    for (int q = st_.e_res_begin[static_cast<std::size_t>(j)]; q < st_.e_res_begin[static_cast<std::size_t>(j) + 1]; ++q) {
      const int i = st_.e_res[static_cast<std::size_t>(q)], m = rows_of(i), sf = f_slot_[static_cast<std::size_t>(i)];
      lines(jac + st_.slot_jac[static_cast<std::size_t>(st_.res_e_slot[static_cast<std::size_t>(i)])], m * te);
      lines(jac + st_.slot_jac[static_cast<std::size_t>(sf)], m * st_.tsize[static_cast<std::size_t>(st_.slot_var[static_cast<std::size_t>(sf)])]);
      __builtin_prefetch(res + st_.row[static_cast<std::size_t>(i)]);
    }
#else
    static_cast<void>(jac);
    static_cast<void>(res);
    static_cast<void>(j);
#endif
  }

  // The per-point part of eliminate_single for 2-row residuals on 3-blocks (BAL, image points), in
  // scalars: V = Σ E_kᵀ E_k + diag(D) and g = Σ E_kᵀ r_k, the 3 x 3 Cholesky factor V = L Lᵀ and
  // V⁻¹ = L⁻ᵀ L⁻¹, then per residual Q_k = E_k V⁻¹ (into Q), gf += F_kᵀ r_k, gred -= F_kᵀ Q_k g and
  // its slot. True when V is singular (e_bad_ set, V⁻¹ = 0: no pair updates), with the test of the
  // general path: a pivot not above 1e-12 sqrt(max diag V).
  template <int kF, class QVec, class SlotVec>
  bool eliminate_point_2x3(const Linearization& lin, const Eigen::Ref<const Vec>& D, int j, int offe, int nb0, int n,
                           QVec& Q, SlotVec& slots, Vec& gf, Vec& gred) {
    using MatF = Eigen::Matrix<double, 2, kF, Eigen::RowMajor>;
    const double* jac = lin.jacobian_values().data();
    const double* res = lin.residuals().data();
    double v00 = D[offe], v11 = D[offe + 1], v22 = D[offe + 2], v01 = 0, v02 = 0, v12 = 0, g0 = 0, g1 = 0, g2 = 0;
    for (int p = 0; p < n; ++p) {
      const int i = nb_res_[static_cast<std::size_t>(nb0 + p)];
      const double* e = jac + st_.slot_jac[static_cast<std::size_t>(st_.res_e_slot[static_cast<std::size_t>(i)])];
      const double* r = res + st_.row[static_cast<std::size_t>(i)];
      v00 += e[0] * e[0] + e[3] * e[3];
      v01 += e[0] * e[1] + e[3] * e[4];
      v02 += e[0] * e[2] + e[3] * e[5];
      v11 += e[1] * e[1] + e[4] * e[4];
      v12 += e[1] * e[2] + e[4] * e[5];
      v22 += e[2] * e[2] + e[5] * e[5];
      g0 += e[0] * r[0] + e[3] * r[1];
      g1 += e[1] * r[0] + e[4] * r[1];
      g2 += e[2] * r[0] + e[5] * r[1];
    }
    double* ge = ge_.data() + (offe - st_.nf_dim);
    ge[0] = g0;
    ge[1] = g1;
    ge[2] = g2;
    double* vi = vinv_.data() + vinv_off_[static_cast<std::size_t>(j)];
    const double thr = 1e-12 * std::sqrt(std::max({v00, v11, v22}) + 1e-300);
    const double l00 = std::sqrt(v00), l10 = v01 / l00, l20 = v02 / l00;
    const double l11 = std::sqrt(v11 - l10 * l10), l21 = (v12 - l20 * l10) / l11;
    const double l22 = std::sqrt(v22 - l20 * l20 - l21 * l21);
    // NaN (a negative pivot under the root) fails the comparisons too
    const bool bad = !(l00 > thr && l11 > thr && l22 > thr);
    double w[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // V⁻¹, row-major
    if (bad) {
      e_bad_[static_cast<std::size_t>(j)] = 1;
    } else {
      // M = L⁻¹ (lower), V⁻¹ = Mᵀ M
      const double m00 = 1.0 / l00, m11 = 1.0 / l11, m22 = 1.0 / l22;
      const double m10 = -l10 * m00 * m11, m21 = -l21 * m11 * m22, m20 = -(l20 * m00 + l21 * m10) * m22;
      w[0] = m00 * m00 + m10 * m10 + m20 * m20;
      w[1] = w[3] = m11 * m10 + m21 * m20;
      w[2] = w[6] = m22 * m20;
      w[4] = m11 * m11 + m21 * m21;
      w[5] = w[7] = m22 * m21;
      w[8] = m22 * m22;
    }
    std::copy(w, w + 9, vi);
    Q.resize(static_cast<std::size_t>(n));
    slots.resize(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) {
      const int i = nb_res_[static_cast<std::size_t>(nb0 + p)];
      const int sf = f_slot_[static_cast<std::size_t>(i)], a = st_.slot_var[static_cast<std::size_t>(sf)];
      const int oa = st_.offset[static_cast<std::size_t>(a)];
      const double* e = jac + st_.slot_jac[static_cast<std::size_t>(st_.res_e_slot[static_cast<std::size_t>(i)])];
      const double* f = jac + st_.slot_jac[static_cast<std::size_t>(sf)];
      const double* r = res + st_.row[static_cast<std::size_t>(i)];
      slots[static_cast<std::size_t>(p)] = {e, f, 2, kF, st_.stride(a)};
      double* q = Q[static_cast<std::size_t>(p)].data();  // E V⁻¹ (2 x 3, row-major)
      for (int row = 0; row < 2; ++row)
        for (int c = 0; c < 3; ++c) q[3 * row + c] = e[3 * row] * w[c] + e[3 * row + 1] * w[3 + c] + e[3 * row + 2] * w[6 + c];
      // gf += Fᵀ r, gred -= Fᵀ (Q g)
      const double z0 = q[0] * g0 + q[1] * g1 + q[2] * g2, z1 = q[3] * g0 + q[4] * g1 + q[5] * g2;
      const Eigen::Map<const MatF> F(f);
      gf.segment(oa, kF).noalias() += F.transpose() * Eigen::Vector2d(r[0], r[1]);
      gred.segment(oa, kF).noalias() -= F.transpose() * Eigen::Vector2d(z0, z1);
    }
    return bad;
  }

  template <int kR, int kE, int kF>
  void eliminate_single(const Linearization& lin, const Eigen::Ref<const Vec>& D, int jb, int je, double* S, Vec& gf, Vec& gred) {
    using MatE = Eigen::Matrix<double, kR, kE, Eigen::RowMajor>;
    using MatF = Eigen::Matrix<double, kR, kF, Eigen::RowMajor>;
    using MatV = Eigen::Matrix<double, kE, kE, Eigen::RowMajor>;
    using MatR = Eigen::Matrix<double, kR, kR, Eigen::RowMajor>;
    using VecE = Eigen::Matrix<double, kE, 1>;
    using VecR = Eigen::Matrix<double, kR, 1>;
    const double* jac = lin.jacobian_values().data();
    const double* res = lin.residuals().data();
    std::vector<MatE, Eigen::aligned_allocator<MatE>> Q;  // E_k V⁻¹ per residual, reused across e blocks
    struct Slot {
      const double *e, *f;
      int m, tf;
      Idx stride;
    };
    std::vector<Slot> slots;
    // the camera-pair kernels of dense_kernel.hpp (2-row residuals, 3-blocks, 9-blocks): 1 AVX2+FMA, 2 AVX-512F
    [[maybe_unused]] const int simd_level = dense_kernel_level();
    for (int j = jb; j < je; ++j) {
      const int v = st_.num_f + j, te = st_.tsize[static_cast<std::size_t>(v)], offe = st_.offset[static_cast<std::size_t>(v)];
      const int nb0 = st_.e_nb_begin[static_cast<std::size_t>(j)], n = st_.e_nb_begin[static_cast<std::size_t>(j) + 1] - nb0;
      if (j + 1 < je) prefetch_e_block(jac, res, j + 1);
      if constexpr (kR == 2 && kE == 3 && kF != Eigen::Dynamic) {
        if (eliminate_point_2x3<kF>(lin, D, j, offe, nb0, n, Q, slots, gf, gred)) continue;
        Idx pp = st_.e_pair_begin[static_cast<std::size_t>(j)];
        for (int p = 0; p < n; ++p) {
          const Slot& sa = slots[static_cast<std::size_t>(p)];
          const double* qa = Q[static_cast<std::size_t>(p)].data();
          for (int q = p; q < n; ++q) {
            const Slot& sb = slots[static_cast<std::size_t>(q)];
            const double* eb = sb.e;
            // P = δ_pq I - Q_p E_qᵀ (2 x 2, row-major)
            double P[4] = {-(qa[0] * eb[0] + qa[1] * eb[1] + qa[2] * eb[2]), -(qa[0] * eb[3] + qa[1] * eb[4] + qa[2] * eb[5]),
                           -(qa[3] * eb[0] + qa[4] * eb[1] + qa[5] * eb[2]), -(qa[3] * eb[3] + qa[4] * eb[4] + qa[5] * eb[5])};
            if (q == p) {
              P[0] += 1.0;
              P[3] += 1.0;
            }
            double* const Bp = S + st_.e_pair_off[static_cast<std::size_t>(pp)];
            ++pp;
#ifdef ISO_SOLVE_HAVE_AVX2_KERNEL
            if constexpr (kF == 9) {
              if (simd_level == 2) {
                schur_pair_2x9_avx512(P, sa.f, sb.f, Bp, sb.stride);
                continue;
              }
              if (simd_level == 1) {
                schur_pair_2x9_avx2(P, sa.f, sb.f, Bp, sb.stride);
                continue;
              }
            }
#endif
            const Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>> Pm(P);
            Eigen::Map<const MatF> Fa(sa.f, 2, kF), Fb(sb.f, 2, kF);
            MatF X;
            p_times_f<kR, kF>(Pm, Fb, X);
            FBlock<kF> B(Bp, kF, kF, Eigen::OuterStride<>(sb.stride));
            add_at_x<kR, kF>(Fa, X, B);
          }
        }
        continue;
      }
      MatV V = MatV::Zero(te, te);
      VecE g = VecE::Zero(te);
      V.diagonal() += D.segment(offe, te);
      for (int p = 0; p < n; ++p) {
        const int i = nb_res_[static_cast<std::size_t>(nb0 + p)], m = rows_of(i);
        Eigen::Map<const MatE> E(jac + st_.slot_jac[static_cast<std::size_t>(st_.res_e_slot[static_cast<std::size_t>(i)])], m, te);
        Eigen::Map<const VecR> r(res + st_.row[static_cast<std::size_t>(i)], m);
        V.noalias() += E.transpose().lazyProduct(E);
        g.noalias() += E.transpose() * r;
      }
      Eigen::LLT<MatV> llt(V);
      Eigen::Map<MatV> Vi(vinv_.data() + vinv_off_[static_cast<std::size_t>(j)], te, te);
      Eigen::Map<VecE>(ge_.data() + (offe - st_.nf_dim), te) = g;
      const bool bad = llt.info() != Eigen::Success ||
                       !(llt.matrixLLT().diagonal().minCoeff() > 1e-12 * std::sqrt(V.diagonal().maxCoeff() + 1e-300));
      if (bad) {
        e_bad_[static_cast<std::size_t>(j)] = 1;
        Vi.setZero();
      } else {
        Vi = llt.solve(MatV::Identity(te, te));
      }
      Q.resize(static_cast<std::size_t>(n));
      slots.resize(static_cast<std::size_t>(n));
      for (int p = 0; p < n; ++p) {
        const int i = nb_res_[static_cast<std::size_t>(nb0 + p)], m = rows_of(i);
        const int sf = f_slot_[static_cast<std::size_t>(i)], a = st_.slot_var[static_cast<std::size_t>(sf)];
        const int ta = st_.tsize[static_cast<std::size_t>(a)], oa = st_.offset[static_cast<std::size_t>(a)];
        Eigen::Map<const MatE> E(jac + st_.slot_jac[static_cast<std::size_t>(st_.res_e_slot[static_cast<std::size_t>(i)])], m, te);
        Eigen::Map<const MatF> F(jac + st_.slot_jac[static_cast<std::size_t>(sf)], m, ta);
        Eigen::Map<const VecR> r(res + st_.row[static_cast<std::size_t>(i)], m);
        slots[static_cast<std::size_t>(p)] = Slot{E.data(), F.data(), m, ta, st_.stride(a)};
        auto& Qp = Q[static_cast<std::size_t>(p)];
        Qp.noalias() = E.lazyProduct(Vi);
        gf.segment(oa, ta).noalias() += F.transpose() * r;
        const VecR qg = Qp * g;
        gred.segment(oa, ta).noalias() -= F.transpose() * qg;
      }
      if (bad) continue;
      Idx pp = st_.e_pair_begin[static_cast<std::size_t>(j)];
      for (int p = 0; p < n; ++p) {
        const Slot& sa = slots[static_cast<std::size_t>(p)];
        Eigen::Map<const MatF> Fa(sa.f, sa.m, sa.tf);
        const auto& Qa = Q[static_cast<std::size_t>(p)];
        for (int q = p; q < n; ++q) {
          const Slot& sb = slots[static_cast<std::size_t>(q)];
          Eigen::Map<const MatE> Eb(sb.e, sb.m, te);
          Eigen::Map<const MatF> Fb(sb.f, sb.m, sb.tf);
          MatR P(sa.m, sb.m);
          P.noalias() = -Qa.lazyProduct(Eb.transpose());
          if (q == p) P.diagonal().array() += 1.0;
          double* const Bp = S + st_.e_pair_off[static_cast<std::size_t>(pp)];
          ++pp;
          MatF X(sa.m, sb.tf);
          p_times_f<kR, kF>(P, Fb, X);
          FBlock<kF> B(Bp, sa.tf, sb.tf, Eigen::OuterStride<>(sb.stride));
          add_at_x<kR, kF>(Fa, X, B);  // diagonal blocks: the lower triangle is overwritten by the mirror after the build
        }
      }
    }
  }

  // Every block product below is written lazyProduct: Eigen sends a product with rows + cols + depth
  // >= 20 (9x3 * 3x9, 9x2 * 2x9) to its cache-blocked GEMM, which on these tiny blocks cost more
  // than the arithmetic (measured: GEMM was half of a ladybug-49 iteration).
  template <int kF>
  using FBlock = Eigen::Map<Eigen::Matrix<double, kF, kF, Eigen::RowMajor>, 0, Eigen::OuterStride<>>;

  template <int kR, int kF>
  void add_ff(const Linearization& lin, int i, double* S, Vec& gf) const {
    using MatF = Eigen::Matrix<double, kR, kF, Eigen::RowMajor>;
    const int m = static_cast<int>(st_.row.size()) > i + 1 ? st_.row[static_cast<std::size_t>(i) + 1] - st_.row[static_cast<std::size_t>(i)]
                                                        : st_.num_rows - st_.row[static_cast<std::size_t>(i)];
    const double* jac = lin.jacobian_values().data();
    Eigen::Map<const Eigen::Matrix<double, kR, 1>> r(lin.residuals().data() + st_.row[static_cast<std::size_t>(i)], m);
    const int s0 = st_.slot_begin[static_cast<std::size_t>(i)], s1 = st_.slot_begin[static_cast<std::size_t>(i) + 1];
    Idx pp = st_.ff_begin[static_cast<std::size_t>(i)];
    for (int s = s0; s < s1; ++s) {
      const int va = st_.slot_var[static_cast<std::size_t>(s)];
      if (va < 0 || va >= st_.num_f) continue;
      const int ta = st_.tsize[static_cast<std::size_t>(va)];
      Eigen::Map<const MatF> Fa(jac + st_.slot_jac[static_cast<std::size_t>(s)], m, ta);
      gf.segment(st_.offset[static_cast<std::size_t>(va)], ta).noalias() += Fa.transpose() * r;
      for (int t = s; t < s1; ++t) {
        const int vb = st_.slot_var[static_cast<std::size_t>(t)];
        if (vb < 0 || vb >= st_.num_f) continue;
        const int tb = st_.tsize[static_cast<std::size_t>(vb)];
        Eigen::Map<const MatF> Fb(jac + st_.slot_jac[static_cast<std::size_t>(t)], m, tb);
        const Idx off = st_.ff_off[static_cast<std::size_t>(pp)];
        if (!st_.ff_transposed[static_cast<std::size_t>(pp)]) {
          FBlock<kF> B(S + off, ta, tb, Eigen::OuterStride<>(st_.stride(vb)));
          B.noalias() += Fa.transpose().lazyProduct(Fb);
        } else {
          FBlock<kF> B(S + off, tb, ta, Eigen::OuterStride<>(st_.stride(va)));
          B.noalias() += Fb.transpose().lazyProduct(Fa);
        }
        ++pp;
      }
    }
  }

  template <int kR, int kE, int kF>
  void eliminate(const Linearization& lin, const Eigen::Ref<const Vec>& D, int jb, int je, double* S, Vec& gf, Vec& gred) {
    using MatE = Eigen::Matrix<double, kR, kE, Eigen::RowMajor>;
    using MatF = Eigen::Matrix<double, kR, kF, Eigen::RowMajor>;
    using MatW = Eigen::Matrix<double, kF, kE, Eigen::RowMajor>;
    using MatV = Eigen::Matrix<double, kE, kE, Eigen::RowMajor>;
    using VecE = Eigen::Matrix<double, kE, 1>;
    const double* jac = lin.jacobian_values().data();
    const double* res = lin.residuals().data();
    std::vector<double> tbuf;
    std::vector<std::size_t> toff;  // reused across e blocks (no allocation per point)
    for (int j = jb; j < je; ++j) {
      const int v = st_.num_f + j, te = st_.tsize[static_cast<std::size_t>(v)], offe = st_.offset[static_cast<std::size_t>(v)];
      MatV V = MatV::Zero(te, te);
      VecE g = VecE::Zero(te);
      V.diagonal() += D.segment(offe, te);
      const int nb0 = st_.e_nb_begin[static_cast<std::size_t>(j)], nbn = st_.e_nb_begin[static_cast<std::size_t>(j) + 1] - nb0;
      for (int p = 0; p < nbn; ++p) {
        const int a = st_.e_nb[static_cast<std::size_t>(nb0 + p)];
        Eigen::Map<MatW>(w_.data() + st_.w_offset[static_cast<std::size_t>(nb0 + p)], st_.tsize[static_cast<std::size_t>(a)], te).setZero();
      }
      for (int q = st_.e_res_begin[static_cast<std::size_t>(j)]; q < st_.e_res_begin[static_cast<std::size_t>(j) + 1]; ++q) {
        const int i = st_.e_res[static_cast<std::size_t>(q)];
        const int m = (i + 1 < static_cast<int>(st_.row.size()) ? st_.row[static_cast<std::size_t>(i) + 1] : st_.num_rows) -
                      st_.row[static_cast<std::size_t>(i)];
        const int se = st_.res_e_slot[static_cast<std::size_t>(i)];
        Eigen::Map<const MatE> E(jac + st_.slot_jac[static_cast<std::size_t>(se)], m, te);
        Eigen::Map<const Eigen::Matrix<double, kR, 1>> r(res + st_.row[static_cast<std::size_t>(i)], m);
        V.noalias() += E.transpose().lazyProduct(E);
        g.noalias() += E.transpose() * r;
        for (int s = st_.slot_begin[static_cast<std::size_t>(i)]; s < st_.slot_begin[static_cast<std::size_t>(i) + 1]; ++s) {
          const int va = st_.slot_var[static_cast<std::size_t>(s)];
          if (va < 0 || va >= st_.num_f) continue;
          const int ta = st_.tsize[static_cast<std::size_t>(va)];
          Eigen::Map<const MatF> F(jac + st_.slot_jac[static_cast<std::size_t>(s)], m, ta);
          Eigen::Map<MatW> Wp(w_.data() + st_.w_offset[static_cast<std::size_t>(nb0 + st_.e_slot_pos[static_cast<std::size_t>(s)])], ta, te);
          Wp.noalias() += F.transpose().lazyProduct(E);
        }
        add_ff<kR, kF>(lin, i, S, gf);
      }
      Eigen::LLT<MatV> llt(V);
      Eigen::Map<MatV> Vi(vinv_.data() + vinv_off_[static_cast<std::size_t>(j)], te, te);
      Eigen::Map<VecE>(ge_.data() + (offe - st_.nf_dim), te) = g;
      if (llt.info() != Eigen::Success || !(llt.matrixLLT().diagonal().minCoeff() > 1e-12 * std::sqrt(V.diagonal().maxCoeff() + 1e-300))) {
        e_bad_[static_cast<std::size_t>(j)] = 1;
        Vi.setZero();
        continue;
      }
      Vi = llt.solve(MatV::Identity(te, te));
      // T_p = W_p V⁻¹
      std::size_t need = 0;
      for (int p = 0; p < nbn; ++p) need += static_cast<std::size_t>(st_.tsize[static_cast<std::size_t>(st_.e_nb[static_cast<std::size_t>(nb0 + p)])] * te);
      tbuf.resize(need);
      std::size_t to = 0;
      toff.resize(static_cast<std::size_t>(nbn));
      for (int p = 0; p < nbn; ++p) {
        const int a = st_.e_nb[static_cast<std::size_t>(nb0 + p)], ta = st_.tsize[static_cast<std::size_t>(a)];
        Eigen::Map<const MatW> Wp(w_.data() + st_.w_offset[static_cast<std::size_t>(nb0 + p)], ta, te);
        Eigen::Map<MatW> Tp(tbuf.data() + to, ta, te);
        Tp.noalias() = Wp.lazyProduct(Vi);
        gred.segment(st_.offset[static_cast<std::size_t>(a)], ta).noalias() -= Tp * g;
        toff[static_cast<std::size_t>(p)] = to;
        to += static_cast<std::size_t>(ta * te);
      }
      Idx pp = st_.e_pair_begin[static_cast<std::size_t>(j)];
      for (int p = 0; p < nbn; ++p) {
        const int a = st_.e_nb[static_cast<std::size_t>(nb0 + p)], ta = st_.tsize[static_cast<std::size_t>(a)];
        Eigen::Map<const MatW> Tp(tbuf.data() + toff[static_cast<std::size_t>(p)], ta, te);
        for (int q = p; q < nbn; ++q) {
          const int b = st_.e_nb[static_cast<std::size_t>(nb0 + q)], tb = st_.tsize[static_cast<std::size_t>(b)];
          Eigen::Map<const MatW> Wq(w_.data() + st_.w_offset[static_cast<std::size_t>(nb0 + q)], tb, te);
          FBlock<kF> B(S + st_.e_pair_off[static_cast<std::size_t>(pp)], ta, tb, Eigen::OuterStride<>(st_.stride(b)));
          B.noalias() -= Tp.lazyProduct(Wq.transpose());
          ++pp;
        }
      }
    }
  }

  void fill_sparse() {
    double* val = sp_.valuePtr();
    for (std::size_t k = 0; k < sp_map_.size(); ++k) val[k] = s_[static_cast<std::size_t>(sp_map_[k])];
  }

  // y = S x with the stored upper blocks.
  void multiply(const Vec& x, Vec& y) const {
    y.setZero(st_.nf_dim);
    for (const auto& pr : st_.pairs) {
      const int ta = st_.tsize[static_cast<std::size_t>(pr.a)], tb = st_.tsize[static_cast<std::size_t>(pr.b)];
      const int oa = st_.offset[static_cast<std::size_t>(pr.a)], ob = st_.offset[static_cast<std::size_t>(pr.b)];
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> B(s_.data() + pr.off, ta, tb);
      y.segment(oa, ta).noalias() += B * x.segment(ob, tb);
      if (pr.a != pr.b) y.segment(ob, tb).noalias() += B.transpose() * x.segment(oa, ta);
    }
  }

  Vec pcg(const Vec& b, int max_it, double tol, int& iterations) const {
    // block-Jacobi (Schur-Jacobi) preconditioner: inverse diagonal blocks of S
    std::vector<Eigen::MatrixXd> pre(static_cast<std::size_t>(st_.num_f));
    for (int a = 0; a < st_.num_f; ++a) {
      const int ta = st_.tsize[static_cast<std::size_t>(a)];
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> B(
          s_.data() + st_.diag_off[static_cast<std::size_t>(a)], ta, ta);
      Eigen::MatrixXd Bs = B;
      Eigen::LDLT<Eigen::MatrixXd> ldlt(Bs);
      pre[static_cast<std::size_t>(a)] = ldlt.solve(Eigen::MatrixXd::Identity(ta, ta));
    }
    auto precond = [&](const Vec& r, Vec& z) {
      z.resize(r.size());
      for (int a = 0; a < st_.num_f; ++a) {
        const int ta = st_.tsize[static_cast<std::size_t>(a)], oa = st_.offset[static_cast<std::size_t>(a)];
        z.segment(oa, ta).noalias() = pre[static_cast<std::size_t>(a)] * r.segment(oa, ta);
      }
    };
    Vec x = Vec::Zero(b.size()), r = b, z, p, q;
    precond(r, z);
    p = z;
    double rz = r.dot(z);
    const double bnorm = b.norm();
    iterations = 0;
    if (bnorm == 0.0) return x;
    for (int it = 0; it < max_it; ++it) {
      multiply(p, q);
      const double pq = p.dot(q);
      if (!(pq > 0)) break;
      const double alpha = rz / pq;
      x.noalias() += alpha * p;
      r.noalias() -= alpha * q;
      iterations = it + 1;
      if (r.norm() <= tol * bnorm) break;
      precond(r, z);
      const double rz_new = r.dot(z);
      p = z + (rz_new / rz) * p;
      rz = rz_new;
    }
    return x;
  }

  const Structure& st_;
  const Linearization* lin_ = nullptr;  // the linearisation of the last build (its Jacobians stand in for W)
  bool single_slot_ = false;
  std::vector<int> f_slot_, nb_res_;  // single-slot: the f slot of each residual; residual of each nb entry
  std::vector<long long> e_cost_;     // single-slot: prefix sums of the Schur work per e block
  static constexpr int kPointGrain = 512;  // e blocks per back-substitution chunk (dynamic balance)
  linear::ReducedSolver solver_;
  BigVector<double> s_;
  BigVector<double> w_;  // W blocks (27 MB for FW1: on 4 KiB pages its first touch alone took ~90 ms)
  BigVector<double> vinv_, ge_;
  std::vector<BigVector<double>> bufs_;
  std::vector<Idx> vinv_off_;
  std::vector<char> e_bad_;
  Vec g_f_, rhs_;
  bool s_factored_ = false;  // dense: s_ holds the Cholesky factor of S (factorize)
  Vec sdiag_;                // diag(S) of the last factorize()
  double min_rel_pivot_ = 1.0;
  Idx min_rel_pivot_index_ = -1;
  void note_pivot(Idx i, double pivot) {
    const double s = sdiag_[i];
    const double rho = s > 0 ? pivot / s : (pivot > 0 ? 1.0 : 0.0);
    if (rho < min_rel_pivot_ || min_rel_pivot_index_ < 0) {
      min_rel_pivot_ = std::min(min_rel_pivot_, rho);
      min_rel_pivot_index_ = i;
    }
  }
  int threads_ = 1;  // of the last build

  Eigen::SparseMatrix<double> sp_;
  std::vector<Idx> sp_map_;
#ifdef ISO_HAVE_CHOLMOD
  // CHOLMOD's supernodal LLᵀ, with access to its factor (selected inversion, inverse_on_pattern)
  struct CholmodFactor : Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
    cholmod_factor* factor() { return this->m_cholmodFactor; }
  };
  CholmodFactor ldlt_;  // sparse factorisation
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt_;  // sparse factorisation
#endif
  bool sparse_ready_ = false;
};

using ReducedSystem = ReducedSystemT<>;

}  // namespace iso::solve::detail
