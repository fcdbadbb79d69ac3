#pragma once
/// \file
/// A-posteriori statistics of an adjusted problem (thesis §4.10.2), in the whitened residual space
/// (Q_ll = I, P = I, eq 4.10.6):
/// - ŝ0² = vᵀ P v / r with the redundancy r = n - u (eq 4.10.8): n active scalar residuals,
///   u free unknowns (tangent coordinates not fixed);
/// - Q_vv = Q_ll - A N⁻¹ Aᵀ (eqs 4.10.9, 4.10.12): its diagonal q_vv,ii = r_i are the redundancy
///   numbers (0 <= r_i <= 1, Σ r_i = r), computed per residual block from the blocks of N⁻¹ it
///   touches (through the Schur complement: S⁻¹ on the block pattern of S by selected inversion,
///   never a dense inverse of a sparse S);
/// - σ_v,i = s0 sqrt(q_vv,ii) (eq 4.10.13) and the normalised residuals w_i = v_i / σ_v,i
///   (eq 4.10.14), both with the a-priori s0 = 1 (Baarda's w-test) and with ŝ0 (Pope's τ flavour,
///   as the thesis uses).
/// With a robust loss the statistics use the robustified (re-weighted) linearisation.
/// `stochastic` gives the statistics and the covariances (covariance.hpp) from one linearisation,
/// factorisation and selected inversion (what an adjustment report needs).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/solve/covariance.hpp"
#include "iso/solve/detail/parallel.hpp"
#include "iso/solve/problem.hpp"

namespace iso::solve {

struct StatisticsOptions {
  bool redundancy_numbers = true;  ///< Q_vv diagonal, r_i and w_i (costs S⁻¹); false: only ŝ0
  int num_threads = 1;
  int dense_limit = 2000;
};

/// One scalar residual (component `component` of residual block `residual`).
struct ResidualStatistics {
  ResidualId residual = 0;
  int component = 0;
  double v = 0;             ///< whitened residual (v_i / σ_l,i for diagonal weights)
  double redundancy = 0;    ///< r_i = q_vv,ii
  double w_a_priori = 0;    ///< v_i / sqrt(r_i) (s0 = 1); 0 when r_i ~ 0 (uncontrolled)
  double w_a_posteriori = 0;  ///< v_i / (ŝ0 sqrt(r_i))
};

struct Statistics {
  double vtpv = 0;        ///< vᵀ P v = 2 F
  int num_observations = 0;  ///< n
  int num_unknowns = 0;      ///< u
  int redundancy = 0;        ///< r = n - u
  double sigma0 = 0;         ///< ŝ0 (eq 4.10.8), 0 when r = 0
  double sum_redundancy_numbers = 0;  ///< Σ r_i (= r up to round-off)
  std::vector<ResidualStatistics> residuals;  ///< active residuals, in residual-block order
};

namespace detail {

/// ŝ0, n, u, r of the set-up normal system; with `redundancy_numbers` also r_i and w_i per scalar
/// residual from `zs` = S⁻¹ on the block pattern of S (ReducedSystem::inverse_on_pattern: memory of
/// the pattern, never a dense inverse of a sparse S). Per residual block with Jacobian blocks J_a
/// of the vars it touches: (A N⁻¹ Aᵀ)_ii = Σ_ab J_a Q_ab J_bᵀ, where Q_ab of two kept blocks is on
/// the pattern (they share the residual), and for its eliminated block e_j with neighbours p, q and
/// W_p = N_{f_p e_j}: Q(e_j, f_q) = -V_j⁻¹ Σ_p W_pᵀ (S⁻¹)_pq, Q(e_j, e_j) = V_j⁻¹ - Q(e_j, f) W V_j⁻¹
/// (the pairs of neighbours are on the pattern too). O(k²) 3 x 6 products per point of k rays.
template <class Lazy>
Statistics statistics_on_pattern(const NormalSystemT<Lazy>& ns, const BigVector<double>* zs, int threads) {
  const auto& st = ns.st;
  Statistics out;
  out.vtpv = 2.0 * ns.cost;
  out.num_observations = st.num_rows;
  int nfixed = 0;
  for (char c : st.fixed) nfixed += c ? 1 : 0;
  out.num_unknowns = st.n_dim - nfixed;
  out.redundancy = out.num_observations - out.num_unknowns;
  out.sigma0 = out.redundancy > 0 ? std::sqrt(out.vtpv / out.redundancy) : 0.0;
  if (zs == nullptr) return out;
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Blk = Eigen::Map<const RowMat, 0, Eigen::OuterStride<>>;
  // the stored block (lo, hi), lo <= hi, at `off`: row-major, rows of lo, columns of hi
  auto zblock = [&](Idx off, int lo, int hi) {
    return Blk(zs->data() + off, st.tsize[static_cast<std::size_t>(lo)], st.tsize[static_cast<std::size_t>(hi)],
               Eigen::OuterStride<>(st.stride(hi)));
  };
  const int ne = st.num_vars - st.num_f;
  // per e block: Q(e_j, f_q) for its neighbours and Q(e_j, e_j)
  std::vector<std::vector<Eigen::MatrixXd>> qef(static_cast<std::size_t>(ne));
  std::vector<Eigen::MatrixXd> qee(static_cast<std::size_t>(ne));
  parallel_for(std::max(1, threads), ne, [&](int, int b, int e) {
    std::vector<Eigen::MatrixXd> wb;
    Eigen::MatrixXd Z;
    for (int j = b; j < e; ++j) {
      const int p0 = st.e_nb_begin[static_cast<std::size_t>(j)], n = st.e_nb_begin[static_cast<std::size_t>(j) + 1] - p0;
      const int te = st.tsize[static_cast<std::size_t>(st.num_f + j)];
      const Idx pp0 = st.e_pair_begin[static_cast<std::size_t>(j)];
      const Eigen::MatrixXd Vi = ns.rs->vinv(j);
      Eigen::MatrixXd inner = Eigen::MatrixXd::Zero(te, te);
      auto& list = qef[static_cast<std::size_t>(j)];
      list.resize(static_cast<std::size_t>(n));
      wb.resize(static_cast<std::size_t>(n));  // W_p once per neighbour (not per pair)
      for (int p = 0; p < n; ++p) wb[static_cast<std::size_t>(p)] = ns.rs->w_block(p0 + p);
      for (int q = 0; q < n; ++q) {
        const int bq = st.e_nb[static_cast<std::size_t>(p0 + q)];
        Z.setZero(te, st.tsize[static_cast<std::size_t>(bq)]);
        for (int p = 0; p < n; ++p) {
          const int lo = std::min(p, q), hi = std::max(p, q);
          const Idx pp = pp0 + static_cast<Idx>(lo) * n - static_cast<Idx>(lo) * (lo - 1) / 2 + (hi - lo);
          const auto X = zblock(st.e_pair_off[static_cast<std::size_t>(pp)], st.e_nb[static_cast<std::size_t>(p0 + lo)],
                                st.e_nb[static_cast<std::size_t>(p0 + hi)]);
          if (p <= q) Z.noalias() += wb[static_cast<std::size_t>(p)].transpose() * X;
          else Z.noalias() += wb[static_cast<std::size_t>(p)].transpose() * X.transpose();
        }
        list[static_cast<std::size_t>(q)] = -Vi * Z;
        inner.noalias() += Z * wb[static_cast<std::size_t>(q)];
      }
      qee[static_cast<std::size_t>(j)] = Vi + Vi * inner * Vi;
    }
  });
  const auto& jac = ns.lin->jacobian_values();
  const auto& res = ns.lin->residuals();
  const int nr = static_cast<int>(st.res_id.size());
  out.residuals.resize(static_cast<std::size_t>(st.num_rows));
  parallel_for(std::max(1, threads), nr, [&](int, int b, int e) {
    Eigen::MatrixXd M, C;
    for (int i = b; i < e; ++i) {
      const int m = (i + 1 < nr ? st.row[static_cast<std::size_t>(i) + 1] : st.num_rows) - st.row[static_cast<std::size_t>(i)];
      const int se = st.res_e_slot[static_cast<std::size_t>(i)];
      const int j = se >= 0 ? st.slot_var[static_cast<std::size_t>(se)] - st.num_f : -1;
      const int s0 = st.slot_begin[static_cast<std::size_t>(i)], s1 = st.slot_begin[static_cast<std::size_t>(i) + 1];
      auto jmap = [&](int s) {
        return Eigen::Map<const RowMat>(jac.data() + st.slot_jac[static_cast<std::size_t>(s)], m,
                                        st.tsize[static_cast<std::size_t>(st.slot_var[static_cast<std::size_t>(s)])]);
      };
      M.setZero(m, m);
      Idx pp = st.ff_begin[static_cast<std::size_t>(i)];  // the f-f pairs in for_each_ff_slot_pair order
      for (int s = s0; s < s1; ++s) {
        const int va = st.slot_var[static_cast<std::size_t>(s)];
        if (va < 0) continue;
        const auto Ja = jmap(s);
        if (va >= st.num_f) {  // the eliminated block: Q(e, e) and the cross terms Q(e, f)
          M.noalias() += Ja * qee[static_cast<std::size_t>(j)] * Ja.transpose();
          const int p0 = st.e_nb_begin[static_cast<std::size_t>(j)], p1 = st.e_nb_begin[static_cast<std::size_t>(j) + 1];
          for (int t = s0; t < s1; ++t) {
            const int vb = st.slot_var[static_cast<std::size_t>(t)];
            if (vb < 0 || vb >= st.num_f) continue;
            const auto it = std::lower_bound(st.e_nb.begin() + p0, st.e_nb.begin() + p1, vb);
            C.noalias() = Ja * qef[static_cast<std::size_t>(j)][static_cast<std::size_t>(it - (st.e_nb.begin() + p0))] * jmap(t).transpose();
            M += C;
            M += C.transpose();
          }
          continue;
        }
        for (int t = s; t < s1; ++t) {
          const int vb = st.slot_var[static_cast<std::size_t>(t)];
          if (vb < 0 || vb >= st.num_f) continue;
          const Idx off = st.ff_off[static_cast<std::size_t>(pp)];
          const bool tr = st.ff_transposed[static_cast<std::size_t>(pp)] != 0;
          ++pp;
          if (!tr) C.noalias() = Ja * zblock(off, va, vb) * jmap(t).transpose();
          else C.noalias() = Ja * zblock(off, vb, va).transpose() * jmap(t).transpose();
          M += C;
          if (t != s) M += C.transpose();
        }
      }
      for (int k = 0; k < m; ++k) {
        auto& r = out.residuals[static_cast<std::size_t>(st.row[static_cast<std::size_t>(i)] + k)];
        r.residual = st.res_id[static_cast<std::size_t>(i)];
        r.component = k;
        r.v = res[static_cast<std::size_t>(st.row[static_cast<std::size_t>(i)] + k)];
        r.redundancy = std::clamp(1.0 - M(k, k), 0.0, 1.0);
        if (r.redundancy > 1e-10) {
          r.w_a_priori = r.v / std::sqrt(r.redundancy);
          r.w_a_posteriori = out.sigma0 > 0 ? r.w_a_priori / out.sigma0 : 0.0;
        }
      }
    }
  });
  for (const auto& r : out.residuals) out.sum_redundancy_numbers += r.redundancy;
  return out;
}

}  // namespace detail

template <class Lazy = void>
core::Result<Statistics> statistics(const Problem& problem, const StatisticsOptions& options = {}) {
  detail::NormalSystemT<Lazy> ns;
  core::Status s = ns.setup(problem, std::max(1, options.num_threads), options.dense_limit);
  if (!s.ok()) return s.with_context("statistics");
  if (!options.redundancy_numbers) return detail::statistics_on_pattern(ns, nullptr, options.num_threads);
  const detail::BigVector<double> zs = ns.rs->inverse_on_pattern();
  return detail::statistics_on_pattern(ns, &zs, options.num_threads);
}

/// What an adjustment report needs from one linearisation, one factorisation and one selected
/// inversion: the statistics (ŝ0, redundancy numbers, w) and the covariances (joint blocks and
/// marginal ones), as `statistics` and `covariances` give them separately.
struct StochasticOptions {
  int num_threads = 1;
  int dense_limit = 2000;   ///< see CovarianceOptions
  double dense_fill = 0.10; ///< see CovarianceOptions
  bool redundancy_numbers = true;
};
struct Stochastic {
  Statistics statistics;
  Covariances covariances;
};

template <class Lazy = void>
core::Result<Stochastic> stochastic(const Problem& problem, const std::vector<const double*>& joint,
                                    const std::vector<const double*>& marginal, const StochasticOptions& options = {}) {
  detail::NormalSystemT<Lazy> ns;
  const int threads = std::max(1, options.num_threads);
  core::Status s = ns.setup(problem, threads, options.dense_limit, options.dense_fill);
  if (!s.ok()) return s.with_context("stochastic output");
  detail::BigVector<double> zs;
  const bool need_zs = options.redundancy_numbers || !marginal.empty();
  if (need_zs) zs = ns.rs->inverse_on_pattern();
  Stochastic out;
  out.statistics = detail::statistics_on_pattern(ns, options.redundancy_numbers ? &zs : nullptr, threads);
  auto c = detail::covariances_from(problem, ns, joint, marginal, need_zs ? &zs : nullptr, threads);
  if (!c.ok()) return c.status();
  out.covariances = std::move(*c);
  return out;
}

#ifdef ISO_SOLVE_EXTERN_TEMPLATES
// Compiled once in the TU that includes iso/solve/instantiate.hpp.
extern template core::Result<Statistics> statistics<void>(const Problem&, const StatisticsOptions&);
extern template core::Result<Stochastic> stochastic<void>(const Problem&, const std::vector<const double*>&,
                                                          const std::vector<const double*>&, const StochasticOptions&);
#endif

}  // namespace iso::solve
