#pragma once
/// \file
/// `LocalCartesian`: the local tangent-plane (topocentric) mapping frame m with an arbitrary origin,
/// the thesis' default adjustment frame (§2.6.1, frame m of Tab. 2.2). Axes: x east, y north, z up
/// along the ellipsoid normal at the origin (ENU at the origin). Right-handed, metres.
///
///   x_in_local = R0 (x_in_ecef - o),   x_in_ecef = o + R0^T x_in_local,
/// with o = ecef_from_geodetic(origin) and R0 = enu_from_ecef(lat0, lon0). The frame is exactly
/// Cartesian (no map distortion): distances and angles are preserved; "up" at a point away from
/// the origin is not the local z axis (use `local_from_enu`).
///
/// Origin and ellipsoid are double; points may be any scalar T (double, float, ceres::Jet). With
/// float the geodetic conversions pass through float ECEF coordinates (~0.5 m resolution).

#include <Eigen/Core>

#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/local_level.hpp"

namespace iso::geodesy {

class LocalCartesian {
 public:
  /// Frame at `origin` (lat, lon [rad], ellipsoidal h [m]) on `ell`; out_of_domain for an invalid origin.
  static core::Result<LocalCartesian> create(const Ellipsoid& ell, const Geodetic<double>& origin) {
    LocalCartesian lc(ell, origin);
    const double llh[3] = {origin.lat, origin.lon, origin.h};
    if (core::Status s = ecef_from_geodetic(ell, llh, lc.origin_in_ecef_.data()); !s.ok())
      return s.with_context("local Cartesian origin");
    lc.local_from_ecef_ = enu_from_ecef(origin.lat, origin.lon);
    return lc;
  }

  const Ellipsoid& ellipsoid() const noexcept { return ellipsoid_; }
  const Geodetic<double>& origin() const noexcept { return origin_; }
  const Eigen::Vector3d& origin_in_ecef() const noexcept { return origin_in_ecef_; }
  /// R0 = enu_from_ecef(lat0, lon0): rotation from ECEF to this frame.
  const Eigen::Matrix3d& rotation_local_from_ecef() const noexcept { return local_from_ecef_; }

  /// x_in_local = R0 (x_in_ecef - o) [m].
  template <class T>
  Eigen::Matrix<T, 3, 1> local_from_ecef(const Eigen::Matrix<T, 3, 1>& x_in_ecef) const {
    return local_from_ecef_.cast<T>() * (x_in_ecef - origin_in_ecef_.cast<T>());
  }
  /// x_in_ecef = o + R0^T x_in_local [m].
  template <class T>
  Eigen::Matrix<T, 3, 1> ecef_from_local(const Eigen::Matrix<T, 3, 1>& x_in_local) const {
    return origin_in_ecef_.cast<T>() + local_from_ecef_.transpose().cast<T>() * x_in_local;
  }

  /// Local coordinates of geodetic `lat_lon_h` [rad, rad, m]. Optional `d_x_d_llh`: 3x3 row-major,
  /// rows x, y, z, columns lat, lon, h (= R0 * d ecef / d llh).
  template <class T, class J = core::NoJac>
  core::Status local_from_geodetic(const T* lat_lon_h, T* x_in_local, J d_x_d_llh = {}) const {
    Eigen::Matrix<T, 3, 1> x_in_ecef = Eigen::Matrix<T, 3, 1>::Zero();
    if constexpr (core::kWantsJacobian<J>) {
      if (d_x_d_llh != nullptr) {
        T jac[9];
        if (core::Status s = ecef_from_geodetic(ellipsoid_, lat_lon_h, x_in_ecef.data(), jac); !s.ok()) return s;
        const Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>> d_ecef(jac);
        Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>> d_out(d_x_d_llh);
        d_out = local_from_ecef_.cast<T>() * d_ecef;
        Eigen::Map<Eigen::Matrix<T, 3, 1>> out(x_in_local);
        out = local_from_ecef(x_in_ecef);
        return {};
      }
    }
    if (core::Status s = ecef_from_geodetic(ellipsoid_, lat_lon_h, x_in_ecef.data()); !s.ok()) return s;
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(x_in_local);
    out = local_from_ecef(x_in_ecef);
    return {};
  }

  /// Geodetic coordinates [rad, rad, m] of a local point; statuses as `geodetic_from_ecef`.
  template <class T>
  core::Status geodetic_from_local(const T* x_in_local, T* lat_lon_h) const {
    const Eigen::Matrix<T, 3, 1> x_in_ecef = ecef_from_local(Eigen::Matrix<T, 3, 1>(x_in_local[0], x_in_local[1], x_in_local[2]));
    return geodetic_from_ecef(ellipsoid_, x_in_ecef.data(), lat_lon_h);
  }

  /// Eigen forms.
  template <class T>
  core::Result<Eigen::Matrix<T, 3, 1>> local_from_geodetic(const Geodetic<T>& g) const {
    const T llh[3] = {g.lat, g.lon, g.h};
    Eigen::Matrix<T, 3, 1> x = Eigen::Matrix<T, 3, 1>::Zero();
    if (core::Status s = local_from_geodetic(llh, x.data()); !s.ok()) return s;
    return x;
  }
  template <class T>
  core::Result<Geodetic<T>> geodetic_from_local(const Eigen::Matrix<T, 3, 1>& x_in_local) const {
    T llh[3];
    if (core::Status s = geodetic_from_local(x_in_local.data(), llh); !s.ok()) return s;
    return Geodetic<T>{llh[0], llh[1], llh[2]};
  }

  /// Rotation from the ENU frame at (lat, lon) [rad] to this frame: R0 * enu_from_ecef(lat, lon)^T.
  /// Identity at the origin; away from it, the tilt between the two normals (about 1 arcmin per
  /// 1.85 km). Use it to express a navigation attitude given in local level at a point in m.
  template <class T>
  Eigen::Matrix<T, 3, 3> local_from_enu(const T& lat, const T& lon) const {
    return local_from_ecef_.cast<T>() * enu_from_ecef(lat, lon).transpose();
  }
  /// Rotation from the NED frame at (lat, lon) [rad] to this frame: R0 * ned_from_ecef(lat, lon)^T.
  template <class T>
  Eigen::Matrix<T, 3, 3> local_from_ned(const T& lat, const T& lon) const {
    return local_from_ecef_.cast<T>() * ned_from_ecef(lat, lon).transpose();
  }

 private:
  LocalCartesian(const Ellipsoid& ell, const Geodetic<double>& origin) : ellipsoid_(ell), origin_(origin) {}

  Ellipsoid ellipsoid_;
  Geodetic<double> origin_;
  Eigen::Vector3d origin_in_ecef_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d local_from_ecef_ = Eigen::Matrix3d::Identity();
};

}  // namespace iso::geodesy
