#pragma once
/// \file
/// `Helmert`: 3- and 7-parameter similarity transformations between geocentric Cartesian datums,
/// as explicit, named operations (EPSG methods 1031 geocentric translations, 1033/9606 position
/// vector, 1032/9607 coordinate frame). Small-angle (linearised) rotation matrix as EPSG defines it:
///
///   x_target = t + (1 + s) R x_source,
///   position vector:  R = [[1, -rz, ry], [rz, 1, -rx], [-ry, rx, 1]],
///   coordinate frame: R = transpose of the above (the same numbers describe the rotation of the
///                     axes instead of the rotation of the position vector: rotations flip sign).
///
/// t [m], rotations [rad], s dimensionless (ppm * 1e-6). `apply_inverse` inverts exactly (solves
/// the 3x3 system), it does not flip the parameter signs. Templated on the scalar T.

#include <Eigen/Core>
#include <Eigen/LU>

#include "iso/core/units.hpp"

namespace iso::geodesy {

/// How the three rotation parameters are to be read (they are opposite in sign between the two).
enum class RotationConvention { kPositionVector, kCoordinateFrame };

struct Helmert {
  double tx = 0, ty = 0, tz = 0;  ///< translation [m]
  double rx = 0, ry = 0, rz = 0;  ///< rotations [rad]
  double scale = 0;               ///< scale difference s (1e-6 per ppm)
  RotationConvention convention = RotationConvention::kPositionVector;

  /// Geocentric translation (3 parameters).
  static constexpr Helmert translation(double tx_m, double ty_m, double tz_m) {
    return Helmert{tx_m, ty_m, tz_m, 0, 0, 0, 0, RotationConvention::kPositionVector};
  }
  /// 7 parameters with rotations in arc seconds and scale in ppm, as published.
  static Helmert from_arcsec_ppm(double tx_m, double ty_m, double tz_m, double rx_arcsec, double ry_arcsec,
                                 double rz_arcsec, double scale_ppm, RotationConvention convention) {
    return Helmert{tx_m, ty_m, tz_m, core::arcsec_to_rad(rx_arcsec), core::arcsec_to_rad(ry_arcsec),
                   core::arcsec_to_rad(rz_arcsec), scale_ppm * 1e-6, convention};
  }

  /// (1 + s) R, see the file comment.
  Eigen::Matrix3d matrix() const {
    Eigen::Matrix3d r;
    r << 1.0, -rz, ry,
         rz, 1.0, -rx,
         -ry, rx, 1.0;
    if (convention == RotationConvention::kCoordinateFrame) r.transposeInPlace();
    return (1.0 + scale) * r;
  }
  /// x_target = t + (1 + s) R x_source [m].
  template <class T>
  Eigen::Matrix<T, 3, 1> apply(const Eigen::Matrix<T, 3, 1>& x_source) const {
    return Eigen::Vector3d(tx, ty, tz).cast<T>() + matrix().cast<T>() * x_source;
  }
  /// Exact inverse: x_source = ((1 + s) R)^-1 (x_target - t) [m].
  template <class T>
  Eigen::Matrix<T, 3, 1> apply_inverse(const Eigen::Matrix<T, 3, 1>& x_target) const {
    return matrix().inverse().cast<T>() * (x_target - Eigen::Vector3d(tx, ty, tz).cast<T>());
  }
};

/// CH1903+ -> WGS 84, EPSG:1676 "CH1903+ to WGS 84 (1)": translation (674.374, 15.056, 405.346) m,
/// stated accuracy 1 m; the transformation PROJ uses for EPSG:2056 <-> EPSG:4326.
inline constexpr Helmert kWgs84FromCh1903Plus = Helmert::translation(674.374, 15.056, 405.346);

}  // namespace iso::geodesy
