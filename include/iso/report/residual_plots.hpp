#pragma once
/// \file
/// The report pictures as SVG strings (thesis Figs. 6.16, 6.17, 7.24 and the check-point maps of
/// ch. 7), drawn with `SvgDocument`:
/// - `image_residual_plot`: residual vectors on the sensor (c' frame, mm, x right, y up), one image
///   or all, arrows from the measured point towards model = measured + v, exaggerated by `scale`
///   (stated in the plot, with a scale arrow);
/// - `radial_residual_plot`: radial and tangential residual components against the radial
///   distance from the principal point, with the mean per distance bin (Fig. 6.17), in the image
///   unit of the cameras shown (mm cameras: residuals in µm against mm; px cameras: px against px);
///   cameras of different units are never drawn in one plot;
/// - `position_residual_plot`: GNSS antenna position residuals X, Y, Z (mm) along time, or against
///   the velocity component, with the straight line of eq 7.5.1 fitted per component (Fig. 7.24);
///   against velocity the slope a0 is the delay dt in s;
/// - `checkpoint_map_plot`: check-point differences (intersected - surveyed) in plan, planimetric
///   arrows and height differences as circles (red up, blue down, radius |dZ| at the arrow scale),
///   control points as triangles.
/// Layout: the plot frame is the document minus `margin_px` on every side (the position plot stacks
/// three panels in it); maps and sensor plots keep equal scales in x and y (`PlotFrame::equal_aspect`).
/// Residual sign: v = model - observation. Errors: an index out of range, or nothing to plot.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/report/detail/format.hpp"
#include "iso/report/statistics.hpp"
#include "iso/report/svg_plot.hpp"
#include "iso/report/write_file.hpp"

namespace iso::report {

struct PlotOptions {
  double width_px = 800.0;
  double height_px = 600.0;
  double margin_px = 70.0;  ///< frame = document inset by this on every side
  std::string title;        ///< empty: a default title naming what is shown
};

struct ImageResidualPlotOptions {
  PlotOptions plot;
  int image = -1;      ///< index in adjusted.images; -1: all images of `camera`
  int camera = 0;      ///< camera whose sensor frame is drawn (all images of it when image = -1)
  double scale = 0.0;  ///< vector exaggeration (sensor mm per residual mm); 0: automatic (nice number)
};

struct RadialPlotOptions {
  PlotOptions plot;
  int camera = -1;        ///< -1: all cameras (of one image unit, see `unit`)
  /// "mm" or "px": only the cameras of that image unit; empty: the unit of the selected cameras
  /// (an error when they mix mm and px cameras).
  std::string unit;
  int bins = 10;          ///< distance bins for the mean curve
  int max_markers = 20000;  ///< at most this many scatter markers (every k-th residual beyond)
};

enum class PositionAxis { kTime, kVelocity };

struct PositionPlotOptions {
  PlotOptions plot;
  PositionAxis axis = PositionAxis::kTime;  ///< kVelocity: x = velocity component (needs velocities)
};

struct CheckPointMapOptions {
  PlotOptions plot;
  double scale = 0.0;  ///< exaggeration of the differences (map m per residual m); 0: automatic
};

namespace detail {
template <class Lazy = void>
PlotFrame inset_frame(const PlotOptions& o) {
  PlotFrame f;
  f.left_px = o.margin_px;
  f.top_px = o.margin_px;
  f.width_px = std::max(1.0, o.width_px - 2 * o.margin_px);
  f.height_px = std::max(1.0, o.height_px - 2 * o.margin_px);
  return f;
}
template <class Lazy = void>
std::string length_label_mm(double mm) {
  if (mm >= 1.0) return fmt("%g mm", mm);
  return fmt("%g µm", 1e3 * mm);
}
template <class Lazy = void>
std::string scale_label(double s) { return fmt("vectors exaggerated %g x", s); }
}  // namespace detail

/// Residual vectors in sensor coordinates. Errors: image/camera index out of range, no finite residual.
template <class Lazy = void>
core::Result<std::string> image_residual_plot(const method::OrientationResult& r,
                                                     const ImageResidualPlotOptions& o = {}) {
  const auto& b = r.adjusted;
  if (o.image >= static_cast<int>(b.images.size()))
    return core::Status::invalid_argument("image_residual_plot: image index " + core::to_text(o.image) +
                                          " out of range [0, " + core::to_text(b.images.size()) + ")");
  int camera = o.camera;
  if (o.image >= 0) camera = b.images[static_cast<std::size_t>(o.image)].camera;
  if (camera < 0 || camera >= static_cast<int>(b.cameras.size()))
    return core::Status::invalid_argument("image_residual_plot: camera index " + core::to_text(camera) +
                                          " out of range [0, " + core::to_text(b.cameras.size()) + ")");
  const auto res = placed_image_residuals(r, o.image, camera);
  if (res.empty())
    return core::Status::invalid_argument("image_residual_plot: no finite image residuals for " +
                                          (o.image >= 0 ? "image '" + b.images[static_cast<std::size_t>(o.image)].id + "'"
                                                        : "camera " + core::to_text(camera)));
  const auto& cam = b.cameras[static_cast<std::size_t>(camera)];
  // px cameras (computer-vision models): columns right, rows down, drawn upright (y = -row)
  const bool px = cam.info().pixels();
  auto pos = [&](const Eigen::Vector2d& v) { return px ? Eigen::Vector2d(v.x(), -v.y()) : v; };
  PlotFrame f = detail::inset_frame(o.plot);
  if (px && cam.width_px > 0 && cam.height_px > 0) {
    f.x_min = 0;
    f.x_max = cam.width_px;
    f.y_min = -cam.height_px;
    f.y_max = 0;
    if (cam.model == method::CameraModel::kBal) {  // BAL: pixels from the centre, y up
      f.x_min = -0.5 * cam.width_px;
      f.x_max = 0.5 * cam.width_px;
      f.y_min = -0.5 * cam.height_px;
      f.y_max = 0.5 * cam.height_px;
    }
  } else if (!px && cam.width_mm > 0 && cam.height_mm > 0) {
    f.x_min = -0.5 * cam.width_mm;
    f.x_max = 0.5 * cam.width_mm;
    f.y_min = -0.5 * cam.height_mm;
    f.y_max = 0.5 * cam.height_mm;
  } else {
    f.x_min = f.y_min = 1e300;
    f.x_max = f.y_max = -1e300;
    for (const auto& p : res) {
      const Eigen::Vector2d q = pos(p.xy);
      f.x_min = std::min(f.x_min, q.x());
      f.x_max = std::max(f.x_max, q.x());
      f.y_min = std::min(f.y_min, q.y());
      f.y_max = std::max(f.y_max, q.y());
    }
  }
  f = f.equal_aspect();
  double sum2 = 0;
  for (const auto& p : res) sum2 += p.v.squaredNorm();
  const double rms_len = std::sqrt(sum2 / static_cast<double>(res.size()));
  double scale = o.scale;
  if (!(scale > 0)) scale = rms_len > 0 ? nice_number(0.04 * (f.x_max - f.x_min) / rms_len, false) : 1.0;

  SvgDocument doc(o.plot.width_px, o.plot.height_px);
  const std::string what = o.image >= 0 ? "image " + b.images[static_cast<std::size_t>(o.image)].id
                                        : "all images of camera " + (cam.id.empty() ? core::to_text(camera) : cam.id);
  draw_axes(doc, f, px ? "column [px]" : "x [mm]", px ? "-row [px]" : "y [mm]",
            o.plot.title.empty()
                ? (px ? detail::fmt("Image residuals, %s (n = %zu, RMS %.2f px)", what.c_str(), res.size(), rms_len)
                      : detail::fmt("Image residuals, %s (n = %zu, RMS %.2f µm)", what.c_str(), res.size(), 1e3 * rms_len))
                : o.plot.title);
  if (!px && cam.width_mm > 0 && cam.height_mm > 0)
    doc.rect(f.px(-0.5 * cam.width_mm), f.py(0.5 * cam.height_mm), cam.width_mm * f.x_scale(),
             cam.height_mm * f.y_scale(), Style{"#888888", 1.0, {}, 1.0});
  const Style vec{"#d62728", 1.0, {}, 1.0};
  doc.begin_group("residuals");
  for (const auto& p : res) {
    const Eigen::Vector2d q = pos(p.xy), e = pos(p.xy + scale * p.v);
    doc.arrow(f.px(q.x()), f.py(q.y()), f.px(e.x()), f.py(e.y()), vec, 4.0);
  }
  doc.end_group();
  // scale arrow under the frame
  const double len_mm = nice_number(std::max(rms_len, 1e-9) * 2.0, false);
  const double y = f.top_px + f.height_px + 52;
  doc.begin_group("scale");
  doc.arrow(f.left_px, y, f.left_px + len_mm * scale * f.x_scale(), y, vec, 6.0);
  doc.text(f.left_px + len_mm * scale * f.x_scale() + 8, y + 4,
           (px ? detail::fmt("%g px", len_mm) : detail::length_label_mm(len_mm)) + " (" + detail::scale_label(scale) + ")", 11);
  doc.end_group();
  return doc.str();
}

/// Radial / tangential components against the radial distance (Fig. 6.17). Errors: camera index out
/// of range, no finite residual.
template <class Lazy = void>
core::Result<std::string> radial_residual_plot(const method::OrientationResult& r,
                                                      const RadialPlotOptions& o = {}) {
  if (o.camera >= static_cast<int>(r.adjusted.cameras.size()))
    return core::Status::invalid_argument("radial_residual_plot: camera index " + core::to_text(o.camera) +
                                          " out of range [0, " + core::to_text(r.adjusted.cameras.size()) + ")");
  if (!o.unit.empty() && o.unit != "mm" && o.unit != "px")
    return core::Status::invalid_argument("radial_residual_plot: unit '" + o.unit + "' is not an image unit (mm or px)");
  const auto& cams = r.adjusted.cameras;
  auto unit_of = [&](const PlacedResidual& p) { return std::string(cams[static_cast<std::size_t>(p.camera)].image_unit()); };
  std::vector<PlacedResidual> res;
  std::string unit = o.unit;
  for (const auto& p : placed_image_residuals(r, -1, o.camera)) {
    if (p.camera < 0 || static_cast<std::size_t>(p.camera) >= cams.size()) continue;
    const std::string u = unit_of(p);
    if (!o.unit.empty() && u != o.unit) continue;
    if (unit.empty()) unit = u;
    if (u != unit)
      return core::Status::invalid_argument("radial_residual_plot: the cameras mix image units (" + unit + " and " + u +
                                            "): choose a camera or a unit (RadialPlotOptions::camera, unit)");
    res.push_back(p);
  }
  if (res.empty())
    return core::Status::invalid_argument("radial_residual_plot: no finite image residuals" +
                                          (o.unit.empty() ? std::string() : " of " + o.unit + " cameras"));
  // mm cameras: residuals in µm against the distance in mm; px cameras: px against px
  const bool mm = unit == "mm";
  const double vs = mm ? 1e3 : 1.0;
  double rmax = 0, vmax = 0;
  for (const auto& p : res) {
    rmax = std::max(rmax, p.radial_distance);
    vmax = std::max({vmax, std::abs(p.v_radial), std::abs(p.v_tangential)});
  }
  PlotFrame f = detail::inset_frame(o.plot);
  f.x_min = 0;
  f.x_max = nice_number(std::max(rmax, 1e-6));
  const double vm = nice_number(std::max(vs * vmax, 1e-6));
  f.y_min = -vm;
  f.y_max = vm;
  f = f.normalised();
  SvgDocument doc(o.plot.width_px, o.plot.height_px);
  draw_axes(doc, f, mm ? "radial distance [mm]" : "radial distance [px]", mm ? "residual [µm]" : "residual [px]",
            o.plot.title.empty() ? detail::fmt("Image residuals vs radial distance (n = %zu)", res.size()) : o.plot.title);
  const std::size_t stride =
      o.max_markers > 0 ? std::max<std::size_t>(1, (res.size() + static_cast<std::size_t>(o.max_markers) - 1) /
                                                       static_cast<std::size_t>(o.max_markers))
                        : 1;
  const Style rad{"#1f77b4", 0.5, "#1f77b4", 0.5}, tan{"#ff7f0e", 0.5, "#ff7f0e", 0.5};
  doc.begin_group("radial");
  for (std::size_t k = 0; k < res.size(); k += stride)
    doc.circle(f.px(res[k].radial_distance), f.py(vs * res[k].v_radial), 1.5, rad);
  doc.end_group();
  doc.begin_group("tangential");
  for (std::size_t k = 0; k < res.size(); k += stride)
    doc.circle(f.px(res[k].radial_distance), f.py(vs * res[k].v_tangential), 1.5, tan);
  doc.end_group();
  // mean per bin
  const int nb = std::max(1, o.bins);
  std::vector<double> sr(static_cast<std::size_t>(nb), 0), st(static_cast<std::size_t>(nb), 0);
  std::vector<int> cnt(static_cast<std::size_t>(nb), 0);
  for (const auto& p : res) {
    const int k = std::min(nb - 1, static_cast<int>(p.radial_distance / f.x_max * nb));
    sr[static_cast<std::size_t>(k)] += p.v_radial;
    st[static_cast<std::size_t>(k)] += p.v_tangential;
    ++cnt[static_cast<std::size_t>(k)];
  }
  std::vector<Eigen::Vector2d> lr, lt;
  for (int k = 0; k < nb; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double xc = f.px((k + 0.5) * f.x_max / nb);
    if (cnt[i] == 0) continue;  // empty bins are bridged
    lr.emplace_back(xc, f.py(vs * sr[i] / cnt[i]));
    lt.emplace_back(xc, f.py(vs * st[i] / cnt[i]));
  }
  doc.polyline(lr, Style{"#08306b", 2.0, {}, 1.0});
  doc.polyline(lt, Style{"#a63603", 2.0, {}, 1.0});
  const double ly = f.top_px + f.height_px + 52;
  doc.circle(f.left_px, ly - 4, 3, rad);
  doc.text(f.left_px + 8, ly, "radial component (line: mean per bin)", 11);
  doc.circle(f.left_px + 300, ly - 4, 3, tan);
  doc.text(f.left_px + 308, ly, "tangential component (line: mean per bin)", 11);
  return doc.str();
}

/// GNSS position residuals X, Y, Z (mm) per event, three panels, with the fitted line f = a0 x + a1
/// (eq 7.5.1) and its slope stated per panel. Errors: no finite position residual (with a velocity
/// for `kVelocity`).
template <class Lazy = void>
core::Result<std::string> position_residual_plot(const method::OrientationResult& r,
                                                        const PositionPlotOptions& o = {}) {
  const auto& b = r.adjusted;
  const bool by_v = o.axis == PositionAxis::kVelocity;
  const std::size_t n = std::min(b.aerial.size(), r.position_residuals_m.size());
  std::vector<std::size_t> used;
  double t0 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = b.aerial[k];
    if (!r.position_residuals_m[k].allFinite() || a.image < 0 || static_cast<std::size_t>(a.image) >= b.images.size())
      continue;
    if (by_v && (!a.has_velocity || !a.velocity_in_m.allFinite())) continue;
    used.push_back(k);
    t0 = std::min(t0, b.images[static_cast<std::size_t>(a.image)].time_s);
  }
  if (used.empty())
    return core::Status::invalid_argument(std::string("position_residual_plot: no finite GNSS position residuals") +
                                          (by_v ? " with observed velocities" : ""));
  SvgDocument doc(o.plot.width_px, o.plot.height_px);
  const PlotFrame all = detail::inset_frame(o.plot);
  const double gap = 50.0;
  const double ph = std::max(1.0, (all.height_px - 2 * gap) / 3.0);
  const char* names[3] = {"X", "Y", "Z"};
  std::string dt_text;
  if (auto d = delay_from_position_residuals(r); d.ok())
    dt_text = detail::fmt(", dt from v = V dt: %.2f ± %.2f ms", 1e3 * d->delay_s, 1e3 * d->sigma_s);
  doc.text(all.left_px + 0.5 * all.width_px, 24,
           o.plot.title.empty() ? detail::fmt("GNSS position residuals (n = %zu%s)", used.size(), dt_text.c_str())
                                : o.plot.title,
           14, TextAnchor::kMiddle);
  for (int c = 0; c < 3; ++c) {
    std::vector<double> xs, ys;
    for (std::size_t k : used) {
      const auto& a = b.aerial[k];
      xs.push_back(by_v ? a.velocity_in_m[c] : b.images[static_cast<std::size_t>(a.image)].time_s - t0);
      ys.push_back(1e3 * r.position_residuals_m[k][c]);
    }
    PlotFrame f = all;
    f.top_px = all.top_px + c * (ph + gap);
    f.height_px = ph;
    f.x_min = *std::min_element(xs.begin(), xs.end());
    f.x_max = *std::max_element(xs.begin(), xs.end());
    double ya = 0;
    for (double y : ys) ya = std::max(ya, std::abs(y));
    f.y_max = nice_number(std::max(ya, 1e-3));
    f.y_min = -f.y_max;
    f = f.normalised();
    auto fit = fit_line(xs, ys);
    std::string label = std::string(names[c]) + " residual [mm]";
    std::string title;
    if (fit.ok())
      title = by_v ? detail::fmt("%s: a0 = %.2f ± %.2f ms (slope = dt)", names[c], fit->a0, fit->sigma_a0)
                   : detail::fmt("%s: trend a0 = %.3f ± %.3f mm/s, offset a1 = %.1f mm", names[c], fit->a0,
                                 fit->sigma_a0, fit->a1);
    draw_axes(doc, f, c == 2 ? (by_v ? "velocity component [m/s]" : "time since first event [s]") : "", label, title);
    doc.begin_group(std::string("residuals_") + names[c]);
    for (std::size_t k = 0; k < xs.size(); ++k) doc.circle(f.px(xs[k]), f.py(ys[k]), 2.0, Style{"#1f77b4", 0.5, "#1f77b4", 0.8});
    doc.end_group();
    if (fit.ok())
      doc.polyline({{f.px(f.x_min), f.py(fit->a0 * f.x_min + fit->a1)}, {f.px(f.x_max), f.py(fit->a0 * f.x_max + fit->a1)}},
                   Style{"#d62728", 1.5, {}, 1.0});
  }
  return doc.str();
}

/// Check-point difference map in plan (mapping frame X east, Y north). Errors: no check-point
/// residuals in the result.
template <class Lazy = void>
core::Result<std::string> checkpoint_map_plot(const method::OrientationResult& r,
                                                     const CheckPointMapOptions& o = {}) {
  const auto& pts = r.adjusted.points;
  std::vector<const method::CheckPointResidual*> cps;
  for (const auto& c : r.checkpoint_residuals)
    if (c.point >= 0 && static_cast<std::size_t>(c.point) < pts.size() && c.d_m.allFinite()) cps.push_back(&c);
  if (cps.empty()) return core::Status::invalid_argument("checkpoint_map_plot: no check-point residuals in the result");
  PlotFrame f = detail::inset_frame(o.plot);
  f.x_min = f.y_min = 1e300;
  f.x_max = f.y_max = -1e300;
  auto extend = [&](const Eigen::Vector3d& x) {
    f.x_min = std::min(f.x_min, x.x());
    f.x_max = std::max(f.x_max, x.x());
    f.y_min = std::min(f.y_min, x.y());
    f.y_max = std::max(f.y_max, x.y());
  };
  for (const auto* c : cps) extend(pts[static_cast<std::size_t>(c->point)].reference_in_m);
  for (const auto& p : pts)
    if (p.role == method::PointRole::kControl && p.reference_in_m.allFinite()) extend(p.reference_in_m);
  const double pad = 0.08 * std::max({f.x_max - f.x_min, f.y_max - f.y_min, 1.0});
  f.x_min -= pad;
  f.x_max += pad;
  f.y_min -= pad;
  f.y_max += pad;
  f = f.equal_aspect();
  double dmax = 0;
  for (const auto* c : cps) dmax = std::max({dmax, c->d_m.head<2>().norm(), std::abs(c->d_m.z())});
  double scale = o.scale;
  if (!(scale > 0)) scale = dmax > 0 ? nice_number(0.08 * (f.x_max - f.x_min) / dmax, false) : 1.0;

  SvgDocument doc(o.plot.width_px, o.plot.height_px);
  draw_axes(doc, f, "X [m]", "Y [m]",
            o.plot.title.empty() ? detail::fmt("Check-point differences (n = %zu; RMS X/Y/Z %.0f/%.0f/%.0f mm)", cps.size(),
                                               1e3 * r.checkpoints.rms_m.x(), 1e3 * r.checkpoints.rms_m.y(),
                                               1e3 * r.checkpoints.rms_m.z())
                                 : o.plot.title);
  doc.begin_group("control");
  for (const auto& p : pts) {
    if (p.role != method::PointRole::kControl || !p.reference_in_m.allFinite()) continue;
    const double x = f.px(p.reference_in_m.x()), y = f.py(p.reference_in_m.y());
    doc.polygon({{x, y - 6}, {x - 5, y + 4}, {x + 5, y + 4}}, Style{"black", 1.0, "#2ca02c", 1.0});
  }
  doc.end_group();
  doc.begin_group("height");
  for (const auto* c : cps) {
    const auto& x = pts[static_cast<std::size_t>(c->point)].reference_in_m;
    const double rad = std::abs(c->d_m.z()) * scale * f.x_scale();
    const std::string col = c->d_m.z() >= 0 ? "#d62728" : "#1f77b4";
    doc.circle(f.px(x.x()), f.py(x.y()), std::max(rad, 1.0), Style{col, 1.0, col, 0.35});
  }
  doc.end_group();
  doc.begin_group("planimetric");
  for (const auto* c : cps) {
    const auto& x = pts[static_cast<std::size_t>(c->point)].reference_in_m;
    doc.arrow(f.px(x.x()), f.py(x.y()), f.px(x.x() + scale * c->d_m.x()), f.py(x.y() + scale * c->d_m.y()),
              Style{"black", 1.2, {}, 1.0}, 6.0);
    doc.text(f.px(x.x()) + 4, f.py(x.y()) - 4, pts[static_cast<std::size_t>(c->point)].id, 9);
  }
  doc.end_group();
  const double len_m = nice_number(std::max(dmax, 1e-6), false);
  const double y = f.top_px + f.height_px + 52;
  doc.begin_group("scale");
  doc.arrow(f.left_px, y, f.left_px + len_m * scale * f.x_scale(), y, Style{"black", 1.2, {}, 1.0}, 6.0);
  doc.text(f.left_px + len_m * scale * f.x_scale() + 8, y + 4,
           detail::length_label_mm(1e3 * len_m) + " (" + detail::scale_label(scale) +
               "; circles: |dZ| at the same scale, red up, blue down; triangles: control points)",
           11);
  doc.end_group();
  return doc.str();
}

/// Writes the standard set into `directory` (which must exist): image_residuals.svg,
/// radial_residuals.svg (radial_residuals_mm.svg and radial_residuals_px.svg when the block mixes
/// mm and px cameras), position_residuals.svg (and position_residuals_velocity.svg when
/// velocities were observed), checkpoints.svg; plots without data are skipped. Returns the paths
/// written. Errors: kIoError from the first file that cannot be written.
template <class Lazy = void>
core::Result<std::vector<std::string>> write_residual_plots(const method::OrientationResult& r,
                                                                   const std::string& directory,
                                                                   const PlotOptions& plot = {}) {
  std::vector<std::string> written;
  const std::string dir = directory.empty() ? std::string(".") : directory;
  auto put = [&](const char* name, const core::Result<std::string>& svg) -> core::Status {
    if (!svg.ok()) return {};
    const std::string path = dir + "/" + name;
    if (core::Status s = write_file(path, *svg); !s.ok()) return s;
    written.push_back(path);
    return {};
  };
  ImageResidualPlotOptions io;
  io.plot = plot;
  RadialPlotOptions ro;
  ro.plot = plot;
  PositionPlotOptions po;
  po.plot = plot;
  PositionPlotOptions pv = po;
  pv.axis = PositionAxis::kVelocity;
  CheckPointMapOptions co;
  co.plot = plot;
  if (auto s = put("image_residuals.svg", image_residual_plot(r, io)); !s.ok()) return s;
  bool mm_cams = false, px_cams = false;
  for (const auto& c : r.adjusted.cameras) (c.info().pixels() ? px_cams : mm_cams) = true;
  if (mm_cams && px_cams) {  // one radial plot per image unit
    ro.unit = "mm";
    if (auto s = put("radial_residuals_mm.svg", radial_residual_plot(r, ro)); !s.ok()) return s;
    ro.unit = "px";
    if (auto s = put("radial_residuals_px.svg", radial_residual_plot(r, ro)); !s.ok()) return s;
  } else if (auto s = put("radial_residuals.svg", radial_residual_plot(r, ro)); !s.ok()) {
    return s;
  }
  if (auto s = put("position_residuals.svg", position_residual_plot(r, po)); !s.ok()) return s;
  if (auto s = put("position_residuals_velocity.svg", position_residual_plot(r, pv)); !s.ok()) return s;
  if (auto s = put("checkpoints.svg", checkpoint_map_plot(r, co)); !s.ok()) return s;
  return written;
}

}  // namespace iso::report
