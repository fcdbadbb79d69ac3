#pragma once
// Linearisation (residuals, tangent-space Jacobians, robust correction, Jacobi scaling) and the
// normal equations with optional Schur elimination. Private to module solve.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/solve/detail/buffer.hpp"
#include "iso/solve/detail/parallel.hpp"
#include "iso/solve/linear.hpp"
#include "iso/solve/manifold.hpp"
#include "iso/solve/problem.hpp"

namespace iso::solve::detail {

using Vec = Eigen::VectorXd;
using Idx = std::ptrdiff_t;

/// An n-vector on huge-page memory (BigVector), used through Eigen maps: the n-vectors of a large
/// problem (gradient, column norms, scaling, per-thread partials, damping, step) then cost a few
/// 2 MiB page faults at set-up instead of one 4 KiB fault per page each.
class BigVec {
 public:
  BigVec() = default;
  explicit BigVec(Idx n, double value = 0.0) : buf_(static_cast<std::size_t>(n), value) {}
  void assign(Idx n, double value) { buf_.assign(static_cast<std::size_t>(n), value); }
  Idx size() const noexcept { return static_cast<Idx>(buf_.size()); }
  double* data() noexcept { return buf_.data(); }
  const double* data() const noexcept { return buf_.data(); }
  double& operator[](Idx i) noexcept { return buf_[static_cast<std::size_t>(i)]; }
  double operator[](Idx i) const noexcept { return buf_[static_cast<std::size_t>(i)]; }
  Eigen::Map<Vec> map() noexcept { return {buf_.data(), size()}; }
  Eigen::Map<const Vec> map() const noexcept { return {buf_.data(), size()}; }

 private:
  BigVector<double> buf_;
};

/// A column-major matrix on huge-page memory (BigVector), used through Eigen maps: the large dense
/// results of the covariance path (the columns of S⁻¹, 32 MB for FW1's joint calibration block,
/// 64 MB for the redundancy numbers) then fault 2 MiB pages, or none when the buffer cache has a
/// mapping, instead of one 4 KiB fault per page (~14 µs each on the 2-core VM).
class BigMat {
 public:
  /// rows x cols, contents unspecified
  void resize(Idx rows, Idx cols) {
    buf_.resize(static_cast<std::size_t>(rows * cols));
    rows_ = rows;
    cols_ = cols;
  }
  void set_zero(Idx rows, Idx cols) {
    buf_.assign(static_cast<std::size_t>(rows * cols), 0.0);
    rows_ = rows;
    cols_ = cols;
  }
  Idx rows() const noexcept { return rows_; }
  Idx cols() const noexcept { return cols_; }
  Eigen::Map<Eigen::MatrixXd> map() noexcept { return {buf_.data(), rows_, cols_}; }
  Eigen::Map<const Eigen::MatrixXd> map() const noexcept { return {buf_.data(), rows_, cols_}; }

 private:
  BigVector<double> buf_;
  Idx rows_ = 0, cols_ = 0;
};

/// Lists of ints per key in CSR form (one allocation instead of a vector per key): size with
/// reset(counts), then push(key, item) in the order the items are to be listed.
class IntLists {
 public:
  struct Range {
    const int *b, *e;
    const int* begin() const noexcept { return b; }
    const int* end() const noexcept { return e; }
    std::size_t size() const noexcept { return static_cast<std::size_t>(e - b); }
  };
  void reset(const std::vector<int>& counts) {
    begin_.assign(counts.size() + 1, 0);
    for (std::size_t k = 0; k < counts.size(); ++k) begin_[k + 1] = begin_[k] + counts[k];
    items_.assign(static_cast<std::size_t>(begin_.back()), 0);
    fill_.assign(begin_.begin(), begin_.end() - 1);
  }
  void push(int key, int item) { items_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(key)]++)] = item; }
  Range operator[](int key) const noexcept {
    return {items_.data() + begin_[static_cast<std::size_t>(key)], items_.data() + begin_[static_cast<std::size_t>(key) + 1]};
  }

 private:
  BigVector<int> begin_, items_, fill_;  // per-residual sizes: on huge-page slabs (buffer.hpp)
};

/// Static structure of a problem: variable blocks (f first, then eliminated e blocks), active
/// residuals, Jacobian storage and the block pattern of the reduced system.
struct Structure {
  // variables
  std::vector<int> var_of_block;  // problem block -> var or -1
  std::vector<int> block_of_var;
  std::vector<int> offset;  // tangent offset of var (f block offsets are offsets into the reduced system)
  std::vector<int> tsize;
  std::vector<int> asize;  // ambient size
  std::vector<core::ManifoldKind> kind;
  int num_f = 0, num_vars = 0, nf_dim = 0, n_dim = 0;
  std::vector<char> fixed;  // per tangent coordinate
  // active residuals (per-residual / per-slot arrays on huge-page memory: see buffer.hpp)
  BigVector<int> res_id, row, slot_begin;  // slot_begin has size num_res + 1
  BigVector<int> slot_var, slot_block;
  BigVector<Idx> slot_jac;
  BigVector<int> res_e_slot;  // absolute slot index of the e block or -1
  int num_rows = 0;
  Idx jac_size = 0;
  // e blocks: residual lists and neighbour f lists (CSR)
  std::vector<int> e_res_begin, e_nb_begin;
  BigVector<int> e_res, e_nb;
  BigVector<int> e_slot_pos;     // per absolute slot: position of its f var in the nb list of its residual's e block (-1)
  std::vector<Idx> e_pair_begin; // CSR into e_pair_off: for a <= b positions, upper-triangle order
  BigVector<Idx> e_pair_off;
  BigVector<Idx> w_offset;       // per nb entry (parallel to e_nb): offset into W storage
  Idx w_size = 0;
  std::vector<int> free_res;     // active residuals without e block
  BigVector<Idx> ff_begin, ff_off;  // per active residual: offsets of its f-slot pairs (s1 <= s2 in slot order)
  BigVector<char> ff_transposed;
  // reduced system storage
  bool dense = true;
  Idx s_size = 0;
  struct Pair { int a, b; Idx off; };
  std::vector<Pair> pairs;      // block-sparse mode: every stored block
  std::vector<Idx> diag_off;    // per f var: offset of its diagonal block
  int uniform_e = -1, uniform_f = -1, uniform_rows = -1;  // -1: mixed

  Idx stride(int b) const { return dense ? nf_dim : tsize[static_cast<std::size_t>(b)]; }
};

/// How build_structure stores the reduced system S: dense (nf_dim x nf_dim, column-major) when
/// nf_dim <= limit, or when nf_dim <= 2 limit and its block pattern (upper triangle with the
/// diagonal blocks, s_size of the block-sparse layout) fills at least `fill` of the matrix,
/// 2 s_size >= fill nf_dim²; block-sparse otherwise. The default is always dense.
struct DenseChoice {
  int limit = std::numeric_limits<int>::max();
  double fill = 2.0;
  static DenseChoice always(bool dense) { return dense ? DenseChoice{} : DenseChoice{-1, 2.0}; }
};

namespace structure_detail {

/// fn(va, vb) for the kept vars of every slot pair s <= t of active residual i (slot order).
template <class Fn>
void for_each_ff_slot_pair(const Structure& st, int i, Fn&& fn) {
  const int s0 = st.slot_begin[static_cast<std::size_t>(i)], s1 = st.slot_begin[static_cast<std::size_t>(i) + 1];
  for (int s = s0; s < s1; ++s) {
    const int va = st.slot_var[static_cast<std::size_t>(s)];
    if (va < 0 || va >= st.num_f) continue;
    for (int t = s; t < s1; ++t) {
      const int vb = st.slot_var[static_cast<std::size_t>(t)];
      if (vb >= 0 && vb < st.num_f) fn(va, vb);
    }
  }
}

/// s_size of the block-sparse layout (Σ t_a t_b over the distinct block pairs a <= b of S: the
/// diagonal, the neighbours of each e block, the f blocks of each residual) without building it:
/// a bit per pair for up to `bit_limit` f blocks (a bit matrix of up to 32 MiB; 2 MiB for the
/// default dense_limit), beyond it the sorted list of pair keys.
inline Idx sparse_s_size(const Structure& st, std::uint64_t bit_limit = std::uint64_t{1} << 14) {
  const auto nf = static_cast<std::uint64_t>(st.num_f);
  const int ne = st.num_vars - st.num_f;
  const auto ts = [&](std::uint64_t a) { return static_cast<Idx>(st.tsize[static_cast<std::size_t>(a)]); };
  Idx size = 0;
  const auto each_pair = [&](auto&& mark) {
    for (std::uint64_t a = 0; a < nf; ++a) mark(a, a);
    for (int j = 0; j < ne; ++j) {
      const int p0 = st.e_nb_begin[static_cast<std::size_t>(j)], p1 = st.e_nb_begin[static_cast<std::size_t>(j) + 1];
      for (int p = p0; p < p1; ++p)
        for (int q = p; q < p1; ++q)  // e_nb ascending per e block
          mark(static_cast<std::uint64_t>(st.e_nb[static_cast<std::size_t>(p)]), static_cast<std::uint64_t>(st.e_nb[static_cast<std::size_t>(q)]));
    }
    const int nr = static_cast<int>(st.res_id.size());
    for (int i = 0; i < nr; ++i)
      for_each_ff_slot_pair(st, i, [&](int va, int vb) {
        mark(static_cast<std::uint64_t>(std::min(va, vb)), static_cast<std::uint64_t>(std::max(va, vb)));
      });
  };
  if (nf <= bit_limit) {
    std::vector<std::uint64_t> bits(static_cast<std::size_t>((nf * nf + 63) / 64), 0);
    each_pair([&](std::uint64_t a, std::uint64_t b) {
      const std::uint64_t k = a * nf + b;
      std::uint64_t& w = bits[static_cast<std::size_t>(k >> 6)];
      const std::uint64_t m = std::uint64_t{1} << (k & 63);
      if ((w & m) == 0) {
        w |= m;
        size += ts(a) * ts(b);
      }
    });
  } else {
    std::vector<std::uint64_t> keys;
    each_pair([&](std::uint64_t a, std::uint64_t b) { keys.push_back(a * nf + b); });
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (std::uint64_t k : keys) size += ts(k / nf) * ts(k % nf);
  }
  return size;
}

}  // namespace structure_detail

/// The structure of `problem` (Schur elimination of point-like blocks when `schur`), S stored as
/// `choice` decides (see DenseChoice).
template <class Lazy = void>
core::Status build_structure(const Problem& problem, bool schur, const DenseChoice& choice, Structure& st) {
  const auto& blocks = problem.parameter_blocks();
  const auto& res = problem.residual_blocks();
  const auto& ids = problem.block_ids();
  const int nb = static_cast<int>(blocks.size());
  st = Structure{};
  // active residuals and block degrees
  std::vector<int> degree(static_cast<std::size_t>(nb), 0);
  // Reserve every per-residual / per-slot array once: on this kind of machine each new 4 KiB page
  // costs a page fault, so vectors that grow by doubling would touch about twice the memory.
  std::size_t num_active = 0, num_slots = 0;
  for (const auto& rb : res)
    if (rb.active) {
      ++num_active;
      num_slots += static_cast<std::size_t>(rb.num_blocks);
    }
  st.res_id.reserve(num_active);
  st.row.reserve(num_active);
  st.res_e_slot.reserve(num_active);
  st.e_res.reserve(num_active);
  st.slot_var.reserve(num_slots);
  st.slot_block.reserve(num_slots);
  st.slot_jac.reserve(num_slots);
  st.e_nb.reserve(num_slots);
  st.w_offset.reserve(num_slots);
  st.ff_begin.reserve(num_active + 1);
  for (int r = 0; r < static_cast<int>(res.size()); ++r) {
    const auto& rb = res[static_cast<std::size_t>(r)];
    if (!rb.active) continue;
    for (int k = 0; k < rb.num_blocks; ++k) {
      const int b = ids[static_cast<std::size_t>(rb.first_block + k)];
      for (int k2 = 0; k2 < k; ++k2)
        if (ids[static_cast<std::size_t>(rb.first_block + k2)] == b)
          return core::Status::invalid_argument("residual block " + core::to_text(r) +
                                                " uses parameter block #" + core::to_text(b) + " twice");
      ++degree[static_cast<std::size_t>(b)];
    }
    st.res_id.push_back(r);
  }
  // choose eliminated blocks
  std::vector<char> is_e(static_cast<std::size_t>(nb), 0);
  if (schur) {
    std::vector<int> order;
    for (int b = 0; b < nb; ++b) {
      const auto& pb = blocks[static_cast<std::size_t>(b)];
      if (pb.constant || degree[static_cast<std::size_t>(b)] == 0 || pb.elimination == Elimination::kKeep) continue;
      order.push_back(b);
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const bool fa = blocks[static_cast<std::size_t>(a)].elimination == Elimination::kEliminate;
      const bool fb = blocks[static_cast<std::size_t>(b)].elimination == Elimination::kEliminate;
      if (fa != fb) return fa;
      return degree[static_cast<std::size_t>(a)] < degree[static_cast<std::size_t>(b)];
    });
    // residuals of each block, in residual order
    IntLists res_of;
    res_of.reset(degree);
    for (int r : st.res_id) {
      const auto& rb = res[static_cast<std::size_t>(r)];
      for (int k = 0; k < rb.num_blocks; ++k) res_of.push(ids[static_cast<std::size_t>(rb.first_block + k)], r);
    }
    BigVector<char> res_has_e(res.size(), 0);
    for (int b : order) {
      bool ok = true;
      for (int r : res_of[b]) ok = ok && !res_has_e[static_cast<std::size_t>(r)];
      if (!ok) {
        if (blocks[static_cast<std::size_t>(b)].elimination == Elimination::kEliminate)
          return core::Status::invalid_argument("parameter block #" + core::to_text(b) +
                                                " is marked for elimination but shares a residual with another eliminated block");
        continue;
      }
      is_e[static_cast<std::size_t>(b)] = 1;
      for (int r : res_of[b]) res_has_e[static_cast<std::size_t>(r)] = 1;
    }
  }
  // variables: f first, then e
  st.var_of_block.assign(static_cast<std::size_t>(nb), -1);
  for (int pass = 0; pass < 2; ++pass) {
    for (int b = 0; b < nb; ++b) {
      const auto& pb = blocks[static_cast<std::size_t>(b)];
      if (pb.constant || degree[static_cast<std::size_t>(b)] == 0) continue;
      if ((pass == 0) == static_cast<bool>(is_e[static_cast<std::size_t>(b)])) continue;
      st.var_of_block[static_cast<std::size_t>(b)] = static_cast<int>(st.block_of_var.size());
      st.block_of_var.push_back(b);
      st.offset.push_back(st.n_dim);
      st.tsize.push_back(pb.info.tangent_size);
      st.asize.push_back(pb.info.size);
      st.kind.push_back(pb.info.kind);
      for (int i = 0; i < pb.info.tangent_size; ++i)
        st.fixed.push_back(std::find(pb.fixed.begin(), pb.fixed.end(), i) != pb.fixed.end() ? 1 : 0);
      st.n_dim += pb.info.tangent_size;
    }
    if (pass == 0) {
      st.num_f = static_cast<int>(st.block_of_var.size());
      st.nf_dim = st.n_dim;
    }
  }
  st.num_vars = static_cast<int>(st.block_of_var.size());
  const int ne = st.num_vars - st.num_f;
  // residual slots and Jacobian storage
  const int nr = static_cast<int>(st.res_id.size());
  st.slot_begin.reserve(static_cast<std::size_t>(nr) + 1);
  BigVector<int> e_of_res;  // per active residual: its e block or -1 (lists per e block below)
  e_of_res.reserve(static_cast<std::size_t>(nr));
  for (int i = 0; i < nr; ++i) {
    const auto& rb = res[static_cast<std::size_t>(st.res_id[static_cast<std::size_t>(i)])];
    st.row.push_back(st.num_rows);
    st.slot_begin.push_back(static_cast<int>(st.slot_var.size()));
    int e_slot = -1;
    for (int k = 0; k < rb.num_blocks; ++k) {
      const int b = ids[static_cast<std::size_t>(rb.first_block + k)];
      const int v = st.var_of_block[static_cast<std::size_t>(b)];
      st.slot_block.push_back(b);
      st.slot_var.push_back(v);
      if (v >= 0) {
        st.slot_jac.push_back(st.jac_size);
        st.jac_size += static_cast<Idx>(rb.num_residuals) * st.tsize[static_cast<std::size_t>(v)];
        if (v >= st.num_f) {
          e_slot = static_cast<int>(st.slot_var.size()) - 1;
        }
      } else {
        st.slot_jac.push_back(-1);
      }
    }
    st.res_e_slot.push_back(e_slot);
    e_of_res.push_back(e_slot >= 0 ? st.slot_var[static_cast<std::size_t>(e_slot)] - st.num_f : -1);
    if (e_slot < 0) st.free_res.push_back(i);
    st.num_rows += rb.num_residuals;
  }
  st.slot_begin.push_back(static_cast<int>(st.slot_var.size()));
  // residuals of each e block, ascending
  IntLists e_residuals;
  {
    std::vector<int> count(static_cast<std::size_t>(ne), 0);
    for (int e : e_of_res)
      if (e >= 0) ++count[static_cast<std::size_t>(e)];
    e_residuals.reset(count);
    for (int i = 0; i < nr; ++i)
      if (e_of_res[static_cast<std::size_t>(i)] >= 0) e_residuals.push(e_of_res[static_cast<std::size_t>(i)], i);
  }
  // uniform sizes (for the fixed-size Schur kernels)
  for (int v = 0; v < st.num_vars; ++v) {
    int& u = v < st.num_f ? st.uniform_f : st.uniform_e;
    const int t = st.tsize[static_cast<std::size_t>(v)];
    u = (u == -1 || u == t) ? t : -2;
  }
  for (int i = 0; i < nr; ++i) {
    if (st.res_e_slot[static_cast<std::size_t>(i)] < 0) continue;
    const int m = res[static_cast<std::size_t>(st.res_id[static_cast<std::size_t>(i)])].num_residuals;
    st.uniform_rows = (st.uniform_rows == -1 || st.uniform_rows == m) ? m : -2;
  }
  // e blocks: their residuals and neighbour f lists (CSR), W storage
  st.e_slot_pos.assign(st.slot_var.size(), -1);
  st.e_res_begin.reserve(static_cast<std::size_t>(ne) + 1);
  st.e_nb_begin.reserve(static_cast<std::size_t>(ne) + 1);
  st.e_pair_begin.reserve(static_cast<std::size_t>(ne) + 1);
  st.e_res_begin.push_back(0);
  st.e_nb_begin.push_back(0);
  {
    std::vector<int> nbs;
    for (int j = 0; j < ne; ++j) {
      const auto lst = e_residuals[j];
      nbs.clear();
      for (int i : lst) {
        st.e_res.push_back(i);
        for (int s = st.slot_begin[static_cast<std::size_t>(i)]; s < st.slot_begin[static_cast<std::size_t>(i) + 1]; ++s) {
          const int v = st.slot_var[static_cast<std::size_t>(s)];
          if (v >= 0 && v < st.num_f) nbs.push_back(v);
        }
      }
      std::sort(nbs.begin(), nbs.end());
      nbs.erase(std::unique(nbs.begin(), nbs.end()), nbs.end());
      for (int i : lst)
        for (int s = st.slot_begin[static_cast<std::size_t>(i)]; s < st.slot_begin[static_cast<std::size_t>(i) + 1]; ++s) {
          const int v = st.slot_var[static_cast<std::size_t>(s)];
          if (v >= 0 && v < st.num_f)
            st.e_slot_pos[static_cast<std::size_t>(s)] = static_cast<int>(std::lower_bound(nbs.begin(), nbs.end(), v) - nbs.begin());
        }
      const int te = st.tsize[static_cast<std::size_t>(st.num_f + j)];
      for (std::size_t p = 0; p < nbs.size(); ++p) {
        st.e_nb.push_back(nbs[p]);
        st.w_offset.push_back(st.w_size);
        st.w_size += static_cast<Idx>(st.tsize[static_cast<std::size_t>(nbs[p])]) * te;
      }
      st.e_res_begin.push_back(static_cast<int>(st.e_res.size()));
      st.e_nb_begin.push_back(static_cast<int>(st.e_nb.size()));
    }
  }
  // dense or block-sparse S (the fill from the pattern alone when the size leaves the choice open)
  {
    const double n = static_cast<double>(st.nf_dim);
    if (st.nf_dim <= choice.limit) st.dense = true;
    else if (n > 2.0 * static_cast<double>(choice.limit)) st.dense = false;
    else st.dense = 2.0 * static_cast<double>(structure_detail::sparse_s_size(st)) >= choice.fill * n * n;
  }
  // reduced-system block pattern
  std::map<std::pair<int, int>, Idx> block_map;
  auto block_of = [&](int a, int b) -> Idx {  // a <= b (var indices)
    if (st.dense) return static_cast<Idx>(st.offset[static_cast<std::size_t>(a)]) * st.nf_dim + st.offset[static_cast<std::size_t>(b)];
    auto it = block_map.find({a, b});
    if (it != block_map.end()) return it->second;
    const Idx off = st.s_size;
    st.s_size += static_cast<Idx>(st.tsize[static_cast<std::size_t>(a)]) * st.tsize[static_cast<std::size_t>(b)];
    block_map.emplace(std::make_pair(a, b), off);
    st.pairs.push_back({a, b, off});
    return off;
  };
  if (st.dense) st.s_size = static_cast<Idx>(st.nf_dim) * st.nf_dim;
  for (int a = 0; a < st.num_f; ++a) st.diag_off.push_back(block_of(a, a));
  // the S blocks of the neighbour pairs of each e block
  st.e_pair_begin.push_back(0);
  {
    // reserved once (no regrowth of large arrays): the neighbour pairs exactly (a residual may
    // touch several f blocks: its e block's residual count does not bound them), ff from above
    std::size_t pairs = 0, ff = 0;
    for (int j = 0; j < ne; ++j) {
      const auto k = static_cast<std::size_t>(st.e_nb_begin[static_cast<std::size_t>(j) + 1] - st.e_nb_begin[static_cast<std::size_t>(j)]);
      pairs += k * (k + 1) / 2;
    }
    for (int i = 0; i < nr; ++i) {
      const std::size_t k = static_cast<std::size_t>(st.slot_begin[static_cast<std::size_t>(i) + 1] - st.slot_begin[static_cast<std::size_t>(i)]);
      ff += k * (k + 1) / 2;
    }
    st.e_pair_off.reserve(pairs);
    st.ff_off.reserve(ff);
    st.ff_transposed.reserve(ff);
  }
  for (int j = 0; j < ne; ++j) {
    const int p0 = st.e_nb_begin[static_cast<std::size_t>(j)], p1 = st.e_nb_begin[static_cast<std::size_t>(j) + 1];
    for (int p = p0; p < p1; ++p)
      for (int q = p; q < p1; ++q)
        st.e_pair_off.push_back(block_of(st.e_nb[static_cast<std::size_t>(p)], st.e_nb[static_cast<std::size_t>(q)]));
    st.e_pair_begin.push_back(static_cast<Idx>(st.e_pair_off.size()));
  }
  // f-f pairs of every residual
  st.ff_begin.push_back(0);
  for (int i = 0; i < nr; ++i) {
    structure_detail::for_each_ff_slot_pair(st, i, [&](int va, int vb) {
      st.ff_off.push_back(va <= vb ? block_of(va, vb) : block_of(vb, va));
      st.ff_transposed.push_back(va <= vb ? 0 : 1);
    });
    st.ff_begin.push_back(static_cast<Idx>(st.ff_off.size()));
  }
  return {};
}

/// The structure with S dense (`dense`) or block-sparse.
template <class Lazy = void>
core::Status build_structure(const Problem& problem, bool schur, bool dense, Structure& st) {
  return build_structure<Lazy>(problem, schur, DenseChoice::always(dense), st);
}

/// Per-linearisation numeric state.
template <class Lazy = void>
class LinearizationT {
 public:
  LinearizationT(const Problem& p, const Structure& st) : p_(p), st_(st) {
    r_.resize(static_cast<std::size_t>(st.num_rows));
    jac_.resize(static_cast<std::size_t>(st.jac_size));
    scale_.assign(st.n_dim, 1.0);
    plus_jac_.resize(static_cast<std::size_t>(st.num_vars));
    var_has_fixed_.assign(static_cast<std::size_t>(st.num_vars), 0);
    for (int v = 0; v < st.num_vars; ++v)
      for (int c = 0; c < st.tsize[static_cast<std::size_t>(v)]; ++c)
        if (st.fixed[static_cast<std::size_t>(st.offset[static_cast<std::size_t>(v)] + c)]) var_has_fixed_[static_cast<std::size_t>(v)] = 1;
    g_.assign(st.n_dim, 0.0);
    col_norm2_.assign(st.n_dim, 0.0);
  }

  /// Evaluate cost (½ Σ rho) and, when `jacobians`, residuals and robustified tangent Jacobians
  /// with, in the same pass, the squared column norms |J_c|² and the gradient g = Jᵀ r. Once the
  /// Jacobi scaling is set (apply_jacobi_scaling), the Jacobians are written scaled by it. Returns
  /// false when a residual is not evaluable or not finite, or the cost overflows; failed_residual()
  /// then names the residual (see there). Deterministic for a fixed thread count:
  /// the cost is summed per fixed chunk in chunk order; with Jacobians every thread takes a fixed
  /// run of chunks and its column-norm and gradient partials are reduced in thread order.
  bool evaluate(bool jacobians, int threads, double& cost) {
    if (jacobians) {
      for (int v = 0; v < st_.num_vars; ++v) {
        if (st_.kind[static_cast<std::size_t>(v)] == core::ManifoldKind::kEuclidean) continue;
        auto& pj = plus_jac_[static_cast<std::size_t>(v)];
        const auto& pb = p_.parameter_block(st_.block_of_var[static_cast<std::size_t>(v)]);
        pj.resize(static_cast<std::size_t>(pb.info.size * pb.info.tangent_size));
        manifold_plus_jacobian(pb.info, pb.data, pj.data());
      }
    }
    const int nr = static_cast<int>(st_.res_id.size());
    const int nc = num_chunks(nr, kGrain);
    std::vector<double> part(static_cast<std::size_t>(nc), 0.0);
    std::vector<int> failed(part.size(), -1);  // per chunk: its first failing residual id
    const int nt = jacobians ? std::max(1, std::min(threads, nc)) : 1;
    if (jacobians) prepare_partials(nt);
    const double* sc = scale_.data();
    const bool scaled = jacobi_applied_;
    // chunk t of [b, e); pn, pg: the column-norm and gradient partials of the calling thread
    auto chunk = [&](int t, int b, int e, double* pn, double* pg) {
      std::vector<double> tmp, rr;
      // parameter / Jacobian pointers of one residual: on the stack up to kStackBlocks blocks
      constexpr int kStackBlocks = 16;
      double* amb_stack[kStackBlocks];
      const double* par_stack[kStackBlocks];
      std::vector<double*> amb_heap;
      std::vector<const double*> par_heap;
      double c = 0;
      for (int i = b; i < e; ++i) {
        const auto& rb = p_.residual_block(st_.res_id[static_cast<std::size_t>(i)]);
        const int m = rb.num_residuals;
        const int s0 = st_.slot_begin[static_cast<std::size_t>(i)];
        double** amb = amb_stack;
        const double** par = par_stack;
        if (rb.num_blocks > kStackBlocks) {
          amb_heap.resize(static_cast<std::size_t>(rb.num_blocks));
          par_heap.resize(static_cast<std::size_t>(rb.num_blocks));
          amb = amb_heap.data();
          par = par_heap.data();
        }
        double* r;
        if (jacobians) {
          r = r_.data() + st_.row[static_cast<std::size_t>(i)];
        } else {
          rr.resize(static_cast<std::size_t>(m));
          r = rr.data();
        }
        std::size_t need = 0;
        for (int k = 0; k < rb.num_blocks; ++k) {
          const int v = st_.slot_var[static_cast<std::size_t>(s0 + k)];
          par[k] = p_.parameter_block(st_.slot_block[static_cast<std::size_t>(s0 + k)]).data;
          if (jacobians && v >= 0 && st_.kind[static_cast<std::size_t>(v)] != core::ManifoldKind::kEuclidean)
            need += static_cast<std::size_t>(m * st_.asize[static_cast<std::size_t>(v)]);
        }
        tmp.resize(need);
        std::size_t used = 0;
        for (int k = 0; k < rb.num_blocks; ++k) {
          const int v = st_.slot_var[static_cast<std::size_t>(s0 + k)];
          if (!jacobians || v < 0) {
            amb[k] = nullptr;
          } else if (st_.kind[static_cast<std::size_t>(v)] == core::ManifoldKind::kEuclidean) {
            amb[k] = jac_.data() + st_.slot_jac[static_cast<std::size_t>(s0 + k)];
          } else {
            amb[k] = tmp.data() + used;
            used += static_cast<std::size_t>(m * st_.asize[static_cast<std::size_t>(v)]);
          }
        }
        if (!p_.group(rb.group).evaluate(rb.index, par, r, jacobians ? amb : nullptr)) {
          failed[static_cast<std::size_t>(t)] = st_.res_id[static_cast<std::size_t>(i)];
          return;
        }
        double s = 0;
        for (int k = 0; k < m; ++k) s += r[k] * r[k];
        if (!std::isfinite(s)) {
          failed[static_cast<std::size_t>(t)] = st_.res_id[static_cast<std::size_t>(i)];
          return;
        }
        double rho[3];
        rb.loss.evaluate(s, rho);
        c += 0.5 * rho[0];
        if (!jacobians) continue;
        // tangent Jacobians, fixed columns
        for (int k = 0; k < rb.num_blocks; ++k) {
          const int v = st_.slot_var[static_cast<std::size_t>(s0 + k)];
          if (v < 0) continue;
          const int ts = st_.tsize[static_cast<std::size_t>(v)], as = st_.asize[static_cast<std::size_t>(v)];
          double* J = jac_.data() + st_.slot_jac[static_cast<std::size_t>(s0 + k)];
          if (st_.kind[static_cast<std::size_t>(v)] != core::ManifoldKind::kEuclidean) {
            const double* P = plus_jac_[static_cast<std::size_t>(v)].data();
            for (int row = 0; row < m; ++row)
              for (int col = 0; col < ts; ++col) {
                double acc = 0;
                for (int q = 0; q < as; ++q) acc += amb[k][row * as + q] * P[q * ts + col];
                J[row * ts + col] = acc;
              }
          }
          if (!var_has_fixed_[static_cast<std::size_t>(v)]) continue;
          const int off = st_.offset[static_cast<std::size_t>(v)];
          for (int col = 0; col < ts; ++col)
            if (st_.fixed[static_cast<std::size_t>(off + col)])
              for (int row = 0; row < m; ++row) J[row * ts + col] = 0.0;
        }
        // robust correction (Triggs et al.)
        if (rb.loss.kind != LossKind::kNone) {
          const double sq = std::sqrt(std::max(rho[1], 0.0));
          double alpha = 0.0;
          if (s > 0.0 && rho[2] > 0.0) {
            alpha = 1.0 - std::sqrt(1.0 + 2.0 * s * rho[2] / rho[1]);
          }
          const double rscale = sq / (1.0 - alpha);
          for (int k = 0; k < rb.num_blocks; ++k) {
            const int v = st_.slot_var[static_cast<std::size_t>(s0 + k)];
            if (v < 0) continue;
            const int ts = st_.tsize[static_cast<std::size_t>(v)];
            double* J = jac_.data() + st_.slot_jac[static_cast<std::size_t>(s0 + k)];
            for (int col = 0; col < ts; ++col) {
              double rj = 0;
              for (int row = 0; row < m; ++row) rj += r[row] * J[row * ts + col];
              for (int row = 0; row < m; ++row)
                J[row * ts + col] = sq * (J[row * ts + col] - (s > 0 ? alpha / s : 0.0) * r[row] * rj);
            }
          }
          for (int row = 0; row < m; ++row) r[row] *= rscale;
        }
        // Jacobi scaling, column norms and gradient while the block is in cache
        for (int k = 0; k < rb.num_blocks; ++k) {
          const int v = st_.slot_var[static_cast<std::size_t>(s0 + k)];
          if (v < 0) continue;
          const int ts = st_.tsize[static_cast<std::size_t>(v)], off = st_.offset[static_cast<std::size_t>(v)];
          double* J = jac_.data() + st_.slot_jac[static_cast<std::size_t>(s0 + k)];
          for (int col = 0; col < ts; ++col) {  // local sums: J, r and the partials may alias
            const double f = scaled ? sc[off + col] : 1.0;
            double nn = 0.0, gg = 0.0;
            for (int row = 0; row < m; ++row) {
              const double x = J[row * ts + col] * f;
              J[row * ts + col] = x;
              nn += x * x;
              gg += x * r[row];
            }
            pn[off + col] += nn;
            pg[off + col] += gg;
          }
        }
      }
      part[static_cast<std::size_t>(t)] = c;
    };
    if (jacobians) {
      parallel_for(nt, nc, [&](int t, int c0, int c1) {
        double* pn = t == 0 ? col_norm2_.data() : parts_[2 * static_cast<std::size_t>(t)].data();
        double* pg = t == 0 ? g_.data() : parts_[2 * static_cast<std::size_t>(t) + 1].data();
        for (int c = c0; c < c1; ++c) chunk(c, c * kGrain, std::min(nr, (c + 1) * kGrain), pn, pg);
      });
    } else {
      parallel_chunks(threads, nr, kGrain, [&](int c, int b, int e) { chunk(c, b, e, nullptr, nullptr); });
    }
    cost = 0;
    failed_residual_ = -1;
    cost_overflow_ = false;
    // chunks are fixed runs of ascending residual ids whatever the thread count, and each stops at
    // its first failure: the smallest of those is the smallest failing id
    for (int f : failed)
      if (f >= 0 && (failed_residual_ < 0 || f < failed_residual_)) failed_residual_ = f;
    if (failed_residual_ >= 0) {
      cost = std::numeric_limits<double>::infinity();
      return false;
    }
    for (std::size_t t = 0; t < part.size(); ++t) cost += part[t];
    if (!std::isfinite(cost)) {
      cost_overflow_ = true;
      failed_residual_ = largest_cost_residual();
      return false;
    }
    if (jacobians)
      for (int t = 1; t < nt; ++t) {  // in thread order
        col_norm2_.map() += parts_[2 * static_cast<std::size_t>(t)].map();
        g_.map() += parts_[2 * static_cast<std::size_t>(t) + 1].map();
      }
    return true;
  }

  /// Jacobi scaling (as Ceres' trust-region minimizer): at the first call, the scale of column c is
  /// set to 1/(1 + |J_c|) from the current Jacobian, which is scaled in place with its column norms
  /// and gradient; the scale is then kept, and every later evaluate() writes the Jacobians scaled
  /// by it (no pass over J here). Idempotent.
  void apply_jacobi_scaling(int threads) {
    if (jacobi_applied_) return;
    for (Idx c = 0; c < st_.n_dim; ++c) scale_[c] = 1.0 / (1.0 + std::sqrt(col_norm2_[c]));
    const double* sc = scale_.data();
    const int nr = static_cast<int>(st_.res_id.size());
    parallel_chunks(threads, nr, kGrain, [&](int, int b, int e) {
      for (int i = b; i < e; ++i) {
        const int m = p_.residual_block(st_.res_id[static_cast<std::size_t>(i)]).num_residuals;
        for (int s = st_.slot_begin[static_cast<std::size_t>(i)]; s < st_.slot_begin[static_cast<std::size_t>(i) + 1]; ++s) {
          const int v = st_.slot_var[static_cast<std::size_t>(s)];
          if (v < 0) continue;
          const int ts = st_.tsize[static_cast<std::size_t>(v)], off = st_.offset[static_cast<std::size_t>(v)];
          double* J = jac_.data() + st_.slot_jac[static_cast<std::size_t>(s)];
          for (int row = 0; row < m; ++row)
            for (int col = 0; col < ts; ++col) J[row * ts + col] *= sc[off + col];
        }
      }
    });
    for (Idx c = 0; c < st_.n_dim; ++c) {
      col_norm2_[c] *= scale_[c] * scale_[c];
      g_[c] *= scale_[c];  // (J S)ᵀ r = S Jᵀ r
    }
    jacobi_applied_ = true;
  }

  /// g = Jᵀ r (tangent, in the current scaling; computed with the Jacobians, scaled with them).
  Eigen::Map<const Vec> gradient() const noexcept {
    return g_.map();
  }

  /// ½|r + J dx|² (model cost, current scaling).
  double model_cost(const Vec& dx, int threads) const {
    const int nr = static_cast<int>(st_.res_id.size());
    std::vector<double> part(static_cast<std::size_t>(num_chunks(nr, kGrain)), 0.0);
    parallel_chunks(threads, nr, kGrain, [&](int t, int b, int e) {
      double c = 0;
      double y[64];
      for (int i = b; i < e; ++i) {
        const int m = p_.residual_block(st_.res_id[static_cast<std::size_t>(i)]).num_residuals;
        const double* r = r_.data() + st_.row[static_cast<std::size_t>(i)];
        std::vector<double> big;
        double* yy = y;
        if (m > 64) {
          big.resize(static_cast<std::size_t>(m));
          yy = big.data();
        }
        for (int row = 0; row < m; ++row) yy[row] = r[row];
        for (int s = st_.slot_begin[static_cast<std::size_t>(i)]; s < st_.slot_begin[static_cast<std::size_t>(i) + 1]; ++s) {
          const int v = st_.slot_var[static_cast<std::size_t>(s)];
          if (v < 0) continue;
          const int ts = st_.tsize[static_cast<std::size_t>(v)], off = st_.offset[static_cast<std::size_t>(v)];
          const double* J = jac_.data() + st_.slot_jac[static_cast<std::size_t>(s)];
          for (int row = 0; row < m; ++row)
            for (int col = 0; col < ts; ++col) yy[row] += J[row * ts + col] * dx[off + col];
        }
        for (int row = 0; row < m; ++row) c += yy[row] * yy[row];
      }
      part[static_cast<std::size_t>(t)] = 0.5 * c;
    });
    double c = 0;
    for (double v : part) c += v;
    return c;
  }

  /// After an evaluate() that returned false: the id of the failing residual block, -1 after a
  /// success. A residual not evaluable or not finite: the smallest such id (the same for every
  /// thread count). Every residual finite but the cost overflowing (cost_overflow()): the block
  /// with the largest cost.
  ResidualId failed_residual() const noexcept { return failed_residual_; }
  /// The last evaluate() failed because the sum of finite residual costs overflowed.
  bool cost_overflow() const noexcept { return cost_overflow_; }

  const BigVector<double>& residuals() const noexcept { return r_; }
  const BigVector<double>& jacobian_values() const noexcept { return jac_; }
  Eigen::Map<const Vec> column_norms2() const noexcept { return col_norm2_.map(); }
  Eigen::Map<const Vec> scale() const noexcept { return scale_.map(); }
  bool jacobi_applied() const noexcept { return jacobi_applied_; }
  const Structure& structure() const noexcept { return st_; }

 private:
  // zeroed column-norm and gradient partials for `nt` threads (thread 0 writes col_norm2_ and g_;
  // the others' vectors are kept across calls)
  void prepare_partials(int nt) {
    if (parts_.size() < 2 * static_cast<std::size_t>(nt)) parts_.resize(2 * static_cast<std::size_t>(nt));
    for (int t = 1; t < nt; ++t)
      for (int k = 0; k < 2; ++k) parts_[2 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k)].assign(st_.n_dim, 0.0);
    col_norm2_.map().setZero();
    g_.map().setZero();
  }

  // the active residual block of the largest cost ½ rho(|r|²) at the current values (serial, cold)
  [[gnu::cold]] ResidualId largest_cost_residual() const {
    ResidualId best = -1;
    double best_cost = -1.0;
    std::vector<double> r;
    for (int r_id : st_.res_id) {
      const auto& rb = p_.residual_block(r_id);
      r.assign(static_cast<std::size_t>(rb.num_residuals), 0.0);
      if (!p_.evaluate_residual_block(r_id, r.data())) return r_id;
      double s = 0, rho[3];
      for (double v : r) s += v * v;
      rb.loss.evaluate(s, rho);
      if (!(0.5 * rho[0] <= best_cost)) {
        best_cost = 0.5 * rho[0];
        best = r_id;
      }
    }
    return best;
  }

  static constexpr int kGrain = 1024;       // residual blocks per chunk

  const Problem& p_;
  const Structure& st_;
  BigVector<double> r_, jac_;
  BigVector<std::vector<double>> plus_jac_;  // per var (non-Euclidean only filled)
  std::vector<char> var_has_fixed_;
  std::vector<BigVec> parts_;  // per-thread partials (threads 1..), kept across calls
  BigVec col_norm2_, scale_, g_;
  bool jacobi_applied_ = false;
  ResidualId failed_residual_ = -1;
  bool cost_overflow_ = false;
};

using Linearization = LinearizationT<>;

/// "<what>: <explanation>" after a failed LinearizationT::evaluate at the current values: the
/// failing residual explained (Problem::explain), or for an overflowing cost the residual with the
/// largest cost and its value. Cold.
template <class Lazy>
[[gnu::cold]] std::string evaluation_failure_message(const Problem& p, const LinearizationT<Lazy>& lin, const char* what) {
  std::string m = what;
  const ResidualId r = lin.failed_residual();
  if (r < 0) return m;
  if (lin.cost_overflow()) {
    const auto& rb = p.residual_block(r);
    std::vector<double> v(static_cast<std::size_t>(rb.num_residuals), 0.0);
    double s = 0;
    if (p.evaluate_residual_block(r, v.data()))
      for (double x : v) s += x * x;
    return m + ": the cost (the sum of finite residual costs) overflows; the largest is residual " + core::to_text(r) +
           " (" + readable_type_name(p.group(rb.group).observation_type()) + ") with |W r|^2 = " + core::to_text(s) +
           ", whitened residual " + brief_values(v.data(), rb.num_residuals);
  }
  core::Status why = p.explain(r);
  if (why.ok())  // evaluable now: should not happen (the values were not changed in between)
    return m + ": residual " + core::to_text(r) + " (evaluable when explained again)";
  return m + ": " + why.message();
}

}  // namespace iso::solve::detail
