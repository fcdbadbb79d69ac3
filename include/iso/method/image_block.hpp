#pragma once
/// \file
/// `ImageBlock`: the photogrammetric block (thesis §4.11, TopoBun's data): cameras with interior
/// orientation, images with exterior orientation, object points (tie, control, check), image
/// measurements, GNSS/IMU aerial observations per image, and the system calibration (lever-arm,
/// boresight, synchronisation delay). Run-time data in double; the models that adjust it are in
/// module observation, the methods that configure the adjustment in `orientation.hpp`.
///
/// Frames and units: mapping frame m (local Cartesian or projected with ellipsoidal heights, metres);
/// image coordinates in the camera model's image unit (`CameraIo::image_unit()`): mm in c' (x right,
/// y up, thesis convention) for the thesis model, pixels (column right, row down) for the
/// computer-vision models; EO = projection centre X0^m and
/// attitude w = angle-axis of R_c^m (m_from_c); lever-arm A^c (m), boresight R_b^c = exp(delta) M
/// (`SystemCalibration`); IMU attitude R_b^m; delay dt = t_exposure - t_mark (s).

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/frames/lever_arm.hpp"
#include "iso/method/camera_model.hpp"

namespace iso::method {

/// A camera of the block: any model of `camera_model.hpp` with its parameter values (`io`, in the
/// model's order and units: `param_name(k)`, `param_unit(k)`), a self-calibration mask and weighted
/// priors. Default: the thesis camera (kThesisBrown: c, x0, y0 [mm], K1 [mm^-2], K2 [mm^-4],
/// K3 [mm^-6], P1, P2 [mm^-1], eq 4.3.1), all zero and fixed; `CameraIo::of_model(m)` sizes the
/// vectors for another model. Image measurements of images of this camera are in the model's image
/// unit (`image_unit()`: mm for the thesis model, px for the computer-vision models and BAL).
struct CameraIo {
  /// Parameter names of the thesis model (kThesisBrown).
  static constexpr std::array<std::string_view, 8> kNames = detail::kThesisBrownNames;
  std::string id;
  CameraModel model = CameraModel::kThesisBrown;
  std::vector<double> io = std::vector<double>(8, 0.0);       ///< the model's parameters
  std::vector<bool> free = std::vector<bool>(8, false);       ///< self-calibration mask (all fixed by default)
  std::vector<double> prior_sigma = std::vector<double>(8, 0.0);  ///< > 0: weighted prior on that parameter; 0: none
  double width_mm = 0.0, height_mm = 0.0;  ///< sensor format (0: unknown), for checks and plots (mm models)
  int width_px = 0, height_px = 0;         ///< image size (0: unknown), for checks and plots (px models)
  /// Rolling shutter (the px models): the rows are exposed one after the other over `readout_s`
  /// (s, >= 0), the centre row (or, with `readout_from_first_row`, the first row) at the image's
  /// exposure time; `free_readout` estimates it (readout_s is then its start value). readout_s = 0
  /// and not free: a global shutter. See observation/rolling_shutter_image_point.hpp.
  double readout_s = 0.0;
  bool readout_from_first_row = false;
  bool free_readout = false;
  bool rolling_shutter() const { return readout_s > 0 || free_readout; }

  /// A camera of model m, every parameter 0 and fixed.
  static CameraIo of_model(CameraModel m, std::string id = {}) {
    CameraIo c;
    c.id = std::move(id);
    c.model = m;
    const auto n = static_cast<std::size_t>(camera_model_info(m).num_params);
    c.io.assign(n, 0.0);
    c.free.assign(n, false);
    c.prior_sigma.assign(n, 0.0);
    return c;
  }
  const CameraModelInfo& info() const { return camera_model_info(model); }
  int num_params() const { return info().num_params; }
  std::string_view param_name(int k) const { return info().param_names[k]; }
  ParameterUnit param_unit(int k) const { return info().param_units[k]; }
  std::string_view image_unit() const { return info().image_unit; }
  /// Index of a parameter name, or not_found naming the camera and listing the model's names.
  core::Result<int> index_of(std::string_view name) const {
    std::string valid;
    for (int k = 0; k < num_params(); ++k) {
      if (param_name(k) == name) return k;
      valid += (k ? ", " : "") + std::string(param_name(k));
    }
    return core::Status::not_found("camera '" + id + "' (model " + std::string(info().name) + "): no parameter '" +
                                   std::string(name) + "' (valid: " + valid + ")");
  }
  /// The principal point in the image unit: (x0, y0) mm of the mm models (thesis, Australis), (cx, cy) px of the
  /// computer-vision models, (0, 0) for BAL (pixels from the image centre).
  Eigen::Vector2d principal_point() const {
    if (is_photogrammetric(model)) return {io[1], io[2]};
    if (model == CameraModel::kBal || io.size() < 4) return Eigen::Vector2d::Zero();
    return {io[io.size() - 2], io[io.size() - 1]};
  }
  /// Frees exactly the named parameters (not_found on an unknown name; the mask is then unchanged).
  core::Status free_only(const std::vector<std::string>& names) {
    std::vector<bool> mask(io.size(), false);
    for (const auto& n : names) {
      auto k = index_of(n);
      if (!k.ok()) return k.status();
      mask[static_cast<std::size_t>(*k)] = true;
    }
    free = std::move(mask);
    return {};
  }
};

struct Image {
  std::string id;
  int camera = 0;
  double time_s = 0.0;   ///< registered time mark
  int strip = -1;        ///< flight line; -1 = none (no relative control, no per-strip bias)
  Eigen::Vector3d x0_in_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_m_from_c = Eigen::Vector3d::Zero();
  bool has_eo = false;   ///< approximate or known EO present
};

enum class PointRole { kTie, kControl, kCheck };

struct ObjectPoint {
  std::string id;
  PointRole role = PointRole::kTie;
  Eigen::Vector3d x_in_m = Eigen::Vector3d::Zero();          ///< estimate / approximate value
  bool has_estimate = false;
  Eigen::Vector3d reference_in_m = Eigen::Vector3d::Zero();  ///< surveyed coordinates (control, check)
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Constant(0.01);  ///< of the surveyed coordinates
};

struct ImageMeasurement {
  int image = 0;
  int point = 0;
  /// In the image unit of the image's camera model (mm for the thesis model, px for the others).
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double sigma = 0.003;  ///< same unit (thesis: 0.5-1.5 px)
};

/// Per-event choice of aerial control (thesis CR1 B2/C2: absolute positions on some events,
/// relative on the others, in one block). kFromConfig: `OrientationConfig::position` / `attitude`.
enum class EventControl { kFromConfig, kNone, kAbsolute, kRelative };

/// GNSS/IMU observations of one image event (one entry per navigation system for redundant IMUs).
struct AerialObservation {
  int image = 0;
  int set = 0;  ///< navigation system index >= 0 (redundant IMUs, Tab. 7.14; own boresight per set)
  EventControl position_control = EventControl::kFromConfig;  ///< how this event's position enters
  EventControl attitude_control = EventControl::kFromConfig;  ///< how this event's attitude enters
  bool has_position = false;
  Eigen::Vector3d position_in_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_position_m = Eigen::Vector3d::Constant(0.02);
  bool has_attitude = false;
  Eigen::Matrix3d m_from_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d sigma_attitude_rad = Eigen::Vector3d::Constant(1e-3);
  bool has_velocity = false;
  Eigen::Vector3d velocity_in_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_velocity_mps = Eigen::Vector3d::Constant(0.02);
  bool has_angular_rate = false;
  Eigen::Vector3d angular_rate_in_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_angular_rate_radps = Eigen::Vector3d::Constant(1e-3);
};

/// System calibration. The boresight is split into the nominal mounting M (exact; default the
/// library's one convention `frames::nadir_mounting()`: a nadir camera with image x forward,
/// c = (forward, left, up), b = (forward, right, down), M = diag(1, -1, -1); the other is
/// `frames::nominal_mounting(frames::Mounting::kNadirImageXRight)`) and the small misalignment delta
/// estimated by self-calibration (thesis Tab. 7.9 values are of this kind): R_b^c = exp([delta]x) M,
/// as `frames::camera_from_body`. Keeping delta small keeps the angle-axis block far from pi.
struct SystemCalibration {
  Eigen::Vector3d lever_arm_in_c = Eigen::Vector3d::Zero();  ///< A^c: projection centre -> antenna (m)
  Eigen::Matrix3d nominal_c_from_b = frames::nadir_mounting().matrix();
  Eigen::Vector3d boresight_delta = Eigen::Vector3d::Zero();  ///< angle-axis delta (rad), in c; navigation set 0
  double delay_s = 0.0;                                        ///< dt = t_exposure - t_mark (s)
  /// Boresight deltas of the further navigation systems (redundant IMUs, Tab. 7.14; thesis §7.4.3:
  /// every IMU needs its own boresight): element s - 1 belongs to `AerialObservation::set` == s >= 1,
  /// set 0's is `boresight_delta`. A set without an element uses `boresight_delta` (in `orient`: as
  /// its start value). The lever-arm A^c, the GNSS shifts/drifts and dt are common to all sets.
  std::vector<Eigen::Vector3d> boresight_delta_per_set;

  /// R_b^c = exp([delta]x) M of navigation set `set` uses this delta (rad).
  Eigen::Vector3d boresight_delta_of(int set) const {
    if (set <= 0) return boresight_delta;
    const auto k = static_cast<std::size_t>(set - 1);
    return k < boresight_delta_per_set.size() ? boresight_delta_per_set[k] : boresight_delta;
  }
  /// Sets the delta of navigation set `set` (>= 0); elements added for sets in between take
  /// `boresight_delta`.
  void set_boresight_delta(int set, const Eigen::Vector3d& delta) {
    if (set <= 0) {
      boresight_delta = delta;
      return;
    }
    const auto k = static_cast<std::size_t>(set - 1);
    if (boresight_delta_per_set.size() <= k) boresight_delta_per_set.resize(k + 1, boresight_delta);
    boresight_delta_per_set[k] = delta;
  }
};

struct ImageBlock {
  std::vector<CameraIo> cameras;
  std::vector<Image> images;
  std::vector<ObjectPoint> points;
  std::vector<ImageMeasurement> measurements;
  std::vector<AerialObservation> aerial;
  SystemCalibration system;

  /// Structural validity: indices in range, finite numbers, positive sigmas and principal distance.
  /// The message names the record (index and id) and the offending value.
  core::Status validate() const {
    auto bad = [](const std::string& what) { return core::Status::invalid_argument(what); };
    for (std::size_t k = 0; k < cameras.size(); ++k) {
      const CameraIo& c = cameras[k];
      const std::string where = "camera " + core::to_text(k) + " '" + c.id + "' (model " + std::string(c.info().name) + ")";
      const auto n = static_cast<std::size_t>(c.num_params());
      if (c.io.size() != n || c.free.size() != n || c.prior_sigma.size() != n)
        return bad(where + ": " + core::to_text(c.io.size()) + " parameter values, " + core::to_text(c.free.size()) +
                   " free flags and " + core::to_text(c.prior_sigma.size()) + " prior sigmas; the model has " +
                   core::to_text(n) + " parameters (use CameraIo::of_model)");
      if (is_photogrammetric(c.model) && !(c.io[0] > 0))
        return bad(where + ": principal distance c_mm = " + core::to_text(c.io[0]) + " must be > 0");
      for (std::size_t j = 0; j < n; ++j)
        if (!(c.prior_sigma[j] >= 0) || !std::isfinite(c.prior_sigma[j]) || !std::isfinite(c.io[j]))
          return bad(where + ": " + std::string(c.param_name(static_cast<int>(j))) + " value " + core::to_text(c.io[j]) +
                     " / prior sigma " + core::to_text(c.prior_sigma[j]) + " must be finite, the sigma >= 0");
      if (!is_photogrammetric(c.model) && c.model != CameraModel::kBal) {
        // fx, fy of the computer-vision models: the last four parameters are fx fy cx cy
        const double fx = c.io[n - 4], fy = c.io[n - 3];
        if (!(fx > 0) || !(fy > 0))
          return bad(where + ": focal lengths fx = " + core::to_text(fx) + ", fy = " + core::to_text(fy) + " px must be > 0");
      }
      if (c.model == CameraModel::kBal && !(c.io[0] > 0))
        return bad(where + ": focal length f = " + core::to_text(c.io[0]) + " px must be > 0");
    }
    for (std::size_t k = 0; k < images.size(); ++k) {
      const Image& im = images[k];
      if (im.camera < 0 || im.camera >= static_cast<int>(cameras.size()))
        return bad("image " + core::to_text(k) + " '" + im.id + "': camera index " + core::to_text(im.camera) +
                   " out of range [0, " + core::to_text(cameras.size()) + ")");
      if (!std::isfinite(im.time_s) || !im.x0_in_m.allFinite() || !im.w_m_from_c.allFinite())
        return bad("image " + core::to_text(k) + " '" + im.id + "': non-finite time or exterior orientation");
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
      const ObjectPoint& p = points[k];
      if (p.role != PointRole::kTie && (!p.reference_in_m.allFinite() || !(p.sigma_m.minCoeff() > 0)))
        return bad("point " + core::to_text(k) + " '" + p.id + "': control/check point needs finite reference "
                   "coordinates and sigmas > 0 (min sigma " + core::to_text(p.sigma_m.minCoeff()) + ")");
    }
    for (std::size_t k = 0; k < measurements.size(); ++k) {
      const ImageMeasurement& m = measurements[k];
      if (m.image < 0 || m.image >= static_cast<int>(images.size()) || m.point < 0 ||
          m.point >= static_cast<int>(points.size()))
        return bad("measurement " + core::to_text(k) + ": image " + core::to_text(m.image) + " / point " +
                   core::to_text(m.point) + " index out of range");
      if (!m.xy.allFinite() || !(m.sigma > 0))
        return bad("measurement " + core::to_text(k) + " (image '" + images[m.image].id + "', point '" +
                   points[m.point].id + "'): non-finite coordinates or sigma = " + core::to_text(m.sigma) + " " +
                   std::string(cameras[static_cast<std::size_t>(images[m.image].camera)].image_unit()));
    }
    for (std::size_t k = 0; k < system.boresight_delta_per_set.size(); ++k)
      if (!system.boresight_delta_per_set[k].allFinite())
        return bad("system.boresight_delta_per_set[" + core::to_text(k) + "] (navigation set " + core::to_text(k + 1) +
                   "): non-finite boresight delta");
    for (std::size_t k = 0; k < aerial.size(); ++k) {
      const AerialObservation& a = aerial[k];
      if (a.image < 0 || a.image >= static_cast<int>(images.size()))
        return bad("aerial observation " + core::to_text(k) + ": image index " + core::to_text(a.image) +
                   " out of range");
      if (a.set < 0)
        return bad("aerial observation " + core::to_text(k) + " (image '" + images[a.image].id +
                   "'): navigation set " + core::to_text(a.set) + " must be >= 0");
      if ((a.has_position && !(a.sigma_position_m.minCoeff() > 0)) ||
          (a.has_attitude && !(a.sigma_attitude_rad.minCoeff() > 0)) ||
          (a.has_velocity && !(a.sigma_velocity_mps.minCoeff() > 0)) ||
          (a.has_angular_rate && !(a.sigma_angular_rate_radps.minCoeff() > 0)))
        return bad("aerial observation " + core::to_text(k) + " (image '" + images[a.image].id +
                   "'): sigmas must be > 0");
      if (!a.position_in_m.allFinite() || !a.m_from_b.allFinite() || !a.velocity_in_m.allFinite() ||
          !a.angular_rate_in_b.allFinite())
        return bad("aerial observation " + core::to_text(k) + " (image '" + images[a.image].id + "'): non-finite value");
    }
    return {};
  }
};

}  // namespace iso::method
