#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include "iso/planning/rinex_nav.hpp"
#include "iso/planning/sp3.hpp"
#include "iso/planning/visibility.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_visibility_test {

namespace pl = iso::planning;
namespace core = iso::core;
namespace geo = iso::geodesy;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct RefView {
  int prn;
  double az_deg, el_deg;
  Eigen::Vector3d los_ecef;  // unit receiver -> satellite
};

// Reference az/el: IGS precise orbit, Earth rotation during the light time applied with Eigen, and
// the local frame from GeographicLib (Geocentric::Reverse, then LocalCartesian::Forward): no iso code.
std::vector<RefView> reference_views(const pl::Sp3Orbit& sp3, core::GpsSeconds t, double lat_deg, double lon_deg,
                                     double h) {
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  GeographicLib::LocalCartesian lc(lat_deg, lon_deg, h, earth);
  double rx[3];
  earth.Forward(lat_deg, lon_deg, h, rx[0], rx[1], rx[2]);
  const Eigen::Vector3d x_rx(rx[0], rx[1], rx[2]);
  std::vector<RefView> out;
  for (const auto& r : sp3.records) {
    if (!(r.t == t) || std::isnan(r.clock_s)) continue;
    const double tau = (r.x_in_ecef - x_rx).norm() / 299792458.0;
    const Eigen::Vector3d xs = Eigen::AngleAxisd(-7.2921151467e-5 * tau, Eigen::Vector3d::UnitZ()) * r.x_in_ecef;
    double lat, lon, hh, e, n, u;
    earth.Reverse(xs.x(), xs.y(), xs.z(), lat, lon, hh);
    lc.Forward(lat, lon, hh, e, n, u);
    double az = std::atan2(e, n) / kDeg;
    if (az < 0) az += 360;
    out.push_back({std::stoi(r.satellite.substr(1)), az, std::atan2(u, std::hypot(e, n)) / kDeg, (xs - x_rx).normalized()});
  }
  return out;
}

// Reference DOP: design matrix in ECEF, cofactors rotated to ENU with GeographicLib's rotation
// (Geocentric::Forward's M, local ENU -> ECEF).
struct RefDop {
  double g, p, h, v, t;
};
RefDop reference_dop(const std::vector<RefView>& sats, double lat_deg, double lon_deg, double h) {
  double x, y, z;
  std::vector<double> m(9);
  GeographicLib::Geocentric::WGS84().Forward(lat_deg, lon_deg, h, x, y, z, m);  // m: ECEF from ENU (row-major)
  Eigen::Matrix3d ecef_from_enu;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) ecef_from_enu(i, j) = m[static_cast<std::size_t>(3 * i + j)];
  Eigen::MatrixXd a(static_cast<Eigen::Index>(sats.size()), 4);
  for (std::size_t k = 0; k < sats.size(); ++k) a.row(static_cast<Eigen::Index>(k)) << -sats[k].los_ecef.transpose(), 1.0;
  const Eigen::Matrix4d q = (a.transpose() * a).inverse();
  const Eigen::Matrix3d qe = ecef_from_enu.transpose() * q.topLeftCorner<3, 3>() * ecef_from_enu;
  return {std::sqrt(q.trace()), std::sqrt(q.topLeftCorner<3, 3>().trace()), std::sqrt(qe(0, 0) + qe(1, 1)),
          std::sqrt(qe(2, 2)), std::sqrt(q(3, 3))};
}
}  // namespace

TEST_CASE("visibility: az/el and DOP from broadcast orbits match an independent computation") {
  auto nav = pl::read_rinex_nav(ISO_REQUIRE_DATA("gnss_rtklib_testdata/rinex/brdc1820.10n"));
  auto sp3 = pl::read_sp3(ISO_REQUIRE_DATA("gnss_rtklib_testdata/igs15904.sp3"));
  REQUIRE(nav.ok());
  REQUIRE(sp3.ok());
  struct Site {
    const char* name;
    double lat, lon, h;
  };
  const Site sites[] = {{"Zurich", 47.376887, 8.547670, 450.0}, {"Tsukuba 0759", 35.15, 139.63, 60.0},
                        {"Cape Town", -33.92, 18.42, 20.0},       {"Ny-Alesund", 78.93, 11.86, 80.0},
                        {"Quito", -0.18, -78.47, 2850.0}};
  double worst_az = 0, worst_el = 0, worst_dop = 0;
  int n_views = 0, n_dops = 0;
  pl::VisibilityOptions opt;
  opt.elevation_mask_rad = 10 * kDeg;
  for (const auto& s : sites) {
    INFO(s.name);
    const geo::Geodetic<double> rx = geo::geodetic_from_deg(s.lat, s.lon, s.h);
    for (std::size_t k = 0; k < sp3->epochs.size(); k += 2) {  // every 30 min over the day
      const core::GpsSeconds t = sp3->epochs[k];
      const auto ref = reference_views(*sp3, t, s.lat, s.lon, s.h);
      auto sats = pl::broadcast_positions(*nav, t);
      REQUIRE(sats.ok());
      // keep the satellites the IGS orbit has a clock for (drops the unhealthy PRN 1, whose one
      // "healthy" brdc record at 06:00 carries another satellite's elements)
      std::vector<pl::SatellitePosition> kept;
      for (const auto& sp : *sats)
        for (const auto& r : ref)
          if (r.prn == sp.prn) kept.push_back(sp);
      *sats = kept;
      auto ev = pl::epoch_visibility(*sats, t, rx, opt);
      REQUIRE(ev.ok());
      std::vector<RefView> ref_visible;
      bool same_set = true;
      for (const auto& r : ref) {
        const pl::SatelliteView* mine = nullptr;
        for (const auto& v : ev->satellites)
          if (v.prn == r.prn) mine = &v;
        if (mine == nullptr) continue;  // no healthy broadcast ephemeris (PRN 1)
        if (r.el_deg >= 10.0) ref_visible.push_back(r);
        if (std::abs(r.el_deg - 10.0) > 0.01) same_set = same_set && (mine->visible() == (r.el_deg >= 10.0));
        if (r.el_deg < 0) continue;
        double daz = mine->azel.azimuth_rad / kDeg - r.az_deg;
        daz -= 360.0 * std::round(daz / 360.0);
        worst_az = std::max(worst_az, std::abs(daz));
        worst_el = std::max(worst_el, std::abs(mine->azel.elevation_rad / kDeg - r.el_deg));
        ++n_views;
      }
      CHECK(same_set);
      if (!same_set || ref_visible.size() < 4) continue;
      REQUIRE(ev->has_dop);
      CHECK(ev->num_visible == static_cast<int>(ref_visible.size()));
      const RefDop d = reference_dop(ref_visible, s.lat, s.lon, s.h);
      for (double diff : {ev->dop.gdop - d.g, ev->dop.pdop - d.p, ev->dop.hdop - d.h, ev->dop.vdop - d.v, ev->dop.tdop - d.t}) {
        worst_dop = std::max(worst_dop, std::abs(diff));
      }
      ++n_dops;
    }
  }
  MESSAGE("az/el vs IGS+GeographicLib: " << n_views << " views, max |d az| " << worst_az << " deg, max |d el| "
                                         << worst_el << " deg; " << n_dops << " epochs, max |d DOP| " << worst_dop);
  CHECK(n_views > 2000);
  CHECK(n_dops == 5 * 48);
  CHECK(worst_az < 0.1);
  CHECK(worst_el < 0.1);
  CHECK(worst_dop < 0.05);
}

TEST_CASE("visibility: DOP of a closed-form geometry") {
  // Zenith plus three satellites at elevation 0, azimuths 0/120/240: with g_i = [-u_i, 1],
  // G^T G = diag(1.5, 1.5, 1, 4) + coupling of up and clock: N_uu = 1, N_ut = -1, N_tt = 4, so
  // Q_ee = Q_nn = 2/3, [Q_uu Q_ut; Q_ut Q_tt] = inv([1 -1; -1 4]) = [4 1; 1 1] / 3, tr Q = 3.
  std::vector<pl::AzEl> sats(4);
  sats[0].unit_in_enu = Eigen::Vector3d(0, 0, 1);
  for (int k = 0; k < 3; ++k) {
    const double az = k * 120 * kDeg;
    sats[static_cast<std::size_t>(k + 1)].unit_in_enu = Eigen::Vector3d(std::sin(az), std::cos(az), 0);
  }
  auto d = pl::dop(sats);
  REQUIRE(d.ok());
  CHECK(d->hdop == doctest::Approx(std::sqrt(4.0 / 3.0)).epsilon(1e-12));
  CHECK(d->vdop == doctest::Approx(std::sqrt(4.0 / 3.0)).epsilon(1e-12));
  CHECK(d->tdop == doctest::Approx(std::sqrt(1.0 / 3.0)).epsilon(1e-12));
  CHECK(d->pdop == doctest::Approx(std::sqrt(8.0 / 3.0)).epsilon(1e-12));
  CHECK(d->gdop == doctest::Approx(std::sqrt(3.0)).epsilon(1e-12));
  sats.pop_back();
  auto bad = pl::dop(sats);
  REQUIRE(!bad.ok());
  CHECK(bad.status().code() == core::StatusCode::kRankDeficient);
  CHECK(bad.status().message() == "DOP: 3 satellites (need >= 4)");
}

namespace {
// A DEM with a ridge of height `ridge_h` (m) along y, between x = 100 m and 110 m, flat 0 elsewhere.
iso::frames::ElevationGrid ridge_dem(double ridge_h) {
  const int cols = 201, rows = 201;  // 2 m spacing, x, y in [-200, 200]
  std::vector<double> h(static_cast<std::size_t>(cols * rows), 0.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double x = -200 + 2.0 * c;
      if (x >= 100 && x <= 110) h[static_cast<std::size_t>(r * cols + c)] = ridge_h;
    }
  auto g = iso::frames::ElevationGrid::create(-200, -200, 2, 2, cols, rows, std::move(h));
  REQUIRE(g.ok());
  return *g;
}
}  // namespace

TEST_CASE("visibility: terrain masking follows the closed-form ridge geometry") {
  const auto dem = ridge_dem(60.0);
  auto frame = geo::LocalCartesian::create(geo::kWgs84, geo::geodetic_from_deg(46.5, 6.6, 500.0));
  REQUIRE(frame.ok());
  pl::VisibilityOptions opt;
  opt.elevation_mask_rad = 5 * kDeg;
  opt.terrain.grid = &dem;
  opt.terrain.frame = &*frame;
  opt.terrain.ray_step_m = 0.25;
  opt.earth_rotation_correction = false;
  const Eigen::Vector3d rx_local(0, 0, 2.0);
  auto rx = frame->geodetic_from_local(rx_local);
  REQUIRE(rx.ok());
  // East (az 90 deg) the ridge top (x = 100..110 m) is 58 m above the antenna; the rising ray is
  // lowest over the ridge at its near top edge: masked iff tan(el) < 58 / 100 (el < 30.11 deg).
  // West (az 270) nothing masks.
  const double limit_deg = std::atan(58.0 / 100.0) / kDeg;
  std::vector<pl::SatellitePosition> sats;
  std::vector<double> els, azs;
  int prn = 1;
  for (double az : {90.0, 270.0})
    for (double el : {6.0, 15.0, 25.0, limit_deg - 0.3, limit_deg + 0.3, 35.0, 60.0}) {
      const Eigen::Vector3d u(std::cos(el * kDeg) * std::sin(az * kDeg), std::cos(el * kDeg) * std::cos(az * kDeg),
                              std::sin(el * kDeg));
      // direction in the receiver's ENU = frame's ENU to < 1e-5 rad here (same point up to 2 m)
      sats.push_back({prn++, frame->ecef_from_local(Eigen::Vector3d(rx_local + 2.2e7 * u))});
      els.push_back(el);
      azs.push_back(az);
    }
  auto views = pl::satellite_views(sats, *rx, opt);
  REQUIRE(views.ok());
  for (std::size_t k = 0; k < views->size(); ++k) {
    INFO("az " << azs[k] << " el " << els[k]);
    const auto& v = (*views)[k];
    CHECK(v.above_mask);
    CHECK(std::abs(v.azel.elevation_rad / kDeg - els[k]) < 1e-3);
    const bool expect_masked = azs[k] == 90.0 && els[k] < limit_deg;
    CHECK(v.terrain_masked == expect_masked);
  }
  // without terrain nothing is masked
  opt.terrain.grid = nullptr;
  auto free_views = pl::satellite_views(sats, *rx, opt);
  REQUIRE(free_views.ok());
  for (const auto& v : *free_views) CHECK(v.visible());
}

TEST_CASE("visibility: best start time maximises the minimum count, then minimises PDOP") {
  auto nav = pl::read_rinex_nav(ISO_REQUIRE_DATA("gnss_rtklib_testdata/rinex/brdc1820.10n"));
  REQUIRE(nav.ok());
  auto positions = [&](core::GpsSeconds t) { return pl::broadcast_positions(*nav, t); };
  // A 20 min mission over two points 2 km apart, every 5 min, from a deep valley (mask 30 deg).
  std::vector<pl::TrajectorySample> path;
  for (int k = 0; k <= 4; ++k)
    path.push_back({300.0 * k, geo::geodetic_from_deg(46.5 + 0.018 * k / 4.0, 6.6, 600.0)});
  pl::VisibilityOptions opt;
  opt.elevation_mask_rad = 30 * kDeg;
  const core::GpsSeconds t0{1590 * 604800.0 + 345600.0 + 6 * 3600.0};
  std::vector<pl::MissionVisibility> all;
  auto best = pl::best_start_time(positions, t0, t0 + 4 * 3600.0, 600.0, path, opt, &all);
  REQUIRE(best.ok());
  REQUIRE(all.size() == 25);
  // independent selection over the candidates, and the candidates against single-epoch evaluation
  int best_count = -1;
  double best_pdop = 1e300;
  for (const auto& m : all) {
    if (m.min_visible > best_count || (m.min_visible == best_count && m.max_pdop < best_pdop))
      best_count = m.min_visible, best_pdop = m.max_pdop;
    int min_count = 1000;
    for (const auto& s : path) {
      auto sats = positions(m.start + s.t_offset_s);
      REQUIRE(sats.ok());
      auto ev = pl::epoch_visibility(*sats, m.start + s.t_offset_s, s.position, opt);
      REQUIRE(ev.ok());
      min_count = std::min(min_count, ev->num_visible);
    }
    CHECK(m.min_visible == min_count);
  }
  CHECK(best->min_visible == best_count);
  CHECK(best->max_pdop == best_pdop);
  int worst_count = 1000;
  for (const auto& m : all) worst_count = std::min(worst_count, m.min_visible);
  MESSAGE("best start +" << (best->start - t0) / 60 << " min: min " << best->min_visible << " satellites, max PDOP "
                         << best->max_pdop << "; worst candidate min " << worst_count);
  CHECK(best->min_visible > worst_count);  // the choice matters with a 30 deg mask
  auto bad = pl::best_start_time(positions, t0, t0 + 60.0, 0.0, path, opt);
  REQUIRE(!bad.ok());
  CHECK(bad.status().message() == "best start time: step 0 s must be > 0 and t0 <= t1 (span 60 s)");
}
}  // namespace iso_tests_planning_visibility_test
