#pragma once
/// \file
/// A tiny SVG 1.1 writer for the report plots (no external library): a document of lines,
/// polylines, arrows, circles, rectangles and text, plus `PlotFrame` (a linear map from a data
/// rectangle to a pixel rectangle, data y up, SVG y down), "nice" tick values and axes with ticks,
/// grid and labels. Coordinates are written with 2 decimals (pixels); text is XML-escaped.
///
///   SvgDocument doc(640, 480);
///   PlotFrame f{60, 20, 560, 400, 0.0, 10.0, -1.0, 1.0};   // left, top, width, height, x/y ranges
///   draw_axes(doc, f, "time [s]", "residual [mm]");
///   doc.polyline({{f.px(0), f.py(0)}, {f.px(10), f.py(1)}}, Style{"#1f77b4", 1.5});
///   std::string svg = doc.str();

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "iso/report/detail/format.hpp"

namespace iso::report {

/// Stroke/fill of an element; empty `fill` = "none".
struct Style {
  std::string stroke = "black";
  double stroke_width = 1.0;
  std::string fill;
  double opacity = 1.0;
};

enum class TextAnchor { kStart, kMiddle, kEnd };

class SvgDocument {
 public:
  SvgDocument(double width_px, double height_px) : width_(width_px), height_(height_px) {}

  double width() const { return width_; }
  double height() const { return height_; }

  void line(double x1, double y1, double x2, double y2, const Style& s = {}) {
    body_ += "<line x1=\"" + n(x1) + "\" y1=\"" + n(y1) + "\" x2=\"" + n(x2) + "\" y2=\"" + n(y2) + "\"" + style(s) +
             "/>\n";
  }
  /// Non-finite points break the polyline into pieces.
  void polyline(const std::vector<Eigen::Vector2d>& pts, const Style& s = {}) {
    std::string cur;
    int count = 0;
    auto flush = [&] {
      if (count >= 2) body_ += "<polyline points=\"" + cur + "\"" + style(s) + "/>\n";
      cur.clear();
      count = 0;
    };
    for (const auto& p : pts) {
      if (!p.allFinite()) {
        flush();
        continue;
      }
      if (count > 0) cur += ' ';
      cur += n(p.x()) + "," + n(p.y());
      ++count;
    }
    flush();
  }
  void circle(double cx, double cy, double r, const Style& s = {}) {
    body_ += "<circle cx=\"" + n(cx) + "\" cy=\"" + n(cy) + "\" r=\"" + n(r) + "\"" + style(s) + "/>\n";
  }
  void rect(double x, double y, double w, double h, const Style& s = {}) {
    body_ += "<rect x=\"" + n(x) + "\" y=\"" + n(y) + "\" width=\"" + n(w) + "\" height=\"" + n(h) + "\"" + style(s) +
             "/>\n";
  }
  /// Closed polygon (filled with `s.fill`).
  void polygon(const std::vector<Eigen::Vector2d>& pts, const Style& s = {}) {
    std::string p;
    for (const auto& q : pts) p += (p.empty() ? "" : " ") + n(q.x()) + "," + n(q.y());
    body_ += "<polygon points=\"" + p + "\"" + style(s) + "/>\n";
  }
  /// Line from (x1, y1) to (x2, y2) with a filled triangular head of `head_px` at the end (the head
  /// shrinks with short arrows so it never overshoots the tip). Zero-length arrows draw nothing.
  void arrow(double x1, double y1, double x2, double y2, const Style& s = {}, double head_px = 6.0) {
    const Eigen::Vector2d a(x1, y1), b(x2, y2);
    const double len = (b - a).norm();
    if (!(len > 0) || !std::isfinite(len)) return;
    const Eigen::Vector2d u = (b - a) / len, nrm(-u.y(), u.x());
    const double h = std::min(head_px, 0.5 * len);
    const Eigen::Vector2d base = b - h * u;
    line(x1, y1, base.x(), base.y(), s);
    Style hs = s;
    hs.fill = s.stroke;
    hs.stroke_width = 0.5 * s.stroke_width;
    polygon({b, base + 0.45 * h * nrm, base - 0.45 * h * nrm}, hs);
  }
  void text(double x, double y, std::string_view t, double size_px = 12.0, TextAnchor anchor = TextAnchor::kStart,
            double rotate_deg = 0.0, std::string_view color = "black") {
    const char* a = anchor == TextAnchor::kStart ? "start" : anchor == TextAnchor::kMiddle ? "middle" : "end";
    body_ += "<text x=\"" + n(x) + "\" y=\"" + n(y) + "\" font-size=\"" + n(size_px) + "\" text-anchor=\"" + a +
             "\" fill=\"" + detail::xml_escape(color) + "\"";
    if (rotate_deg != 0.0) body_ += " transform=\"rotate(" + n(rotate_deg) + " " + n(x) + " " + n(y) + ")\"";
    body_ += ">" + detail::xml_escape(t) + "</text>\n";
  }
  void begin_group(std::string_view id) { body_ += "<g id=\"" + detail::xml_escape(id) + "\">\n"; ++open_groups_; }
  void end_group() {
    if (open_groups_ > 0) {
      body_ += "</g>\n";
      --open_groups_;
    }
  }

  /// The complete document (open groups are closed).
  std::string str() const {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + n(width_) + "\" height=\"" +
           n(height_) + "\" viewBox=\"0 0 " + n(width_) + " " + n(height_) + "\" font-family=\"sans-serif\">\n";
    out += "<rect x=\"0\" y=\"0\" width=\"" + n(width_) + "\" height=\"" + n(height_) + "\" fill=\"white\"/>\n";
    out += body_;
    for (int k = 0; k < open_groups_; ++k) out += "</g>\n";
    out += "</svg>\n";
    return out;
  }

 private:
  static std::string n(double v) { return detail::num(v, 2); }
  static std::string style(const Style& s) {
    std::string out = " stroke=\"" + (s.stroke.empty() ? std::string("none") : detail::xml_escape(s.stroke)) + "\"";
    if (!s.stroke.empty()) out += " stroke-width=\"" + n(s.stroke_width) + "\"";
    out += " fill=\"" + (s.fill.empty() ? std::string("none") : detail::xml_escape(s.fill)) + "\"";
    if (s.opacity < 1.0) out += " opacity=\"" + detail::num(s.opacity, 3) + "\"";
    return out;
  }
  double width_, height_;
  std::string body_;
  int open_groups_ = 0;
};

/// Pixel rectangle (left, top, width, height) showing the data range [x_min, x_max] x [y_min, y_max]:
///   px(x) = left + (x - x_min) / (x_max - x_min) width,  py(y) = top + (y_max - y) / (y_max - y_min) height.
/// Degenerate ranges are widened by `normalised()` (callers get a valid map).
struct PlotFrame {
  double left_px = 60, top_px = 40, width_px = 500, height_px = 400;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;

  double px(double x) const { return left_px + (x - x_min) / (x_max - x_min) * width_px; }
  double py(double y) const { return top_px + (y_max - y) / (y_max - y_min) * height_px; }
  /// Pixels per data unit along x.
  double x_scale() const { return width_px / (x_max - x_min); }
  double y_scale() const { return height_px / (y_max - y_min); }

  PlotFrame normalised() const {
    PlotFrame f = *this;
    auto fix = [](double& lo, double& hi) {
      if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0;
        hi = 1;
      }
      if (hi < lo) std::swap(lo, hi);
      if (!(hi - lo > 1e-12 * std::max(1.0, std::abs(lo)))) {
        const double d = std::max(1.0, std::abs(lo)) * 0.5;
        lo -= d;
        hi += d;
      }
    };
    fix(f.x_min, f.x_max);
    fix(f.y_min, f.y_max);
    return f;
  }
  /// Same pixel rectangle, data ranges enlarged about their centres so that 1 data unit has the same
  /// pixel length in x and y (maps and sensor plots).
  PlotFrame equal_aspect() const {
    PlotFrame f = normalised();
    const double s = std::min(f.x_scale(), f.y_scale());
    const double cx = 0.5 * (f.x_min + f.x_max), cy = 0.5 * (f.y_min + f.y_max);
    f.x_min = cx - 0.5 * f.width_px / s;
    f.x_max = cx + 0.5 * f.width_px / s;
    f.y_min = cy - 0.5 * f.height_px / s;
    f.y_max = cy + 0.5 * f.height_px / s;
    return f;
  }
};

/// "Nice" round number >= |x| of the form {1, 2, 5} x 10^k (used for ticks and scale arrows).
inline double nice_number(double x, bool round_up = true) {
  if (!(x > 0) || !std::isfinite(x)) return 1.0;
  const double e = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, e);
  double nf;
  if (round_up)
    nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  else
    nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  return nf * std::pow(10.0, e);
}

/// Tick values k * step within [lo, hi], step = nice_number((hi - lo) / target), about `target` ticks.
inline std::vector<double> nice_ticks(double lo, double hi, int target = 5) {
  std::vector<double> t;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || target < 1) return t;
  const double step = nice_number((hi - lo) / target, false);
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + 1e-9 * step && t.size() < 100; v += step) t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

/// Tick label with as many decimals as the step needs.
inline std::string tick_label(double v, double step) {
  const int d = step > 0 ? std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9))) : 0;
  return detail::num(v, std::min(d, 9));
}

/// Frame, grid, ticks and labels of a plot; optional title above the frame.
inline void draw_axes(SvgDocument& doc, const PlotFrame& f, std::string_view x_label, std::string_view y_label,
                      std::string_view title = {}) {
  const Style grid{"#dddddd", 0.5, {}, 1.0};
  const Style frame{"black", 1.0, {}, 1.0};
  const auto xt = nice_ticks(f.x_min, f.x_max, 6), yt = nice_ticks(f.y_min, f.y_max, 5);
  const double xs = xt.size() >= 2 ? xt[1] - xt[0] : 1.0, ys = yt.size() >= 2 ? yt[1] - yt[0] : 1.0;
  const double bottom = f.top_px + f.height_px, right = f.left_px + f.width_px;
  for (double v : xt) {
    const double x = f.px(v);
    doc.line(x, f.top_px, x, bottom, grid);
    doc.line(x, bottom, x, bottom + 5, frame);
    doc.text(x, bottom + 18, tick_label(v, xs), 11, TextAnchor::kMiddle);
  }
  for (double v : yt) {
    const double y = f.py(v);
    doc.line(f.left_px, y, right, y, grid);
    doc.line(f.left_px - 5, y, f.left_px, y, frame);
    doc.text(f.left_px - 8, y + 4, tick_label(v, ys), 11, TextAnchor::kEnd);
  }
  doc.rect(f.left_px, f.top_px, f.width_px, f.height_px, frame);
  if (!x_label.empty()) doc.text(f.left_px + 0.5 * f.width_px, bottom + 36, x_label, 12, TextAnchor::kMiddle);
  if (!y_label.empty()) {
    const double x = f.left_px - 46, y = f.top_px + 0.5 * f.height_px;
    doc.text(x, y, y_label, 12, TextAnchor::kMiddle, -90.0);
  }
  if (!title.empty()) doc.text(f.left_px + 0.5 * f.width_px, f.top_px - 10, title, 14, TextAnchor::kMiddle);
}

}  // namespace iso::report
