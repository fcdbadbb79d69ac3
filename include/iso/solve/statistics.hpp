#pragma once
/// \file
/// A-posteriori statistics of an adjusted problem (thesis §4.10.2), in the whitened residual space
/// (Q_ll = I, P = I, eq 4.10.6):
/// - ŝ0² = vᵀ P v / r with the redundancy r = n - u (eq 4.10.8): n active scalar residuals,
///   u free unknowns (tangent coordinates not fixed);
/// - Q_vv = Q_ll - A N⁻¹ Aᵀ (eqs 4.10.9, 4.10.12): its diagonal q_vv,ii = r_i are the redundancy
///   numbers (0 <= r_i <= 1, Σ r_i = r), computed per residual block from the blocks of N⁻¹ it
///   touches (through the Schur complement: S⁻¹ for the kept blocks, which is formed densely);
/// - σ_v,i = s0 sqrt(q_vv,ii) (eq 4.10.13) and the normalised residuals w_i = v_i / σ_v,i
///   (eq 4.10.14), both with the a-priori s0 = 1 (Baarda's w-test) and with ŝ0 (Pope's τ flavour,
///   as the thesis uses).
/// With a robust loss the statistics use the robustified (re-weighted) linearisation.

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

template <class Lazy = void>
core::Result<Statistics> statistics(const Problem& problem, const StatisticsOptions& options = {}) {
  detail::NormalSystemT<Lazy> ns;
  core::Status s = ns.setup(problem, std::max(1, options.num_threads), options.dense_limit);
  if (!s.ok()) return s.with_context("statistics");
  const auto& st = ns.st;
  Statistics out;
  out.vtpv = 2.0 * ns.cost;
  out.num_observations = st.num_rows;
  int nfixed = 0;
  for (char c : st.fixed) nfixed += c ? 1 : 0;
  out.num_unknowns = st.n_dim - nfixed;
  out.redundancy = out.num_observations - out.num_unknowns;
  out.sigma0 = out.redundancy > 0 ? std::sqrt(out.vtpv / out.redundancy) : 0.0;
  if (!options.redundancy_numbers) return out;
  std::vector<int> all(static_cast<std::size_t>(st.num_f));
  for (int a = 0; a < st.num_f; ++a) all[static_cast<std::size_t>(a)] = a;
  std::vector<int> col_off;
  detail::BigMat xbuf;
  ns.inverse_columns(all, col_off, xbuf);  // S⁻¹ (nf x nf)
  const auto X = xbuf.map();
  const int ne = st.num_vars - st.num_f;
  // per e block: Q(e_j, f_q) for its neighbours and Q(e_j, e_j)
  std::vector<std::vector<Eigen::MatrixXd>> qef(static_cast<std::size_t>(ne));
  std::vector<Eigen::MatrixXd> qee(static_cast<std::size_t>(ne));
  detail::parallel_for(std::max(1, options.num_threads), ne, [&](int, int b, int e) {
    for (int j = b; j < e; ++j) {
      const int p0 = st.e_nb_begin[static_cast<std::size_t>(j)], p1 = st.e_nb_begin[static_cast<std::size_t>(j) + 1];
      const int te = st.tsize[static_cast<std::size_t>(st.num_f + j)];
      const Eigen::MatrixXd Vi = ns.rs->vinv(j);
      Eigen::MatrixXd inner = Eigen::MatrixXd::Zero(te, te);
      auto& list = qef[static_cast<std::size_t>(j)];
      list.resize(static_cast<std::size_t>(p1 - p0));
      std::vector<Eigen::MatrixXd> wb(static_cast<std::size_t>(p1 - p0));  // W_p once per neighbour (not per pair)
      for (int p = p0; p < p1; ++p) wb[static_cast<std::size_t>(p - p0)] = ns.rs->w_block(p);
      for (int q = p0; q < p1; ++q) {
        const int bq = st.e_nb[static_cast<std::size_t>(q)], tq = st.tsize[static_cast<std::size_t>(bq)];
        Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(te, tq);
        for (int p = p0; p < p1; ++p) {
          const int ap = st.e_nb[static_cast<std::size_t>(p)];
          Z.noalias() += wb[static_cast<std::size_t>(p - p0)].transpose() *
                         X.block(st.offset[static_cast<std::size_t>(ap)], st.offset[static_cast<std::size_t>(bq)], st.tsize[static_cast<std::size_t>(ap)], tq);
        }
        list[static_cast<std::size_t>(q - p0)] = -Vi * Z;
        inner.noalias() += Z * wb[static_cast<std::size_t>(q - p0)];
      }
      qee[static_cast<std::size_t>(j)] = Vi + Vi * inner * Vi;
    }
  });
  const auto& jac = ns.lin->jacobian_values();
  const auto& res = ns.lin->residuals();
  const int nr = static_cast<int>(st.res_id.size());
  out.residuals.resize(static_cast<std::size_t>(st.num_rows));
  auto tangent_q = [&](int va, int vb, int j) -> Eigen::MatrixXd {  // Q(va, vb) for vars in one residual
    const int ta = st.tsize[static_cast<std::size_t>(va)], tb = st.tsize[static_cast<std::size_t>(vb)];
    if (va < st.num_f && vb < st.num_f) return X.block(st.offset[static_cast<std::size_t>(va)], st.offset[static_cast<std::size_t>(vb)], ta, tb);
    const int p0 = j >= 0 ? st.e_nb_begin[static_cast<std::size_t>(j)] : 0;
    auto pos = [&](int a) {
      const auto b = st.e_nb.begin() + p0, e = st.e_nb.begin() + st.e_nb_begin[static_cast<std::size_t>(j) + 1];
      return static_cast<std::size_t>(std::lower_bound(b, e, a) - b);
    };
    if (va >= st.num_f && vb >= st.num_f) return qee[static_cast<std::size_t>(j)];
    if (va >= st.num_f) return qef[static_cast<std::size_t>(j)][pos(vb)];
    return qef[static_cast<std::size_t>(j)][pos(va)].transpose();
  };
  detail::parallel_for(std::max(1, options.num_threads), nr, [&](int, int b, int e) {
    for (int i = b; i < e; ++i) {
      const int m = (i + 1 < nr ? st.row[static_cast<std::size_t>(i) + 1] : st.num_rows) - st.row[static_cast<std::size_t>(i)];
      const int se = st.res_e_slot[static_cast<std::size_t>(i)];
      const int j = se >= 0 ? st.slot_var[static_cast<std::size_t>(se)] - st.num_f : -1;
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(m, m);
      for (int s1 = st.slot_begin[static_cast<std::size_t>(i)]; s1 < st.slot_begin[static_cast<std::size_t>(i) + 1]; ++s1) {
        const int va = st.slot_var[static_cast<std::size_t>(s1)];
        if (va < 0) continue;
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Ja(
            jac.data() + st.slot_jac[static_cast<std::size_t>(s1)], m, st.tsize[static_cast<std::size_t>(va)]);
        for (int s2 = st.slot_begin[static_cast<std::size_t>(i)]; s2 < st.slot_begin[static_cast<std::size_t>(i) + 1]; ++s2) {
          const int vb = st.slot_var[static_cast<std::size_t>(s2)];
          if (vb < 0) continue;
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jb(
              jac.data() + st.slot_jac[static_cast<std::size_t>(s2)], m, st.tsize[static_cast<std::size_t>(vb)]);
          M.noalias() += Ja * tangent_q(va, vb, j) * Jb.transpose();
        }
      }
      for (int k = 0; k < m; ++k) {
        auto& rs = out.residuals[static_cast<std::size_t>(st.row[static_cast<std::size_t>(i)] + k)];
        rs.residual = st.res_id[static_cast<std::size_t>(i)];
        rs.component = k;
        rs.v = res[static_cast<std::size_t>(st.row[static_cast<std::size_t>(i)] + k)];
        rs.redundancy = std::clamp(1.0 - M(k, k), 0.0, 1.0);
        if (rs.redundancy > 1e-10) {
          rs.w_a_priori = rs.v / std::sqrt(rs.redundancy);
          rs.w_a_posteriori = out.sigma0 > 0 ? rs.w_a_priori / out.sigma0 : 0.0;
        }
      }
    }
  });
  for (const auto& r : out.residuals) out.sum_redundancy_numbers += r.redundancy;
  return out;
}

#ifdef ISO_SOLVE_EXTERN_TEMPLATES
// Compiled once in the TU that includes iso/solve/instantiate.hpp.
extern template core::Result<Statistics> statistics<void>(const Problem&, const StatisticsOptions&);
#endif

}  // namespace iso::solve
