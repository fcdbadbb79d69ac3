#pragma once
/// \file
/// Results of map projections: grid coordinates with the meridian convergence and the point scale,
/// and the rotation between the local ENU frame and the grid axes.
///
/// Convergence gamma [rad]: the angle from true north to grid north, positive clockwise (grid north
/// points east of true north; GeographicLib's convention). Grid azimuth = true azimuth - gamma.
/// East of the central meridian in the northern hemisphere gamma > 0 for transverse Mercator.
/// Point scale k: ratio of a small grid distance to the ellipsoidal distance (conformal: the same
/// in all directions). Heights are not projected: they stay ellipsoidal.

#include <cmath>

#include <Eigen/Core>

namespace iso::geodesy {

/// Output of a forward projection (easting, northing [m], convergence [rad], scale [-]).
struct ProjectedPoint {
  double easting = 0;
  double northing = 0;
  double convergence = 0;
  double scale = 1;
};

/// Output of an inverse projection (lat, lon [rad], convergence [rad], scale [-] at that point).
struct GeographicPoint {
  double lat = 0;
  double lon = 0;
  double convergence = 0;
  double scale = 1;
};

/// Rotation from the local ENU frame at a point to the grid frame (grid east, grid north, up) given
/// the convergence gamma there: x_in_grid = grid_from_enu(gamma) * x_in_enu (directions only; grid
/// distances are additionally scaled by k horizontally). A rotation by +gamma about up:
///   [[cos g, -sin g, 0], [sin g, cos g, 0], [0, 0, 1]].
/// Templated so that a convergence carrying derivatives can be used.
template <class T>
Eigen::Matrix<T, 3, 3> grid_from_enu(const T& convergence) {
  using std::cos;
  using std::sin;
  const T c = cos(convergence), s = sin(convergence);
  Eigen::Matrix<T, 3, 3> r;
  r << c, -s, T(0.0),
       s, c, T(0.0),
       T(0.0), T(0.0), T(1.0);
  return r;
}

}  // namespace iso::geodesy
