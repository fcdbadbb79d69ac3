#pragma once
/// \file
/// Overlap and GSD assessment on a DEM grid (thesis §3.4.5, eq 3.4.1), for a planned mission or a
/// flown one (exterior orientations imported with `exposures_from_eo`).
///
/// The map cells are the DEM cells: cell (j, i) has the corner nodes (j, i), (j+1, i), (j+1, i+1),
/// (j, i+1) (3D points x, y, h) and their centroid. For every exposure (ideal pinhole: principal
/// distance c, pixel p, principal point at the sensor centre; v = R_c^m^T (X - X0), image
/// x = -c v_x / v_z, y = -c v_y / v_z, in front when v_z < 0):
/// - overlap: the cell's counter is incremented when the projected centroid lies on the sensor
///   (|x| <= W p / 2, |y| <= H p / 2);
/// - GSD: the projected corners form a polygon of area A_cam [px^2] (shoelace), the ground quad has
///   the area A_ENU = |(X2 - X0) x (X3 - X1)| / 2 [m^2]; eq 3.4.1 gives their ratio in m^2/px^2,
///   we report its square root GSD = sqrt(A_ENU / A_cam) [m/px] (a length, comparable with eq 2.8.2).
///   The map keeps the smallest (best) and the mean GSD over the images that see the cell.
/// Cells whose centroid is outside the optional AOI polygon, or with a no-data corner, are not
/// evaluated (`evaluated == 0`).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/frames/frame.hpp"
#include "iso/frames/transform.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/photo_geometry.hpp"

namespace iso::planning {

struct QualityStatistics {
  int cells = 0;              ///< evaluated cells
  int min_count = 0, max_count = 0;
  double mean_count = 0;
  int uncovered = 0;          ///< evaluated cells seen by no image
  double gsd_min = 0, gsd_mean = 0, gsd_max = 0;  ///< over the cells' best GSD [m]
};

struct QualityMap {
  double x0 = 0, y0 = 0, dx = 1, dy = 1;  ///< first DEM node and spacing [m]
  int cols = 0, rows = 0;                 ///< cells (DEM nodes - 1)
  std::vector<int> count;                 ///< images seeing each cell (row-major, rows x cols)
  std::vector<double> gsd_best;           ///< [m], NaN when unseen
  std::vector<double> gsd_mean;           ///< [m], NaN when unseen
  std::vector<unsigned char> evaluated;   ///< 1 when inside the AOI with data

  std::size_t index(int col, int row) const { return static_cast<std::size_t>(row) * cols + col; }
  /// Centre (x, y) of a cell [m].
  Eigen::Vector2d centre(int col, int row) const { return {x0 + (col + 0.5) * dx, y0 + (row + 0.5) * dy}; }

  QualityStatistics statistics() const {
    QualityStatistics s;
    s.min_count = std::numeric_limits<int>::max();
    s.gsd_min = std::numeric_limits<double>::infinity();
    s.gsd_max = 0;
    double sum_c = 0, sum_g = 0;
    int n_g = 0;
    for (std::size_t k = 0; k < count.size(); ++k) {
      if (!evaluated[k]) continue;
      ++s.cells;
      s.min_count = std::min(s.min_count, count[k]), s.max_count = std::max(s.max_count, count[k]);
      sum_c += count[k];
      if (count[k] == 0) ++s.uncovered;
      if (std::isfinite(gsd_best[k])) {
        s.gsd_min = std::min(s.gsd_min, gsd_best[k]), s.gsd_max = std::max(s.gsd_max, gsd_best[k]);
        sum_g += gsd_best[k], ++n_g;
      }
    }
    if (s.cells == 0) s.min_count = 0;
    s.mean_count = s.cells > 0 ? sum_c / s.cells : 0;
    s.gsd_mean = n_g > 0 ? sum_g / n_g : std::numeric_limits<double>::quiet_NaN();
    if (n_g == 0) s.gsd_min = s.gsd_max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  /// Fraction of the evaluated cells seen by at least k images.
  double fraction_at_least(int k) const {
    int n = 0, ok = 0;
    for (std::size_t i = 0; i < count.size(); ++i)
      if (evaluated[i]) ++n, ok += count[i] >= k ? 1 : 0;
    return n > 0 ? double(ok) / n : 0.0;
  }
};

/// Exposures from flown exterior orientations R_c^m, X0 (`Transform<Mapping, Camera>`).
inline std::vector<Exposure> exposures_from_eo(const std::vector<frames::Transform<frames::Mapping, frames::Camera, double>>& eo) {
  std::vector<Exposure> out;
  for (std::size_t i = 0; i < eo.size(); ++i)
    out.push_back({eo[i].translation(), eo[i].rotation().matrix(), static_cast<int>(i)});
  return out;
}

/// The overlap and GSD maps of `exposures` seen by `cam` on `dem` (mission frame), restricted to the
/// cells whose centroid is inside `aoi` when given. invalid_argument for an invalid camera or no exposure;
/// out_of_domain when the AOI lies outside the DEM (names the extent).
inline core::Result<QualityMap> quality_map(const frames::ElevationGrid& dem, const std::vector<Exposure>& exposures,
                                            const FrameCamera& cam, const Polygon* aoi = nullptr) {
  using detail::num;
  if (core::Status s = cam.check(); !s.ok()) return s;
  if (exposures.empty()) return core::Status::invalid_argument("quality map: no exposure");
  if (aoi != nullptr)
    for (std::size_t i = 0; i < aoi->vertices().size(); ++i) {
      const auto& v = aoi->vertices()[i];
      if (!dem.contains(v.x(), v.y()))
        return core::Status::out_of_domain("the DEM does not cover the area: AOI vertex " + core::to_text(i) + " at (" +
                                           num(v.x()) + ", " + num(v.y()) + ") m is outside the DEM [" + num(dem.x_min()) +
                                           ", " + num(dem.x_max()) + "] x [" + num(dem.y_min()) + ", " + num(dem.y_max()) + "] m");
    }
  QualityMap q;
  q.cols = dem.cols() - 1, q.rows = dem.rows() - 1, q.dx = dem.dx(), q.dy = dem.dy();
  q.x0 = dem.x_min(), q.y0 = dem.dy() > 0 ? dem.y_min() : dem.y_max();
  const std::size_t n = static_cast<std::size_t>(q.cols) * static_cast<std::size_t>(q.rows);
  q.count.assign(n, 0);
  q.gsd_best.assign(n, std::numeric_limits<double>::quiet_NaN());
  q.gsd_mean.assign(n, std::numeric_limits<double>::quiet_NaN());
  q.evaluated.assign(n, 0);
  const double c = cam.principal_distance, p = cam.pixel_size;
  const double hw = 0.5 * cam.width_px * p, hh = 0.5 * cam.height_px * p;
  std::vector<Eigen::Matrix3d> rt;
  for (const auto& e : exposures) rt.push_back(e.mapping_from_camera.transpose());
  for (int i = 0; i < q.rows; ++i)
    for (int j = 0; j < q.cols; ++j) {
      Eigen::Vector3d corner[4];
      const int cj[4] = {j, j + 1, j + 1, j}, ci[4] = {i, i, i + 1, i + 1};
      bool ok = true;
      for (int k = 0; k < 4; ++k) {
        const double h = dem.node(cj[k], ci[k]);
        if (!std::isfinite(h)) ok = false;
        corner[k] = Eigen::Vector3d(q.x0 + cj[k] * q.dx, q.y0 + ci[k] * q.dy, h);
      }
      if (!ok) continue;
      const Eigen::Vector3d centroid = 0.25 * (corner[0] + corner[1] + corner[2] + corner[3]);
      if (aoi != nullptr && !aoi->contains(centroid.head<2>())) continue;
      const std::size_t idx = q.index(j, i);
      q.evaluated[idx] = 1;
      const double a_enu = 0.5 * (corner[2] - corner[0]).cross(corner[3] - corner[1]).norm();
      double best = std::numeric_limits<double>::infinity(), sum = 0;
      int seen = 0, n_gsd = 0;
      for (std::size_t e = 0; e < exposures.size(); ++e) {
        const Eigen::Vector3d v = rt[e] * (centroid - exposures[e].position);
        if (!(v.z() < 0)) continue;
        const double x = -c * v.x() / v.z(), y = -c * v.y() / v.z();
        if (std::abs(x) > hw || std::abs(y) > hh) continue;
        ++seen;
        Eigen::Vector2d img[4];
        bool front = true;
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector3d w = rt[e] * (corner[k] - exposures[e].position);
          if (!(w.z() < 0)) front = false;
          img[k] = Eigen::Vector2d(-c * w.x() / w.z() / p, -c * w.y() / w.z() / p);
        }
        if (!front) continue;
        double a_cam = 0;
        for (int k = 0; k < 4; ++k) a_cam += img[k].x() * img[(k + 1) % 4].y() - img[(k + 1) % 4].x() * img[k].y();
        a_cam = 0.5 * std::abs(a_cam);
        if (!(a_cam > 0)) continue;
        const double g = std::sqrt(a_enu / a_cam);
        best = std::min(best, g), sum += g, ++n_gsd;
      }
      q.count[idx] = seen;
      if (seen > 0 && std::isfinite(best)) q.gsd_best[idx] = best, q.gsd_mean[idx] = sum / n_gsd;
    }
  return q;
}

}  // namespace iso::planning
