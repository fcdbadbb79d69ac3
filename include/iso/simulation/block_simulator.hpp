#pragma once
/// \file
/// Synthetic photogrammetric blocks with known truth (thesis ch. 6-7 data sets in miniature):
/// terrain, flight lines at one or two heights with optional cross strips or a corridor, a nadir
/// camera, tie/control/check points, image noise, GNSS noise with an optional bias segment, IMU
/// attitude noise, lever-arm, boresight and a synchronisation delay with the velocity and angular-rate
/// signals it needs. Everything is in a local ENU mapping frame (metres).
///
/// Motion model per strip: position p(t) = start + d s(t) with s(t) = v t + a t^2 / 2 (the speed
/// varies with "wind", §7.5.1), heading along d, small sinusoidal roll/pitch oscillations (body
/// rates for spatio-temporal control). The camera exposes at t_exp; the time mark is
/// t_mark = t_exp - dt and every GNSS/IMU observation is taken at t_mark (delay convention of
/// module trajectory). The approximate EO given to the adjustment comes from the (noisy) GNSS/IMU.
///
/// Terrain: a plane z = 0, analytic hills z = a sin(k x) cos(0.7 k y), or a DEM (`Terrain::kGrid`,
/// a `frames::ElevationGrid`, e.g. read by io::read_esri_ascii_grid). With a DEM the local frame is
/// the grid's (projected, metric) frame translated: local (x, y) = (E - E0, N - N0) with (E0, N0) =
/// `terrain_grid_origin` (default the centre of the grid's node extent) under the block centre, x
/// east and y north along the grid axes, and z = h_grid(E, N) - h_grid(E0, N0) (bilinear), so the
/// flight heights stay relative to the terrain at the block centre. Every tie, control and check
/// point must fall inside the grid in cells without no-data nodes (else out_of_domain naming the
/// point), and below the lowest flight height.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "iso/camera/collinearity_brown.hpp"
#include "iso/camera/distortion/brown.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/camera_model.hpp"
#include "iso/method/image_block.hpp"
#include "iso/trajectory/nav_sample.hpp"

namespace iso::simulation {

/// kPlane: z = 0; kHills: analytic hills (terrain_amplitude_m, terrain_wavelength_m); kGrid: a DEM
/// (ScenarioOptions::terrain_grid, see the file comment for the frame).
enum class Terrain { kPlane, kHills, kGrid };
enum class Pattern { kBlock, kBlockWithCrossStrips, kCorridorSingle, kCorridorDouble };

struct ScenarioOptions {
  std::string name = "custom";
  unsigned seed = 1;
  // camera (thesis Tab. 7.9, Sony NEX-5R + 16 mm, sensor 23.5 x 15.6 mm, pixel 4.78 um)
  std::array<double, 8> io{15.8352, -0.0645, 0.0609, -2.62e-4, 1.42e-6, 0.0, 0.0, 0.0};
  double width_mm = 23.5, height_mm = 15.6, pixel_mm = 0.00478;
  /// Another camera model instead of the thesis camera above (empty: the thesis camera `io`): any
  /// block camera (`method::CameraIo::of_model`, e.g. opencv with fx fy cx cy k1 k2 p1 p2 in px),
  /// measured in its image unit with sigma `image_sigma_px` (px models) and kept inside the image
  /// (`CameraIo::width_px`, `height_px`, required for px models; `width_mm`, `height_mm` for the mm
  /// models, e.g. photogrammetric_australis, whose sigma is `image_sigma_px * pixel_mm`). The
  /// measurement of a measurement-correcting model is the exact inverse of its correction
  /// (`method::project_in_c`). The thesis camera frame c is the
  /// same for every model (the image-point observation flips the computer-vision axes).
  std::optional<method::CameraIo> camera;
  // flight
  Pattern pattern = Pattern::kBlock;
  Terrain terrain = Terrain::kHills;
  double terrain_amplitude_m = 8.0, terrain_wavelength_m = 150.0;
  /// Terrain::kGrid: the DEM (metric grid frame, e.g. UTM) and the grid point (E0, N0) [m, grid
  /// frame] that becomes the local origin under the block centre; NaN: the centre of the node extent.
  std::shared_ptr<const frames::ElevationGrid> terrain_grid;
  Eigen::Vector2d terrain_grid_origin = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double area_length_m = 400.0;  ///< along the flight lines
  double area_width_m = 250.0;   ///< across (ignored for corridors)
  /// > 0 (Pattern::kBlock only): exactly this many parallel strips, `strip spacing` = footprint
  /// across track x (1 - side_overlap) apart (area_width_m is then ignored); 0: from area_width_m.
  int num_strips = 0;
  /// > 0 (Pattern::kBlock only): exactly this many images per strip, the strip (K - 1) bases long
  /// with base = footprint along track x (1 - forward_overlap) (area_length_m is then ignored); 0:
  /// from area_length_m.
  int images_per_strip = 0;
  double height_m = 120.0;       ///< above the mean terrain
  double second_height_m = 0.0;  ///< > 0: repeat the strips at this height (Fig. 3.6 B)
  double forward_overlap = 0.8, side_overlap = 0.6;
  double speed_mps = 15.0;
  double speed_variation_mps = 3.0;  ///< wind: speed differs per strip by up to this
  double acceleration_mps2 = 0.15;   ///< along-track acceleration within a strip
  double roll_pitch_amplitude_rad = 0.03, roll_pitch_period_s = 6.0;
  // points
  double tie_spacing_m = 25.0;
  /// Fraction in (0, 1] of the images seeing a tie point in which it is measured (automatic
  /// matching does not find every tie point in every image: thesis FW1, Tab. 6.1, has 188k image
  /// observations of 12k tie points, about 15.7 per point, fewer than its overlap allows). Each
  /// (tie point, image) pair is kept with this probability, drawn from a generator of its own (the
  /// other noise does not change with it); 1: every visible tie point is measured (no draws).
  double tie_measurement_rate = 1.0;
  /// Tie points measured in fewer images are dropped with their measurements (a matcher outputs no
  /// single-ray ties); 0: keep every tie point that was measured at all. Control and check points
  /// are always kept. The ids of the kept points do not change.
  int min_tie_rays = 0;
  int num_control = 6;
  int num_check = 10;
  double control_sigma_m = 0.01;
  // errors
  double image_sigma_px = 1.0;
  Eigen::Vector3d gnss_sigma_m{0.02, 0.02, 0.04};
  Eigen::Vector3d gnss_bias_m = Eigen::Vector3d::Zero();  ///< added on the bias strips
  std::vector<int> gnss_bias_strips;                     ///< empty + nonzero bias: all strips
  /// GNSS drift D^m (m/s) on the bias strips: D^m (t - t0) with t0 the strip's first image (eq 4.5.1).
  Eigen::Vector3d gnss_drift_mps = Eigen::Vector3d::Zero();
  /// Float-ambiguity periods: a constant offset on every GNSS position with t_begin_s <= t < t_end_s
  /// (image time marks, s), added to the strip bias and drift.
  struct BiasSegment {
    double t_begin_s = 0.0, t_end_s = 0.0;
    Eigen::Vector3d bias_m = Eigen::Vector3d::Zero();
  };
  std::vector<BiasSegment> gnss_bias_segments;
  double imu_attitude_sigma_rad = 2.5e-4;                ///< about 0.014 deg
  Eigen::Vector3d lever_arm_in_c{-0.433, -0.031, 0.147};  ///< thesis §7.3.2
  Eigen::Vector3d boresight_delta_rad{-0.021 * 0.017453292519943295, 0.635 * 0.017453292519943295,
                                      0.942 * 0.017453292519943295};  ///< Tab. 7.9
  double delay_s = 0.0;
  /// Rolling shutter of the generic camera (`camera`, a px model): its rows are exposed over
  /// readout_s (s), the centre row at the exposure time; each measurement is the projection at the
  /// exact pose of its own row's time (fixed-point iteration on the row). 0: global shutter.
  double readout_s = 0.0;
  double velocity_sigma_mps = 0.02;
  double angular_rate_sigma_radps = 5e-4;
  /// > 0: also output the GNSS/IMU navigation solution sampled at this rate (Hz) over every strip
  /// (+- `navigation_margin_s`), for re-interpolation at t_mark + dt (Fig. 7.23). Its errors have the
  /// sigmas of the event observations and are first-order Gauss-Markov in time with correlation time
  /// `navigation_correlation_s` (a filtered trajectory is smooth, not white per sample); they come
  /// from their own generator, so turning the output on does not change the block's noise.
  double navigation_rate_hz = 0.0;
  double navigation_margin_s = 2.0;
  double navigation_correlation_s = 1.0;
};

struct SimulatedBlock {
  method::ImageBlock block;  ///< what an adjustment sees: noisy observations, approximate EO
  method::ImageBlock truth;  ///< true EO, points and system calibration (same indexing)
  /// With `navigation_rate_hz > 0`: the navigation solution (set 0) in the mapping frame, time-ordered,
  /// one segment per strip: antenna position (the point of eq 4.5.1), its velocity, attitude R_b^m
  /// and body rates at the true times (trajectory::Trajectory::create takes it as is). Events at
  /// t_mark + dt of every image lie inside. Empty otherwise.
  std::vector<trajectory::NavSample> navigation;
};

/// Presets mirroring the thesis data sets at reduced size (documented per preset): "cr1" (small
/// multicopter block, 4 strips), "fw1" (fixed-wing block with cross strips, two heights),
/// "fw2" (fixed-wing block), "fw1-corridor" (single-strip corridor). Unknown names: not_found.
/// The scale scenario of any size is `block_preset(strips, images_per_strip)`.
inline core::Result<ScenarioOptions> preset(std::string_view name) {
  ScenarioOptions o;
  o.name = std::string(name);
  if (name == "cr1") {
    o.height_m = 60;
    o.area_length_m = 160;
    o.area_width_m = 120;
    o.speed_mps = 5;
    o.speed_variation_mps = 1;
    o.tie_spacing_m = 20;
    o.num_control = 5;
    o.num_check = 12;
    o.terrain_amplitude_m = 3;
  } else if (name == "fw1") {
    o.pattern = Pattern::kBlockWithCrossStrips;
    o.height_m = 120;
    o.second_height_m = 150;
    o.area_length_m = 600;
    o.area_width_m = 350;
    o.tie_spacing_m = 30;
  } else if (name == "fw2") {
    o.height_m = 140;
    o.area_length_m = 500;
    o.area_width_m = 300;
    o.tie_spacing_m = 30;
    o.num_control = 8;
    o.num_check = 15;
  } else if (name == "fw1-corridor") {
    o.pattern = Pattern::kCorridorSingle;
    o.height_m = 120;
    o.area_length_m = 900;
    o.tie_spacing_m = 20;
    o.num_control = 4;
    o.num_check = 9;
  } else {
    return core::Status::not_found("unknown scenario '" + std::string(name) + "' (known: cr1, fw1, fw2, fw1-corridor" +
                                   (name == "block" ? "; the scale scenario block is block_preset(strips, images_per_strip))"
                                                    : ")"));
  }
  return o;
}

namespace detail {
/// Image format over principal distance / focal length along camera x and y (the footprint per
/// metre of flying height): the thesis camera, or the generic `camera` of the options.
inline Eigen::Vector2d format_over_focal(const ScenarioOptions& o) {
  double fov_x = o.width_mm / o.io[0], fov_y = o.height_mm / o.io[0];
  if (o.camera) {
    const auto& cam = *o.camera;
    const std::size_t n = cam.io.size();
    if (method::is_photogrammetric(cam.model)) {
      fov_x = cam.width_mm / cam.io[0];
      fov_y = cam.height_mm / cam.io[0];
    } else if (cam.model == method::CameraModel::kBal) {
      fov_x = cam.width_px / cam.io[0];
      fov_y = cam.height_px / cam.io[0];
    } else {
      fov_x = cam.width_px / cam.io[n - 4];
      fov_y = cam.height_px / cam.io[n - 3];
    }
  }
  return {fov_x, fov_y};
}
}  // namespace detail

/// Upper bound of `block_preset`'s number of images (strips x images_per_strip).
inline constexpr long long kMaxBlockImages = 20000;

/// Footprint of the nadir image on the mean terrain (z = 0) at the flying height of `o`: along the
/// flight line (camera x) and across it (camera y) [m]. The thesis camera's format over its principal
/// distance; with a generic `camera` its own format over its focal length.
inline Eigen::Vector2d nadir_footprint_m(const ScenarioOptions& o) { return detail::format_over_focal(o) * o.height_m; }

/// A scale scenario "block": a nadir block of `strips` parallel strips with `images_per_strip`
/// images each (the thesis camera at 120 m, GSD 3.6 cm, hilly terrain), 80 % forward and 60 % side
/// overlap: the base (35.6 m) and the strip spacing (47.3 m) follow from the camera's footprint at
/// the flying height (`nadir_footprint_m`, 178 x 118 m). GNSS/IMU on every image with the sigmas of
/// the other presets, ground control points at the four block corners (the outer projection
/// centres), check points inside (10 + images / 50), tie points on an 8 m grid of which each image
/// measures 60 % of those it sees (`tie_measurement_rate`, tie points with fewer than 2 rays
/// dropped: `min_tie_rays`), typically about 180 per image (fewer at the block edges) and 6-7 rays per tie point. Sizes: 500
/// images about 14k points and 90k image observations, 5000 images 133k and 0.93M.
/// Errors (invalid_argument): strips < 2, images_per_strip < 3, more than kMaxBlockImages images.
inline core::Result<ScenarioOptions> block_preset(int strips, int images_per_strip) {
  if (strips < 2)
    return core::Status::invalid_argument("block scenario: strips = " + core::to_text(strips) +
                                          " is below 2 (a block needs at least two parallel strips)");
  if (images_per_strip < 3)
    return core::Status::invalid_argument("block scenario: images_per_strip = " + core::to_text(images_per_strip) +
                                          " is below 3 (a strip needs at least three images for its forward overlap)");
  const long long n = static_cast<long long>(strips) * images_per_strip;
  if (n > kMaxBlockImages)
    return core::Status::invalid_argument("block scenario: strips x images_per_strip = " + core::to_text(strips) + " x " +
                                          core::to_text(images_per_strip) + " = " + core::to_text(n) +
                                          " images is above the limit of " + core::to_text(kMaxBlockImages));
  ScenarioOptions o;
  o.name = "block";
  o.pattern = Pattern::kBlock;
  o.terrain = Terrain::kHills;
  o.height_m = 120;
  o.forward_overlap = 0.8;
  o.side_overlap = 0.6;
  o.num_strips = strips;
  o.images_per_strip = images_per_strip;
  const Eigen::Vector2d footprint = nadir_footprint_m(o);
  o.area_length_m = (images_per_strip - 1) * footprint.x() * (1 - o.forward_overlap);  // first to last centre
  o.area_width_m = (strips - 1) * footprint.y() * (1 - o.side_overlap);              // outer strips
  o.tie_spacing_m = 8;
  o.tie_measurement_rate = 0.6;
  o.min_tie_rays = 2;
  o.num_control = 4;  // the corners (simulate places the first four at the corners)
  o.num_check = static_cast<int>(10 + n / 50);
  return o;
}

/// The grid point under the local origin: terrain_grid_origin, or the centre of the node extent.
inline Eigen::Vector2d terrain_grid_origin(const ScenarioOptions& o) {
  if (o.terrain_grid && !o.terrain_grid_origin.allFinite())
    return {0.5 * (o.terrain_grid->x_min() + o.terrain_grid->x_max()), 0.5 * (o.terrain_grid->y_min() + o.terrain_grid->y_max())};
  return o.terrain_grid_origin;
}

namespace detail {
/// Terrain height at local (x, y); `h0` is the grid height at the origin (Terrain::kGrid).
inline core::Result<double> terrain_height(const ScenarioOptions& o, double h0, double x, double y) {
  if (o.terrain == Terrain::kPlane) return 0.0;
  if (o.terrain == Terrain::kGrid) {
    const Eigen::Vector2d e0 = terrain_grid_origin(o);
    auto h = o.terrain_grid->height_at(e0.x() + x, e0.y() + y);
    if (!h.ok()) return h.status();
    return *h - h0;
  }
  const double k = 2 * 3.141592653589793 / o.terrain_wavelength_m;
  return o.terrain_amplitude_m * std::sin(k * x) * std::cos(0.7 * k * y);
}
struct Strip {
  Eigen::Vector3d start;
  Eigen::Vector3d dir;  ///< unit, horizontal
  double length, speed, accel;
  int id;
};
inline Eigen::Matrix3d rot(const Eigen::Vector3d& w) { return lie::rotation_from_angle_axis<double>(w); }
}  // namespace detail

/// Generates the block. Errors: non-positive sizes/overlaps out of (0, 1), a camera that sees nothing;
/// with Terrain::kGrid no grid, an origin or a ground point outside the grid / in a no-data cell
/// (out_of_domain), terrain at or above the flight height.
inline core::Result<SimulatedBlock> simulate(const ScenarioOptions& o) {
  if (!(o.height_m > 0) || !(o.area_length_m > 0) || !(o.forward_overlap > 0 && o.forward_overlap < 1) ||
      !(o.side_overlap > 0 && o.side_overlap < 1) || !(o.speed_mps > 0) || !(o.tie_spacing_m > 0) ||
      !(o.tie_measurement_rate > 0 && o.tie_measurement_rate <= 1) || o.min_tie_rays < 0)
    return core::Status::invalid_argument("scenario '" + o.name + "': heights, sizes, speed and spacing must be > 0, "
                                          "overlaps in (0, 1), tie_measurement_rate in (0, 1] (is " +
                                          core::to_text(o.tie_measurement_rate) + "), min_tie_rays >= 0 (is " +
                                          core::to_text(o.min_tie_rays) + ")");
  if (!(o.navigation_rate_hz >= 0) || !std::isfinite(o.navigation_rate_hz) || !(o.navigation_margin_s >= 0) ||
      !(o.navigation_margin_s <= 25.0) || !(o.navigation_correlation_s > 0))
    return core::Status::invalid_argument("scenario '" + o.name + "': navigation_rate_hz = " +
                                          core::to_text(o.navigation_rate_hz) + " must be >= 0 and navigation_margin_s = " +
                                          core::to_text(o.navigation_margin_s) + " in [0, 25] s (strips are 60 s apart), navigation_correlation_s > 0");
  if (o.num_strips < 0 || o.images_per_strip < 0 ||
      ((o.num_strips > 0 || o.images_per_strip > 0) && o.pattern != Pattern::kBlock))
    return core::Status::invalid_argument("scenario '" + o.name + "': num_strips = " + core::to_text(o.num_strips) +
                                          " and images_per_strip = " + core::to_text(o.images_per_strip) +
                                          " must be >= 0 (0: from the area) and are for Pattern::kBlock only");
  if (o.speed_variation_mps >= o.speed_mps)
    return core::Status::invalid_argument("scenario '" + o.name + "': speed variation " +
                                          core::to_text(o.speed_variation_mps) + " m/s >= speed");
  for (std::size_t k = 0; k < o.gnss_bias_segments.size(); ++k) {
    const auto& seg = o.gnss_bias_segments[k];
    if (!(seg.t_end_s > seg.t_begin_s) || !seg.bias_m.allFinite())
      return core::Status::invalid_argument("scenario '" + o.name + "': GNSS bias segment " + core::to_text(k) +
                                            " needs t_end_s > t_begin_s and a finite bias (t " +
                                            core::to_text(seg.t_begin_s) + " .. " + core::to_text(seg.t_end_s) + " s)");
  }
  double grid_h0 = 0.0;  // Terrain::kGrid: grid height at the local origin
  if (o.terrain == Terrain::kGrid) {
    if (!o.terrain_grid)
      return core::Status::invalid_argument("scenario '" + o.name + "': terrain kGrid needs terrain_grid (a DEM)");
    const Eigen::Vector2d e0 = terrain_grid_origin(o);
    auto h0 = e0.allFinite() ? o.terrain_grid->height_at(e0.x(), e0.y())
                             : core::Result<double>(core::Status::invalid_argument("not finite"));
    if (!h0.ok())
      return core::Status::out_of_domain("scenario '" + o.name + "': terrain grid origin (E, N) = (" +
                                         core::to_text(e0.x()) + ", " + core::to_text(e0.y()) +
                                         ") m under the block centre: " + h0.status().message());
    grid_h0 = *h0;
  }
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::mt19937_64 nav_rng(o.seed ^ 0x9e3779b97f4a7c15ULL);  // navigation noise (own stream)
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const double c = o.io[0];
  SimulatedBlock sim;
  method::CameraIo cam;
  cam.id = "cam0";
  cam.io.assign(o.io.begin(), o.io.end());
  cam.width_mm = o.width_mm;
  cam.height_mm = o.height_mm;
  if (o.camera) {
    cam = *o.camera;
    if (cam.id.empty()) cam.id = "cam0";
    cam.free.assign(cam.io.size(), false);
    if (cam.info().pixels() && (cam.width_px <= 0 || cam.height_px <= 0))
      return core::Status::invalid_argument("scenario '" + o.name + "': camera model " + std::string(cam.info().name) +
                                            " needs its image size (CameraIo::width_px, height_px)");
    if (!cam.info().pixels() && (!(cam.width_mm > 0) || !(cam.height_mm > 0)))
      return core::Status::invalid_argument("scenario '" + o.name + "': camera model " + std::string(cam.info().name) +
                                            " needs its sensor format (CameraIo::width_mm, height_mm)");
    method::ImageBlock probe;
    probe.cameras.push_back(cam);
    if (core::Status st = probe.validate(); !st.ok()) return st.with_context("scenario '" + o.name + "'");
  }
  const bool generic_camera = o.camera.has_value();
  if (o.readout_s != 0 && (!generic_camera || !cam.info().pixels() || !(o.readout_s > 0) || !std::isfinite(o.readout_s)))
    return core::Status::invalid_argument("scenario '" + o.name + "': readout_s = " + core::to_text(o.readout_s) +
                                          " needs a generic px camera (ScenarioOptions::camera) and a finite value >= 0");
  if (o.readout_s > 0) cam.readout_s = o.readout_s;
  // image format over principal distance (footprint per flying height) along camera x and y
  const Eigen::Vector2d fov = detail::format_over_focal(o);
  const double fov_x = fov.x(), fov_y = fov.y();
  sim.truth.cameras.push_back(cam);
  sim.block.cameras.push_back(cam);
  method::SystemCalibration sys;
  sys.lever_arm_in_c = o.lever_arm_in_c;
  sys.boresight_delta = o.boresight_delta_rad;
  sys.delay_s = o.delay_s;
  sim.truth.system = sys;
  sim.block.system.nominal_c_from_b = sys.nominal_c_from_b;  // known mounting; delta, lever-arm, dt unknown
  const Eigen::Matrix3d c_from_b = detail::rot(sys.boresight_delta) * sys.nominal_c_from_b;

  // Flight lines.
  std::vector<detail::Strip> strips;
  std::vector<double> heights{o.height_m};
  if (o.second_height_m > 0) heights.push_back(o.second_height_m);
  int sid = 0;
  for (double h : heights) {
    const double footprint_across = fov_y * h;  // camera y across track
    const double spacing = footprint_across * (1 - o.side_overlap);
    int n_lines = 1;
    if (o.pattern == Pattern::kCorridorDouble) n_lines = 2;
    if (o.pattern == Pattern::kBlock || o.pattern == Pattern::kBlockWithCrossStrips)
      n_lines = o.num_strips > 0 ? o.num_strips : std::max(2, static_cast<int>(std::ceil(o.area_width_m / spacing)) + 1);
    const double y0 = -0.5 * spacing * (n_lines - 1);
    // images_per_strip > 0: the strip is exactly K - 1 bases long (base as in the exposure loop below)
    const double length = o.images_per_strip > 0 ? (o.images_per_strip - 1) * fov_x * h * (1 - o.forward_overlap)
                                                 : o.area_length_m;
    for (int l = 0; l < n_lines; ++l) {
      const bool reverse = l % 2 == 1;
      detail::Strip s;
      s.dir = Eigen::Vector3d(reverse ? -1 : 1, 0, 0);
      s.start = Eigen::Vector3d(reverse ? 0.5 * length : -0.5 * length, y0 + l * spacing, h);
      s.length = length;
      s.speed = o.speed_mps + o.speed_variation_mps * uni(rng);
      // along-track acceleration, alternating in sign, bounded so the speed changes by <= 30 %
      s.accel = std::min(o.acceleration_mps2, 0.3 * s.speed * s.speed / s.length) * (l % 2 == 0 ? 1 : -1);
      s.id = sid++;
      strips.push_back(s);
    }
    if (o.pattern == Pattern::kBlockWithCrossStrips) {
      for (int l = 0; l < 2; ++l) {
        detail::Strip s;
        s.dir = Eigen::Vector3d(0, l == 0 ? 1 : -1, 0);
        const double x = (l == 0 ? -0.3 : 0.3) * o.area_length_m;
        s.start = Eigen::Vector3d(x, l == 0 ? -0.5 * o.area_width_m : 0.5 * o.area_width_m, h);
        s.length = o.area_width_m;
        s.speed = o.speed_mps + o.speed_variation_mps * uni(rng);
        s.accel = std::min(o.acceleration_mps2, 0.3 * s.speed * s.speed / s.length);
        s.id = sid++;
        strips.push_back(s);
      }
    }
  }

  // Images along the strips: motion model, exposure at t_exp, marks at t_exp - dt.
  double t_start = 1000.0;
  const double omega_rp = 2 * 3.141592653589793 / o.roll_pitch_period_s;
  auto pose_at = [&](const detail::Strip& s, double tau, Eigen::Vector3d& x0, Eigen::Matrix3d& m_from_b) {
    const double along = s.speed * tau + 0.5 * s.accel * tau * tau;
    x0 = s.start + s.dir * along;
    const double heading = std::atan2(s.dir.y(), s.dir.x());  // ENU, from East
    const double roll = o.roll_pitch_amplitude_rad * std::sin(omega_rp * tau + s.id);
    const double pitch = o.roll_pitch_amplitude_rad * std::cos(0.8 * omega_rp * tau + 2 * s.id);
    // camera attitude: kappa = heading about up, then small roll/pitch about camera x/y
    const Eigen::Matrix3d m_from_c = detail::rot(Eigen::Vector3d(0, 0, heading)) *
                                     detail::rot(Eigen::Vector3d(roll, 0, 0)) * detail::rot(Eigen::Vector3d(0, pitch, 0));
    m_from_b = m_from_c * c_from_b;
  };
  std::vector<std::pair<std::size_t, double>> image_motion;  // per image: its strip and time along it (rolling shutter)
  for (const auto& s : strips) {
    const double h = s.start.z();
    const double base = fov_x * h * (1 - o.forward_overlap);
    const int n = o.images_per_strip > 0 ? o.images_per_strip : static_cast<int>(std::floor(s.length / base)) + 1;
    // time of the k-th exposure: solve along(tau) = k * base
    for (int k = 0; k < n; ++k) {
      const double along = k * base;
      double tau = along / s.speed;
      if (std::abs(s.accel) > 1e-12) {
        const double disc = s.speed * s.speed + 2 * s.accel * along;
        if (disc <= 0) break;
        tau = (-s.speed + std::sqrt(disc)) / s.accel;
      }
      Eigen::Vector3d x0;
      Eigen::Matrix3d m_from_b;
      pose_at(s, tau, x0, m_from_b);
      method::Image im;
      im.id = "img" + core::to_text(sim.truth.images.size());
      im.camera = 0;
      im.strip = s.id;
      const double t_exp = t_start + tau;
      im.time_s = t_exp - o.delay_s;  // registered mark
      im.x0_in_m = x0;
      im.w_m_from_c = lie::angle_axis_from_rotation<double>(Eigen::Matrix3d(m_from_b * c_from_b.transpose()));
      im.has_eo = true;
      sim.truth.images.push_back(im);
      image_motion.emplace_back(static_cast<std::size_t>(&s - strips.data()), tau);
      // GNSS/IMU at the mark (tau - dt): antenna position, attitude, velocity, body rate.
      const double tm = tau - o.delay_s;
      Eigen::Vector3d xm, xp, xq;
      Eigen::Matrix3d bm, bp, bq;
      pose_at(s, tm, xm, bm);
      const double hdt = 1e-3;
      pose_at(s, tm + hdt, xp, bp);
      pose_at(s, tm - hdt, xq, bq);
      const Eigen::Matrix3d cm = bm * c_from_b.transpose();
      const Eigen::Matrix3d cp = bp * c_from_b.transpose(), cq = bq * c_from_b.transpose();
      method::AerialObservation a;
      a.image = static_cast<int>(sim.truth.images.size()) - 1;
      a.has_position = a.has_attitude = a.has_velocity = a.has_angular_rate = true;
      const Eigen::Vector3d ant = xm + cm * sys.lever_arm_in_c;
      const Eigen::Vector3d antp = xp + cp * sys.lever_arm_in_c, antq = xq + cq * sys.lever_arm_in_c;
      a.position_in_m = ant;
      a.velocity_in_m = (antp - antq) / (2 * hdt);
      a.m_from_b = bm;
      a.angular_rate_in_b = lie::angle_axis_from_rotation<double>(Eigen::Matrix3d(bq.transpose() * bp)) / (2 * hdt);
      a.sigma_position_m = o.gnss_sigma_m;
      a.sigma_attitude_rad = Eigen::Vector3d::Constant(o.imu_attitude_sigma_rad);
      a.sigma_velocity_mps = Eigen::Vector3d::Constant(o.velocity_sigma_mps);
      a.sigma_angular_rate_radps = Eigen::Vector3d::Constant(o.angular_rate_sigma_radps);
      sim.truth.aerial.push_back(a);
    }
    // the strip's own duration (its speed and acceleration), then a 60 s turn
    double duration = s.length / s.speed;
    if (std::abs(s.accel) > 1e-12) {
      const double disc = s.speed * s.speed + 2 * s.accel * s.length;
      duration = disc > 0 ? (-s.speed + std::sqrt(disc)) / s.accel : s.length / s.speed;
    }
    if (o.navigation_rate_hz > 0) {
      // the navigation solution over the strip: true motion + white noise from its own generator
      const double step = 1.0 / o.navigation_rate_hz;
      const int n_nav = static_cast<int>(std::floor((duration + 2 * o.navigation_margin_s) / step)) + 1;
      // Gauss-Markov errors e_{k+1} = phi e_k + sqrt(1 - phi^2) sigma w_k (stationary sigma), unit-variance states
      const double phi = std::exp(-step / o.navigation_correlation_s), kick = std::sqrt(1 - phi * phi);
      Eigen::Matrix<double, 12, 1> e;
      for (int j = 0; j < 12; ++j) e[j] = gauss(nav_rng);
      for (int q = 0; q < n_nav; ++q) {
        if (q > 0)
          for (int j = 0; j < 12; ++j) e[j] = phi * e[j] + kick * gauss(nav_rng);
        const double tau = -o.navigation_margin_s + q * step;
        Eigen::Vector3d xm, xp, xq;
        Eigen::Matrix3d bm, bp, bq;
        const double hdt = 1e-3;
        pose_at(s, tau, xm, bm);
        pose_at(s, tau + hdt, xp, bp);
        pose_at(s, tau - hdt, xq, bq);
        const Eigen::Vector3d ant = xm + bm * c_from_b.transpose() * sys.lever_arm_in_c;
        const Eigen::Vector3d antp = xp + bp * c_from_b.transpose() * sys.lever_arm_in_c;
        const Eigen::Vector3d antq = xq + bq * c_from_b.transpose() * sys.lever_arm_in_c;
        trajectory::NavSample n;
        n.time_s = t_start + tau;
        n.position_in_n = ant + o.gnss_sigma_m.cwiseProduct(e.segment<3>(0));
        n.velocity_in_n = (antp - antq) / (2 * hdt) + o.velocity_sigma_mps * e.segment<3>(3);
        n.n_from_b = bm * detail::rot(Eigen::Vector3d(o.imu_attitude_sigma_rad * e.segment<3>(6)));
        n.angular_rate_in_b = lie::angle_axis_from_rotation<double>(Eigen::Matrix3d(bq.transpose() * bp)) / (2 * hdt) +
                              o.angular_rate_sigma_radps * e.segment<3>(9);
        n.has_velocity = n.has_attitude = n.has_angular_rate = true;
        n.sigma_position_m = o.gnss_sigma_m;
        n.sigma_velocity_mps = Eigen::Vector3d::Constant(o.velocity_sigma_mps);
        n.sigma_attitude_rad = Eigen::Vector3d::Constant(o.imu_attitude_sigma_rad);
        n.sigma_angular_rate_radps = Eigen::Vector3d::Constant(o.angular_rate_sigma_radps);
        sim.navigation.push_back(n);
      }
    }
    t_start += duration + 60.0;
  }
  if (sim.truth.images.empty()) return core::Status::invalid_argument("scenario '" + o.name + "': no images generated");

  // Object points: ties on a grid over the covered area, control and check points at random.
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& im : sim.truth.images) {
    xmin = std::min(xmin, im.x0_in_m.x());
    xmax = std::max(xmax, im.x0_in_m.x());
    ymin = std::min(ymin, im.x0_in_m.y());
    ymax = std::max(ymax, im.x0_in_m.y());
  }
  const double margin = 0.25 * fov_y * o.height_m;
  xmin -= margin;
  xmax += margin;
  ymin -= margin;
  ymax += margin;
  core::Status terrain_error;  // the first ground point off the terrain grid
  double lowest_flight = std::numeric_limits<double>::infinity();
  for (const auto& s : strips) lowest_flight = std::min(lowest_flight, s.start.z());
  auto add_point = [&](method::PointRole role, double x, double y) {
    method::ObjectPoint p;
    p.role = role;
    const char* prefix = role == method::PointRole::kTie ? "t" : role == method::PointRole::kControl ? "gcp" : "chp";
    p.id = prefix + core::to_text(sim.truth.points.size());
    auto z = detail::terrain_height(o, grid_h0, x, y);
    if (!z.ok() || !(*z < lowest_flight)) {
      if (terrain_error.ok()) {
        const Eigen::Vector2d e0 = terrain_grid_origin(o);
        terrain_error = core::Status::out_of_domain(
            "scenario '" + o.name + "': " + (role == method::PointRole::kTie ? "tie" : role == method::PointRole::kControl ? "control" : "check") +
            " point " + p.id + " at local (" + core::to_text(x) + ", " + core::to_text(y) + ") m" +
            (o.terrain == Terrain::kGrid ? " = grid (" + core::to_text(e0.x() + x) + ", " + core::to_text(e0.y() + y) + ")" : std::string()) +
            ": " + (z.ok() ? "terrain " + core::to_text(*z) + " m reaches the flight height " + core::to_text(lowest_flight) + " m"
                           : z.status().message() + "; the block footprint must lie inside the grid (move the grid origin or shrink the area)"));
      }
      return;
    }
    p.x_in_m = Eigen::Vector3d(x, y, *z);
    p.has_estimate = true;
    p.reference_in_m = p.x_in_m;
    p.sigma_m = Eigen::Vector3d::Constant(o.control_sigma_m);
    sim.truth.points.push_back(p);
  };
  for (double x = xmin + 0.5 * o.tie_spacing_m; x < xmax; x += o.tie_spacing_m)
    for (double y = ymin + 0.5 * o.tie_spacing_m; y < ymax; y += o.tie_spacing_m)
      add_point(method::PointRole::kTie, x + 0.3 * o.tie_spacing_m * uni(rng), y + 0.3 * o.tie_spacing_m * uni(rng));
  const double ix0 = xmin + margin, ix1 = xmax - margin, iy0 = ymin + margin, iy1 = ymax - margin;
  // control: corners first, then along the edges / centre
  const double cx[] = {ix0, ix1, ix1, ix0, 0.5 * (ix0 + ix1), 0.5 * (ix0 + ix1), ix0, ix1};
  const double cy[] = {iy0, iy0, iy1, iy1, iy0, iy1, 0.5 * (iy0 + iy1), 0.5 * (iy0 + iy1)};
  for (int k = 0; k < o.num_control; ++k) {
    if (k < 8)
      add_point(method::PointRole::kControl, cx[k], cy[k]);
    else
      add_point(method::PointRole::kControl, ix0 + (ix1 - ix0) * 0.5 * (1 + uni(rng)), iy0 + (iy1 - iy0) * 0.5 * (1 + uni(rng)));
  }
  for (int k = 0; k < o.num_check; ++k)
    add_point(method::PointRole::kCheck, ix0 + (ix1 - ix0) * 0.5 * (1 + 0.9 * uni(rng)),
              iy0 + (iy1 - iy0) * 0.5 * (1 + 0.9 * uni(rng)));
  if (!terrain_error.ok()) return terrain_error;

  // Image measurements: exact projection + noise. The thesis' Brown model corrects the measurement
  // (ideal = measured - delta(measured), eq 4.2.1 with 4.3.1), so the measurement of an ideal image
  // point is the inverse: camera::distortion::Brown<>::project (Newton).
  const double sigma_mm = generic_camera && cam.info().pixels() ? o.image_sigma_px : o.image_sigma_px * o.pixel_mm;
  const camera::distortion::Brown<> brown;
  std::mt19937_64 match_rng(o.seed ^ 0x5851f42d4c957f2dULL);  // tie_measurement_rate draws (own stream)
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Candidate points per image from a horizontal grid of point buckets (thesis camera): a point is
  // measured only if its ideal image point lies inside the format, i.e. its ray is at most
  // theta_max = atan(|half format + principal point offset| / c) off the optical axis and at most
  // theta_max + tilt off the nadir, so its horizontal distance from X0 is at most
  // (Z0 - lowest point) tan(theta_max + tilt). The candidates of an image are visited in index order,
  // so the result is the same as testing every point (the tie_measurement_rate draws included);
  // without it a 5000-image block would project 10^9 point-image pairs. Generic camera models (their
  // own projection, possibly a fisheye) test every point.
  const std::size_t num_points = sim.truth.points.size();
  double z_low = std::numeric_limits<double>::infinity();
  for (const auto& q : sim.truth.points) z_low = std::min(z_low, q.x_in_m.z());
  const double cell = std::max(o.tie_spacing_m, 0.25 * fov_y * o.height_m);
  const int grid_nx = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell)));
  const int grid_ny = std::max(1, static_cast<int>(std::ceil((ymax - ymin) / cell)));
  auto cell_of = [&](double v, double v0, int n) { return std::clamp(static_cast<int>(std::floor((v - v0) / cell)), 0, n - 1); };
  std::vector<std::vector<int>> buckets;
  if (!generic_camera) {
    buckets.resize(static_cast<std::size_t>(grid_nx) * static_cast<std::size_t>(grid_ny));
    for (std::size_t p = 0; p < num_points; ++p) {
      const Eigen::Vector3d& x = sim.truth.points[p].x_in_m;
      buckets[static_cast<std::size_t>(cell_of(x.y(), ymin, grid_ny)) * static_cast<std::size_t>(grid_nx) +
              static_cast<std::size_t>(cell_of(x.x(), xmin, grid_nx))]
          .push_back(static_cast<int>(p));
    }
  }
  const double theta_max = std::atan(std::hypot(0.5 * o.width_mm + std::abs(o.io[1]), 0.5 * o.height_mm + std::abs(o.io[2])) / c);
  std::vector<int> candidates;
  for (std::size_t i = 0; i < sim.truth.images.size(); ++i) {
    const auto& im = sim.truth.images[i];
    const Eigen::Matrix3d R = detail::rot(im.w_m_from_c);
    candidates.clear();
    const double tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0));  // of the optical axis -R e_z from the nadir -e_z
    const double cone = theta_max + tilt;
    if (generic_camera || !(theta_max > 0) || !(cone < 1.5) || !std::isfinite(z_low)) {  // 1.5 rad: 86 deg
      candidates.resize(num_points);
      for (std::size_t p = 0; p < num_points; ++p) candidates[p] = static_cast<int>(p);
    } else {
      const double reach = std::max(0.0, im.x0_in_m.z() - z_low) * std::tan(cone) + 1.0;  // + 1 m of slack
      const int cx0 = cell_of(im.x0_in_m.x() - reach, xmin, grid_nx), cx1 = cell_of(im.x0_in_m.x() + reach, xmin, grid_nx);
      const int cy0 = cell_of(im.x0_in_m.y() - reach, ymin, grid_ny), cy1 = cell_of(im.x0_in_m.y() + reach, ymin, grid_ny);
      for (int gy = cy0; gy <= cy1; ++gy)
        for (int gx = cx0; gx <= cx1; ++gx) {
          const auto& b = buckets[static_cast<std::size_t>(gy) * static_cast<std::size_t>(grid_nx) + static_cast<std::size_t>(gx)];
          candidates.insert(candidates.end(), b.begin(), b.end());
        }
      std::sort(candidates.begin(), candidates.end());
    }
    for (const int pi : candidates) {
      const std::size_t p = static_cast<std::size_t>(pi);
      const Eigen::Vector3d n = R.transpose() * (sim.truth.points[p].x_in_m - im.x0_in_m);
      if (n.z() >= 0) continue;
      if (generic_camera) {  // the model's own projection (the measurement-correcting mm models: inverted)
        Eigen::Vector2d xy;
        if (!method::project_in_c(cam.model, cam.io.data(), n, &xy).ok()) continue;
        if (o.readout_s > 0) {  // the exact pose of the row's own time: fixed-point iteration on the row
          bool ok = true;
          const double rows = static_cast<double>(cam.height_px);
          for (int it = 0; it < 8 && ok; ++it) {
            const double row_fraction = (xy[1] - 0.5 * (rows - 1.0)) / rows;
            Eigen::Vector3d xr;
            Eigen::Matrix3d br;
            pose_at(strips[image_motion[i].first], image_motion[i].second + o.readout_s * row_fraction, xr, br);
            const Eigen::Matrix3d rr = br * c_from_b.transpose();  // R_c^m of the row
            const Eigen::Vector3d nr = rr.transpose() * (sim.truth.points[p].x_in_m - xr);
            ok = nr.z() < 0 && method::project_in_c(cam.model, cam.io.data(), nr, &xy).ok();
          }
          if (!ok) continue;
        }
        const bool inside = cam.info().pixels()
                                ? (cam.model == method::CameraModel::kBal
                                       ? std::abs(xy[0]) < 0.5 * cam.width_px - 2 && std::abs(xy[1]) < 0.5 * cam.height_px - 2
                                       : xy[0] > 2 && xy[0] < cam.width_px - 2 && xy[1] > 2 && xy[1] < cam.height_px - 2)
                                : std::abs(xy[0]) < 0.5 * cam.width_mm - 0.2 && std::abs(xy[1]) < 0.5 * cam.height_mm - 0.2;
        if (!inside) continue;
        if (o.tie_measurement_rate < 1 && sim.truth.points[p].role == method::PointRole::kTie &&
            !(unit(match_rng) < o.tie_measurement_rate))
          continue;
        method::ImageMeasurement m;
        m.image = static_cast<int>(i);
        m.point = static_cast<int>(p);
        m.xy = Eigen::Vector2d(xy[0], xy[1]);
        m.sigma = sigma_mm;
        sim.truth.measurements.push_back(m);
        continue;
      }
      const double ideal_reduced[2] = {-c * n.x() / n.z(), -c * n.y() / n.z()};
      if (std::abs(o.io[1] + ideal_reduced[0]) > 0.5 * o.width_mm - 0.2 ||
          std::abs(o.io[2] + ideal_reduced[1]) > 0.5 * o.height_mm - 0.2)
        continue;
      double measured_reduced[2];
      if (!brown.project(ideal_reduced, o.io.data() + 3, measured_reduced).ok()) continue;  // outside the fold
      if (o.tie_measurement_rate < 1 && sim.truth.points[p].role == method::PointRole::kTie &&
          !(unit(match_rng) < o.tie_measurement_rate))
        continue;  // not matched in this image
      const double mx = o.io[1] + measured_reduced[0], my = o.io[2] + measured_reduced[1];
      method::ImageMeasurement m;
      m.image = static_cast<int>(i);
      m.point = static_cast<int>(p);
      m.xy = Eigen::Vector2d(mx, my);
      m.sigma = sigma_mm;
      sim.truth.measurements.push_back(m);
    }
  }

  if (o.min_tie_rays > 1) {  // drop the tie points with too few rays, renumber the rest
    std::vector<int> rays(sim.truth.points.size(), 0), new_index(sim.truth.points.size(), -1);
    for (const auto& m : sim.truth.measurements) ++rays[static_cast<std::size_t>(m.point)];
    std::size_t kept = 0;
    for (std::size_t p = 0; p < sim.truth.points.size(); ++p) {
      if (sim.truth.points[p].role == method::PointRole::kTie && rays[p] < o.min_tie_rays) continue;
      new_index[p] = static_cast<int>(kept);
      if (kept != p) sim.truth.points[kept] = std::move(sim.truth.points[p]);
      ++kept;
    }
    sim.truth.points.resize(kept);
    std::size_t k = 0;
    for (const auto& m : sim.truth.measurements) {
      const int q = new_index[static_cast<std::size_t>(m.point)];
      if (q < 0) continue;
      sim.truth.measurements[k] = m;
      sim.truth.measurements[k].point = q;
      ++k;
    }
    sim.truth.measurements.resize(k);
  }

  // The observed block: noise on measurements and aerial observations, approximate EO from GNSS/IMU.
  sim.block.images = sim.truth.images;
  sim.block.points = sim.truth.points;
  sim.block.measurements = sim.truth.measurements;
  sim.block.aerial = sim.truth.aerial;
  for (auto& m : sim.block.measurements) m.xy += sigma_mm * Eigen::Vector2d(gauss(rng), gauss(rng));
  for (auto& p : sim.block.points) {
    if (p.role == method::PointRole::kTie) {
      p.has_estimate = false;
      p.x_in_m.setZero();
    } else {
      p.reference_in_m += o.control_sigma_m * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      p.x_in_m = p.reference_in_m;
      if (p.role == method::PointRole::kCheck) p.has_estimate = false;
    }
  }
  std::map<int, double> strip_t0;
  for (const auto& im : sim.block.images) {
    auto it = strip_t0.find(im.strip);
    if (it == strip_t0.end() || im.time_s < it->second) strip_t0[im.strip] = im.time_s;
  }
  for (auto& a : sim.block.aerial) {
    const auto& image = sim.block.images[static_cast<std::size_t>(a.image)];
    const bool biased = (o.gnss_bias_m.norm() > 0 || o.gnss_drift_mps.norm() > 0) &&
                        (o.gnss_bias_strips.empty() ||
                         std::find(o.gnss_bias_strips.begin(), o.gnss_bias_strips.end(),
                                   sim.block.images[static_cast<std::size_t>(a.image)].strip) != o.gnss_bias_strips.end());
    a.position_in_m += o.gnss_sigma_m.cwiseProduct(Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)));
    if (biased) a.position_in_m += o.gnss_bias_m + o.gnss_drift_mps * (image.time_s - strip_t0[image.strip]);
    for (const auto& seg : o.gnss_bias_segments)
      if (image.time_s >= seg.t_begin_s && image.time_s < seg.t_end_s) a.position_in_m += seg.bias_m;
    a.m_from_b = a.m_from_b * detail::rot(o.imu_attitude_sigma_rad * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)));
    a.velocity_in_m += o.velocity_sigma_mps * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    a.angular_rate_in_b += o.angular_rate_sigma_radps * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  }
  // approximate EO: direct georeferencing with the nominal mounting and no lever-arm knowledge
  for (const auto& a : sim.block.aerial) {
    auto& im = sim.block.images[static_cast<std::size_t>(a.image)];
    const Eigen::Matrix3d m_from_c = a.m_from_b * sys.nominal_c_from_b.transpose();
    im.w_m_from_c = lie::angle_axis_from_rotation<double>(m_from_c);
    im.x0_in_m = a.position_in_m;
  }
  return sim;
}

}  // namespace iso::simulation
