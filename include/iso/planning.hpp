#pragma once
/// \file
/// Module `planning`: photogrammetric mission planning (thesis §2.8, ch. 3, §6.4.2).
///
/// - photo_geometry.hpp: photo scale, GSD, footprint, base/line spacing (eq 3.3.1), trigger interval
///   (eq 3.3.2) against the camera's minimum, motion blur (eqs 3.3.3-3.3.4), expected precision
///   (eqs 2.8.3-2.8.4), ground error of attitude (Fig. 2.22) and synchronisation errors (Figs.
///   6.9-6.10), turning radius; `bottom_up` (GSD + overlaps -> height, spacing) and `top_down`
///   (height + spacing -> GSD, overlaps).
/// - flight_pattern.hpp: AOI polygon (WGS 84 -> local ENU), `plan_block`: parallel lines at any
///   heading, cross strips, two flight levels, terrain following / level relative to terrain or home,
///   overshoot, smoothed fixed-wing turns, skip-line order; `resample_dem` (DEM in a CRS -> mission frame).
/// - corridor.hpp: `plan_corridor` along a polyline with 1-3 strips.
/// - close_range.hpp: `plan_orbits`, multi-level orbits around an object with convergent images (Fig. 3.4).
/// - mission.hpp: `Mission` (waypoints, exposures, lines), `split_by_endurance`.
/// - quality_map.hpp: overlap-count and GSD maps on a DEM grid (§3.4.5, eq 3.4.1) with statistics.
/// - export.hpp: waypoints CSV, GeoJSON, QGroundControl .plan, MAVLink "QGC WPL 110", SVG.
/// - almanac.hpp, rinex_nav.hpp, sp3.hpp: YUMA almanac, RINEX 2/3 GPS navigation and SP3 readers
///   (errors name file:line, field and text); gps_orbit.hpp: satellite positions per IS-GPS-200 from
///   broadcast ephemerides and almanacs, light-time / Earth-rotation correction (§3.4.6).
/// - visibility.hpp: azimuth/elevation, elevation mask, terrain masking against a DEM, visible count
///   and GDOP/PDOP/HDOP/VDOP/TDOP over a time window, best survey start time (§3.4.6, Fig. 3.13).
/// - line_of_sight.hpp: operator-to-platform line of sight along the path, maximal distance (§3.4.7).
/// - accuracy_prediction.hpp: predicted object-point precision (sigma X, Y, Z, precision map) of a
///   planned block from the noise-free adjustment covariance, validated by Monte Carlo (§8.3).
///
/// Conventions: mission frame ENU (x east, y north, z up) in metres, a `geodesy::LocalCartesian`;
/// headings are azimuths (clockwise from north) in radians; overlaps are fractions in [0, 1);
/// heights are ellipsoidal (DEM heights are taken as ellipsoidal, no geoid). No function throws or
/// prints: errors are `core::Status` naming the value and the limit.
///
/// Example (bottom-up block over a WGS 84 polygon):
/// \code
///   namespace pl = iso::planning;
///   auto cam = pl::FrameCamera::sony_nex5r_16mm();
///   pl::Platform uav;  uav.fixed_wing = true; uav.speed = 14; uav.max_height = 150;
///   auto fp = pl::bottom_up(cam, uav, 0.03, 0.8, 0.6);        // GSD 3 cm, 80 % / 60 %
///   auto aoi = pl::area_from_wgs84({{46.52, 6.56}, {46.52, 6.57}, {46.525, 6.57}, {46.525, 6.56}}, 400);
///   pl::BlockOptions opt;  opt.heading = 0.3;  opt.turns = pl::TurnStyle::kSmoothed;
///   auto mission = pl::plan_block(aoi->frame, aoi->polygon, cam, uav, *fp, opt);
///   std::string plan = pl::to_qgc_plan(*mission);             // QGroundControl .plan text
/// \endcode

#include "iso/planning/accuracy_prediction.hpp"
#include "iso/planning/almanac.hpp"
#include "iso/planning/close_range.hpp"
#include "iso/planning/corridor.hpp"
#include "iso/planning/export.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/gps_orbit.hpp"
#include "iso/planning/line_of_sight.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/photo_geometry.hpp"
#include "iso/planning/quality_map.hpp"
#include "iso/planning/rinex_nav.hpp"
#include "iso/planning/sp3.hpp"
#include "iso/planning/visibility.hpp"
