// block_plan: plan a photogrammetric block over a WGS 84 polygon bottom-up (thesis §3.3).
// Estimated: nothing (planning). Fixed: camera (Sony NEX-5R + 16 mm), fixed-wing platform, GSD 3 cm,
// overlaps 80 % / 60 %. Observations: none. Backend: none. Prints the flight parameters, the line
// count, the overlap/GSD statistics on a flat ground grid and the mission split by endurance.
#include <cstdio>

#include "iso/frames/elevation_grid.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/photo_geometry.hpp"
#include "iso/planning/quality_map.hpp"
// (the planning headers, not the facade iso/planning.hpp: that one also pulls the adjustment in)

namespace pl = iso::planning;

int main() {
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.fixed_wing = true, uav.speed = 14, uav.max_height = 150, uav.endurance = 20 * 60;
  auto fp = pl::bottom_up(cam, uav, 0.03, 0.8, 0.6);
  if (!fp.ok()) return std::fprintf(stderr, "%s\n", fp.status().to_string().c_str()), 1;
  std::printf("height %.1f m, base %.2f m, line spacing %.2f m, trigger every %.2f s, blur %.2f px, turn radius %.1f m\n",
              fp->height, fp->base, fp->line_spacing, fp->trigger_interval, fp->blur_px, uav.turn_radius());
  auto aoi = pl::area_from_wgs84({{46.5200, 6.5600}, {46.5200, 6.5750}, {46.5280, 6.5770}, {46.5290, 6.5610}}, 400);
  if (!aoi.ok()) return std::fprintf(stderr, "%s\n", aoi.status().to_string().c_str()), 1;
  pl::BlockOptions opt;
  opt.heading = iso::core::deg_to_rad(80.0), opt.turns = pl::TurnStyle::kSmoothed, opt.order = pl::LineOrder::kSkipOne;
  opt.overshoot = 30, opt.ground_z = 0, opt.home = Eigen::Vector3d(-600, -400, 0);
  auto m = pl::plan_block(aoi->frame, aoi->polygon, cam, uav, *fp, opt);
  if (!m.ok()) return std::fprintf(stderr, "%s\n", m.status().to_string().c_str()), 1;
  std::printf("%zu lines, %zu exposures, %zu waypoints, %.0f m, %.1f min\n", m->lines.size(), m->exposures.size(),
              m->waypoints.size(), m->path_length(), m->flight_time() / 60);
  auto ground = iso::frames::ElevationGrid::create(-900, -700, 10, 10, 181, 141, std::vector<double>(181 * 141, 0.0));
  auto q = pl::quality_map(*ground, m->exposures, cam, &aoi->polygon);
  if (!q.ok()) return std::fprintf(stderr, "%s\n", q.status().to_string().c_str()), 1;
  const auto st = q->statistics();
  std::printf("overlap map: %d cells, images per cell %d..%d (mean %.1f), GSD %.4f..%.4f m\n", st.cells, st.min_count,
              st.max_count, st.mean_count, st.gsd_min, st.gsd_max);
  auto parts = pl::split_by_endurance(*m);
  if (!parts.ok()) return std::fprintf(stderr, "%s\n", parts.status().to_string().c_str()), 1;
  for (std::size_t i = 0; i < parts->size(); ++i)
    std::printf("mission %zu: %zu lines, %.1f min\n", i + 1, (*parts)[i].lines.size(), (*parts)[i].flight_time() / 60);
  return st.uncovered == 0 ? 0 : 1;
}
