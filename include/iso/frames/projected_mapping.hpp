#pragma once
/// \file
/// `ProjectedMapping<Projection>`: the mapping frame m as map-projected coordinates
/// (easting, northing [m]) plus the ellipsoidal height h [m] on the projection's ellipsoid — the
/// national-frame case of §2.6.4 (UTM, LV95, Lambert-93 via geodesy).
///
/// `Projection` needs `core::Result<geodesy::ProjectedPoint> forward(double lat, double lon) const`
/// and `core::Result<geodesy::GeographicPoint> inverse(double easting, double northing) const`
/// (geodesy::Utm, geodesy::TransverseMercator, geodesy::LambertConformalConic, `Lv95Grid`), with
/// lat/lon on the projection's ellipsoid. A datum shift (geodesy::Helmert) between the navigation
/// datum (WGS 84) and the projection datum is optional (`lv95_mapping()` uses it).
///
/// Orientation: at a point, the grid axes (grid east, grid north, up) are the local ENU axes turned
/// by the meridian convergence γ about the vertical (geodesy::grid_from_enu), so
/// R_e^m(x) = grid_from_enu(γ(x)) R_e^ENU(x) (the usual convergence-only correction). Exact for
/// directions at the ellipsoid; at height h the map (E, N, h) is slightly anisotropic (horizontal
/// radii M + h, N + h instead of M, N), which turns grid azimuths by up to h (N - M) / (2 M N)
/// (about 3e-7 rad at 1500 m, mid latitudes) — far below IMU accuracy. The frame is not Cartesian (horizontal scale k != 1 vs. vertical scale 1, Earth
/// curvature), so rays traced in it are approximations (§2.6.4): adjust in a LocalCartesianMapping
/// when that matters, or correct per point.

#include <Eigen/Core>
#include <utility>

#include "iso/core/status.hpp"
#include "iso/frames/frame.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/vector.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/helmert.hpp"
#include "iso/geodesy/local_level.hpp"
#include "iso/geodesy/lv95.hpp"
#include "iso/geodesy/projected_point.hpp"
#include "iso/lie/so3.hpp"

namespace iso::frames {

template <class Projection>
class ProjectedMapping {
 public:
  static constexpr bool kIsCartesian = false;

  /// Projection on `ellipsoid`; navigation positions and ECEF coordinates are in the same datum.
  ProjectedMapping(Projection projection, const geodesy::Ellipsoid& ellipsoid)
      : projection_(std::move(projection)), projection_ellipsoid_(ellipsoid), nav_ellipsoid_(ellipsoid) {}

  /// Projection on `projection_ellipsoid` in another datum: ECEF coordinates of the navigation datum
  /// (geodetic on `nav_ellipsoid`, e.g. WGS 84) relate to the projection datum's by
  /// x_nav = nav_from_projection_datum.apply(x_datum) (e.g. geodesy::kWgs84FromCh1903Plus). The
  /// mapping-frame height is the ellipsoidal height in the projection datum.
  ProjectedMapping(Projection projection, const geodesy::Ellipsoid& projection_ellipsoid,
                   const geodesy::Helmert& nav_from_projection_datum, const geodesy::Ellipsoid& nav_ellipsoid)
      : projection_(std::move(projection)),
        projection_ellipsoid_(projection_ellipsoid),
        nav_ellipsoid_(nav_ellipsoid),
        datum_(nav_from_projection_datum),
        has_datum_(true) {
    // Orthogonal part of the datum rotation (the linearised Helmert matrix differs by O(r^2)).
    double r[3] = {datum_.rx, datum_.ry, datum_.rz}, m[9];
    lie::so3_exp(r, m);
    Eigen::Matrix3d nav_from_datum;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) nav_from_datum(i, j) = m[3 * i + j];
    if (datum_.convention == geodesy::RotationConvention::kCoordinateFrame) nav_from_datum.transposeInPlace();
    datum_from_nav_ = nav_from_datum.transpose();
  }

  /// The ellipsoid of navigation positions (eo_from_nav / nav_from_eo use it).
  const geodesy::Ellipsoid& ellipsoid() const { return nav_ellipsoid_; }
  const geodesy::Ellipsoid& projection_ellipsoid() const { return projection_ellipsoid_; }
  const Projection& projection() const { return projection_; }

  /// (E, N, h) of an ECEF point (navigation datum); statuses of geodetic_from_ecef and of the
  /// projection's domain.
  core::Result<Point<Mapping>> mapping_from_ecef(const Point<Ecef>& x) const {
    double llh[3];
    if (core::Status s = datum_geodetic(x, llh); !s.ok()) return s;
    auto g = projection_.forward(llh[0], llh[1]);
    if (!g.ok()) return core::Status(g.status()).with_context("projected mapping");
    return Point<Mapping>(g->easting, g->northing, llh[2]);
  }
  /// ECEF (navigation datum) of (E, N, h).
  core::Result<Point<Ecef>> ecef_from_mapping(const Point<Mapping>& x) const {
    if (!x.xyz.allFinite()) return core::Status::invalid_argument("projected mapping: grid point is not finite");
    auto g = projection_.inverse(x.xyz[0], x.xyz[1]);
    if (!g.ok()) return core::Status(g.status()).with_context("projected mapping");
    const double llh[3] = {g->lat, g->lon, x.xyz[2]};
    Eigen::Vector3d xd;
    if (core::Status s = geodesy::ecef_from_geodetic(projection_ellipsoid_, llh, xd.data()); !s.ok())
      return s.with_context("projected mapping");
    return Point<Ecef>(has_datum_ ? Eigen::Vector3d(datum_.apply(xd)) : xd);
  }
  /// R_e^m at x = grid_from_enu(γ) enu_from_ecef(lat, lon) [R_datum^nav], everything in the
  /// projection datum at x.
  core::Result<Rotation<Mapping, Ecef>> rotation_at(const Point<Ecef>& x) const {
    double llh[3];
    if (core::Status s = datum_geodetic(x, llh); !s.ok()) return s;
    auto g = projection_.forward(llh[0], llh[1]);
    if (!g.ok()) return core::Status(g.status()).with_context("projected mapping");
    const Eigen::Matrix3d r = geodesy::grid_from_enu(g->convergence) * geodesy::enu_from_ecef(llh[0], llh[1]);
    return Rotation<Mapping, Ecef>(has_datum_ ? Eigen::Matrix3d(r * datum_from_nav_) : r);
  }
  /// Meridian convergence γ [rad] (w.r.t. the projection datum's north) and point scale k at x.
  core::Result<geodesy::ProjectedPoint> projected_point(const Point<Ecef>& x) const {
    double llh[3];
    if (core::Status s = datum_geodetic(x, llh); !s.ok()) return s;
    return projection_.forward(llh[0], llh[1]);
  }

 private:
  core::Status datum_geodetic(const Point<Ecef>& x, double* llh) const {
    const Eigen::Vector3d xd = has_datum_ ? Eigen::Vector3d(datum_.apply_inverse(x.xyz)) : x.xyz;
    if (core::Status s = geodesy::geodetic_from_ecef(projection_ellipsoid_, xd.data(), llh); !s.ok())
      return s.with_context("projected mapping");
    return {};
  }

  Projection projection_;
  geodesy::Ellipsoid projection_ellipsoid_;
  geodesy::Ellipsoid nav_ellipsoid_;
  geodesy::Helmert datum_{};
  bool has_datum_ = false;
  Eigen::Matrix3d datum_from_nav_ = Eigen::Matrix3d::Identity();
};

/// The Swiss oblique Mercator of LV95 restricted to the EPSG:2056 domain (geodesy::Lv95::check),
/// on Bessel 1841 latitudes/longitudes (CH1903+).
class Lv95Grid {
 public:
  core::Result<geodesy::ProjectedPoint> forward(double lat, double lon) const {
    if (core::Status s = geodesy::Lv95::check(lat, lon); !s.ok()) return s.with_context("LV95");
    return lv95_.projection().forward(lat, lon);
  }
  core::Result<geodesy::GeographicPoint> inverse(double easting, double northing) const {
    auto g = lv95_.projection().inverse(easting, northing);
    if (!g.ok()) return g;
    if (core::Status s = geodesy::Lv95::check(g->lat, g->lon); !s.ok()) return s.with_context("LV95");
    return g;
  }

 private:
  geodesy::Lv95 lv95_;
};

/// LV95 (EPSG:2056) mapping frame for WGS 84 navigation: E, N [m] and the CH1903+ (Bessel)
/// ellipsoidal height [m]; datum shift geodesy::kWgs84FromCh1903Plus (3 parameters, ~1 m accuracy).
inline ProjectedMapping<Lv95Grid> lv95_mapping() {
  return ProjectedMapping<Lv95Grid>(Lv95Grid(), geodesy::kBessel1841, geodesy::kWgs84FromCh1903Plus, geodesy::kWgs84);
}

}  // namespace iso::frames
