#pragma once
// Gauss-Newton and Levenberg-Marquardt iterations over the linearisation / reduced system.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/solve/detail/normal_equations.hpp"
#include "iso/solve/detail/reduced_system.hpp"
#include "iso/solve/options.hpp"
#include "iso/solve/problem.hpp"

namespace iso::solve::detail {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Saved values of the variable blocks; apply x <- x ⊞ dx.
template <class Lazy = void>
class StateT {
 public:
  StateT(const Problem& p, const Structure& st) : p_(p), st_(st) {
    for (int v = 0; v < st.num_vars; ++v) {
      off_.push_back(static_cast<int>(n_));
      n_ += static_cast<std::size_t>(st.asize[static_cast<std::size_t>(v)]);
    }
    saved_.resize(n_);
  }
  void save() {
    for (int v = 0; v < st_.num_vars; ++v) {
      const auto& pb = p_.parameter_block(st_.block_of_var[static_cast<std::size_t>(v)]);
      std::copy(pb.data, pb.data + pb.info.size, saved_.begin() + off_[static_cast<std::size_t>(v)]);
    }
  }
  void restore() {
    for (int v = 0; v < st_.num_vars; ++v) {
      const auto& pb = p_.parameter_block(st_.block_of_var[static_cast<std::size_t>(v)]);
      std::copy(saved_.begin() + off_[static_cast<std::size_t>(v)], saved_.begin() + off_[static_cast<std::size_t>(v)] + pb.info.size, pb.data);
    }
  }
  /// From the saved values: x = saved ⊞ dx.
  void plus_from_saved(const Eigen::Ref<const Vec>& dx) {
    for (int v = 0; v < st_.num_vars; ++v) {
      const auto& pb = p_.parameter_block(st_.block_of_var[static_cast<std::size_t>(v)]);
      manifold_plus(pb.info, saved_.data() + off_[static_cast<std::size_t>(v)], dx.data() + st_.offset[static_cast<std::size_t>(v)], pb.data);
    }
  }
  double saved_norm() const {
    double s = 0;
    for (double x : saved_) s += x * x;
    return std::sqrt(s);
  }
  double saved_max_abs() const {
    double s = 0;
    for (double x : saved_) s = std::max(s, std::abs(x));
    return s;
  }

 private:
  const Problem& p_;
  const Structure& st_;
  std::vector<int> off_;
  std::size_t n_ = 0;
  BigVector<double> saved_;
};

/// The rank analysis of the reduced system: the Jacobi-scaled S̃ = D⁻½ S D⁻½ (D = diag S; an
/// unknown with S_ii = 0 keeps a zero row) is regular when every eigenvalue exceeds 1e-10 λ_max.
/// Up to kDatumEigenLimit unknowns a dense eigendecomposition (exact, n³); above it (or forced) a
/// subspace inverse iteration: m = min(n, 24) random vectors, X <- (S̃ + τ I)⁻¹ X orthonormalised
/// five times (τ = 1e-9: a null direction grows by 1/τ per step, one with eigenvalue λ by
/// 1/(λ + τ)), then Rayleigh-Ritz on XᵀS̃X; the sparse factor of S̃ + τ I costs what the solver's
/// factorisation costs. A defect of m or more is reported as "at least m".
inline constexpr Idx kDatumEigenLimit = 1500;
/// The datum check after a factorisation: a relative pivot (ReducedSystem::min_relative_pivot) or
/// an estimate of the smallest eigenvalue of the scaled S (min_scaled_eigenvalue_estimate, never
/// below the true one) under this starts the rank analysis, which decides with 1e-10 λ_max (a
/// defect gives ~1e-13; a near defect such as the roll of a single straight strip ~1e-10; the
/// weakest regular test blocks ~1e-6 and the FW1-type blocks ~5e-5).
inline constexpr double kDatumPivotSuspect = 1e-7;

enum class NullSpaceMethod { kAuto, kEigen, kSubspace };

/// Null space of the scaled reduced system: its dimension, whether it may be larger (subspace
/// iteration saturated), and per f var the share of the null vectors (squared norms).
struct NullSpace {
  int defect = 0;
  bool at_least = false;
  Vec weight;
};

template <class Lazy = void>
NullSpace null_space_eigen(const Structure& st, Eigen::MatrixXd S) {
  NullSpace ns;
  Vec d = S.diagonal();
  for (Idx i = 0; i < d.size(); ++i) d[i] = d[i] > 0 ? 1.0 / std::sqrt(d[i]) : 0.0;
  S = d.asDiagonal() * S * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
  const Vec ev = es.eigenvalues();
  const double tol = 1e-10 * std::max(ev.cwiseAbs().maxCoeff(), 1e-300);
  for (Idx i = 0; i < ev.size(); ++i) ns.defect += ev[i] <= tol ? 1 : 0;
  ns.weight = Vec::Zero(st.num_f);
  for (int k = 0; k < ns.defect; ++k) {
    const Vec nv = es.eigenvectors().col(k);
    for (int a = 0; a < st.num_f; ++a)
      ns.weight[a] += nv.segment(st.offset[static_cast<std::size_t>(a)], st.tsize[static_cast<std::size_t>(a)]).squaredNorm();
  }
  return ns;
}

template <class Lazy = void>
NullSpace null_space_subspace(const Structure& st, Eigen::SparseMatrix<double> S /* lower */) {
  NullSpace ns;
  const Idx n = S.rows();
  ns.weight = Vec::Zero(st.num_f);
  if (n == 0) return ns;
  Vec d = S.diagonal();
  for (Idx i = 0; i < n; ++i) d[i] = d[i] > 0 ? 1.0 / std::sqrt(d[i]) : 0.0;
  S = d.asDiagonal() * S * d.asDiagonal();
  const auto Sf = S.template selfadjointView<Eigen::Lower>();
  // λ_max by power iteration (tolerance scale only)
  std::mt19937 rng(20261222u);
  std::normal_distribution<double> nd(0.0, 1.0);
  Vec v(n);
  for (Idx i = 0; i < n; ++i) v[i] = nd(rng);
  double lmax = 0;
  for (int it = 0; it < 30; ++it) {
    const double nv = v.norm();
    if (!(nv > 0)) break;
    v /= nv;
    Vec w = Sf * v;
    lmax = std::max(lmax, v.dot(w));
    v = w;
  }
  const double tol = 1e-10 * std::max(lmax, 1e-300);
  Eigen::SparseMatrix<double> A = S;
  Eigen::SparseMatrix<double> I(n, n);
  I.setIdentity();
#ifdef ISO_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> fac;
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> fac;
#endif
  double tau = 1e-9;
  bool factored = false;
  for (int attempt = 0; attempt < 4 && !factored; ++attempt, tau *= 100) {
    A = S + tau * I;
    fac.compute(A);
    factored = fac.info() == Eigen::Success;
  }
  const Idx m = std::min<Idx>(n, 24);
  Eigen::MatrixXd X(n, m);
  for (Idx c = 0; c < m; ++c)
    for (Idx i = 0; i < n; ++i) X(i, c) = nd(rng);
  auto orthonormalise = [&] {
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(X);
    X = qr.householderQ() * Eigen::MatrixXd::Identity(n, m);
  };
  orthonormalise();
  if (factored)
    for (int it = 0; it < 5; ++it) {
      X = fac.solve(X).eval();
      orthonormalise();
    }
  const Eigen::MatrixXd SX = Sf * X;
  const Eigen::MatrixXd H = X.transpose() * SX;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H + H.transpose()));
  const Vec th = es.eigenvalues();
  for (Idx i = 0; i < th.size(); ++i) ns.defect += th[i] <= tol ? 1 : 0;
  ns.at_least = ns.defect == m && m < n;
  for (int k = 0; k < ns.defect; ++k) {
    const Vec nv = X * es.eigenvectors().col(k);
    for (int a = 0; a < st.num_f; ++a)
      ns.weight[a] += nv.segment(st.offset[static_cast<std::size_t>(a)], st.tsize[static_cast<std::size_t>(a)]).squaredNorm();
  }
  return ns;
}

/// Rank analysis of the normal equations at the current linearisation (undamped): ok when regular,
/// else rank_deficient naming the defect and the blocks that carry it (see NullSpace; the method by
/// size unless forced). `free_blocks` (optional): the parameter blocks carrying the null space,
/// largest share first (all of them with a share above 1e-6 of the defect). Precondition: S built
/// and not overwritten by a dense factorisation (has_s()).
template <class Lazy>
core::Status datum_status(const Problem& p, const Structure& st, const ReducedSystemT<Lazy>& rs,
                          std::vector<int>* free_blocks = nullptr, NullSpaceMethod method = NullSpaceMethod::kAuto) {
  const int bad = rs.bad_e_block();
  if (bad >= 0) {
    const int b = st.block_of_var[static_cast<std::size_t>(st.num_f + bad)];
    if (free_blocks != nullptr) free_blocks->assign(1, b);
    return core::Status::rank_deficient(
        "parameter block #" + core::to_text(b) + " (size " + core::to_text(p.parameter_block(b).info.size) +
        ") is not determined by its observations (singular normal-equation block, e.g. a point seen by a single ray)");
  }
  if (free_blocks != nullptr) free_blocks->clear();
  if (st.nf_dim == 0) return {};
  if (!rs.has_s()) return core::Status::numerical_failure("internal: datum analysis after the reduced system was factorised in place");
  const bool eigen = method == NullSpaceMethod::kEigen || (method == NullSpaceMethod::kAuto && st.nf_dim <= kDatumEigenLimit);
  const NullSpace ns = eigen ? null_space_eigen<Lazy>(st, rs.dense_s()) : null_space_subspace<Lazy>(st, rs.sparse_s_lower());
  if (ns.defect == 0) return {};
  const int defect = ns.defect;
  const Vec& weight = ns.weight;
  std::vector<int> order(static_cast<std::size_t>(st.num_f));
  for (int a = 0; a < st.num_f; ++a) order[static_cast<std::size_t>(a)] = a;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return weight[a] > weight[b]; });
  if (free_blocks != nullptr)
    for (int a : order)
      if (weight[a] > 1e-6 * defect) free_blocks->push_back(st.block_of_var[static_cast<std::size_t>(a)]);
  std::ostringstream os;
  os << "rank defect " << (ns.at_least ? "at least " : "") << defect << " of the normal equations (" << st.n_dim
     << " unknowns): the datum is not defined. A free photogrammetric network lacks 7 datum parameters "
        "(3 translations, 3 rotations, 1 scale) when there are no ground control points and no absolute "
        "aerial control (GNSS positions / IMU attitudes); add control, fix blocks or coordinates "
        "(minimal constraints) or use inner constraints. Null space mainly in parameter blocks";
  for (std::size_t k = 0; k < std::min<std::size_t>(5, order.size()); ++k)
    os << (k ? ", #" : " #") << st.block_of_var[static_cast<std::size_t>(order[k])];
  return core::Status::rank_deficient(os.str());
}

/// Factorises the built S and checks the datum on the way, without an eigendecomposition for a
/// regular system: the factorisation's relative pivots (ReducedSystem::min_relative_pivot) and
/// three steps of block inverse iteration with the factor (min_scaled_eigenvalue_estimate) all at
/// or above kDatumPivotSuspect mean regular (both bound the smallest eigenvalue of the scaled S
/// from above); otherwise, when the factorisation fails, or for PCG (no factor), `rebuild()`
/// restores S (a dense factorisation overwrote it) and datum_status decides and names the free
/// blocks. A regular but ill-conditioned S is factorised again and accepted.
template <class Lazy, class Rebuild>
core::Status factorize_with_datum_check(const Problem& p, const Structure& st, ReducedSystemT<Lazy>& rs, Rebuild&& rebuild,
                                        std::vector<int>* free_blocks = nullptr) {
  if (free_blocks != nullptr) free_blocks->clear();
  if (rs.bad_e_block() >= 0) return datum_status(p, st, rs, free_blocks);
  core::Status fs = rs.factorize();
  if (fs.ok() && st.nf_dim > 0 && rs.solver() != linear::ReducedSolver::kPcg && rs.min_relative_pivot() >= kDatumPivotSuspect &&
      rs.min_scaled_eigenvalue_estimate() >= kDatumPivotSuspect)
    return {};
  const bool rebuilt = !rs.has_s();
  if (rebuilt) rebuild();
  core::Status d = datum_status(p, st, rs, free_blocks);
  if (!d.ok()) return d;
  if (!fs.ok())
    return core::Status::rank_deficient(fs.message() + " although the rank analysis finds every unknown determined "
                                        "(numerically singular: an ill-conditioned configuration)");
  return rebuilt ? rs.factorize() : core::Status{};
}

template <class Lazy = void>
Vec fixed_diagonal(const Structure& st) {
  Vec D = Vec::Zero(st.n_dim);
  for (Idx i = 0; i < st.n_dim; ++i)
    if (st.fixed[static_cast<std::size_t>(i)]) D[i] = 1.0;
  return D;
}

/// A whitened (robustified) residual block with |W r| above this (2^26 ~ 6.7e7 sigma) makes the
/// adjustment numerically meaningless: its cost term is so large that a change of one sigma in
/// any other observation is below the rounding of the cost (relative 2^-52), so no step can be
/// judged (a GCP at Z = 1e20 with 5 cm stops every step at the rounding of the cost).
inline constexpr double kHugeWhitenedResidual = 67108864.0;

/// After a solve that did not fail: the residual block of the largest |W r| at the final values
/// (the linearisation's residuals), and a failure naming it when it exceeds kHugeWhitenedResidual.
template <class Lazy>
void huge_residual_check(const Problem& p, const Structure& st, const LinearizationT<Lazy>& lin, Summary& sum) {
  const auto& r = lin.residuals();
  const int nr = static_cast<int>(st.res_id.size());
  double best = 0.0;
  int bi = -1;
  for (int i = 0; i < nr; ++i) {
    const int m = p.residual_block(st.res_id[static_cast<std::size_t>(i)]).num_residuals;
    const double* ri = r.data() + st.row[static_cast<std::size_t>(i)];
    double s = 0.0;
    for (int k = 0; k < m; ++k) s += ri[k] * ri[k];
    if (s > best) {
      best = s;
      bi = i;
    }
  }
  if (bi < 0 || !(best > kHugeWhitenedResidual * kHugeWhitenedResidual)) return;
  const ResidualId id = st.res_id[static_cast<std::size_t>(bi)];
  const auto& rb = p.residual_block(id);
  sum.failed_residual = id;
  sum.termination = Termination::kFailure;
  sum.status = core::Status::numerical_failure(
      "residual " + core::to_text(id) + " (" + readable_type_name(p.group(rb.group).observation_type()) +
      ") is |W r| = " + core::to_text(std::sqrt(best)) + " sigma at the final values (whitened " +
      brief_values(r.data() + st.row[static_cast<std::size_t>(bi)], rb.num_residuals) + "), above " +
      core::to_text(kHugeWhitenedResidual) +
      ": the cost cannot resolve the other observations beside it, so the result is meaningless (a gross error "
      "or a unit mistake in this observation or its sigma?); the iteration had ended with: " + sum.message);
  sum.message = sum.status.message();
}

template <class Lazy = void>
struct MinimizerT {
  enum class Kind { kGaussNewton, kLevenbergMarquardt };

  /// Defined out of class so that `extern template struct MinimizerT<void>;` (ISO_SOLVE_EXTERN_TEMPLATES,
  /// iso/solve/instantiate.hpp) keeps the engine out of the caller's translation unit.
  static Summary run(Problem& problem, const SolverOptions& o, Kind kind, bool schur, linear::ReducedSolver solver);
};

template <class Lazy>
Summary MinimizerT<Lazy>::run(Problem& problem, const SolverOptions& o, Kind kind, bool schur,
                              linear::ReducedSolver solver) {
  Summary sum;
  const auto t0 = Clock::now();
  const int threads = std::max(1, o.num_threads);
  Structure st;
  const bool automatic = solver == linear::ReducedSolver::kAuto;
  core::Status s = automatic ? build_structure<Lazy>(problem, schur, DenseChoice{2000, 0.10}, st)
                             : build_structure<Lazy>(problem, schur, solver == linear::ReducedSolver::kDense, st);
  if (automatic) solver = st.dense ? linear::ReducedSolver::kDense : linear::ReducedSolver::kSparse;
  if (!s.ok()) {
    sum.status = s;
    sum.message = s.message();
    return sum;
  }
  sum.num_residuals = st.num_rows;
  int nfixed = 0;
  for (char c : st.fixed) nfixed += c ? 1 : 0;
  sum.num_parameters = st.n_dim - nfixed;
  LinearizationT<Lazy> lin(problem, st);
  ReducedSystemT<Lazy> rs(st, solver);
  StateT<Lazy> state(problem, st);
  double cost = 0;
  auto tl = Clock::now();
  if (!lin.evaluate(true, threads, cost)) {
    sum.failed_residual = lin.failed_residual();
    sum.status = core::Status::numerical_failure(
        evaluation_failure_message(problem, lin, "the residuals are not evaluable at the initial values"));
    sum.message = sum.status.message();
    sum.seconds_total = seconds_since(t0);
    return sum;
  }
  sum.seconds_linearize += seconds_since(tl);
  sum.initial_cost = sum.final_cost = cost;
  // Appends one iteration to the log (and tells the caller's callback).
  auto record = [&](IterationLog lg, Clock::time_point ti, double cost_now, bool accepted) {
    lg.cost = cost_now;
    lg.step_accepted = accepted;
    lg.seconds = seconds_since(ti);
    lg.seconds_total = seconds_since(t0);
    sum.log.push_back(lg);
    if (o.iteration_callback) o.iteration_callback(sum.log.back());
  };
  record(IterationLog{}, Clock::now(), cost, true);  // iteration 0: the initial values
  // Residuals and Jacobians at the current parameters (timed); on failure the summary says `what`.
  auto relinearize = [&](double& c, const char* what) {
    const auto t = Clock::now();
    const bool good = lin.evaluate(true, threads, c);
    sum.seconds_linearize += seconds_since(t);
    if (!good) {
      sum.failed_residual = lin.failed_residual();
      sum.status = core::Status::numerical_failure(evaluation_failure_message(problem, lin, what));
      sum.termination = Termination::kFailure;
      sum.message = sum.status.message();
    }
    return good;
  };
  // n-vectors on huge-page memory (BigVec): fixed-coordinate diagonal, damping, scaled step
  BigVec dfix_buf(st.n_dim, 0.0);
  for (Idx i = 0; i < st.n_dim; ++i)
    if (st.fixed[static_cast<std::size_t>(i)]) dfix_buf[i] = 1.0;
  const Eigen::Map<const Vec> dfix = std::as_const(dfix_buf).map();
  if (st.n_dim == 0) {
    sum.termination = Termination::kConvergence;
    sum.message = "no variable parameters";
    sum.seconds_total = seconds_since(t0);
    return sum;
  }
  if (kind == Kind::kGaussNewton && o.check_datum) {
    const auto tb = Clock::now();
    rs.build(lin, dfix, threads);
    core::Status ds = factorize_with_datum_check(problem, st, rs, [&] { rs.build(lin, dfix, threads); });
    sum.seconds_linear_solver += seconds_since(tb);
    if (!ds.ok()) {
      sum.status = ds;
      sum.message = ds.message();
      sum.seconds_total = seconds_since(t0);
      return sum;
    }
  }
  double radius = o.initial_trust_region_radius, decrease = 2.0;
  bool relinearized = true;
  // LM evaluates a candidate with its Jacobians while the steps are accepted (one pass instead of
  // a cost pass plus a Jacobian pass per accepted step); after a rejection, until the next
  // accepted step, the cost alone (a rejection then re-evaluates the Jacobians at the kept state,
  // which gives them bit for bit, as before)
  bool last_accepted = true;
  // per-iteration vectors, allocated once (a fresh n-vector per iteration costs page faults)
  BigVec d_buf(st.n_dim, 0.0), step_buf(st.n_dim, 0.0);
  Eigen::Map<Vec> D = d_buf.map(), step = step_buf.map();
  D = dfix;
  Vec dx;
  double gmax = 0.0;
  // the last candidate step's evaluation failure (": <explanation>"), for the termination message
  std::string candidate_failure;
  ResidualId candidate_failed_residual = -1;
  for (int it = 1; it <= o.max_iterations; ++it) {
    const auto ti = Clock::now();
    IterationLog lg;
    lg.iteration = it;
    const auto sc = lin.scale();
    if (relinearized) {
      if (o.jacobi_scaling && kind == Kind::kLevenbergMarquardt) lin.apply_jacobi_scaling(threads);
      gmax = (lin.gradient().array() / sc.array()).abs().maxCoeff();  // unscaled max |Jᵀ r|
      relinearized = false;
    }
    lg.gradient_max_norm = gmax;
    if (gmax <= o.gradient_tolerance) {
      sum.termination = Termination::kConvergence;
      sum.message = "gradient tolerance reached: max |g| = " + core::to_text(gmax);
      break;
    }
    if (kind == Kind::kLevenbergMarquardt) {
      const auto cn = lin.column_norms2();
      for (Idx i = 0; i < st.n_dim; ++i)
        if (!st.fixed[static_cast<std::size_t>(i)])
          D[i] = std::clamp(cn[i], o.min_lm_diagonal, o.max_lm_diagonal) / radius;
      lg.damping = 1.0 / radius;
    }
    const auto tb = Clock::now();
    rs.build(lin, D, threads);
    core::Status fs = rs.bad_e_block() >= 0 ? datum_status(problem, st, rs) : rs.factorize();
    int lin_it = 0;
    if (fs.ok()) rs.solve_step(dx, threads, lin_it, o.pcg_max_iterations, o.pcg_relative_tolerance);
    sum.seconds_linear_solver += seconds_since(tb);
    lg.linear_iterations = lin_it;
    if (!fs.ok() || !dx.allFinite()) {
      if (kind == Kind::kGaussNewton) {
        if (!fs.ok() && !rs.has_s()) rs.build(lin, D, threads);  // the failed factorisation overwrote S
        sum.status = fs.ok() ? core::Status::numerical_failure("non-finite Gauss-Newton step")
                             : datum_status(problem, st, rs);
        if (sum.status.ok()) sum.status = fs;
        sum.termination = Termination::kFailure;
        sum.message = sum.status.message();
        break;
      }
      radius /= decrease;
      decrease *= 2;
      record(lg, ti, cost, false);
      ++sum.iterations;
      if (radius < o.min_trust_region_radius) {
        sum.termination = Termination::kFailure;
        sum.status =
            core::Status::numerical_failure("trust region radius below its minimum: " + fs.message());
        sum.message = sum.status.message();
        break;
      }
      continue;
    }
    // model decrease F - ½|r + J dx|² = -gᵀdx - ½ dxᵀJᵀJ dx; a direct solve gives (JᵀJ + D) dx = -g
    // to rounding, so it equals ½ (-gᵀdx + dxᵀ D dx) (two non-negative terms, no pass over J); PCG
    // leaves a residual in the system: the model is evaluated on J
    const double model = solver == linear::ReducedSolver::kPcg
                             ? cost - lin.model_cost(dx, threads)
                             : 0.5 * (-lin.gradient().dot(dx) + dx.dot(D.cwiseProduct(dx)));
    step = dx.cwiseProduct(sc);
    lg.step_norm = step.norm();
    lg.max_correction = step.cwiseAbs().maxCoeff();
    state.save();
    if (lg.step_norm <= (state.saved_norm() + o.parameter_tolerance) * o.parameter_tolerance &&
        candidate_failed_residual >= 0) {
      // LM: the steps shrank to nothing because the last candidates left the residuals' domain (a
      // huge but finite residual pulls a point behind its cameras, ...): not a solution
      sum.failed_residual = candidate_failed_residual;
      sum.termination = Termination::kFailure;
      sum.status = core::Status::numerical_failure(
          "the steps shrank to the parameter tolerance (|dx| = " + core::to_text(lg.step_norm) +
          ") at the boundary of the residuals' domain: the last candidate step was not evaluable" + candidate_failure);
      sum.message = sum.status.message();
      break;
    }
    if (lg.step_norm <= (state.saved_norm() + o.parameter_tolerance) * o.parameter_tolerance) {
      sum.termination = Termination::kConvergence;
      sum.message = "parameter tolerance reached: |dx| = " + core::to_text(lg.step_norm);
      ++sum.iterations;
      record(lg, ti, cost, true);  // converged: the state is kept
      break;
    }
    double factor = 1.0, new_cost = 0.0;
    bool ok = false;
    const int halvings = kind == Kind::kGaussNewton ? o.max_step_halvings : 0;
    const bool with_jacobians = kind == Kind::kLevenbergMarquardt && last_accepted;
    for (int h = 0; h <= halvings; ++h) {
      if (h > 0) step *= 0.5;  // step = factor * (the full step), factor = 0.5^h
      state.plus_from_saved(step);
      tl = Clock::now();
      ok = lin.evaluate(with_jacobians, threads, new_cost);
      sum.seconds_linearize += seconds_since(tl);
      if (kind == Kind::kLevenbergMarquardt || (ok && new_cost <= cost)) break;
      factor *= 0.5;
    }
    // a candidate that is not evaluable: explained at its values (cold; before they are restored)
    if (!ok) {
      candidate_failure = evaluation_failure_message(problem, lin, "");
      candidate_failed_residual = lin.failed_residual();
    } else {
      candidate_failure.clear();
      candidate_failed_residual = -1;
    }
    const double change = ok ? cost - new_cost : -std::numeric_limits<double>::infinity();
    lg.cost_change = change;
    const double rho = model > 0 ? change / model : -1.0;
    lg.relative_decrease = rho;
    bool accept;
    if (kind == Kind::kGaussNewton) {
      accept = ok && new_cost <= cost;
      lg.damping = factor;
    } else {
      accept = ok && rho > o.min_relative_decrease;
    }
    ++sum.iterations;
    last_accepted = accept;
    if (accept) {
      ++sum.successful_iterations;
      const double old = cost;
      if (with_jacobians) {
        cost = new_cost;
      } else if (!relinearize(cost, "Jacobian evaluation failed after an accepted step")) {
        state.restore();
        break;
      }
      relinearized = true;
      if (kind == Kind::kLevenbergMarquardt) {
        const double f = 1.0 - std::pow(2.0 * rho - 1.0, 3);
        radius = std::min(o.max_trust_region_radius, radius / std::max(1.0 / 3.0, f));
        decrease = 2.0;
      }
      record(lg, ti, cost, true);
      if (std::abs(old - cost) <= o.function_tolerance * old) {
        sum.termination = Termination::kConvergence;
        sum.message = "function tolerance reached: |dF|/F = " + core::to_text(std::abs(old - cost) / old);
        break;
      }
      if (kind == Kind::kGaussNewton &&
          lg.max_correction <= o.parameter_tolerance * (state.saved_max_abs() + o.parameter_tolerance)) {
        sum.termination = Termination::kConvergence;
        sum.message = "maximal correction below the tolerance: " + core::to_text(lg.max_correction);
        break;
      }
    } else {
      state.restore();
      if (with_jacobians) {  // the candidate's Jacobians replaced those of the kept state
        double kept = 0.0;
        if (!relinearize(kept, "the residuals are not evaluable at the kept parameter values")) break;
        relinearized = true;
      }
      record(lg, ti, cost, false);
      if (kind == Kind::kGaussNewton) {
        if (candidate_failed_residual >= 0) {  // even the shortest step leaves the domain
          sum.failed_residual = candidate_failed_residual;
          sum.termination = Termination::kFailure;
          sum.status = core::Status::numerical_failure(
              "no Gauss-Newton step is evaluable (the full step and " + core::to_text(halvings) +
               " halvings, the shortest " + core::to_text(std::ldexp(1.0, -halvings)) + " of it; the parameters keep the values of iteration " +
              core::to_text(it - 1) + ")" + candidate_failure);
          sum.message = sum.status.message();
          break;
        }
        sum.termination = Termination::kConvergence;
        sum.message = "no Gauss-Newton step (with halving) decreases the cost";
        break;
      }
      radius /= decrease;
      decrease *= 2.0;
      if (radius < o.min_trust_region_radius) {
        sum.termination = Termination::kConvergence;
        sum.message = "trust region radius below its minimum";
        if (candidate_failed_residual >= 0) {  // as at the parameter tolerance above
          sum.failed_residual = candidate_failed_residual;
          sum.termination = Termination::kFailure;
          sum.status = core::Status::numerical_failure(sum.message + " at the boundary of the residuals' domain: the last "
                                                       "candidate step was not evaluable" + candidate_failure);
          sum.message = sum.status.message();
        }
        break;
      }
    }
  }
  if (sum.message.empty()) {
    sum.termination = Termination::kNoConvergence;
    sum.message = "iteration limit " + core::to_text(o.max_iterations) + " reached";
    sum.status = core::Status::not_converged(sum.message);
  }
  if (sum.termination != Termination::kFailure) huge_residual_check(problem, st, lin, sum);
  sum.final_cost = cost;
  sum.seconds_total = seconds_since(t0);
  return sum;
}

using Minimizer = MinimizerT<>;

#ifdef ISO_SOLVE_EXTERN_TEMPLATES
extern template struct MinimizerT<void>;
#endif

}  // namespace iso::solve::detail
