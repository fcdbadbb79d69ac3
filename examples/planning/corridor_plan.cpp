// corridor_plan: plan a corridor of two strips along a polyline (thesis §2.8.4, Fig. 2.20) and
// export it. Estimated: nothing (planning). Fixed: camera (Sony NEX-5R + 16 mm), fixed-wing platform,
// top-down height 120 m with 60 % side and 80 % forward overlap. Observations: none. Backend: none.
// Prints the flight parameters, the ground precision to expect (eqs 2.8.3-2.8.4) and the first
// lines of the "QGC WPL 110" export.
#include <cstdio>
#include <string>

#include "iso/planning/corridor.hpp"
#include "iso/planning/export.hpp"
#include "iso/planning/photo_geometry.hpp"
// (the planning headers, not the facade iso/planning.hpp: that one also pulls the adjustment in)

namespace pl = iso::planning;

int main() {
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.fixed_wing = true, uav.speed = 15, uav.max_height = 150;
  const double h = 120;
  const auto fpr = pl::footprint(cam, h);
  auto fp = pl::top_down(cam, uav, h, 0.4 * fpr.across, 0.2 * fpr.along);
  if (!fp.ok()) return std::fprintf(stderr, "%s\n", fp.status().to_string().c_str()), 1;
  const double sigma_img = 1.0 * cam.pixel_size;  // 1 px automatic tie points (§9 of the notes)
  std::printf("GSD %.4f m, footprint %.1f x %.1f m, sigma XY %.3f m, sigma Z (stereo base %.1f m) %.3f m\n", fp->gsd,
              fp->footprint.across, fp->footprint.along, pl::sigma_xy(cam, sigma_img, h), fp->base,
              pl::sigma_z(cam, sigma_img, h, fp->base));
  std::printf("5 ms sync error at 15 m/s: %.3f m; 0.1 deg attitude error: %.3f m on the ground\n",
              pl::position_error_from_sync(5e-3, 15), pl::ground_error_from_attitude(h, iso::core::deg_to_rad(0.1)));
  auto frame = iso::geodesy::LocalCartesian::create(iso::geodesy::kWgs84, iso::geodesy::geodetic_from_deg(46.60, 6.90, 500));
  pl::CorridorOptions opt;
  opt.width = 200, opt.overshoot = 40;
  auto m = pl::plan_corridor(*frame, {{0, 0}, {1500, 300}, {2600, 1200}}, cam, uav, *fp, opt);
  if (!m.ok()) return std::fprintf(stderr, "%s\n", m.status().to_string().c_str()), 1;
  std::printf("%zu strips, %zu exposures, %.1f km, %.1f min\n", m->lines.size(), m->exposures.size(), m->path_length() / 1000,
              m->flight_time() / 60);
  auto wpl = pl::qgc_wpl(*m);
  if (!wpl.ok()) return std::fprintf(stderr, "%s\n", wpl.status().to_string().c_str()), 1;
  std::printf("%s", wpl->substr(0, wpl->find('\n', wpl->find('\n', wpl->find('\n') + 1) + 1) + 1).c_str());
  return 0;
}
