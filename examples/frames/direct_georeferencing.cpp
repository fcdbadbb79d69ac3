// direct_georeferencing: project the four corners of an image onto a DEM (thesis eq 2.6.3).
//   Estimated: the ground points of the image corners (ray-terrain intersection, scale s_i solved
//              iteratively), nothing is adjusted.
//   Fixed:     exterior orientation from one navigation epoch (boresight, lever-arm), interior
//              orientation of the Sony NEX-5R + 16 mm (c = 15.8777 mm, 23.5 x 15.6 mm sensor).
//   Input:     a synthetic DEM (rolling hills, 5 m grid) built here in a local Cartesian frame.
//   Backend:   none (iso::frames).
// The corners are intersected with the DEM (first visible surface, and the classical iteration of
// the scale) and, for comparison, with the horizontal plane at the DEM's mean height.
#include <cmath>
#include <cstdio>
#include <vector>

#include <iso/frames.hpp>
#include <iso/geodesy.hpp>

namespace fr = iso::frames;
namespace geo = iso::geodesy;

int main() {
  // Local Cartesian mapping frame at the project centre.
  auto mapping = fr::LocalCartesianMapping::create(geo::kWgs84, geo::geodetic_from_deg(46.52, 6.565, 400.0));
  if (!mapping.ok()) return std::fprintf(stderr, "%s\n", mapping.status().to_string().c_str()), 1;

  // Synthetic DEM in the local frame (z = height above the origin's tangent plane, the origin being at
  // h = 400 m): z = 20 + 25 sin(x / 70) cos(y / 90) m on [-600, 600]^2 m, 5 m spacing, north-up.
  const int n = 241;
  const double spacing = 5.0, x0 = -600.0, y0 = 600.0;
  std::vector<double> heights;
  heights.reserve(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = x0 + j * spacing, y = y0 - i * spacing;
      heights.push_back(20.0 + 25.0 * std::sin(x / 70.0) * std::cos(y / 90.0));
    }
  auto dem = fr::ElevationGrid::create(x0, y0, spacing, -spacing, n, n, heights);
  if (!dem.ok()) return std::fprintf(stderr, "%s\n", dem.status().to_string().c_str()), 1;

  // Exterior orientation from a navigation epoch ~180 m above the terrain (antenna at h = 600 m),
  // slightly banked.
  const fr::NavEpoch nav{geo::geodetic_from_deg(46.5205, 6.5655, 600.0),
                         {iso::core::deg_to_rad(3.0), iso::core::deg_to_rad(-1.5), iso::core::deg_to_rad(40.0)}};
  fr::SensorCalibration cal;
  cal.camera_from_body = fr::camera_from_body(fr::nadir_mounting(), iso::core::deg_to_rad(-0.021),
                                              iso::core::deg_to_rad(0.635), iso::core::deg_to_rad(0.942));
  cal.camera_to_reference_in_camera = fr::Vector<fr::Camera>(-0.433, -0.031, 0.147);
  const auto eo = fr::eo_from_nav(nav, cal, *mapping);
  if (!eo.ok()) return std::fprintf(stderr, "%s\n", eo.status().to_string().c_str()), 1;
  std::printf("projection centre (local frame): %.3f %.3f %.3f m\n", eo->translation().x(), eo->translation().y(),
              eo->translation().z());

  const double c = 15.8777, half_w = 23.5 / 2, half_h = 15.6 / 2;  // mm
  const double corners[4][2] = {{-half_w, half_h}, {half_w, half_h}, {half_w, -half_h}, {-half_w, -half_h}};
  const char* names[4] = {"top-left", "top-right", "bottom-right", "bottom-left"};
  const double mean_h = 0.5 * (dem->min_height() + dem->max_height());
  fr::DemIntersectionOptions iterative;
  iterative.method = fr::DemIntersection::kIterativeScale;
  int failures = 0;
  for (int k = 0; k < 4; ++k) {
    const auto ray = fr::image_ray(*eo, fr::image_vector(corners[k][0], corners[k][1], 0.0, 0.0, c));
    const auto hit = fr::intersect_dem(ray, *dem);
    const auto hit_iter = fr::intersect_dem(ray, *dem, iterative);
    const auto flat = fr::intersect_height(ray, mean_h);
    if (!hit.ok()) {
      std::printf("%-12s DEM: %s\n", names[k], hit.status().to_string().c_str());
      ++failures;
      continue;
    }
    std::printf("%-12s DEM: %9.3f %9.3f %8.3f m (s = %7.2f m/mm)", names[k], hit->point.xyz.x(), hit->point.xyz.y(),
                hit->point.xyz.z(), hit->scale);
    if (hit_iter.ok())
      std::printf("  iterative scale: %d iterations, diff %.1e m", hit_iter->iterations,
                  (hit_iter->point.xyz - hit->point.xyz).norm());
    else
      std::printf("  iterative scale: %s", hit_iter.status().to_string().c_str());
    if (flat.ok())
      std::printf("  plane h = %.1f m: off by %.2f m", mean_h, (flat->point.xyz - hit->point.xyz).head<2>().norm());
    std::printf("\n");
  }
  return failures == 0 ? 0 : 1;
}
