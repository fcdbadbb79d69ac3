#pragma once
/// \file
/// Local-level frames l at a point (thesis Tab. 2.2): ENU (east, north, up) and NED (north, east,
/// down), as rotations from ECEF. Templated on the scalar T.
///
/// With lat = phi, lon = lambda (radians), the rows of R_e^l are the local axes in ECEF:
///   enu_from_ecef = [[-sin lam,          cos lam,          0      ],
///                    [-sin phi cos lam, -sin phi sin lam,  cos phi],
///                    [ cos phi cos lam,  cos phi sin lam,  sin phi]]
///   ned_from_ecef = [[-sin phi cos lam, -sin phi sin lam,  cos phi],
///                    [-sin lam,          cos lam,          0      ],
///                    [-cos phi cos lam, -cos phi sin lam, -sin phi]]
/// so x_in_enu = enu_from_ecef(lat, lon) * (x_in_ecef - origin_in_ecef). The geodetic (not the
/// geocentric) latitude defines "up": the ellipsoid normal.

#include <cmath>

#include <Eigen/Core>

namespace iso::geodesy {

/// Rotation R_e^{ENU} from ECEF to the local east-north-up frame at (lat, lon) [rad].
template <class T>
Eigen::Matrix<T, 3, 3> enu_from_ecef(const T& lat, const T& lon) {
  using std::cos;
  using std::sin;
  const T sp = sin(lat), cp = cos(lat), sl = sin(lon), cl = cos(lon);
  Eigen::Matrix<T, 3, 3> r;
  r << -sl, cl, T(0.0),
       -sp * cl, -sp * sl, cp,
       cp * cl, cp * sl, sp;
  return r;
}

/// Rotation R_e^{NED} from ECEF to the local north-east-down frame at (lat, lon) [rad].
template <class T>
Eigen::Matrix<T, 3, 3> ned_from_ecef(const T& lat, const T& lon) {
  using std::cos;
  using std::sin;
  const T sp = sin(lat), cp = cos(lat), sl = sin(lon), cl = cos(lon);
  Eigen::Matrix<T, 3, 3> r;
  r << -sp * cl, -sp * sl, cp,
       -sl, cl, T(0.0),
       -cp * cl, -cp * sl, -sp;
  return r;
}

/// Constant axis swap between the two local-level conventions: x_in_ned = ned_from_enu() * x_in_enu
/// (it is its own inverse).
template <class T = double>
Eigen::Matrix<T, 3, 3> ned_from_enu() {
  Eigen::Matrix<T, 3, 3> r;
  r << T(0.0), T(1.0), T(0.0),
       T(1.0), T(0.0), T(0.0),
       T(0.0), T(0.0), T(-1.0);
  return r;
}

}  // namespace iso::geodesy
