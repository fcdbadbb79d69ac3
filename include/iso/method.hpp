#pragma once
/// \file
/// Module `method`: the photogrammetric block and the orientation methods of the thesis.
///
/// - `ImageBlock` (`image_block.hpp`): cameras of any model, images, points, measurements, GNSS/IMU
///   observations (control chosen per event), system calibration; frames and units documented there.
/// - `CameraModel` (`camera_model.hpp`): the closed set of camera models a block camera may have
///   (thesis Brown and Australis in mm; OpenCV, pinhole, Kannala-Brandt, BAL in px), each with its image-point
///   observation, parameter names and units; `ideal_ray_in_c` and `image_residual` make
///   intersection, resection and start values model-generic. One camera frame c for every model
///   (x right, y up, looking along -z); the computer-vision models' frame is c rotated 180 deg about x.
/// - `intersect_point` (`intersection.hpp`): forward intersection from known EO/IO.
/// - `Adjustment` (`adjustment.hpp`): the composable adjustment. A block, a list of observation
///   groups (`group::ImagePoints`, `GroundControl`, `GnssPosition`, `ImuAttitude`, `UserGroup`), the
///   calibration `Unknowns` and the `StochasticOutput`; `build()` composes the `solve::Problem`,
///   `problem()` gives it to the caller before the solve, `solve(backend)` runs any backend through
///   `AnyBackend` (the engine is compiled once for all of them; method/instantiate.hpp). The
///   thesis' methods are `presets::` compositions (indirect SO, ISO with absolute/relative position
///   and attitude control, Fast AT §7.4, spatio-temporal ISO); the datum from the normal equations;
///   settings that would be ignored are errors; check-point statistics as in the thesis tables.
/// - `orient(block, config, backend)` (`orientation.hpp`): the same engine with the composition
///   flattened into `OrientationConfig` (the project file's form; `OrientationConfig::X()` =
///   `presets::X().to_config()`).
/// - `align_to_positions` / `apply_alignment` (`alignment.hpp`): a block in a model's arbitrary
///   similarity frame (COLMAP, OpenSfM) moved into the mapping frame by a robust 7-parameter
///   similarity to its GNSS positions and GCPs (RANSAC + least squares, residuals and outliers).
/// - `direct_georeferencing` (`direct.hpp`): DiSO, EO from GNSS/IMU and the system calibration.
/// - System calibration (ch. 6, §7.3.2, §7.5), each taking the adjustment as a callable
///   `orient(block, config) -> Result<OrientationResult>` (never instantiating `orient` itself):
///   `lever_arm_calibration.hpp` (static pseudo-measurements eqs 6.2.2-6.2.4; in-flight cases I-III of
///   Tab. 7.6 with the correlations of Tab. 7.7), `boresight_calibration.hpp` (indirect robust SO(3)
///   mean, self-calibrating eq 4.5.2, one boresight per IMU set), `delay_calibration.hpp` (the four
///   delay methods of §7.5.2 with the re-extraction loop of Fig. 7.23 and an observability report).
/// - `calibrate_planar(observations, options, backend)` (`planar_calibration.hpp`): OpenCV-style
///   target calibration (fx fy cx cy, k1 k2 p1 p2 k3 [k4 k5 k6], view poses) with Zhang's closed-form
///   start from homographies (3D targets: DLT), rms / per-view RMS, sigmas and correlations.
/// - `self_calibrate_stepwise(block, config, options, orient)` (`self_calibration.hpp`): the thesis'
///   CR2 procedure (§6.5.1): Brown parameters added group by group with a significance report.
/// - `compare_calibrations(a, b)` (`calibration_comparison.hpp`): differences in units of the
///   combined sigmas (Tab. 7.20).
///
/// Example:
/// \code
///   namespace m = iso::method;
///   auto sim = iso::simulation::simulate(*iso::simulation::preset("fw2"));
///   m::Adjustment adj(sim->block, m::presets::iso_full_aerial_control());  // or add groups one by one
///   auto r = adj.solve(iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>{});
///   if (r.ok()) std::printf("ChP RMS Z %.3f m\n", r->checkpoints.rms_m.z());
/// \endcode

#include "iso/method/adjustment.hpp"
#include "iso/method/alignment.hpp"
#include "iso/method/boresight_calibration.hpp"
#include "iso/method/calibration_comparison.hpp"
#include "iso/method/camera_model.hpp"
#include "iso/method/delay_calibration.hpp"
#include "iso/method/direct.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/intersection.hpp"
#include "iso/method/lever_arm_calibration.hpp"
#include "iso/method/linear_intersection.hpp"
#include "iso/method/orientation.hpp"
#include "iso/method/planar_calibration.hpp"
#include "iso/method/resection.hpp"
#include "iso/method/self_calibration.hpp"
