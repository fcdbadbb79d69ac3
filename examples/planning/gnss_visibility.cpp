// GNSS visibility planning for a drone mission in a valley (thesis §3.4.6-3.4.7, Figs. 3.12-3.13).
// Estimated: nothing is adjusted. Computed: GPS satellite positions from a YUMA almanac (IS-GPS-200
// Keplerian orbits), azimuth/elevation along the planned path, elevation mask 10 deg, terrain masking
// by ray tests against a DEM, visible count and DOP every 10 min over a 3 h window, the best survey
// start time, and the operator's line of sight with the maximal distance.
// Input: the YUMA almanac given as the first argument; without it, the nominal 24-slot GPS
// constellation (6 planes x 4 slots, 55 deg, circular) is written as YUMA text and read back.
// Fixed: a synthetic DEM (valley with a ridge to the east) in a local ENU frame at 46.5 N, 6.6 E.
// Backend: none (geometry only).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "iso/core/time.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/planning/almanac.hpp"
#include "iso/planning/line_of_sight.hpp"
#include "iso/planning/visibility.hpp"

namespace pl = iso::planning;
namespace geo = iso::geodesy;
namespace core = iso::core;

namespace {
std::string nominal_constellation_yuma() {
  std::string text;
  const double kPi = 3.14159265358979323846;
  int prn = 1;
  for (int plane = 0; plane < 6; ++plane)
    for (int slot = 0; slot < 4; ++slot, ++prn) {
      char buf[900];
      std::snprintf(buf, sizeof buf,
                    "******** Week 38 almanac for PRN-%02d ********\nID: %02d\nHealth: 000\nEccentricity: 0.0\n"
                    "Time of Applicability(s): 503808.0\nOrbital Inclination(rad): %.10f\n"
                    "Rate of Right Ascen(r/s): -8.0E-9\nSQRT(A)  (m 1/2): 5153.6\nRight Ascen at Week(rad): %.10f\n"
                    "Argument of Perigee(rad): 0.0\nMean Anom(rad): %.10f\nAf0(s): 0.0\nAf1(s/s): 0.0\nweek: 38\n\n",
                    prn, prn, 55.0 * kPi / 180, plane * kPi / 3 - kPi, slot * kPi / 2 + plane * kPi / 12 - kPi);
      text += buf;
    }
  return text;
}
}  // namespace

int main(int argc, char** argv) {
  auto alm = argc > 1 ? pl::read_yuma(argv[1]) : pl::parse_yuma(nominal_constellation_yuma(), "nominal-24.alm");
  if (!alm.ok()) {
    std::fprintf(stderr, "%s\n", alm.status().to_string().c_str());
    return 1;
  }
  std::printf("almanac %s: %zu satellites\n", alm->source.c_str(), alm->satellites.size());

  // DEM: 2 x 2 km, 10 m cells, heights = local up (valley floor at the frame origin, 500 m
  // ellipsoidal), a 250 m high ridge 500 m east of the flight line.
  auto frame = geo::LocalCartesian::create(geo::kWgs84, geo::geodetic_from_deg(46.5, 6.6, 500.0));
  if (!frame.ok()) return 1;
  const int n = 201;
  std::vector<double> h(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = -1000 + 10.0 * c;
      h[static_cast<std::size_t>(r * n + c)] = 250.0 * std::exp(-std::pow((x - 500.0) / 120.0, 2));
    }
  auto dem = iso::frames::ElevationGrid::create(-1000, -1000, 10, 10, n, n, std::move(h));
  if (!dem.ok()) return 1;

  // Path: a 600 m line northwards at 60 m above the valley floor, 12 min at ~1 m/s incl. turns.
  std::vector<pl::TrajectorySample> path;
  std::vector<Eigen::Vector3d> path_local;
  for (int k = 0; k <= 6; ++k) {
    const Eigen::Vector3d x(0.0, -300.0 + 100.0 * k, 60.0);
    auto g = frame->geodetic_from_local(x);
    if (!g.ok()) return 1;
    path.push_back({120.0 * k, *g});
    path_local.push_back(x);
  }
  pl::VisibilityOptions opt;  // 10 deg mask
  opt.terrain.grid = &*dem;
  opt.terrain.frame = &*frame;
  auto positions = [&](core::GpsSeconds t) { return pl::almanac_positions(*alm, t); };
  auto t0 = core::from_utc({2020, 1, 1, 8, 0, 0.0});
  if (!t0.ok()) return 1;

  std::printf("\nstart [min]  min visible  max PDOP   (along the path, terrain masked)\n");
  std::vector<pl::MissionVisibility> all;
  auto best = pl::best_start_time(positions, *t0, *t0 + 3 * 3600.0, 600.0, path, opt, &all);
  if (!best.ok()) {
    std::fprintf(stderr, "%s\n", best.status().to_string().c_str());
    return 1;
  }
  for (const auto& m : all) std::printf("%10.0f  %11d  %8.2f\n", (m.start - *t0) / 60.0, m.min_visible, m.max_pdop);
  std::printf("best start: +%.0f min (min %d satellites, max PDOP %.2f)\n", (best->start - *t0) / 60.0,
              best->min_visible, best->max_pdop);

  // Sky at the take-off point at the best start: which satellites the ridge hides.
  auto sats = positions(best->start);
  if (!sats.ok()) return 1;
  auto ev = pl::epoch_visibility(*sats, best->start, path.front().position, opt);
  if (!ev.ok()) return 1;
  std::printf("\nPRN  az [deg]  el [deg]  state\n");
  for (const auto& v : ev->satellites)
    if (v.azel.elevation_rad > 0)
      std::printf("%3d  %8.1f  %8.1f  %s\n", v.prn, v.azel.azimuth_rad * 180 / 3.14159265358979,
                  v.azel.elevation_rad * 180 / 3.14159265358979,
                  v.visible() ? "visible" : (v.above_mask ? "masked by terrain" : "below mask"));
  if (ev->has_dop)
    std::printf("GDOP %.2f PDOP %.2f HDOP %.2f VDOP %.2f TDOP %.2f with %d satellites\n", ev->dop.gdop, ev->dop.pdop,
                ev->dop.hdop, ev->dop.vdop, ev->dop.tdop, ev->num_visible);

  // Line of sight from an operator 300 m west of the line.
  pl::LineOfSightOptions lo;
  auto los = pl::line_of_sight(*dem, Eigen::Vector2d(-300, 0), path_local, lo);
  if (!los.ok()) {
    std::fprintf(stderr, "%s\n", los.status().to_string().c_str());
    return 1;
  }
  std::printf("\nline of sight: %zu samples, %d blocked, maximal distance %.0f m (limit %.0f m: %s)\n",
              los->samples.size(), los->num_blocked, los->max_distance_m, lo.max_distance_m, los->ok() ? "ok" : "exceeded");
  return best->min_visible >= 4 ? 0 : 1;
}
