#pragma once
/// \file
/// `ElevationGrid`: a regular grid of terrain heights in the mapping frame (a DEM), bilinear
/// interpolation with its gradient. Nodes at (x0 + j dx, y0 + i dy), i = 0..rows-1 (row), j = 0..cols-1
/// (column), heights row-major h[i * cols + j] [m]. dy may be negative (north-up rasters whose first
/// row is the northern edge). NaN marks "no data". Reading DEM files is the io module's job.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::frames {

class ElevationGrid {
 public:
  /// Height and gradient at a point.
  struct Sample {
    double height = 0;  ///< [m]
    double dh_dx = 0;   ///< slope along x [-]
    double dh_dy = 0;   ///< slope along y [-]
  };

  /// Validated grid: cols, rows >= 2, finite dx > 0 and dy != 0, heights.size() == rows * cols,
  /// at least one finite height.
  static core::Result<ElevationGrid> create(double x0, double y0, double dx, double dy, int cols, int rows,
                                            std::vector<double> heights) {
    if (cols < 2 || rows < 2)
      return core::Status::invalid_argument("elevation grid: need at least 2 x 2 nodes, got " + core::to_text(cols) +
                                            " x " + core::to_text(rows));
    if (!std::isfinite(x0) || !std::isfinite(y0))
      return core::Status::invalid_argument("elevation grid: origin is not finite");
    if (!std::isfinite(dx) || !(dx > 0))
      return core::Status::invalid_argument("elevation grid: dx = " + core::to_text(dx) + " m (must be > 0)");
    if (!std::isfinite(dy) || dy == 0)
      return core::Status::invalid_argument("elevation grid: dy = " + core::to_text(dy) + " m (must be != 0)");
    if (heights.size() != static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows))
      return core::Status::invalid_argument("elevation grid: " + core::to_text(heights.size()) +
                                            " heights for " + core::to_text(cols) + " x " + core::to_text(rows) +
                                            " nodes");
    ElevationGrid g;
    g.x0_ = x0, g.y0_ = y0, g.dx_ = dx, g.dy_ = dy, g.cols_ = cols, g.rows_ = rows;
    g.min_ = std::numeric_limits<double>::infinity();
    g.max_ = -std::numeric_limits<double>::infinity();
    for (double h : heights)
      if (std::isfinite(h)) g.min_ = std::min(g.min_, h), g.max_ = std::max(g.max_, h);
    if (!std::isfinite(g.min_)) return core::Status::invalid_argument("elevation grid: no finite height");
    g.h_ = std::move(heights);
    return g;
  }

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  double x_min() const { return x0_; }
  double x_max() const { return x0_ + (cols_ - 1) * dx_; }
  double y_min() const { return std::min(y0_, y0_ + (rows_ - 1) * dy_); }
  double y_max() const { return std::max(y0_, y0_ + (rows_ - 1) * dy_); }
  double min_height() const { return min_; }  ///< lowest finite node height
  double max_height() const { return max_; }  ///< highest finite node height
  double node(int col, int row) const { return h_[static_cast<std::size_t>(row) * cols_ + col]; }

  bool contains(double x, double y) const {
    return x >= x_min() && x <= x_max() && y >= y_min() && y <= y_max();
  }

  /// Bilinear height and gradient at (x, y). out_of_domain outside the grid or in a cell with a
  /// no-data node.
  core::Result<Sample> sample(double x, double y) const {
    if (!std::isfinite(x) || !std::isfinite(y) || !contains(x, y))
      return core::Status::out_of_domain("elevation grid: point (" + core::to_text(x) + ", " + core::to_text(y) +
                                         ") outside the grid [" + core::to_text(x_min()) + ", " +
                                         core::to_text(x_max()) + "] x [" + core::to_text(y_min()) + ", " +
                                         core::to_text(y_max()) + "] m");
    const double u = (x - x0_) / dx_, v = (y - y0_) / dy_;
    const int j = std::clamp(static_cast<int>(std::floor(u)), 0, cols_ - 2);
    const int i = std::clamp(static_cast<int>(std::floor(v)), 0, rows_ - 2);
    const double fu = u - j, fv = v - i;
    const double h00 = node(j, i), h10 = node(j + 1, i), h01 = node(j, i + 1), h11 = node(j + 1, i + 1);
    if (!std::isfinite(h00) || !std::isfinite(h10) || !std::isfinite(h01) || !std::isfinite(h11))
      return core::Status::out_of_domain("elevation grid: no data around (" + core::to_text(x) + ", " +
                                         core::to_text(y) + ") (cell column " + core::to_text(j) + ", row " +
                                         core::to_text(i) + ")");
    Sample s;
    s.height = (1 - fu) * (1 - fv) * h00 + fu * (1 - fv) * h10 + (1 - fu) * fv * h01 + fu * fv * h11;
    s.dh_dx = ((1 - fv) * (h10 - h00) + fv * (h11 - h01)) / dx_;
    s.dh_dy = ((1 - fu) * (h01 - h00) + fu * (h11 - h10)) / dy_;
    return s;
  }

  /// Bilinear height only.
  core::Result<double> height_at(double x, double y) const {
    auto s = sample(x, y);
    if (!s.ok()) return s.status();
    return s->height;
  }

 private:
  ElevationGrid() = default;
  double x0_ = 0, y0_ = 0, dx_ = 1, dy_ = 1;
  int cols_ = 0, rows_ = 0;
  double min_ = 0, max_ = 0;
  std::vector<double> h_;
};

}  // namespace iso::frames
