#pragma once
/// \file
/// Cofactor matrix Q_xx = N⁻¹ (eq 4.10.11) of requested parameter blocks, in their tangent spaces,
/// computed through the Schur complement without forming N⁻¹: with the eliminated blocks e and the
/// kept blocks f, S = N_ff - N_fe N_ee⁻¹ N_ef and T_j = N_fe_j N_ee_j⁻¹,
///   Q_ff = S⁻¹ (only the columns of the requested / needed f blocks are solved for),
///   Q_e_j f = -T_jᵀ Q_ff,   Q_e_j e_k = δ_jk N_ee_j⁻¹ + T_jᵀ Q_ff T_k.
/// The covariance is C_xx = s0² Q_xx (a-priori s0 = 1 for whitened residuals, or the a-posteriori
/// ŝ0 of eq 4.10.8, see statistics.hpp); standard deviations σ_x = s0 sqrt(diag Q_xx) (eq 4.10.10).
/// Fixed coordinates and constant blocks have zero rows and columns. The normal equations are
/// linearised at the current parameter values (call after solve). A rank defect is reported as
/// kRankDeficient naming the missing datum.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/solve/detail/minimizer.hpp"
#include "iso/solve/detail/normal_equations.hpp"
#include "iso/solve/detail/parallel.hpp"
#include "iso/solve/detail/reduced_system.hpp"
#include "iso/solve/problem.hpp"

namespace iso::solve {

struct CovarianceOptions {
  int num_threads = 1;
  /// Reduced system solved sparse above this size (dense below).
  int dense_limit = 2000;
  /// Also dense up to 2 dense_limit when the block pattern of S fills at least this fraction of
  /// the matrix (aerial blocks with long tie-point tracks over two flying heights: S of FW1 is
  /// about 14 % full with only the points eliminated, and its sparse factor about 75 %, so a
  /// sparse factorisation gains nothing; a nadir block of 500 images with 80 %/60 % overlap fills
  /// about 5 % and is faster sparse). Was 0.25 while orient() let the solver eliminate the
  /// boresight, whose Schur complement added every pair of attitude blocks to the pattern.
  double dense_fill = 0.10;
};

/// Joint cofactor matrix of the requested blocks, in request order.
struct Covariance {
  std::vector<BlockId> blocks;
  std::vector<int> offsets;  ///< row/column offset of each block in `q`
  std::vector<int> sizes;    ///< tangent size of each block
  Eigen::MatrixXd q;         ///< Q_xx (tangent space), unitless cofactors of the whitened problem

  /// Q block of requested blocks i and j (request indices).
  Eigen::MatrixXd block(int i, int j) const {
    return q.block(offsets[static_cast<std::size_t>(i)], offsets[static_cast<std::size_t>(j)],
                   sizes[static_cast<std::size_t>(i)], sizes[static_cast<std::size_t>(j)]);
  }
  /// Standard deviations s0 sqrt(diag Q) (eq 4.10.10).
  Eigen::VectorXd sigmas(double s0 = 1.0) const { return s0 * q.diagonal().cwiseMax(0.0).cwiseSqrt(); }
  /// Correlation matrix ρ_ij = Q_ij / sqrt(Q_ii Q_jj) (0 for fixed coordinates).
  Eigen::MatrixXd correlation() const {
    Eigen::VectorXd d = q.diagonal();
    for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = d[i] > 0 ? 1.0 / std::sqrt(d[i]) : 0.0;
    return d.asDiagonal() * q * d.asDiagonal();
  }
};

namespace detail {

/// Undamped normal equations at the current values, Schur-reduced and factorised.
template <class Lazy = void>
struct NormalSystemT {
  using M3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  using M3Buffer = std::vector<M3, Eigen::aligned_allocator<M3>>;  // W blocks of one point (marginal3)
  Structure st;
  std::unique_ptr<LinearizationT<Lazy>> lin;
  std::unique_ptr<ReducedSystemT<Lazy>> rs;
  double cost = 0;
  ResidualId failed_residual = -1;  ///< after a failed setup: the residual that is not evaluable

  core::Status setup(const Problem& problem, int threads, int dense_limit, double dense_fill = 2.0) {
    // S dense up to dense_limit, or up to 2 dense_limit when its block pattern fills dense_fill of
    // the matrix (decided inside build_structure from the pattern: one build, see DenseChoice)
    core::Status s = build_structure<Lazy>(problem, true, DenseChoice{dense_limit, dense_fill}, st);
    if (!s.ok()) return s;
    lin = std::make_unique<LinearizationT<Lazy>>(problem, st);
    if (!lin->evaluate(true, threads, cost)) {
      failed_residual = lin->failed_residual();
      return core::Status::numerical_failure(
          evaluation_failure_message(problem, *lin, "the residuals are not evaluable at the current values"));
    }
    rs = std::make_unique<ReducedSystemT<Lazy>>(st, st.dense ? linear::ReducedSolver::kDense : linear::ReducedSolver::kSparse);
    auto build = [&] {
      rs->build(*lin, fixed_diagonal<Lazy>(st), threads);
      rs->release_accumulators();  // one build only: their memory serves the inverse
    };
    build();
    // the datum from the factorisation's pivots (the rank analysis only when they are suspicious)
    return factorize_with_datum_check(problem, st, *rs, build);
  }

  /// X = S⁻¹ restricted to the columns of the f vars `cols` (nf_dim x Σ tsize, on huge-page
  /// memory): copied from `zs` = S⁻¹ when that is the full inverse (dense S, inverse_on_pattern);
  /// for a dense S and at least nf_dim / 3 columns from the full inverse computed here (2 nf³/3
  /// flops against 2 nf² per column for the solves); solved for otherwise.
  void inverse_columns(const std::vector<int>& cols, std::vector<int>& col_off, BigMat& X,
                       const detail::BigVector<double>* zs = nullptr) const {
    int n = 0;
    col_off.assign(static_cast<std::size_t>(st.num_f), -1);
    for (int a : cols) {
      col_off[static_cast<std::size_t>(a)] = n;
      n += st.tsize[static_cast<std::size_t>(a)];
    }
    detail::BigVector<double> own;
    if (zs == nullptr && st.dense && 3 * static_cast<Idx>(n) >= st.nf_dim) {
      own = rs->inverse_on_pattern();
      zs = &own;
    }
    X.resize(st.nf_dim, n);
    auto Xm = X.map();
    if (zs != nullptr && st.dense) {
      const Eigen::Map<const Eigen::MatrixXd> Z(zs->data(), st.nf_dim, st.nf_dim);
      for (int a : cols)
        Xm.middleCols(col_off[static_cast<std::size_t>(a)], st.tsize[static_cast<std::size_t>(a)]) =
            Z.middleCols(st.offset[static_cast<std::size_t>(a)], st.tsize[static_cast<std::size_t>(a)]);
    } else {
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(st.nf_dim, n);
      for (int a : cols)
        for (int i = 0; i < st.tsize[static_cast<std::size_t>(a)]; ++i)
          B(st.offset[static_cast<std::size_t>(a)] + i, col_off[static_cast<std::size_t>(a)] + i) = 1.0;
      Xm = rs->solve_reduced(B);
    }
    // fixed coordinates: zero
    for (Eigen::Index i = 0; i < st.nf_dim; ++i)
      if (st.fixed[static_cast<std::size_t>(i)]) Xm.row(i).setZero();
    for (int a : cols)
      for (int i = 0; i < st.tsize[static_cast<std::size_t>(a)]; ++i)
        if (st.fixed[static_cast<std::size_t>(st.offset[static_cast<std::size_t>(a)] + i)])
          Xm.col(col_off[static_cast<std::size_t>(a)] + i).setZero();
  }

  /// Marginal Q of var v (f or e) from S⁻¹ on the pattern of S (`zs`, ReducedSystem::inverse_on_pattern):
  /// Q_aa = (S⁻¹)_aa for a kept block; for an eliminated block j with neighbours p, q and
  /// W_p = N_{f_p e_j}: Q_jj = V_j⁻¹ + V_j⁻¹ (Σ_pq W_pᵀ (S⁻¹)_pq W_q) V_j⁻¹. Fixed coordinates: zero.
  Eigen::MatrixXd marginal(int v, const BigVector<double>& zs, std::vector<Eigen::MatrixXd>& wbuf, M3Buffer& w3) const {
    using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    using Blk = Eigen::Map<const RowMat, 0, Eigen::OuterStride<>>;
    const int tv = st.tsize[static_cast<std::size_t>(v)];
    Eigen::MatrixXd Q;
    if (v < st.num_f) {
      Q = Blk(zs.data() + st.diag_off[static_cast<std::size_t>(v)], tv, tv, Eigen::OuterStride<>(st.stride(v)));
    } else {
      const int j = v - st.num_f;
      const int p0 = st.e_nb_begin[static_cast<std::size_t>(j)], n = st.e_nb_begin[static_cast<std::size_t>(j) + 1] - p0;
      if (st.uniform_e == 3 && st.uniform_f == 3) {
        Q = marginal3(j, zs, w3);
      } else {
        wbuf.resize(static_cast<std::size_t>(n));
        for (int p = 0; p < n; ++p) wbuf[static_cast<std::size_t>(p)] = rs->w_block(p0 + p);  // once per neighbour
        const Idx pp0 = st.e_pair_begin[static_cast<std::size_t>(j)];
        Eigen::MatrixXd inner = Eigen::MatrixXd::Zero(tv, tv), Z;
        for (int q = 0; q < n; ++q) {
          const int bq = st.e_nb[static_cast<std::size_t>(p0 + q)], tq = st.tsize[static_cast<std::size_t>(bq)];
          Z.setZero(tv, tq);
          for (int p = 0; p < n; ++p) {
            const int lo = std::min(p, q), hi = std::max(p, q);
            const Idx pp = pp0 + static_cast<Idx>(lo) * n - static_cast<Idx>(lo) * (lo - 1) / 2 + (hi - lo);  // (lo, hi) in upper-triangle order
            const int blo = st.e_nb[static_cast<std::size_t>(p0 + lo)], bhi = st.e_nb[static_cast<std::size_t>(p0 + hi)];
            const Blk X(zs.data() + st.e_pair_off[static_cast<std::size_t>(pp)], st.tsize[static_cast<std::size_t>(blo)],
                        st.tsize[static_cast<std::size_t>(bhi)], Eigen::OuterStride<>(st.stride(bhi)));
            if (p <= q) Z.noalias() += wbuf[static_cast<std::size_t>(p)].transpose() * X;
            else Z.noalias() += wbuf[static_cast<std::size_t>(p)].transpose() * X.transpose();
          }
          inner.noalias() += Z * wbuf[static_cast<std::size_t>(q)];
        }
        const Eigen::MatrixXd Vi = rs->vinv(j);
        Q = Vi + Vi * inner * Vi;
      }
    }
    const int o = st.offset[static_cast<std::size_t>(v)];
    for (int r = 0; r < tv; ++r)
      if (st.fixed[static_cast<std::size_t>(o + r)]) {
        Q.row(r).setZero();
        Q.col(r).setZero();
      }
    return Q;
  }

  /// `marginal` of eliminated block j when every block has 3 coordinates (points; X0 and w of an
  /// aerial block): fixed-size products, no allocation per pair.
  Eigen::MatrixXd marginal3(int j, const BigVector<double>& zs, M3Buffer& w3) const {
    using Blk = Eigen::Map<const M3, 0, Eigen::OuterStride<>>;
    const int p0 = st.e_nb_begin[static_cast<std::size_t>(j)], n = st.e_nb_begin[static_cast<std::size_t>(j) + 1] - p0;
    auto& W = w3;  // the caller's (per thread), reused across points
    W.resize(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) {
      if (const double* wd = rs->w_data(p0 + p)) W[static_cast<std::size_t>(p)] = Eigen::Map<const M3>(wd);
      else W[static_cast<std::size_t>(p)] = rs->w_block(p0 + p);
    }
    const Idx pp0 = st.e_pair_begin[static_cast<std::size_t>(j)];
    M3 inner = M3::Zero();
    for (int q = 0; q < n; ++q) {
      M3 Z = M3::Zero();
      const int bq = st.e_nb[static_cast<std::size_t>(p0 + q)];
      for (int p = 0; p < n; ++p) {
        const int lo = std::min(p, q), hi = std::max(p, q);
        const Idx pp = pp0 + static_cast<Idx>(lo) * n - static_cast<Idx>(lo) * (lo - 1) / 2 + (hi - lo);
        const int bhi = p <= q ? bq : st.e_nb[static_cast<std::size_t>(p0 + p)];
        const Blk X(zs.data() + st.e_pair_off[static_cast<std::size_t>(pp)], 3, 3, Eigen::OuterStride<>(st.stride(bhi)));
        if (p <= q) Z.noalias() += W[static_cast<std::size_t>(p)].transpose().lazyProduct(X);
        else Z.noalias() += W[static_cast<std::size_t>(p)].transpose().lazyProduct(X.transpose());
      }
      inner.noalias() += Z.lazyProduct(W[static_cast<std::size_t>(q)]);
    }
    const M3 Vi = rs->vinv(j);
    const M3 Q = Vi + Vi.lazyProduct(inner).lazyProduct(Vi);
    return Q;
  }

  /// G_j = Σ_p X[rows, cols of nb_p] ... helper: U_j = Σ_p X_{(:), nb_p}ᵀ ... (see covariance()).
  /// Returns -T_jᵀ X (te x X.cols()), i.e. Q(e_j, cols), for an e block j whose nbs are in X's rows.
  Eigen::MatrixXd e_times(int j, const Eigen::Ref<const Eigen::MatrixXd>& X) const {
    const int te = st.tsize[static_cast<std::size_t>(st.num_f + j)];
    Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(te, X.cols());
    for (int p = st.e_nb_begin[static_cast<std::size_t>(j)]; p < st.e_nb_begin[static_cast<std::size_t>(j) + 1]; ++p) {
      const int a = st.e_nb[static_cast<std::size_t>(p)];
      acc.noalias() += rs->w_block(p).transpose() * X.middleRows(st.offset[static_cast<std::size_t>(a)], st.tsize[static_cast<std::size_t>(a)]);
    }
    return -(rs->vinv(j) * acc);
  }
};

}  // namespace detail

namespace detail {

/// The pieces shared by `covariance` and `marginal_covariances`: the vars of the requested blocks,
/// the needed columns X = S⁻¹(:, cols), and Q(e_j, cols) for the requested eliminated blocks.
template <class Lazy = void>
struct CovarianceColumnsT {
  std::vector<int> vars, sizes, col_off;
  BigMat X;
  std::vector<Eigen::MatrixXd> qe;

  // zs: S⁻¹ on the pattern of S when already computed (used when it is the full inverse)
  core::Status compute(const Problem& problem, const NormalSystemT<Lazy>& ns, const std::vector<const double*>& blocks,
                       const detail::BigVector<double>* zs = nullptr) {
    const auto& st = ns.st;
    for (const double* b : blocks) {
      const int id = problem.block_id(b);
      if (id < 0) return core::Status::not_found("covariance: unknown parameter block");
      sizes.push_back(problem.parameter_block(id).info.tangent_size);
      vars.push_back(st.var_of_block[static_cast<std::size_t>(id)]);
    }
    std::vector<char> need(static_cast<std::size_t>(st.num_f), 0);
    for (int v : vars) {
      if (v < 0) continue;
      if (v < st.num_f) {
        need[static_cast<std::size_t>(v)] = 1;
      } else {
        const int j = v - st.num_f;
        for (int p = st.e_nb_begin[static_cast<std::size_t>(j)]; p < st.e_nb_begin[static_cast<std::size_t>(j) + 1]; ++p)
          need[static_cast<std::size_t>(st.e_nb[static_cast<std::size_t>(p)])] = 1;
      }
    }
    std::vector<int> cols;
    for (int a = 0; a < st.num_f; ++a)
      if (need[static_cast<std::size_t>(a)]) cols.push_back(a);
    ns.inverse_columns(cols, col_off, X, zs);
    qe.resize(vars.size());
    for (std::size_t i = 0; i < vars.size(); ++i)
      if (vars[i] >= st.num_f) qe[i] = ns.e_times(vars[i] - st.num_f, X.map());
    return {};
  }

  /// Q block of requested blocks i and k (request indices); zero rows/columns for fixed coordinates.
  Eigen::MatrixXd pair(const NormalSystemT<Lazy>& ns, std::size_t i, std::size_t k) const {
    const auto& st = ns.st;
    const int vi = vars[i], vk = vars[k];
    if (vi < 0 || vk < 0) return Eigen::MatrixXd::Zero(sizes[i], sizes[k]);
    const auto ti = st.tsize[static_cast<std::size_t>(vi)], tk = st.tsize[static_cast<std::size_t>(vk)];
    Eigen::MatrixXd B;
    if (vi < st.num_f && vk < st.num_f) {
      B = X.map().block(st.offset[static_cast<std::size_t>(vi)], col_off[static_cast<std::size_t>(vk)], ti, tk);
    } else if (vi >= st.num_f && vk < st.num_f) {
      B = qe[i].middleCols(col_off[static_cast<std::size_t>(vk)], tk);
    } else if (vi < st.num_f && vk >= st.num_f) {
      B = qe[k].middleCols(col_off[static_cast<std::size_t>(vi)], ti).transpose();
    } else {
      // δ V_j⁻¹ + T_jᵀ S⁻¹ T_k = δ V_j⁻¹ - Q(e_j, f) T_k   with Q(e_j, f_a) from qe[i]
      const int j = vi - st.num_f, kk = vk - st.num_f;
      B = Eigen::MatrixXd::Zero(ti, tk);
      for (int p = st.e_nb_begin[static_cast<std::size_t>(kk)]; p < st.e_nb_begin[static_cast<std::size_t>(kk) + 1]; ++p) {
        const int a = st.e_nb[static_cast<std::size_t>(p)];
        B.noalias() -= qe[i].middleCols(col_off[static_cast<std::size_t>(a)], st.tsize[static_cast<std::size_t>(a)]) *
                       ns.rs->w_block(p) * ns.rs->vinv(kk);
      }
      if (j == kk) B += ns.rs->vinv(j);
    }
    for (int r = 0; r < B.rows(); ++r)
      if (st.fixed[static_cast<std::size_t>(st.offset[static_cast<std::size_t>(vi)] + r)]) B.row(r).setZero();
    for (int c = 0; c < B.cols(); ++c)
      if (st.fixed[static_cast<std::size_t>(st.offset[static_cast<std::size_t>(vk)] + c)]) B.col(c).setZero();
    return B;
  }
};

}  // namespace detail

/// Q_xx of the requested blocks (joint, request order). Cost: one reduced solve per column of the
/// requested kept blocks and of the kept blocks observing the requested eliminated blocks.
template <class Lazy = void>
core::Result<Covariance> covariance(const Problem& problem, const std::vector<const double*>& blocks,
                                    const CovarianceOptions& options = {}) {
  detail::NormalSystemT<Lazy> ns;
  core::Status s = ns.setup(problem, std::max(1, options.num_threads), options.dense_limit);
  if (!s.ok()) return s.with_context("covariance");
  detail::CovarianceColumnsT<Lazy> cc;
  if (s = cc.compute(problem, ns, blocks); !s.ok()) return s;
  Covariance out;
  int n = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    out.blocks.push_back(problem.block_id(blocks[i]));
    out.offsets.push_back(n);
    out.sizes.push_back(cc.sizes[i]);
    n += cc.sizes[i];
  }
  out.q = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (std::size_t k = i; k < blocks.size(); ++k) {
      const Eigen::MatrixXd B = cc.pair(ns, i, k);
      out.q.block(out.offsets[i], out.offsets[k], B.rows(), B.cols()) = B;
      if (k != i) out.q.block(out.offsets[k], out.offsets[i], B.cols(), B.rows()) = B.transpose();
    }
  return out;
}

/// Joint cofactor matrix of some blocks and marginal ones of (many) others, from ONE linearisation
/// and factorisation (what an adjustment report needs: the calibration parameters jointly, every
/// EO and object point marginally).
struct Covariances {
  Covariance joint;                     ///< of `joint` blocks (request order); empty without
  std::vector<Eigen::MatrixXd> marginal;  ///< Q_bb of each `marginal` block (request order)
};

/// Joint Q of `joint` and marginal Q_bb of `marginal` (tangent spaces). The marginals come from S⁻¹
/// on the block pattern of the reduced system (selected inversion of the sparse factor, see
/// ReducedSystem::inverse_on_pattern; the full inverse only for a dense system): Q_aa for a kept
/// block, V_j⁻¹ + V_j⁻¹ (Σ_pq W_pᵀ (S⁻¹)_pq W_q) V_j⁻¹ for an eliminated one (Schur path, per point).
/// The joint part solves S for the columns of its kept blocks (and of the kept blocks observing its
/// eliminated ones), as `covariance`; with a dense S and marginals requested it copies them from
/// the full inverse instead (no second set of solves).
namespace detail {

/// `covariances` on a set-up normal system; `zs` = S⁻¹ on the pattern of S when already computed
/// (required when `marginal` is not empty).
template <class Lazy>
core::Result<Covariances> covariances_from(const Problem& problem, const NormalSystemT<Lazy>& ns,
                                           const std::vector<const double*>& joint, const std::vector<const double*>& marginal,
                                           const BigVector<double>* zs, int threads) {
  std::vector<int> vars;
  vars.reserve(marginal.size());
  for (const double* b : marginal) {
    const int id = problem.block_id(b);
    if (id < 0) return core::Status::not_found("covariances: unknown parameter block");
    vars.push_back(ns.st.var_of_block[static_cast<std::size_t>(id)]);
  }
  if (!marginal.empty() && zs == nullptr) return core::Status::invalid_argument("internal: marginal covariances without S⁻¹");
  Covariances out;
  if (!joint.empty()) {
    CovarianceColumnsT<Lazy> cc;
    if (core::Status s = cc.compute(problem, ns, joint, zs); !s.ok()) return s;
    int n = 0;
    for (std::size_t i = 0; i < joint.size(); ++i) {
      out.joint.blocks.push_back(problem.block_id(joint[i]));
      out.joint.offsets.push_back(n);
      out.joint.sizes.push_back(cc.sizes[i]);
      n += cc.sizes[i];
    }
    out.joint.q = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t i = 0; i < joint.size(); ++i)
      for (std::size_t k = i; k < joint.size(); ++k) {
        const Eigen::MatrixXd B = cc.pair(ns, i, k);
        out.joint.q.block(out.joint.offsets[i], out.joint.offsets[k], B.rows(), B.cols()) = B;
        if (k != i) out.joint.q.block(out.joint.offsets[k], out.joint.offsets[i], B.cols(), B.rows()) = B.transpose();
      }
  }
  if (marginal.empty()) return out;
  out.marginal.resize(marginal.size());
  parallel_for(std::max(1, threads), static_cast<int>(marginal.size()), [&](int, int b, int e) {
    std::vector<Eigen::MatrixXd> wbuf;
    typename NormalSystemT<Lazy>::M3Buffer w3;
    for (int i = b; i < e; ++i) {
      const int v = vars[static_cast<std::size_t>(i)];
      if (v < 0) {
        const int t = problem.parameter_block(problem.block_id(marginal[static_cast<std::size_t>(i)])).info.tangent_size;
        out.marginal[static_cast<std::size_t>(i)] = Eigen::MatrixXd::Zero(t, t);
      } else {
        out.marginal[static_cast<std::size_t>(i)] = ns.marginal(v, *zs, wbuf, w3);
      }
    }
  });
  return out;
}

}  // namespace detail

template <class Lazy = void>
core::Result<Covariances> covariances(const Problem& problem, const std::vector<const double*>& joint,
                                      const std::vector<const double*>& marginal, const CovarianceOptions& options = {}) {
  detail::NormalSystemT<Lazy> ns;
  core::Status s = ns.setup(problem, std::max(1, options.num_threads), options.dense_limit, options.dense_fill);
  if (!s.ok()) return s.with_context("covariances");
  for (const double* b : marginal)
    if (problem.block_id(b) < 0) return core::Status::not_found("covariances: unknown parameter block");
  // S⁻¹ on the pattern of S; for a dense S the full inverse, which also gives the joint columns
  detail::BigVector<double> zs;
  if (!marginal.empty()) zs = ns.rs->inverse_on_pattern();
  return detail::covariances_from(problem, ns, joint, marginal, marginal.empty() ? nullptr : &zs, options.num_threads);
}

/// Marginal cofactor matrices Q_bb (tangent space, one per requested block, request order) sharing
/// one factorisation: the per-point precision of a block with many object points without the joint
/// matrix (`covariances` with no joint blocks).
template <class Lazy = void>
core::Result<std::vector<Eigen::MatrixXd>> marginal_covariances(const Problem& problem,
                                                                const std::vector<const double*>& blocks,
                                                                const CovarianceOptions& options = {}) {
  auto c = covariances<Lazy>(problem, {}, blocks, options);
  if (!c.ok()) return core::Status(c.status()).with_context("marginal_covariances");
  return std::move(c->marginal);
}

#ifdef ISO_SOLVE_EXTERN_TEMPLATES
// Compiled once in the TU that includes iso/solve/instantiate.hpp.
extern template core::Result<Covariance> covariance<void>(const Problem&, const std::vector<const double*>&,
                                                          const CovarianceOptions&);
extern template core::Result<std::vector<Eigen::MatrixXd>> marginal_covariances<void>(const Problem&,
                                                                                     const std::vector<const double*>&,
                                                                                     const CovarianceOptions&);
extern template core::Result<Covariances> covariances<void>(const Problem&, const std::vector<const double*>&,
                                                            const std::vector<const double*>&, const CovarianceOptions&);
#endif

/// The datum of a problem at its current values: the rank of the undamped normal equations (Schur
/// reduced over the eliminated blocks; eigenvalues below 1e-10 of the largest after Jacobi
/// scaling). `status` ok: every free unknown is determined. Otherwise `status` is rank_deficient
/// and `free_blocks` lists the parameter blocks (indices of `Problem::parameter_block`) that carry
/// the null space, largest share first, so that a caller can name them (a free network's missing
/// translations, rotations, scale; a point seen by one ray). Cost: one linearisation and one
/// Cholesky factorisation of the reduced system (dense up to 2000 unknowns, sparse above); its
/// relative pivots decide a regular system, and only a suspicious one gets the rank analysis
/// (detail::datum_status: dense eigenvalues up to 1500 unknowns, subspace iteration above).
struct DatumReport {
  core::Status status;
  std::vector<int> free_blocks;
  /// The residual block that is not evaluable at the current values (status numerical_failure
  /// explaining it, see Summary::failed_residual), -1 otherwise.
  ResidualId failed_residual = -1;
};

template <class Lazy = void>
DatumReport datum_report(const Problem& problem, int threads = 1) {
  DatumReport rep;
  detail::Structure st;
  rep.status = detail::build_structure<Lazy>(problem, true, detail::DenseChoice{2000, 0.10}, st);
  if (!rep.status.ok()) return rep;
  if (st.n_dim == 0) return rep;
  detail::LinearizationT<Lazy> lin(problem, st);
  double cost = 0;
  if (!lin.evaluate(true, threads, cost)) {
    rep.failed_residual = lin.failed_residual();
    rep.status = core::Status::numerical_failure(
        detail::evaluation_failure_message(problem, lin, "datum check: the residuals are not evaluable at the current values"));
    return rep;
  }
  detail::ReducedSystemT<Lazy> rs(st, st.dense ? linear::ReducedSolver::kDense : linear::ReducedSolver::kSparse);
  auto build = [&] { rs.build(lin, detail::fixed_diagonal<Lazy>(st), std::max(1, threads)); };
  build();
  rep.status = detail::factorize_with_datum_check(problem, st, rs, build, &rep.free_blocks);
  if (rep.status.ok()) rep.free_blocks.clear();
  return rep;
}

}  // namespace iso::solve
