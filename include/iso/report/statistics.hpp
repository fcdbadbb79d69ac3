#pragma once
/// \file
/// Summaries derived from an `OrientationResult` for the reports (thesis Tab. 7.10, Fig. 6.17,
/// Fig. 7.24, eq 7.5.1). All inputs are the aligned vectors of the result; entries with non-finite
/// values (observations that did not enter, rejected ones) are skipped.
///
/// Residual sign: v = model - observation (as `OrientationResult`). For GNSS antenna positions the
/// model is X0 + R_c^m A^c at the exposure, the observation the antenna at the time mark, so an
/// unmodelled delay dt = t_exposure - t_mark shows as v ~= V dt (V = antenna velocity).

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation_result.hpp"

namespace iso::report {

/// Mean and poorest (largest) a-posteriori sigma X, Y, Z (m) over the estimated points of one role
/// (as Tab. 7.10 "mean / poorest precision values on object points / control points").
struct PrecisionSummary {
  int count = 0;
  Eigen::Vector3d mean_sigma_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_sigma_m = Eigen::Vector3d::Zero();
};

/// Points with a finite, non-zero covariance in `r.point_precision` (aligned with `r.adjusted.points`) and
/// the given role. count = 0 when the result carries no point covariances.
template <class Lazy = void>
PrecisionSummary point_precision_summary(const method::OrientationResult& r, method::PointRole role) {
  PrecisionSummary s;
  const std::size_t n = std::min(r.point_precision.size(), r.adjusted.points.size());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < n; ++p) {
    if (r.adjusted.points[p].role != role) continue;
    const Eigen::Matrix3d& c = r.point_precision[p].covariance_m2;
    if (!c.allFinite() || c.isZero(0.0)) continue;
    const Eigen::Vector3d sg = r.point_precision[p].sigma_m();
    sum += sg;
    s.max_sigma_m = s.max_sigma_m.cwiseMax(sg);
    ++s.count;
  }
  if (s.count > 0) s.mean_sigma_m = sum / s.count;
  return s;
}

/// Count, mean, RMS and max |.| per axis of a set of 3-vectors (m).
struct VectorStats {
  int count = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d rms = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_abs = Eigen::Vector3d::Zero();
};

template <class Lazy = void>
VectorStats vector_stats(const std::vector<Eigen::Vector3d>& v) {
  VectorStats s;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (const auto& x : v) {
    if (!x.allFinite()) continue;
    sum += x;
    sum2 += x.cwiseProduct(x);
    s.max_abs = s.max_abs.cwiseMax(x.cwiseAbs());
    ++s.count;
  }
  if (s.count > 0) {
    s.mean = sum / s.count;
    s.rms = (sum2 / s.count).cwiseSqrt();
  }
  return s;
}

/// GNSS position residuals (Tab. 7.10 "RMS / maximum of aerial position residuals"), m.
template <class Lazy = void>
VectorStats position_residual_stats(const method::OrientationResult& r) {
  return vector_stats(r.position_residuals_m);
}

/// Image residuals over the measurements that entered, in one image unit (`unit`: "mm" for the
/// photogrammetric cameras, "px" for the computer-vision ones and BAL): RMS and max |.| of x, y.
/// Residuals of different units are never mixed: `image_residual_stats(r, unit)` takes the
/// measurements of the cameras whose image unit is `unit`; an empty `unit` takes the block's unit
/// when all its cameras share one, else "mm" (in a block that mixes units the px cameras' RMS is in
/// `OrientationResult::groups`, one image-point group per unit, or asked for with unit "px").
struct ImageResidualStats {
  int count = 0;
  std::string unit;  ///< image unit of `rms` and `max_abs`: "mm" or "px"
  Eigen::Vector2d rms = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_abs = Eigen::Vector2d::Zero();
};

template <class Lazy = void>
ImageResidualStats image_residual_stats(const method::OrientationResult& r, std::string_view unit = {}) {
  ImageResidualStats s;
  const auto& b = r.adjusted;
  if (unit.empty()) {
    bool mm = false, px = false;
    for (const auto& c : b.cameras) (c.info().pixels() ? px : mm) = true;
    unit = px && !mm ? "px" : "mm";
  }
  s.unit = std::string(unit);
  Eigen::Vector2d sum2 = Eigen::Vector2d::Zero();
  const std::size_t n = std::min(r.image_residuals.size(), b.measurements.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& v = r.image_residuals[k];
    if (!v.allFinite()) continue;
    const int im = b.measurements[k].image;
    if (im < 0 || static_cast<std::size_t>(im) >= b.images.size()) continue;
    const int cam = b.images[static_cast<std::size_t>(im)].camera;
    if (cam < 0 || static_cast<std::size_t>(cam) >= b.cameras.size() ||
        b.cameras[static_cast<std::size_t>(cam)].image_unit() != unit)
      continue;
    sum2 += v.cwiseProduct(v);
    s.max_abs = s.max_abs.cwiseMax(v.cwiseAbs());
    ++s.count;
  }
  if (s.count > 0) s.rms = (sum2 / s.count).cwiseSqrt();
  return s;
}

/// One image residual placed on the sensor: measured position (mm, c'), residual (mm), radial
/// distance from the principal point (x0, y0) of the camera and the radial / tangential components
/// (v_r = v . u, v_t = v . (-u_y, u_x), u = (xy - x0y0) / |xy - x0y0|). Lengths are in the image
/// unit of the camera (`CameraIo::image_unit()`): mm in c' for the thesis model, px about the
/// principal point (cx, cy) for the computer-vision models.
struct PlacedResidual {
  int measurement = -1;
  int image = -1;
  int camera = -1;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  double radial_distance = 0.0;
  double v_radial = 0.0;
  double v_tangential = 0.0;
};

/// The finite image residuals with their sensor positions; `image` >= 0 keeps one image,
/// `camera` >= 0 one camera. Indices out of range simply select nothing.
template <class Lazy = void>
std::vector<PlacedResidual> placed_image_residuals(const method::OrientationResult& r, int image = -1,
                                                          int camera = -1) {
  std::vector<PlacedResidual> out;
  const auto& b = r.adjusted;
  const std::size_t n = std::min(r.image_residuals.size(), b.measurements.size());
  for (std::size_t k = 0; k < n; ++k) {
    const auto& v = r.image_residuals[k];
    if (!v.allFinite()) continue;
    const auto& m = b.measurements[k];
    if (m.image < 0 || static_cast<std::size_t>(m.image) >= b.images.size()) continue;
    if (image >= 0 && m.image != image) continue;
    const int cam = b.images[static_cast<std::size_t>(m.image)].camera;
    if (camera >= 0 && cam != camera) continue;
    PlacedResidual p;
    p.measurement = static_cast<int>(k);
    p.image = m.image;
    p.camera = cam;
    p.xy = m.xy;
    p.v = v;
    Eigen::Vector2d pp = Eigen::Vector2d::Zero();
    if (cam >= 0 && static_cast<std::size_t>(cam) < b.cameras.size())
      pp = b.cameras[static_cast<std::size_t>(cam)].principal_point();
    const Eigen::Vector2d d = m.xy - pp;
    p.radial_distance = d.norm();
    if (p.radial_distance > 0) {
      const Eigen::Vector2d u = d / p.radial_distance;
      p.v_radial = v.dot(u);
      p.v_tangential = -v.x() * u.y() + v.y() * u.x();
    }
    out.push_back(p);
  }
  return out;
}

/// Least-squares straight line f(x) = a0 x + a1 (thesis eq 7.5.1), with the a-posteriori sigma of
/// the slope sigma_a0 = s / sqrt(sum (x - mean x)^2), s^2 = sum e^2 / (n - 2) (0 when n = 2).
struct LinearFit {
  double a0 = 0.0;  ///< slope, units of y per unit of x
  double a1 = 0.0;  ///< offset (value at x = 0)
  double sigma_a0 = 0.0;
  int count = 0;
};

/// Errors: fewer than 2 finite pairs, sizes differ, or all x equal (slope undefined).
template <class Lazy = void>
core::Result<LinearFit> fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    return core::Status::invalid_argument("fit_line: " + core::to_text(x.size()) + " x values but " +
                                          core::to_text(y.size()) + " y values");
  double sx = 0, sy = 0;
  int n = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::isfinite(x[k]) && std::isfinite(y[k])) {
      sx += x[k];
      sy += y[k];
      ++n;
    }
  if (n < 2) return core::Status::invalid_argument("fit_line: " + core::to_text(n) + " finite pairs, need >= 2");
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::isfinite(x[k]) && std::isfinite(y[k])) {
      sxx += (x[k] - mx) * (x[k] - mx);
      sxy += (x[k] - mx) * (y[k] - my);
    }
  if (!(sxx > 0)) return core::Status::invalid_argument("fit_line: all x values equal, slope undefined");
  LinearFit f;
  f.count = n;
  f.a0 = sxy / sxx;
  f.a1 = my - f.a0 * mx;
  if (n > 2) {
    double see = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (std::isfinite(x[k]) && std::isfinite(y[k])) {
        const double e = y[k] - (f.a0 * x[k] + f.a1);
        see += e * e;
      }
    f.sigma_a0 = std::sqrt(see / (n - 2) / sxx);
  }
  return f;
}

/// Delay seen in the GNSS position residuals (thesis §7.5.4, Fig. 7.24): v = V dt + e, solved over
/// all components of the events with a finite residual and an observed velocity:
///   dt = sum V.v / sum V.V,  sigma_dt = s / sqrt(sum V.V),  s^2 = sum |v - V dt|^2 / (3n - 1).
/// Meaningful when the adjustment did not estimate dt (e.g. indirect SO, method I of Tab. 7.18).
struct DelayFit {
  double delay_s = 0.0;
  double sigma_s = 0.0;
  int count = 0;  ///< events used
};

/// Errors: no event with both a finite position residual and a velocity, or zero velocities.
template <class Lazy = void>
core::Result<DelayFit> delay_from_position_residuals(const method::OrientationResult& r) {
  const auto& aerial = r.adjusted.aerial;
  const std::size_t n = std::min(aerial.size(), r.position_residuals_m.size());
  double svv = 0, svr = 0;
  int count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& v = r.position_residuals_m[k];
    if (!aerial[k].has_velocity || !v.allFinite() || !aerial[k].velocity_in_m.allFinite()) continue;
    svv += aerial[k].velocity_in_m.squaredNorm();
    svr += aerial[k].velocity_in_m.dot(v);
    ++count;
  }
  if (count == 0)
    return core::Status::invalid_argument("delay_from_position_residuals: no event with both a position residual "
                                          "and an observed velocity");
  if (!(svv > 0)) return core::Status::invalid_argument("delay_from_position_residuals: all velocities are zero");
  DelayFit f;
  f.count = count;
  f.delay_s = svr / svv;
  double see = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& v = r.position_residuals_m[k];
    if (!aerial[k].has_velocity || !v.allFinite() || !aerial[k].velocity_in_m.allFinite()) continue;
    see += (v - aerial[k].velocity_in_m * f.delay_s).squaredNorm();
  }
  if (3 * count > 1) f.sigma_s = std::sqrt(see / (3 * count - 1) / svv);
  return f;
}

}  // namespace iso::report
