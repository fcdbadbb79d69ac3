#pragma once
/// \file
/// `Sensor`: the sensor geometry and the conversion between image millimetres (frame c': x right,
/// y up, origin at the sensor centre = principal-point reference) and pixels (column right, row down).
///
/// Pixel-centre convention (documented choice, `PixelConvention`):
/// - kIntegerCentres (default; OpenCV, BAL-style): pixel (i, j) has its centre at integer
///   coordinates; the top-left pixel's centre is (0, 0), the image spans [-0.5, W - 0.5] x
///   [-0.5, H - 0.5], the sensor centre is at ((W - 1) / 2, (H - 1) / 2).
/// - kHalfIntegerCentres (COLMAP, many photogrammetric packages): the top-left pixel's corner is
///   (0, 0), its centre (0.5, 0.5), the sensor centre is at (W / 2, H / 2).
/// Conversion (y flips between photogrammetric y up and pixel rows down):
///   col = x / pixel_width + col_c,   row = -y / pixel_height + row_c,
///   x = (col - col_c) pixel_width,   y = -(row - row_c) pixel_height.
/// As a stage: mm (2) -> px (2), no parameters (the geometry is configuration, not estimated).

#include <array>
#include <string_view>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"

namespace iso::camera {

enum class PixelConvention { kIntegerCentres, kHalfIntegerCentres };

struct Sensor {
  static constexpr std::string_view kName = "sensor";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 0;
  static constexpr std::array<std::string_view, 0> kParamNames{};
  static constexpr Direction kDirection = Direction::kExact;

  int width_px_ = 0;
  int height_px_ = 0;
  double pixel_width_mm_ = 0;
  double pixel_height_mm_ = 0;
  PixelConvention convention_ = PixelConvention::kIntegerCentres;

  /// A sensor of width x height pixels of size pixel_mm (square pixels).
  static Sensor square(int width_px, int height_px, double pixel_mm,
                       PixelConvention convention = PixelConvention::kIntegerCentres) {
    return Sensor{width_px, height_px, pixel_mm, pixel_mm, convention};
  }

  /// Valid: positive sizes.
  core::Status check() const {
    if (width_px_ <= 0 || height_px_ <= 0)
      return detail::domain_error("sensor", "image size width * height [px]", double(width_px_) * height_px_, "> 0");
    if (!(pixel_width_mm_ > 0) || !(pixel_height_mm_ > 0))
      return detail::domain_error("sensor", "pixel size [mm]", pixel_width_mm_ > 0 ? pixel_height_mm_ : pixel_width_mm_, "> 0");
    return {};
  }

  double width_mm() const { return width_px_ * pixel_width_mm_; }
  double height_mm() const { return height_px_ * pixel_height_mm_; }
  /// Pixel coordinates of the sensor centre.
  double centre_col() const { return convention_ == PixelConvention::kIntegerCentres ? 0.5 * (width_px_ - 1) : 0.5 * width_px_; }
  double centre_row() const { return convention_ == PixelConvention::kIntegerCentres ? 0.5 * (height_px_ - 1) : 0.5 * height_px_; }
  /// Pixel coordinates of the outer image corners (top-left, top-right, bottom-left, bottom-right).
  std::array<std::array<double, 2>, 4> corners_px() const {
    const double lo = convention_ == PixelConvention::kIntegerCentres ? -0.5 : 0.0;
    return {{{lo, lo}, {lo + width_px_, lo}, {lo, lo + height_px_}, {lo + width_px_, lo + height_px_}}};
  }
  /// True when a pixel position lies on the sensor (closed outer boundary).
  template <class T>
  bool contains(const T* px) const {
    const auto c = corners_px();
    const double u = double(core::value_of(px[0])), v = double(core::value_of(px[1]));
    return u >= c[0][0] && u <= c[3][0] && v >= c[0][1] && v <= c[3][1];
  }

  /// image mm (2) -> pixels (2). d_px_d_mm = diag(1 / pixel_width, -1 / pixel_height).
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  core::Status project(const T* mm, const T* /*params*/, T* px, JIn d_px_d_mm = {}, JPar = {}) const {
    using R = core::RealOf<T>;
    const R sx = R(1.0 / pixel_width_mm_), sy = R(1.0 / pixel_height_mm_);
    px[0] = mm[0] * sx + R(centre_col());
    px[1] = -mm[1] * sy + R(centre_row());
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_px_d_mm != nullptr) {
        d_px_d_mm[0] = T(sx); d_px_d_mm[1] = T(0); d_px_d_mm[2] = T(0); d_px_d_mm[3] = T(-sy);
      }
    }
    return {};
  }

  /// pixels (2) -> image mm (2).
  template <class T>
  core::Status unproject(const T* px, const T* /*params*/, T* mm) const {
    using R = core::RealOf<T>;
    mm[0] = (px[0] - R(centre_col())) * R(pixel_width_mm_);
    mm[1] = -(px[1] - R(centre_row())) * R(pixel_height_mm_);
    return {};
  }
};

}  // namespace iso::camera
