#pragma once
/// \file
/// Module `geodesy`: reference ellipsoids, geodetic <-> ECEF, local-level frames (ENU/NED), the
/// local Cartesian mapping frame, datum shifts, map projections and a small CRS vocabulary
/// (thesis §2.6.1 frames e, l, m of Tab. 2.2; §2.6.4 national mapping frames).
///
/// Contents
/// - `Ellipsoid` (kWgs84, kGrs80, kBessel1841, validated user ellipsoids), `Geodetic<T>`.
/// - `ecef_from_geodetic`, `geodetic_from_ecef` (templated; inverse exact to < 1e-9 m).
/// - `enu_from_ecef`, `ned_from_ecef`, `ned_from_enu` (local-level rotations, templated).
/// - `LocalCartesian`: tangent-plane ENU mapping frame at any origin (templated points).
/// - `Helmert` (3/7 parameters, position-vector vs coordinate-frame), `kWgs84FromCh1903Plus`.
/// - Projections with convergence and point scale (double): `TransverseMercator`, `Utm`,
///   `SwissObliqueMercator`, `Lv95` (EPSG:2056 incl. the CH1903+ datum shift),
///   `LambertConformalConic` (`lambert93()`, EPSG:2154); `grid_from_enu(convergence)`.
/// - `Crs::parse("EPSG:2056")`, `convert(from, to, xyz)`: the CRS vocabulary of iso_convert.
///
/// Conventions
/// - SI and radians inside: latitude/longitude in rad, heights and coordinates in m. Degrees only
///   at the edges (`geodetic_from_deg`, CRS text I/O of `EPSG:4326` which is lat, lon order).
/// - Heights are ellipsoidal everywhere. iso applies no geoid: orthometric heights (e.g. LN02,
///   NGF-IGN69) need a geoid model supplied by the user. A projected CRS keeps the ellipsoidal
///   height of its own datum (see `Lv95`).
/// - Templated kernels (double, float, ceres::Jet; safe inside cost functions): `Ellipsoid` radii,
///   `ecef_from_geodetic` (+ analytic 3x3 Jacobian), `geodetic_from_ecef`, `enu_from_ecef`,
///   `ned_from_ecef`, `LocalCartesian`. Map projections and CRS conversions are double-only and
///   belong at the boundary (inputs/outputs), never inside a cost function.
/// - Every conversion checks its domain on the value part and returns `core::Status` /
///   `core::Result` naming the offending value and the domain (latitude beyond +-90 deg, NaN,
///   points outside a projection's area). Nothing throws, prints or aborts.
/// - Transforms are named `a_from_b`; rotations are returned as Eigen 3x3 matrices.
///
/// Example:
/// \code
///   #include <iso/geodesy.hpp>
///   namespace geo = iso::geodesy;
///   const auto zurich = geo::geodetic_from_deg(47.376887, 8.547670, 450.0);
///   auto x = geo::ecef_from_geodetic(geo::kWgs84, zurich);   // Result<Vector3d>, ECEF [m]
///   auto frame = geo::LocalCartesian::create(geo::kWgs84, zurich);
///   Eigen::Vector3d enu = frame->local_from_ecef(*x);        // (0, 0, 0)
///   Eigen::Matrix3d r_ned = geo::ned_from_ecef(zurich.lat, zurich.lon);
///   auto lv95 = geo::Lv95().forward(zurich);                  // E, N, h_bessel, convergence, scale
///   auto wgs = geo::Crs::parse("EPSG:4326"), ch = geo::Crs::parse("EPSG:2056");
///   auto en = geo::convert(*wgs, *ch, Eigen::Vector3d(47.376887, 8.547670, 450.0));
/// \endcode

#include "iso/geodesy/crs.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/helmert.hpp"
#include "iso/geodesy/lambert_conformal_conic.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/geodesy/local_level.hpp"
#include "iso/geodesy/lv95.hpp"
#include "iso/geodesy/projected_point.hpp"
#include "iso/geodesy/swiss_oblique_mercator.hpp"
#include "iso/geodesy/transverse_mercator.hpp"
#include "iso/geodesy/utm.hpp"
