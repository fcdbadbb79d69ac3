#pragma once
// Reusable checks for camera stages and chains (DESIGN.md section 5): analytic vs central-difference
// Jacobians, Jet vs analytic, float instantiation, project/unproject round trips.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "iso/camera/stage.hpp"
#include "tests/support/numeric_diff.hpp"

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace iso::test::camera {

/// Central differences with a per-column step h * max(|x_j|, min(1 + |x_j|, (1 + |f|) / max_i |J_ij|)):
/// parameters of very different scales (K3 ~ 1e-11 mm^-6 next to c ~ 16 mm) each get a step that
/// moves the output by about h relative. `jac` is only used to choose the steps. `noise` receives,
/// per column, the rounding noise of the difference quotient (100 eps (1 + |f|) / step).
template <class F>
std::vector<double> scaled_central_diff(F&& f, std::vector<double> x, int n_out, const double* jac,
                                        std::vector<double>* noise = nullptr, double h = 1e-6) {
  const int n = static_cast<int>(x.size());
  std::vector<double> out(static_cast<std::size_t>(n_out * n)), fp(n_out), fm(n_out), f0(n_out);
  f(x.data(), f0.data());
  double fmax = 0;
  for (double v : f0) fmax = std::max(fmax, std::abs(v));
  if (noise) noise->assign(n, 0.0);
  for (int j = 0; j < n; ++j) {
    double cmax = 0;
    for (int i = 0; i < n_out; ++i) cmax = std::max(cmax, std::abs(jac[i * n + j]));
    const double scale = cmax > 0 ? std::max(std::abs(x[j]), std::min(1.0 + std::abs(x[j]), (1 + fmax) / cmax)) : 1.0 + std::abs(x[j]);
    const double step = h * scale;
    if (noise) (*noise)[j] = 100 * 2.2e-16 * (1 + fmax) / step;
    const double x0 = x[j];
    x[j] = x0 + step;
    f(x.data(), fp.data());
    x[j] = x0 - step;
    f(x.data(), fm.data());
    x[j] = x0;
    for (int i = 0; i < n_out; ++i) out[i * n + j] = (fp[i] - fm[i]) / (2 * step);
  }
  return out;
}

/// Max over entries of |a - b| / (column scale of b + noise_j / tol): relative per column, entries
/// below the difference-quotient noise do not count.
inline double max_col_rel_diff(const double* a, const double* b, int rows, int cols, const std::vector<double>& noise,
                               double tol) {
  double m = 0;
  for (int j = 0; j < cols; ++j) {
    double cs = 0;
    for (int i = 0; i < rows; ++i) cs = std::max(cs, std::abs(b[i * cols + j]));
    const double den = cs + noise[j] / tol + 1e-300;
    for (int i = 0; i < rows; ++i) m = std::max(m, std::abs(a[i * cols + j] - b[i * cols + j]) / den);
  }
  return m;
}

template <class S>
struct Sample {
  std::array<double, S::kIn> in;
  std::array<double, (S::kNumParams > 0 ? S::kNumParams : 1)> params;
};

/// Analytic Jacobians of stage.project vs central differences (relative tolerance tol).
template <class S>
void check_project_jacobians(const S& stage, const double* in, const double* params, double tol = 1e-6) {
  constexpr int kI = S::kIn, kO = S::kOut, kP = S::kNumParams;
  std::array<double, kO> out{};
  std::array<double, kO * kI> j_in{};
  std::array<double, (kP > 0 ? kO * kP : 1)> j_par{};
  auto st = stage.project(in, params, out.data(), j_in.data(), j_par.data());
  REQUIRE_MESSAGE(st.ok(), st.to_string());
  std::vector<double> pv(params, params + kP);
  std::vector<double> noise;
  auto fd_in = scaled_central_diff(
      [&](const double* x, double* o) { stage.project(x, pv.data(), o).ignore(); }, std::vector<double>(in, in + kI), kO,
      j_in.data(), &noise);
  double e_in = max_col_rel_diff(j_in.data(), fd_in.data(), kO, kI, noise, tol);
  CHECK_MESSAGE(e_in < tol, S::kName, ": d_out_d_in mismatch ", e_in);
  if constexpr (kP > 0) {
    std::vector<double> iv(in, in + kI);
    auto fd_p = scaled_central_diff([&](const double* p, double* o) { stage.project(iv.data(), p, o).ignore(); }, pv, kO,
                                    j_par.data(), &noise);
    double e_p = max_col_rel_diff(j_par.data(), fd_p.data(), kO, kP, noise, tol);
    CHECK_MESSAGE(e_p < tol, S::kName, ": d_out_d_params mismatch ", e_p);
  }
}

/// Jet (ceres::Jet) evaluation vs analytic Jacobians, to 1e-12 relative.
template <class S>
void check_project_jet(const S& stage, const double* in, const double* params, double tol = 1e-11) {
#ifdef ISO_TEST_HAVE_CERES
  constexpr int kI = S::kIn, kO = S::kOut, kP = S::kNumParams;
  using J = ceres::Jet<double, kI + kP>;
  std::array<J, kI> ji;
  std::array<J, (kP > 0 ? kP : 1)> jp;
  for (int i = 0; i < kI; ++i) ji[i] = J(in[i], i);
  for (int i = 0; i < kP; ++i) jp[i] = J(params[i], kI + i);
  std::array<J, kO> jo;
  auto sj = stage.project(ji.data(), jp.data(), jo.data());
  REQUIRE_MESSAGE(sj.ok(), sj.to_string());
  std::array<double, kO> out{};
  std::array<double, kO * kI> j_in{};
  std::array<double, (kP > 0 ? kO * kP : 1)> j_par{};
  stage.project(in, params, out.data(), j_in.data(), j_par.data()).ignore();
  double e = 0;
  for (int r = 0; r < kO; ++r) {
    e = std::max(e, std::abs(jo[r].a - out[r]) / (1 + std::abs(out[r])));
    for (int c = 0; c < kI; ++c) e = std::max(e, std::abs(jo[r].v[c] - j_in[r * kI + c]) / (1 + std::abs(j_in[r * kI + c])));
    for (int c = 0; c < kP; ++c)
      e = std::max(e, std::abs(jo[r].v[kI + c] - j_par[r * kP + c]) / (1 + std::abs(j_par[r * kP + c])));
  }
  CHECK_MESSAGE(e < tol, S::kName, ": Jet vs analytic ", e);
#else
  (void)stage; (void)in; (void)params; (void)tol;
#endif
}

/// float instantiation equals double to float precision.
template <class S>
void check_project_float(const S& stage, const double* in, const double* params, double tol = 1e-4) {
  constexpr int kI = S::kIn, kO = S::kOut, kP = S::kNumParams;
  std::array<float, kI> fi;
  std::array<float, (kP > 0 ? kP : 1)> fp{};
  for (int i = 0; i < kI; ++i) fi[i] = static_cast<float>(in[i]);
  for (int i = 0; i < kP; ++i) fp[i] = static_cast<float>(params[i]);
  std::array<float, kO> fo{};
  std::array<float, kO * kI> fj{};
  stage.project(fi.data(), fp.data(), fo.data(), fj.data()).ignore();
  std::array<double, kO> out{};
  stage.project(in, params, out.data()).ignore();
  for (int r = 0; r < kO; ++r) CHECK(std::abs(fo[r] - out[r]) <= tol * (1 + std::abs(out[r])));
}

/// For 2->2 stages: unproject(project(x)) == x; for 3->2: project(unproject(project(X))) == project(X).
template <class S>
void check_round_trip(const S& stage, const double* in, const double* params, double tol = 1e-9) {
  constexpr int kI = S::kIn, kO = S::kOut;
  std::array<double, kO> out{};
  auto s1 = stage.project(in, params, out.data());
  REQUIRE_MESSAGE(s1.ok(), s1.to_string());
  std::array<double, kI> back{};
  auto s2 = stage.unproject(out.data(), params, back.data());
  REQUIRE_MESSAGE(s2.ok(), s2.to_string());
  if constexpr (kI == kO) {
    for (int i = 0; i < kI; ++i) CHECK_MESSAGE(std::abs(back[i] - in[i]) <= tol * (1 + std::abs(in[i])), S::kName, " round trip ", i, ": ", back[i], " vs ", in[i]);
  } else {
    std::array<double, kO> again{};
    auto s3 = stage.project(back.data(), params, again.data());
    REQUIRE_MESSAGE(s3.ok(), s3.to_string());
    for (int i = 0; i < kO; ++i) CHECK_MESSAGE(std::abs(again[i] - out[i]) <= tol * (1 + std::abs(out[i])), S::kName, " round trip ", i, ": ", again[i], " vs ", out[i]);
  }
}

/// For 2->2 stages whose unproject takes Jacobians (distortion stages): d_in_d_out (2x2) and
/// d_in_d_params (2 x kNumParams) of unproject vs central differences.
template <class S>
void check_unproject_jacobians_2d(const S& s, const double* y, const double* p, double tol = 1e-6) {
  constexpr int kP = S::kNumParams;
  double x[2]{}, ji[4]{}, jp[2 * kP]{};
  auto st = s.unproject(y, p, x, ji, jp);
  REQUIRE_MESSAGE(st.ok(), st.to_string());
  std::vector<double> pv(p, p + kP);
  std::vector<double> noise_in, noise_p;
  auto fd_in = scaled_central_diff([&](const double* a, double* o) { s.unproject(a, pv.data(), o).ignore(); },
                                   std::vector<double>(y, y + 2), 2, ji, &noise_in);
  auto fd_p = scaled_central_diff([&](const double* q, double* o) { s.unproject(y, q, o).ignore(); }, pv, 2, jp, &noise_p);
  const double e_in = max_col_rel_diff(ji, fd_in.data(), 2, 2, noise_in, tol);
  const double e_p = max_col_rel_diff(jp, fd_p.data(), 2, kP, noise_p, tol);
  CHECK_MESSAGE(e_in < tol, S::kName, ": unproject d_in_d_out mismatch ", e_in);
  CHECK_MESSAGE(e_p < tol, S::kName, ": unproject d_in_d_params mismatch ", e_p);
}

/// All four checks on one sample.
template <class S>
void check_stage(const S& stage, const double* in, const double* params, double jac_tol = 1e-6) {
  check_project_jacobians(stage, in, params, jac_tol);
  check_project_jet(stage, in, params);
  check_project_float(stage, in, params);
  check_round_trip(stage, in, params);
}

}  // namespace iso::test::camera
