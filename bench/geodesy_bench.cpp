// Micro-benchmarks of module geodesy: geodetic <-> ECEF (double, with Jacobian, Jet), the LV95
// forward (datum shift + Swiss oblique Mercator), UTM and Lambert-93.
#include <benchmark/benchmark.h>

#include <array>

#include <iso/geodesy.hpp>

#ifdef ISO_BENCH_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {

namespace geo = iso::geodesy;

// A few points in Switzerland (rad, rad, m), cycled so the compiler cannot fold them.
std::array<geo::Geodetic<double>, 8> swiss_points() {
  return {geo::geodetic_from_deg(46.877098, 7.465278, 956.0), geo::geodetic_from_deg(46.951083, 7.438632, 0.0),
          geo::geodetic_from_deg(46.044131, 8.730497, 650.6), geo::geodetic_from_deg(47.376887, 8.547670, 450.0),
          geo::geodetic_from_deg(46.204391, 6.143158, 420.0), geo::geodetic_from_deg(46.849491, 9.530670, 600.0),
          geo::geodetic_from_deg(46.003678, 8.951052, 300.0), geo::geodetic_from_deg(47.559599, 7.588576, 300.0)};
}

void BM_GeodeticToEcefToGeodetic(benchmark::State& state) {
  const auto pts = swiss_points();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = pts[i++ & 7];
    const double llh[3] = {g.lat, g.lon, g.h};
    double x[3], back[3];
    benchmark::DoNotOptimize(geo::ecef_from_geodetic(geo::kWgs84, llh, x));
    benchmark::DoNotOptimize(geo::geodetic_from_ecef(geo::kWgs84, x, back));
    benchmark::DoNotOptimize(back);
  }
}
BENCHMARK(BM_GeodeticToEcefToGeodetic);

void BM_EcefFromGeodetic(benchmark::State& state) {
  const auto pts = swiss_points();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = pts[i++ & 7];
    const double llh[3] = {g.lat, g.lon, g.h};
    double x[3];
    benchmark::DoNotOptimize(geo::ecef_from_geodetic(geo::kWgs84, llh, x));
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_EcefFromGeodetic);

void BM_EcefFromGeodeticWithJacobian(benchmark::State& state) {
  const auto pts = swiss_points();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = pts[i++ & 7];
    const double llh[3] = {g.lat, g.lon, g.h};
    double x[3], jac[9];
    benchmark::DoNotOptimize(geo::ecef_from_geodetic(geo::kWgs84, llh, x, jac));
    benchmark::DoNotOptimize(jac);
  }
}
BENCHMARK(BM_EcefFromGeodeticWithJacobian);

void BM_GeodeticFromEcef(benchmark::State& state) {
  const auto pts = swiss_points();
  std::array<std::array<double, 3>, 8> xs{};
  for (int k = 0; k < 8; ++k) {
    const double llh[3] = {pts[k].lat, pts[k].lon, pts[k].h};
    geo::ecef_from_geodetic(geo::kWgs84, llh, xs[k].data()).ignore();
  }
  std::size_t i = 0;
  for (auto _ : state) {
    double llh[3];
    benchmark::DoNotOptimize(geo::geodetic_from_ecef(geo::kWgs84, xs[i++ & 7].data(), llh));
    benchmark::DoNotOptimize(llh);
  }
}
BENCHMARK(BM_GeodeticFromEcef);

#ifdef ISO_BENCH_HAVE_CERES
void BM_EcefFromGeodeticJet3(benchmark::State& state) {
  using Jet = ceres::Jet<double, 3>;
  const auto pts = swiss_points();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = pts[i++ & 7];
    const Jet llh[3] = {Jet(g.lat, 0), Jet(g.lon, 1), Jet(g.h, 2)};
    Jet x[3];
    benchmark::DoNotOptimize(geo::ecef_from_geodetic(geo::kWgs84, llh, x));
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_EcefFromGeodeticJet3);
#endif

void BM_Lv95Forward(benchmark::State& state) {
  const auto pts = swiss_points();
  const geo::Lv95 lv95;
  std::size_t i = 0;
  for (auto _ : state) {
    auto p = lv95.forward(pts[i++ & 7]);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_Lv95Forward);

void BM_SwissObliqueMercatorForwardBessel(benchmark::State& state) {
  const auto pts = swiss_points();
  const geo::Lv95 lv95;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = pts[i++ & 7];
    auto p = lv95.projection().forward(g.lat, g.lon);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_SwissObliqueMercatorForwardBessel);

void BM_UtmForward(benchmark::State& state) {
  const auto pts = swiss_points();
  const auto utm = *geo::Utm::create(32, true);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = pts[i++ & 7];
    auto p = utm.forward(g.lat, g.lon);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_UtmForward);

void BM_Lambert93Forward(benchmark::State& state) {
  const auto pts = swiss_points();
  const auto l93 = geo::LambertConformalConic::lambert93();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = pts[i++ & 7];
    auto p = l93.forward(g.lat, g.lon);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_Lambert93Forward);

}  // namespace
