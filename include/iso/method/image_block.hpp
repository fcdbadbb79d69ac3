#pragma once
/// \file
/// `ImageBlock`: the photogrammetric block (thesis §4.11, TopoBun's data): cameras with interior
/// orientation, images with exterior orientation, object points (tie, control, check), image
/// measurements, GNSS/IMU aerial observations per image, and the system calibration (lever-arm,
/// boresight, synchronisation delay). Run-time data in double; the models that adjust it are in
/// module observation, the methods that configure the adjustment in `orientation.hpp`.
///
/// Frames and units: mapping frame m (local Cartesian or projected with ellipsoidal heights, metres);
/// image coordinates in c' (mm, x right, y up, thesis convention); EO = projection centre X0^m and
/// attitude w = angle-axis of R_c^m (m_from_c); lever-arm A^c (m), boresight R_b^c = exp(delta) M
/// (`SystemCalibration`); IMU attitude R_b^m; delay dt = t_exposure - t_mark (s).

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::method {

/// Thesis camera: c, x0, y0 [mm], K1 [mm^-2], K2 [mm^-4], K3 [mm^-6], P1, P2 [mm^-1] (eq 4.3.1).
struct CameraIo {
  static constexpr std::array<const char*, 8> kNames{"c_mm", "x0_mm", "y0_mm", "K1", "K2", "K3", "P1", "P2"};
  std::string id;
  std::array<double, 8> io{};
  std::array<bool, 8> free{};         ///< self-calibration mask (all fixed by default)
  std::array<double, 8> prior_sigma{};  ///< > 0: weighted prior on that parameter; 0: none
  double width_mm = 0.0, height_mm = 0.0;  ///< sensor format (0: unknown), for checks and plots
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
  Eigen::Vector2d xy_mm = Eigen::Vector2d::Zero();
  double sigma_mm = 0.003;  ///< thesis: 0.5-1.5 px
};

/// GNSS/IMU observations of one image event (one entry per navigation system for redundant IMUs).
struct AerialObservation {
  int image = 0;
  int set = 0;  ///< navigation system index >= 0 (redundant IMUs, Tab. 7.14; own boresight per set)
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

/// System calibration. The boresight is split into the nominal mounting M (exact, e.g. a nadir
/// camera with x forward: c = (forward, left, up), b = (forward, right, down), M = diag(1, -1, -1))
/// and the small misalignment delta estimated by self-calibration (thesis Tab. 7.9 values are of this
/// kind): R_b^c = exp([delta]x) M. Keeping delta small keeps the angle-axis block far from pi.
struct SystemCalibration {
  Eigen::Vector3d lever_arm_in_c = Eigen::Vector3d::Zero();  ///< A^c: projection centre -> antenna (m)
  Eigen::Matrix3d nominal_c_from_b = (Eigen::Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();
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
    for (std::size_t k = 0; k < cameras.size(); ++k)
      if (!(cameras[k].io[0] > 0))
        return bad("camera " + core::to_text(k) + " '" + cameras[k].id + "': principal distance c_mm = " +
                   core::to_text(cameras[k].io[0]) + " must be > 0");
    for (std::size_t k = 0; k < cameras.size(); ++k)
      for (std::size_t j = 0; j < 8; ++j)
        if (!(cameras[k].prior_sigma[j] >= 0) || !std::isfinite(cameras[k].prior_sigma[j]) ||
            !std::isfinite(cameras[k].io[j]))
          return bad("camera " + core::to_text(k) + " '" + cameras[k].id + "': " + CameraIo::kNames[j] +
                     " value " + core::to_text(cameras[k].io[j]) + " / prior sigma " +
                     core::to_text(cameras[k].prior_sigma[j]) + " must be finite, the sigma >= 0");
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
      if (!m.xy_mm.allFinite() || !(m.sigma_mm > 0))
        return bad("measurement " + core::to_text(k) + " (image '" + images[m.image].id + "', point '" +
                   points[m.point].id + "'): non-finite coordinates or sigma_mm = " + core::to_text(m.sigma_mm));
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
