#pragma once
/// \file
/// Human-readable adjustment report of an `OrientationResult`, as plain text or Markdown (one
/// function, `TextFormat` chooses). Sections, in order (thesis §4.10-4.11, ch. 6-7 tables):
///  1. method and convergence: termination, iterations (successful), seconds, solver message;
///  2. global test: sigma0 (eq 4.10.8) and redundancy n, u, r = n - u;
///  3. residual RMS per observation type in its unit (image residuals converted by the group's unit:
///     mm groups also in micrometres and, when `pixel_mm` > 0, in pixels; px groups in pixels as
///     they are; attitude also in degrees), RMS of the normalised residuals, sum r_i;
///  4. check points: count, mean, RMS and max |d| in X, Y, Z (mm), as Tabs. 7.2-7.19;
///  5. estimated parameters (IO, lever-arm, boresight, dt, GNSS shifts) with a-posteriori sigmas,
///     displayed in the unit of the name's suffix (`_rad` in deg, `_s` in ms, `_m`, `_mm`); fixed
///     ones in one line (or in the table with `show_fixed_parameters`);
///  6. significant correlations |rho| in percent (as Tabs. 6.8, 7.7);
///  7. data-snooping rejections with w_i, image and point ids (eq 4.10.15);
///  8. GNSS/IMU quality and object-point precision: RMS / max aerial position residuals, mean /
///     poorest sigma X, Y, Z of tie and of control points, mean EO sigmas (as Tab. 7.10);
///  9. notes (data checks, exclusions).
/// Sections without data are omitted (e.g. no covariances -> no precision section).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/report/detail/format.hpp"
#include "iso/report/detail/table.hpp"
#include "iso/report/statistics.hpp"
#include "iso/report/write_file.hpp"
#include "iso/solve/options.hpp"

namespace iso::report {

enum class TextFormat { kPlain, kMarkdown };

struct TextReportOptions {
  TextFormat format = TextFormat::kPlain;
  std::string title;            ///< empty: "Orientation report: <method>"
  double pixel_mm = 0.0;        ///< pixel pitch (mm); > 0 adds the image residuals of mm cameras in pixels
  double min_abs_correlation = 0.0;  ///< additional filter on `result.correlations` (|rho| >= this)
  int max_rejections = 100;     ///< list at most this many rejections (the count is always given)
  bool show_fixed_parameters = false;  ///< false: fixed parameters in one line "fixed: name = value, ..."
};

/// "1.2345 ± 0.0012"-style strings for a parameter: value and sigma in the display unit of its
/// `ParameterEstimate::unit` (rad -> deg, s -> ms, m/s -> mm/s, the others as they are: m, mm, px,
/// 1/mm^k, "-" for dimensionless); never from the name. Decimals follow the sigma (2 significant
/// digits), scientific notation for |value| < 1e-3.
struct ParameterDisplay {
  std::string value, sigma, unit;
};

template <class Lazy = void>
ParameterDisplay display_parameter(const method::ParameterEstimate& p) {
  constexpr double kPi = 3.14159265358979323846;
  double f = 1.0;
  ParameterDisplay d;
  switch (p.unit) {
    case method::ParameterUnit::kRadian:
      f = 180.0 / kPi;
      d.unit = "deg";
      break;
    case method::ParameterUnit::kSecond:
      f = 1e3;
      d.unit = "ms";
      break;
    case method::ParameterUnit::kMetrePerSecond:
      f = 1e3;
      d.unit = "mm/s";
      break;
    default:
      d.unit = std::string(method::to_string(p.unit));
  }
  const double v = p.value * f, s = p.sigma * f;
  const bool sci = (v != 0.0 && std::abs(v) < 1e-3) || std::abs(v) >= 1e6;
  int decimals = 6;
  if (s > 0 && std::isfinite(s)) decimals = std::max(0, std::min(8, 1 - static_cast<int>(std::floor(std::log10(s)))));
  d.value = !std::isfinite(v) ? "nan" : sci ? detail::fmt("%.3e", v) : detail::fmt("%.*f", decimals, v);
  if (!p.free)
    d.sigma = "fixed";
  else if (!(s > 0) || !std::isfinite(s))
    d.sigma = "-";
  else
    d.sigma = sci ? detail::fmt("%.2e", s) : detail::fmt("%.*f", decimals, s);
  return d;
}

template <class Lazy = void>
const char* to_string(solve::Termination t) {
  switch (t) {
    case solve::Termination::kConvergence: return "converged";
    case solve::Termination::kNoConvergence: return "iteration limit (not converged)";
    case solve::Termination::kFailure: return "failure";
  }
  return "unknown";
}

namespace detail {
struct TextWriter {
  bool md;
  std::string out;
  void heading(const std::string& h, int level = 2) {
    if (md) {
      out += std::string(static_cast<std::size_t>(level), '#') + " " + h + "\n\n";
    } else {
      if (!out.empty() && out.back() == '\n' && (out.size() < 2 || out[out.size() - 2] != '\n')) out += "\n";
      out += h + "\n" + std::string(Table::width(h), level <= 1 ? '=' : '-') + "\n";
    }
  }
  void para(const std::string& s) { out += s + (md ? "\n\n" : "\n"); }
  void bullet(const std::string& s) { out += (md ? "- " : "  - ") + s + "\n"; }
  void end_list() { out += "\n"; }
  void table(const Table& t) {
    out += t.render(md);
    out += "\n";
  }
};
}  // namespace detail

/// The report as one string (UTF-8; Markdown tables with right-aligned numeric columns).
template <class Lazy = void>
std::string text_report(const method::OrientationResult& r, const TextReportOptions& o = {}) {
  using detail::fmt;
  using detail::Table;
  constexpr double kRadToDeg = 57.29577951308232;
  detail::TextWriter w{o.format == TextFormat::kMarkdown, {}};
  w.heading(o.title.empty() ? "Orientation report: " + r.method : o.title, 1);

  // 1-2. Convergence and global test.
  {
    const auto& s = r.summary;
    w.para(fmt("Solver: %s after %d iterations (%d successful), %.3f s%s", to_string(s.termination), s.iterations,
               s.successful_iterations, r.seconds > 0 ? r.seconds : s.seconds_total,
               s.message.empty() ? "" : (" - " + s.message).c_str()));
    if (!s.status.ok()) w.para("Solver status: " + s.status.message());
    w.para(fmt("sigma0 = %.4f (a-posteriori, unitless), redundancy r = n - u = %d - %d = %d", r.sigma0,
               r.num_observations, r.num_unknowns, r.redundancy));
  }

  // 3. Residuals per observation type.
  if (!r.groups.empty()) {
    w.heading("Residuals per observation type");
    Table t;
    t.header = {"type", "n", "RMS per component", "unit", "RMS(v/sigma)", "sum r_i"};
    for (const auto& g : r.groups) {
      std::string comps;
      for (Eigen::Index c = 0; c < g.rms.size(); ++c) comps += (c > 0 ? " / " : "") + fmt("%.4g", g.rms[c]);
      t.rows.push_back({(g.name.empty() ? std::string(method::to_string(g.type)) : g.name), core::to_text(g.count), comps, g.unit,
                        fmt("%.3f", g.rms_normalised), fmt("%.1f", g.redundancy_sum)});
    }
    w.table(t);
    for (const auto& g : r.groups) {
      if (g.type == method::ObservationType::kImagePoint && g.rms.size() >= 2) {
        std::string line;
        if (g.unit == "px") {  // a computer-vision camera: measured in pixels
          line = fmt("Image residuals RMS vx / vy = %.2f / %.2f px", g.rms[0], g.rms[1]);
        } else {
          line = fmt("Image residuals RMS vx / vy = %.2f / %.2f µm", 1e3 * g.rms[0], 1e3 * g.rms[1]);
          if (o.pixel_mm > 0) line += fmt(" = %.2f / %.2f px", g.rms[0] / o.pixel_mm, g.rms[1] / o.pixel_mm);
        }
        w.para(line);
      }
      if ((g.type == method::ObservationType::kAbsoluteAttitude || g.type == method::ObservationType::kRelativeAttitude ||
           g.type == method::ObservationType::kSpatioTemporalAttitude ||
           g.type == method::ObservationType::kRelativeSpatioTemporalAttitude) &&
          g.rms.size() >= 3)
        w.para(fmt("%s residuals RMS = %.4f / %.4f / %.4f deg", method::to_string(g.type), kRadToDeg * g.rms[0],
                   kRadToDeg * g.rms[1], kRadToDeg * g.rms[2]));
    }
  }

  // 4. Check points (Tabs. 7.2-7.19).
  w.heading("Check points");
  if (r.checkpoints.count == 0) {
    w.para("No check points evaluated.");
  } else {
    w.para(fmt("Differences intersected - surveyed at %d check points (mm):", r.checkpoints.count));
    Table t;
    t.header = {"Position residual", "X [mm]", "Y [mm]", "Z [mm]"};
    auto row = [&](const char* label, const Eigen::Vector3d& v) {
      t.rows.push_back({label, fmt("%.0f", 1e3 * v.x()), fmt("%.0f", 1e3 * v.y()), fmt("%.0f", 1e3 * v.z())});
    };
    row("Mean", r.checkpoints.mean_m);
    row("RMS", r.checkpoints.rms_m);
    row("Max |d|", r.checkpoints.max_abs_m);
    w.table(t);
  }

  // 5. Parameters.
  if (!r.parameters.empty()) {
    w.heading("Estimated parameters");
    Table t;
    t.header = {"parameter", "estimate", "sigma", "unit"};
    std::string fixed;
    for (const auto& p : r.parameters) {
      const auto d = display_parameter(p);
      if (!p.free && !o.show_fixed_parameters) {
        fixed += (fixed.empty() ? "" : ", ") + p.name + " = " + d.value + (d.unit == "-" ? "" : " " + d.unit);
        continue;
      }
      t.rows.push_back({p.name, d.value, d.sigma, d.unit});
    }
    if (!t.rows.empty()) w.table(t);
    if (!fixed.empty()) w.para("Fixed: " + fixed);
  }

  // 6. Correlations (Tabs. 6.8, 7.7).
  {
    std::vector<const method::Correlation*> shown;
    for (const auto& c : r.correlations)
      if (std::abs(c.rho) >= o.min_abs_correlation) shown.push_back(&c);
    if (!shown.empty()) {
      w.heading("Significant correlations");
      Table t;
      t.header = {"parameters", "correlation [%]"};
      for (const auto* c : shown) t.rows.push_back({c->a + " - " + c->b, fmt("%.0f", 100.0 * c->rho)});
      w.table(t);
    }
  }

  // 7. Data snooping.
  if (!r.rejected.empty()) {
    w.heading("Data snooping");
    w.para(fmt("%zu observations rejected (|w_i| above the critical value, eq 4.10.15):", r.rejected.size()));
    Table t;
    t.header = {"cycle", "type", "index", "image", "point", "component", "w_i"};
    int listed = 0;
    for (const auto& x : r.rejected) {
      if (listed++ >= o.max_rejections) break;
      t.rows.push_back({core::to_text(x.cycle), (x.group.empty() ? std::string(method::to_string(x.type)) : x.group), core::to_text(x.index),
                        x.image.empty() ? "-" : x.image, x.point.empty() ? "-" : x.point, core::to_text(x.component),
                        fmt("%.2f", x.w)});
    }
    w.table(t);
    if (static_cast<int>(r.rejected.size()) > o.max_rejections)
      w.para(fmt("(%zu more not listed)", r.rejected.size() - static_cast<std::size_t>(o.max_rejections)));
  }

  // 8. Tab. 7.10.
  {
    const VectorStats pos = position_residual_stats(r);
    const PrecisionSummary tie = point_precision_summary(r, method::PointRole::kTie);
    const PrecisionSummary gcp = point_precision_summary(r, method::PointRole::kControl);
    if (pos.count > 0 || tie.count > 0 || gcp.count > 0) {
      w.heading("GNSS/IMU data quality and object-point precision");
      Table t;
      t.header = {"Parameter", "X [m]", "Y [m]", "Z [m]"};
      auto row = [&](const std::string& label, const Eigen::Vector3d& v) {
        t.rows.push_back({label, fmt("%.3f", v.x()), fmt("%.3f", v.y()), fmt("%.3f", v.z())});
      };
      if (pos.count > 0) {
        row(fmt("RMS of aerial position residuals (n=%d)", pos.count), pos.rms);
        row("Maximum aerial position residuals", pos.max_abs);
      }
      if (tie.count > 0) {
        row(fmt("Mean precision on object points (n=%d)", tie.count), tie.mean_sigma_m);
        row("Poorest precision on object points", tie.max_sigma_m);
      }
      if (gcp.count > 0) {
        row(fmt("Mean precision on control points (n=%d)", gcp.count), gcp.mean_sigma_m);
        row("Poorest precision on control points", gcp.max_sigma_m);
      }
      w.table(t);
    }
    if (!r.eo_precision.empty()) {
      Eigen::Vector3d sx = Eigen::Vector3d::Zero(), sw = Eigen::Vector3d::Zero();
      int n = 0;
      for (const auto& e : r.eo_precision) {  // images with estimated EO and omega-phi-kappa defined
        if (!e.sigma_x0_m.allFinite() || !e.sigma_opk_rad.allFinite() || !(e.sigma_x0_m.maxCoeff() > 0)) continue;
        sx += e.sigma_x0_m;
        sw += e.sigma_opk_rad;
        ++n;
      }
      if (n > 0) {
        sx /= n;
        sw /= n;
        w.para(fmt("Mean EO precision over %d images: X0 / Y0 / Z0 %.3f / %.3f / %.3f m, omega / phi / kappa "
                   "%.4f / %.4f / %.4f deg", n, sx.x(), sx.y(), sx.z(), kRadToDeg * sw.x(), kRadToDeg * sw.y(),
                   kRadToDeg * sw.z()));
      }
    }
  }

  // 9. Notes.
  if (!r.notes.empty()) {
    w.heading("Notes");
    for (const auto& n : r.notes) w.bullet(n);
    w.end_list();
  }
  while (w.out.size() >= 2 && w.out[w.out.size() - 1] == '\n' && w.out[w.out.size() - 2] == '\n') w.out.pop_back();
  return w.out;
}

/// Writes `text_report(r, o)` to `path`. Errors: kIoError naming the path and the errno text.
template <class Lazy = void>
core::Status write_text_report(const method::OrientationResult& r, const std::string& path,
                                      const TextReportOptions& o = {}) {
  return write_file(path, text_report(r, o));
}

}  // namespace iso::report
