#pragma once
/// \file
/// Module `io`: iso's own text formats, the project file, and importers/exporters of foreign formats
/// (thesis §4.11, the TopoBun data flow of Fig. 4.5). docs/formats.md is the user reference.
///
/// Contents (foreign formats, io-foreign): BAL (bal.hpp), COLMAP text and binary models (colmap.hpp,
/// colmap_binary.hpp, colmap_model.hpp), MicMac/IGN (micmac.hpp), OpenSfM
/// gcp_list.txt (opensfm_gcp.hpp), AICON flat files (aicon.hpp); drone metadata (per-image GNSS
/// position and attitude, `ImageGeotags`, image_geotags.hpp): senseFly geoinfo
/// (sensefly_geoinfo.hpp), OpenDroneMap geo.txt (odm_geo.hpp), exiftool -n -csv exports of DJI
/// tags (exiftool_dji.hpp), each a project input (`observations.exterior_orientations.format`).
///
/// Contents (iso formats)
/// - `Table`, `parse_table`, `read_table` (table.hpp): whitespace or CSV tables with a header line
///   naming the columns, `#` comments, typed access by column name.
/// - Image observations (image_observations.hpp), control/check points (control_points.hpp),
///   exterior orientations / GNSS-IMU events (exterior_orientations.hpp), trajectories into
///   `trajectory::NavSample` (trajectory_table.hpp): readers (`read_*`, `parse_*`) and writers
///   (`format_*`, `write_*`) that round-trip exactly (shortest round-trip number text).
/// - ESRI ASCII grids (elevation_grid.hpp): `parse_esri_ascii_grid`, `read_esri_ascii_grid` ->
///   `frames::ElevationGrid` (DEM; row 0 = northern row, dy < 0; NODATA -> NaN).
/// - Camera file (camera_file.hpp): JSON, registry model name + named parameters + sensor;
///   `to_camera_io` gives the thesis Brown `method::CameraIo` orient() uses.
/// - Project file (project.hpp): `load_project` -> `Project` {block, config, backend, outputs,
///   frame}; `write_project`; `backend_name_check` / `parse_backend`; `preset_config`.
///
/// Conventions
/// - Readers never throw, print or abort. Errors are `core::Status` from `core::InputError`:
///   `file:line:column: field 'name': what is wrong and what is valid (value 'text')`, or for JSON
///   `file: field 'key.path': ... (value '...')`. Nothing is half-loaded: a reader returns all
///   records or an error.
/// - Inside the block everything is SI and radians, image coordinates in mm (x right, y up, origin
///   at the sensor centre); file units (deg/gon/rad, px) are converted by load_project.
///
/// Example:
/// \code
///   #include <iso/io.hpp>
///   auto project = iso::io::load_project("examples/data/demo/project.json");
///   if (!project.ok()) { std::cerr << project.status().message() << "\n"; return 1; }
///   const iso::method::ImageBlock& block = project->block;          // validated
///   auto backend = iso::io::parse_backend(project->backend);         // -> compile-time backend
/// \endcode

#include "iso/io/aicon.hpp"
#include "iso/io/bal.hpp"
#include "iso/io/colmap.hpp"
#include "iso/io/colmap_binary.hpp"
#include "iso/io/colmap_model.hpp"
#include "iso/io/camera_file.hpp"
#include "iso/io/control_points.hpp"
#include "iso/io/elevation_grid.hpp"
#include "iso/io/exiftool_dji.hpp"
#include "iso/io/exterior_orientations.hpp"
#include "iso/io/image_geotags.hpp"
#include "iso/io/image_observations.hpp"
#include "iso/io/micmac.hpp"
#include "iso/io/odm_geo.hpp"
#include "iso/io/opensfm_gcp.hpp"
#include "iso/io/project.hpp"
#include "iso/io/sensefly_geoinfo.hpp"
#include "iso/io/table.hpp"
#include "iso/io/trajectory_table.hpp"
