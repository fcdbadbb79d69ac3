// Camera micro-benchmarks: ns per projection for every model, value only / with analytic Jacobians /
// with ceres::Jet autodiff (when Ceres is available), plus the thesis image observation
// (collinearity + Brown on the measured side) fused and as generic stages.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include <iso/camera.hpp>

#ifdef ISO_BENCH_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {
using namespace iso::camera;

constexpr int kNumPts = 64;

// Camera-frame points for +z models and for -z models.
std::vector<std::array<double, 3>> points(bool minus_z) {
  std::vector<std::array<double, 3>> p;
  for (int i = 0; i < kNumPts; ++i) {
    const double x = -0.4 + 0.8 * ((i * 37) % kNumPts) / kNumPts, y = -0.3 + 0.6 * ((i * 11) % kNumPts) / kNumPts;
    const double z = 2.0 + 0.01 * i;
    p.push_back({x * z, y * z, minus_z ? -z : z});
  }
  return p;
}

template <class M>
void run_value(benchmark::State& state, const M& m, const double* params, bool minus_z) {
  const auto pts = points(minus_z);
  int i = 0;
  for (auto _ : state) {
    double px[2];
    auto s = m.project(pts[i].data(), params, px);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(px);
    i = (i + 1) & (kNumPts - 1);
  }
}

template <class M>
void run_jac(benchmark::State& state, const M& m, const double* params, bool minus_z) {
  const auto pts = points(minus_z);
  int i = 0;
  for (auto _ : state) {
    double px[2], ji[2 * M::kIn], jp[2 * (M::kNumParams > 0 ? M::kNumParams : 1)];
    if constexpr (M::kNumParams > 0) {
      auto s = m.project(pts[i].data(), params, px, ji, jp);
      benchmark::DoNotOptimize(s);
    } else {
      auto s = m.project(pts[i].data(), params, px, ji);
      benchmark::DoNotOptimize(s);
    }
    benchmark::DoNotOptimize(px);
    benchmark::DoNotOptimize(ji);
    benchmark::DoNotOptimize(jp);
    i = (i + 1) & (kNumPts - 1);
  }
}

#ifdef ISO_BENCH_HAVE_CERES
template <class M>
void run_jet(benchmark::State& state, const M& m, const double* params, bool minus_z) {
  constexpr int kN = M::kIn + M::kNumParams;
  using J = ceres::Jet<double, kN>;
  const auto pts = points(minus_z);
  std::array<J, (M::kNumParams > 0 ? M::kNumParams : 1)> jp;
  for (int k = 0; k < M::kNumParams; ++k) jp[k] = J(params[k], M::kIn + k);
  int i = 0;
  for (auto _ : state) {
    J x[3] = {J(pts[i][0], 0), J(pts[i][1], 1), J(pts[i][2], 2)};
    J px[2];
    auto s = m.project(x, jp.data(), px);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(px);
    i = (i + 1) & (kNumPts - 1);
  }
}
#endif

const double kBal[3] = {399.75, -0.05, 0.015};
const double kOpenCv[16] = {-0.2, 0.05, 5e-4, 3e-4, -0.004, 0.02, 0.003, -0.001, 1.5e-3, -4e-4, -1e-3, 2.5e-4,
                            1500, 1500, 1000, 750};
const double kPinhole[4] = {1500, 1500, 1000, 750};
const double kKb[8] = {-0.013, 0.0018, -0.0005, 0.0001, 320, 321, 500, 500};
const double kNex[8] = {15.8777, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5, -0.1694, 0.1190};
const double kColl[3] = {15.8777, -0.1694, 0.1190};
const Sensor kSensor = Sensor::square(4912, 3264, 4.78e-3);

#define ISO_CAMERA_BENCH(Name, expr, params, minus_z)                                                      \
  void BM_##Name##_Value(benchmark::State& s) { run_value(s, expr, params, minus_z); }                     \
  BENCHMARK(BM_##Name##_Value);                                                                            \
  void BM_##Name##_Analytic(benchmark::State& s) { run_jac(s, expr, params, minus_z); }                    \
  BENCHMARK(BM_##Name##_Analytic);
#ifdef ISO_BENCH_HAVE_CERES
#define ISO_CAMERA_BENCH_JET(Name, expr, params, minus_z)                                                  \
  void BM_##Name##_Jet(benchmark::State& s) { run_jet(s, expr, params, minus_z); }                         \
  BENCHMARK(BM_##Name##_Jet);
#else
#define ISO_CAMERA_BENCH_JET(Name, expr, params, minus_z)
#endif

ISO_CAMERA_BENCH(Bal, projection::Bal{}, kBal, true)
ISO_CAMERA_BENCH_JET(Bal, projection::Bal{}, kBal, true)
ISO_CAMERA_BENCH(Pinhole, PinholeCamera{}, kPinhole, false)
ISO_CAMERA_BENCH_JET(Pinhole, PinholeCamera{}, kPinhole, false)
ISO_CAMERA_BENCH(OpenCv, OpenCvCamera{}, kOpenCv, false)
ISO_CAMERA_BENCH_JET(OpenCv, OpenCvCamera{}, kOpenCv, false)
ISO_CAMERA_BENCH(KannalaBrandt, KannalaBrandtCamera{}, kKb, false)
ISO_CAMERA_BENCH_JET(KannalaBrandt, KannalaBrandtCamera{}, kKb, false)
ISO_CAMERA_BENCH(PhotogrammetricPinhole, PhotogrammetricPinhole({}, kSensor), kColl, true)
ISO_CAMERA_BENCH_JET(PhotogrammetricPinhole, PhotogrammetricPinhole({}, kSensor), kColl, true)
// Prediction through the thesis Brown needs its Newton inverse (the measurement side does not).
ISO_CAMERA_BENCH(PhotogrammetricBrownPredict, make_photogrammetric_brown(kSensor), kNex, true)
ISO_CAMERA_BENCH_JET(PhotogrammetricBrownPredict, make_photogrammetric_brown(kSensor), kNex, true)

// ---- Measurement side of the thesis model: Brown correction (closed form) -----------------------
const double kK[5] = {-2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5};
std::vector<std::array<double, 2>> reduced() {
  std::vector<std::array<double, 2>> m;
  for (int i = 0; i < kNumPts; ++i) m.push_back({-11.0 + 22.0 * ((i * 37) % kNumPts) / kNumPts, -7.5 + 15.0 * ((i * 11) % kNumPts) / kNumPts});
  return m;
}
void BM_BrownCorrect_Value(benchmark::State& state) {
  const auto m = reduced();
  const distortion::Brown<> b;
  int i = 0;
  for (auto _ : state) {
    double out[2];
    auto s = b.unproject(m[i].data(), kK, out);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_BrownCorrect_Value);
void BM_BrownCorrect_Analytic(benchmark::State& state) {
  const auto m = reduced();
  const distortion::Brown<> b;
  int i = 0;
  for (auto _ : state) {
    double out[2], ji[4], jp[10];
    auto s = b.unproject(m[i].data(), kK, out, ji, jp);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out);
    benchmark::DoNotOptimize(ji);
    benchmark::DoNotOptimize(jp);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_BrownCorrect_Analytic);
#ifdef ISO_BENCH_HAVE_CERES
void BM_BrownCorrect_Jet(benchmark::State& state) {
  using J = ceres::Jet<double, 7>;
  const auto m = reduced();
  const distortion::Brown<> b;
  J k[5];
  for (int j = 0; j < 5; ++j) k[j] = J(kK[j], 2 + j);
  int i = 0;
  for (auto _ : state) {
    const J in[2] = {J(m[i][0], 0), J(m[i][1], 1)};
    J out[2];
    auto s = b.unproject(in, k, out);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_BrownCorrect_Jet);
#endif

// ---- BAL camera with pose (9 + 3 unknowns) -----------------------------------------------------
// First camera of ladybug-49; points in front of it (P_z < 0 after the pose).
const double kBalCam[9] = {0.0157, -0.0128, -0.0044, -0.034, -0.1075, -1.12, 399.75, -3.2e-7, 5.9e-13};
void BM_BalSnavely_Value(benchmark::State& state) {
  const auto pts = points(true);
  int i = 0;
  for (auto _ : state) {
    double px[2];
    auto s = BalSnavely::project(kBalCam, pts[i].data(), px);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(px);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_BalSnavely_Value);
void BM_BalSnavely_Analytic(benchmark::State& state) {
  const auto pts = points(true);
  int i = 0;
  for (auto _ : state) {
    double px[2], jc[18], jp[6];
    auto s = BalSnavely::project(kBalCam, pts[i].data(), px, jc, jp);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(px);
    benchmark::DoNotOptimize(jc);
    benchmark::DoNotOptimize(jp);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_BalSnavely_Analytic);
#ifdef ISO_BENCH_HAVE_CERES
void BM_BalSnavely_Jet(benchmark::State& state) {
  using J = ceres::Jet<double, 12>;
  const auto pts = points(true);
  J cam[9];
  for (int k = 0; k < 9; ++k) cam[k] = J(kBalCam[k], k);
  int i = 0;
  for (auto _ : state) {
    J x[3] = {J(pts[i][0], 9), J(pts[i][1], 10), J(pts[i][2], 11)};
    J px[2];
    auto s = BalSnavely::project(cam, x, px);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(px);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_BalSnavely_Jet);
#endif

// ---- Thesis image observation: collinearity + Brown, Jacobian w.r.t. pose, point and IO ---------
struct ObsData {
  std::array<double, 9> r;  // R_c^m, nadir-ish with kappa = 0.3 rad
  std::array<double, 3> centre{100.0, 200.0, 520.0};
  std::vector<std::array<double, 3>> pts;
  std::vector<std::array<double, 2>> meas;
  ObsData() {
    const double k = 0.3;
    r = {std::cos(k), -std::sin(k), 0, std::sin(k), std::cos(k), 0, 0, 0, 1};
    for (int i = 0; i < kNumPts; ++i) {
      pts.push_back({100.0 + (i % 8) * 10.0 - 35.0, 200.0 + (i / 8) * 8.0 - 28.0, 400.0 + (i % 5)});
      meas.push_back({-10.0 + 0.3 * i, 7.0 - 0.2 * i});
    }
  }
};

// io order of the fused kernel: c, x0, y0, K1, K2, K3, P1, P2.
const double kIo[8] = {15.8777, -0.1694, 0.1190, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5};

void BM_CollinearityBrownFused_Value(benchmark::State& state) {
  const ObsData d;
  int i = 0;
  for (auto _ : state) {
    double v[2];
    auto s = CollinearityBrown::residual(d.r.data(), d.centre.data(), d.pts[i].data(), kIo,
                                         d.meas[i].data(), v);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(v);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_CollinearityBrownFused_Value);


void BM_CollinearityBrownFused_Analytic(benchmark::State& state) {
  const ObsData d;
  int i = 0;
  for (auto _ : state) {
    double v[2], jr[6], jc[6], jx[6], jio[16];
    auto s = CollinearityBrown::residual(d.r.data(), d.centre.data(), d.pts[i].data(), kIo, d.meas[i].data(), v, jr,
                                         jc, jx, jio);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(jr);
    benchmark::DoNotOptimize(jc);
    benchmark::DoNotOptimize(jx);
    benchmark::DoNotOptimize(jio);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_CollinearityBrownFused_Analytic);

// The same Jacobians from the generic stages: N = R^T (X - X0) by hand, PrincipalDistance with
// Jacobians on the prediction, Brown::unproject with Jacobians on the measurement.
void BM_CollinearityBrownStages_Analytic(benchmark::State& state) {
  const ObsData d;
  const distortion::Brown<> brown;
  int i = 0;
  for (auto _ : state) {
    const double* r = d.r.data();
    const double* X = d.pts[i].data();
    const double dd[3] = {X[0] - d.centre[0], X[1] - d.centre[1], X[2] - d.centre[2]};
    const double n[3] = {r[0] * dd[0] + r[3] * dd[1] + r[6] * dd[2], r[1] * dd[0] + r[4] * dd[1] + r[7] * dd[2],
                         r[2] * dd[0] + r[5] * dd[1] + r[8] * dd[2]};
    double pred[2], jn[6], jcp[2];
    auto s1 = projection::PrincipalDistance::project(n, kIo, pred, jn, jcp);
    const double red[2] = {d.meas[i][0] - kIo[1], d.meas[i][1] - kIo[2]};
    double corr[2], jb_in[4], jb_p[10];
    auto s2 = brown.unproject(red, kIo + 3, corr, jb_in, jb_p);
    double v[2] = {pred[0] - corr[0], pred[1] - corr[1]};
    double jx[6], jc[6], jr[6], jio[16];
    for (int a = 0; a < 2; ++a) {
      for (int j = 0; j < 3; ++j) {
        jx[a * 3 + j] = jn[a * 3] * r[3 * j] + jn[a * 3 + 1] * r[3 * j + 1] + jn[a * 3 + 2] * r[3 * j + 2];
        jc[a * 3 + j] = -jx[a * 3 + j];
      }
      jr[a * 3 + 0] = jn[a * 3 + 1] * -n[2] + jn[a * 3 + 2] * n[1];
      jr[a * 3 + 1] = jn[a * 3] * n[2] - jn[a * 3 + 2] * n[0];
      jr[a * 3 + 2] = -jn[a * 3] * n[1] + jn[a * 3 + 1] * n[0];
      jio[a * 8] = jcp[a];
      jio[a * 8 + 1] = jb_in[a * 2];  // d(-corr)/dx0 = +d corr / d red
      jio[a * 8 + 2] = jb_in[a * 2 + 1];
      for (int k = 0; k < 5; ++k) jio[a * 8 + 3 + k] = -jb_p[a * 5 + k];
    }
    benchmark::DoNotOptimize(s1);
    benchmark::DoNotOptimize(s2);
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(jr);
    benchmark::DoNotOptimize(jc);
    benchmark::DoNotOptimize(jx);
    benchmark::DoNotOptimize(jio);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_CollinearityBrownStages_Analytic);

#ifdef ISO_BENCH_HAVE_CERES
// Jet over the same 17 unknowns: rotation perturbation d (R exp([d]x) to first order), centre,
// point and the 8 IO parameters.
void BM_CollinearityBrownFused_Jet(benchmark::State& state) {
  using J = ceres::Jet<double, 17>;
  const ObsData d;
  int i = 0;
  J io[8];
  for (int k = 0; k < 8; ++k) io[k] = J(kIo[k], 9 + k);
  for (auto _ : state) {
    const J dr[3] = {J(0.0, 0), J(0.0, 1), J(0.0, 2)};
    J r[9];
    for (int a = 0; a < 3; ++a) {  // R (I + [d]x)
      const double* ra = d.r.data() + 3 * a;
      r[3 * a + 0] = J(ra[0]) + J(ra[1]) * dr[2] - J(ra[2]) * dr[1];
      r[3 * a + 1] = J(ra[1]) - J(ra[0]) * dr[2] + J(ra[2]) * dr[0];
      r[3 * a + 2] = J(ra[2]) + J(ra[0]) * dr[1] - J(ra[1]) * dr[0];
    }
    const J c[3] = {J(d.centre[0], 3), J(d.centre[1], 4), J(d.centre[2], 5)};
    const J x[3] = {J(d.pts[i][0], 6), J(d.pts[i][1], 7), J(d.pts[i][2], 8)};
    const J m[2] = {J(d.meas[i][0]), J(d.meas[i][1])};
    J v[2];
    auto s = CollinearityBrown::residual(r, c, x, io, m, v);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(v);
    i = (i + 1) & (kNumPts - 1);
  }
}
BENCHMARK(BM_CollinearityBrownFused_Jet);
#endif

}  // namespace
