#pragma once
/// \file
/// Planning maths of a nadir frame camera (thesis §2.8, §3.3): photo scale, GSD, footprint, base and
/// line spacing, trigger interval, motion blur, expected ground precision, error budgets, the
/// fixed-wing turning radius, and the two planning directions (bottom-up, top-down; §3.3.2).
/// SI units inside: metres, seconds, radians; overlaps are fractions in [0, 1) (the thesis' o / 100).

#include <cmath>
#include <string>

#include "iso/camera/sensor.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/frames/lever_arm.hpp"
#include "iso/planning/detail/format.hpp"

namespace iso::planning {

/// Standard gravity [m/s^2] used by the turning radius.
inline constexpr double kStandardGravity = 9.80665;

/// How the sensor is mounted relative to the flight direction: the library's one mounting
/// convention (`frames::Mounting`, R_b^c = `frames::nominal_mounting(mount)`), so a planned
/// exposure's attitude and a block's `SystemCalibration::nominal_c_from_b` agree:
/// - kNadirImageXRight ("standard", planning's default: the long side across track): image x
///   (columns, sensor width) across track to the right, image y (up) forward.
/// - kNadirImageXForward ("sideways" for planning, the block's and the simulator's default):
///   image x forward, image y to the left.
using CameraMount = frames::Mounting;

/// An ideal (distortion-free) frame camera for planning: principal distance c and square pixels of
/// size p, principal point at the sensor centre, and its triggering/exposure limits.
struct FrameCamera {
  double principal_distance = 0;      ///< c [m]
  double pixel_size = 0;              ///< p [m] (square)
  int width_px = 0;                   ///< columns (image x)
  int height_px = 0;                  ///< rows (image y)
  double min_trigger_interval = 0;    ///< shortest time between two exposures [s] (0: no limit)
  double exposure_time = 0;           ///< shutter time epsilon [s] (for blur; 0: unknown)
  CameraMount mount = CameraMount::kNadirImageXRight;

  /// From the camera module's sensor geometry (square pixels) and c [mm].
  static FrameCamera from_sensor(const camera::Sensor& s, double c_mm) {
    FrameCamera f;
    f.principal_distance = c_mm * 1e-3;
    f.pixel_size = s.pixel_width_mm_ * 1e-3;
    f.width_px = s.width_px_;
    f.height_px = s.height_px_;
    return f;
  }
  /// Sony NEX-5R + 16 mm of the thesis (§9 of the notes): c 16 mm, 4.78 um, 4912 x 3264 px.
  static FrameCamera sony_nex5r_16mm() {
    FrameCamera f;
    f.principal_distance = 0.016, f.pixel_size = 4.78e-6, f.width_px = 4912, f.height_px = 3264;
    f.min_trigger_interval = 1.0, f.exposure_time = 1.0 / 1000;
    return f;
  }

  double sensor_width() const { return width_px * pixel_size; }    ///< [m]
  double sensor_height() const { return height_px * pixel_size; }  ///< [m]
  /// Sensor extent across track / along track [m] for the mount.
  double sensor_across() const { return mount == CameraMount::kNadirImageXRight ? sensor_width() : sensor_height(); }
  double sensor_along() const { return mount == CameraMount::kNadirImageXRight ? sensor_height() : sensor_width(); }

  /// Valid: c > 0, p > 0, sizes > 0, interval and exposure >= 0 (all finite).
  core::Status check() const {
    using detail::num;
    if (!std::isfinite(principal_distance) || !(principal_distance > 0))
      return core::Status::invalid_argument("camera: principal distance = " + num(principal_distance) + " m (must be > 0)");
    if (!std::isfinite(pixel_size) || !(pixel_size > 0))
      return core::Status::invalid_argument("camera: pixel size = " + num(pixel_size) + " m (must be > 0)");
    if (width_px <= 0 || height_px <= 0)
      return core::Status::invalid_argument("camera: image size " + core::to_text(width_px) + " x " +
                                            core::to_text(height_px) + " px (must be > 0)");
    if (!std::isfinite(min_trigger_interval) || min_trigger_interval < 0)
      return core::Status::invalid_argument("camera: minimum trigger interval = " + num(min_trigger_interval) +
                                            " s (must be >= 0)");
    if (!std::isfinite(exposure_time) || exposure_time < 0)
      return core::Status::invalid_argument("camera: exposure time = " + num(exposure_time) + " s (must be >= 0)");
    return {};
  }
};

/// Photo scale s_p = c / h (eq 2.8.1), h the height above ground [m].
inline double photo_scale(double principal_distance, double height) { return principal_distance / height; }
/// GSD = p / s_p = p h / c [m] (eq 2.8.2).
inline double gsd(const FrameCamera& cam, double height) { return cam.pixel_size * height / cam.principal_distance; }
/// Height above ground giving a GSD: h = GSD c / p [m] (eq 2.8.2 inverted).
inline double height_for_gsd(const FrameCamera& cam, double gsd_m) { return gsd_m * cam.principal_distance / cam.pixel_size; }

/// Ground footprint of a nadir image on flat ground [m]: sensor size / s_p.
struct Footprint {
  double across = 0;  ///< across track [m]
  double along = 0;   ///< along track [m]
};
inline Footprint footprint(const FrameCamera& cam, double height) {
  return {cam.sensor_across() * height / cam.principal_distance, cam.sensor_along() * height / cam.principal_distance};
}

/// Spacing for an overlap (eq 3.3.1): d = (w / s_p)(100 - o)/100 = footprint (1 - overlap) [m].
inline double spacing_for_overlap(double footprint_length, double overlap) { return footprint_length * (1 - overlap); }
/// Overlap of two footprints of `footprint_length` a `spacing` apart: 1 - d / footprint (eq 3.3.1 inverted).
inline double overlap_for_spacing(double footprint_length, double spacing) { return 1 - spacing / footprint_length; }

/// Trigger interval dt = d / v (eq 3.3.2) [s], d the base [m], v the ground speed [m/s].
inline double trigger_interval(double base, double ground_speed) { return base / ground_speed; }

/// The interval against the camera's minimum; the message names both and the fixes.
inline core::Status check_trigger_interval(const FrameCamera& cam, double interval) {
  using detail::num;
  if (!(interval >= cam.min_trigger_interval))
    return core::Status::out_of_domain("trigger interval " + num(interval) + " s is below the camera's minimum " +
                                       num(cam.min_trigger_interval) +
                                       " s (fly higher, slower or with less forward overlap)");
  return {};
}

/// Blur from forward motion b = v eps c / (h p) [px] (eq 3.3.3).
inline double blur_from_speed_px(const FrameCamera& cam, double ground_speed, double height) {
  return ground_speed * cam.exposure_time * cam.principal_distance / (height * cam.pixel_size);
}
/// Blur from an angular rate b = c omega eps / p [px] (eq 3.3.4), omega [rad/s].
inline double blur_from_rate_px(const FrameCamera& cam, double angular_rate) {
  return cam.principal_distance * angular_rate * cam.exposure_time / cam.pixel_size;
}

/// Expected horizontal ground precision sigma_XY = sigma_x' / s_p [m] (eq 2.8.3); sigma_image [m].
inline double sigma_xy(const FrameCamera& cam, double sigma_image, double height) {
  return sigma_image * height / cam.principal_distance;
}
/// Expected depth precision of the normal stereo case sigma_Z = (sigma_x' / s_p)(h / b) [m] (eq 2.8.4).
inline double sigma_z(const FrameCamera& cam, double sigma_image, double height, double base) {
  return sigma_xy(cam, sigma_image, height) * height / base;
}

/// Ground displacement of the image centre from an attitude (roll or pitch) error [rad] at height h:
/// h tan(error) [m] (Fig. 2.22).
inline double ground_error_from_attitude(double height, double attitude_error) { return height * std::tan(attitude_error); }
/// Horizontal position error of a synchronisation error dt [s] at speed v: dt v [m] (Fig. 6.9).
inline double position_error_from_sync(double sync_error, double speed) { return sync_error * speed; }
/// Ground error of a synchronisation error through the angular rate omega [rad/s]: the attitude error
/// omega dt projected from height h, h tan(omega dt) [m] (Fig. 6.10).
inline double ground_error_from_sync_rate(double sync_error, double angular_rate, double height) {
  return ground_error_from_attitude(height, angular_rate * sync_error);
}

/// Turning radius of a coordinated turn r = v^2 / (g tan(bank)) [m], bank in (0, pi/2) [rad].
inline double turning_radius(double speed, double bank) { return speed * speed / (kStandardGravity * std::tan(bank)); }

/// Platform limits used by the planner.
struct Platform {
  bool fixed_wing = false;        ///< fixed wing: turns respect `turn_radius()`
  double speed = 10;              ///< planned ground speed [m/s]
  double min_speed = 0;           ///< [m/s]
  double max_speed = 1e9;         ///< [m/s]
  double min_height = 0;          ///< lowest allowed height above ground [m]
  double max_height = 1e9;        ///< highest allowed height above ground (legal limit) [m]
  double endurance = 1e9;         ///< usable flight time per mission, reserve deducted [s]
  double max_bank = core::deg_to_rad(30.0);  ///< [rad]
  double turn_radius() const { return fixed_wing ? turning_radius(speed, max_bank) : 0.0; }

  core::Status check() const {
    using detail::num;
    if (!std::isfinite(speed) || !(speed > 0)) return core::Status::invalid_argument("platform: speed = " + num(speed) + " m/s (must be > 0)");
    if (speed < min_speed || speed > max_speed)
      return core::Status::out_of_domain("platform: speed " + num(speed) + " m/s outside the platform's range [" +
                                         num(min_speed) + ", " + num(max_speed) + "] m/s");
    if (!(min_height >= 0) || !(max_height > min_height))
      return core::Status::invalid_argument("platform: height limits [" + num(min_height) + ", " + num(max_height) +
                                            "] m (need 0 <= min < max)");
    if (!(endurance > 0)) return core::Status::invalid_argument("platform: endurance = " + num(endurance) + " s (must be > 0)");
    if (fixed_wing && !(max_bank > 0 && max_bank < core::deg_to_rad(89.0)))
      return core::Status::invalid_argument("platform: maximum bank = " + num(core::rad_to_deg(max_bank)) +
                                            " deg (must be in (0, 89) deg)");
    return {};
  }
};

/// The photogrammetric parameters of one flight level (flat ground, nadir camera).
struct FlightParameters {
  double height = 0;          ///< above ground [m]
  double gsd = 0;             ///< [m]
  Footprint footprint;        ///< [m]
  double base = 0;            ///< distance between exposures along track [m]
  double line_spacing = 0;    ///< distance between flight lines [m]
  double forward_overlap = 0; ///< fraction
  double side_overlap = 0;    ///< fraction
  double trigger_interval = 0;///< base / speed [s]
  double blur_px = 0;         ///< forward-motion blur (eq 3.3.3) [px]
};

namespace detail {
inline core::Status check_overlap(const char* what, double o) {
  if (!std::isfinite(o) || o < 0 || o >= 1)
    return core::Status::invalid_argument(std::string(what) + " overlap = " + num(o) + " (must be in [0, 1))");
  return {};
}
inline core::Status check_height(const FrameCamera& cam, const Platform& pf, double h, double gsd_m) {
  if (h < pf.min_height || h > pf.max_height) {
    const bool low = h < pf.min_height;
    return core::Status::out_of_domain(
        "GSD " + num(gsd_m) + " m needs a height of " + num(h) + " m above ground, " + (low ? "below" : "above") +
        " the platform's " + (low ? "minimum " : "maximum ") + num(low ? pf.min_height : pf.max_height) +
        " m (reachable GSD range [" + num(planning::gsd(cam, pf.min_height)) + ", " +
        num(planning::gsd(cam, pf.max_height)) + "] m)");
  }
  return {};
}
inline FlightParameters finish(const FrameCamera& cam, const Platform& pf, FlightParameters p) {
  p.trigger_interval = trigger_interval(p.base, pf.speed);
  p.blur_px = blur_from_speed_px(cam, pf.speed, p.height);
  return p;
}
}  // namespace detail

/// Bottom-up (§3.3.2): from the GSD and the overlaps to height, base and line spacing. Errors: invalid
/// camera/platform/overlaps, a height outside the platform's limits (names the GSD, the height, the
/// limit and the reachable GSD range), a trigger interval below the camera's minimum.
inline core::Result<FlightParameters> bottom_up(const FrameCamera& cam, const Platform& pf, double gsd_m,
                                                double forward_overlap, double side_overlap) {
  if (core::Status s = cam.check(); !s.ok()) return s;
  if (core::Status s = pf.check(); !s.ok()) return s;
  if (!std::isfinite(gsd_m) || !(gsd_m > 0))
    return core::Status::invalid_argument("GSD = " + detail::num(gsd_m) + " m (must be > 0)");
  if (core::Status s = detail::check_overlap("forward", forward_overlap); !s.ok()) return s;
  if (core::Status s = detail::check_overlap("side", side_overlap); !s.ok()) return s;
  FlightParameters p;
  p.height = height_for_gsd(cam, gsd_m);
  if (core::Status s = detail::check_height(cam, pf, p.height, gsd_m); !s.ok()) return s;
  p.gsd = gsd_m;
  p.footprint = footprint(cam, p.height);
  p.forward_overlap = forward_overlap, p.side_overlap = side_overlap;
  p.base = spacing_for_overlap(p.footprint.along, forward_overlap);
  p.line_spacing = spacing_for_overlap(p.footprint.across, side_overlap);
  p = detail::finish(cam, pf, p);
  if (core::Status s = check_trigger_interval(cam, p.trigger_interval); !s.ok()) return s;
  return p;
}

/// Top-down (§3.3.2): from the height, the line spacing and the base to GSD and overlaps. Same errors;
/// an overlap <= 0 (gaps between lines or images) is an error naming the spacing and the footprint.
inline core::Result<FlightParameters> top_down(const FrameCamera& cam, const Platform& pf, double height,
                                               double line_spacing, double base) {
  using detail::num;
  if (core::Status s = cam.check(); !s.ok()) return s;
  if (core::Status s = pf.check(); !s.ok()) return s;
  if (!std::isfinite(height) || !(height > 0)) return core::Status::invalid_argument("height = " + num(height) + " m (must be > 0)");
  if (height < pf.min_height || height > pf.max_height)
    return core::Status::out_of_domain("height " + num(height) + " m outside the platform's limits [" +
                                       num(pf.min_height) + ", " + num(pf.max_height) + "] m");
  FlightParameters p;
  p.height = height;
  p.gsd = gsd(cam, height);
  p.footprint = footprint(cam, height);
  if (!(line_spacing > 0) || line_spacing >= p.footprint.across)
    return core::Status::out_of_domain("line spacing " + num(line_spacing) + " m must be in (0, " +
                                       num(p.footprint.across) + ") m, the across-track footprint");
  if (!(base > 0) || base >= p.footprint.along)
    return core::Status::out_of_domain("base " + num(base) + " m must be in (0, " + num(p.footprint.along) +
                                       ") m, the along-track footprint");
  p.line_spacing = line_spacing, p.base = base;
  p.side_overlap = overlap_for_spacing(p.footprint.across, line_spacing);
  p.forward_overlap = overlap_for_spacing(p.footprint.along, base);
  p = detail::finish(cam, pf, p);
  if (core::Status s = check_trigger_interval(cam, p.trigger_interval); !s.ok()) return s;
  return p;
}

}  // namespace iso::planning
