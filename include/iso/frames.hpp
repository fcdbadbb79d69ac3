#pragma once
/// \file
/// Module `frames`: typed reference frames and the transformations of integrated sensor
/// orientation — lever-arms and boresight (§6.2), navigation attitude to photogrammetric exterior
/// orientation (the CAMEO step of §7.2.3), and direct georeferencing (eq 2.6.3).
///
/// Conventions
/// - Frame tags (Tab. 2.2): `Image` c', `Camera` c, `Body` b, `Ecef` e, `LocalLevelNed` /
///   `LocalLevelEnu` l, `Mapping` m (frame.hpp). Users may add tags.
/// - `Vector<F>` (offsets, directions) and `Point<F>` (positions) are tagged with their frame;
///   `Rotation<To, From>` is R_From^To; `Transform<To, From>` maps points x_to = R x_from + t with t
///   the origin of From in To. Composition is right to left and checked at compile time:
///   `Transform<Mapping, Camera> * Transform<Camera, Body>` gives `Transform<Mapping, Body>`; a
///   mismatched pair does not compile (`kComposable<L, R>` tells without a failing build).
/// - Lever-arms are named `<from>_to_<to>_in_<frame>` (lever_arm.hpp): a_CAM-IMU^c, a_IMU-ARP^b,
///   a_CAM-ARP^c; the boresight is R_b^c = `Rotation<Camera, Body>`, typically `nadir_mounting()`
///   times small misalignment angles.
/// - Mapping frames: `LocalCartesianMapping` (Cartesian tangent plane, exact) and
///   `ProjectedMapping<Projection>` (easting, northing, ellipsoidal height; meridian convergence in
///   R_e^m; optional Helmert datum shift), e.g. UTM, Lambert-93, and `lv95_mapping()` (EPSG:2056,
///   WGS 84 navigation, CH1903+ heights). Heights are ellipsoidal; no geoid.
/// - Navigation -> EO (`eo_from_nav`, `nav_from_eo`), exact round trips. Double precision at this
///   boundary; typed rotations/transforms and the lever-arm algebra are templated on T.
/// - Direct georeferencing (`image_ray`, `intersect_plane`, `intersect_height`, `intersect_dem`
///   with `ElevationGrid`): statuses for rays that miss, point away or do not converge.
///
/// Example:
/// \code
///   #include <iso/frames.hpp>
///   namespace fr = iso::frames;
///   auto mapping = fr::LocalCartesianMapping::create(iso::geodesy::kWgs84,
///                                                    iso::geodesy::geodetic_from_deg(46.5, 6.6, 400));
///   fr::NavEpoch nav{iso::geodesy::geodetic_from_deg(46.5005, 6.6003, 550.0), {0.01, -0.02, 1.2}};
///   fr::SensorCalibration cal;                              // nadir mounting, zero lever-arm
///   cal.camera_to_reference_in_camera = fr::Vector<fr::Camera>(-0.433, -0.031, 0.147);
///   auto eo = fr::eo_from_nav(nav, cal, *mapping);          // Result<Transform<Mapping, Camera>>
///   auto opk = fr::omega_phi_kappa(*eo);                    // omega, phi, kappa [rad]
///   auto ray = fr::image_ray(*eo, fr::image_vector(1.2, -3.4, 0.0, 0.0, 15.88));  // mm
///   auto ground = fr::intersect_height(ray, 400.0);         // Result<GroundIntersection>
/// \endcode

#include "iso/frames/direct_georeferencing.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/frames/exterior_orientation.hpp"
#include "iso/frames/frame.hpp"
#include "iso/frames/lever_arm.hpp"
#include "iso/frames/local_cartesian_mapping.hpp"
#include "iso/frames/projected_mapping.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/transform.hpp"
#include "iso/frames/vector.hpp"
