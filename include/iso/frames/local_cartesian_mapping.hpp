#pragma once
/// \file
/// `LocalCartesianMapping`: the mapping frame m as a local Cartesian tangent plane (ENU at an origin,
/// geodesy::LocalCartesian), the thesis' default adjustment frame. Exactly Cartesian: rays stay
/// straight and R_e^m is the same everywhere.
///
/// Mapping-frame interface (shared with ProjectedMapping, used by eo_from_nav / nav_from_eo):
///   const geodesy::Ellipsoid& ellipsoid() const;
///   core::Result<Point<Mapping>> mapping_from_ecef(const Point<Ecef>&) const;
///   core::Result<Point<Ecef>> ecef_from_mapping(const Point<Mapping>&) const;
///   core::Result<Rotation<Mapping, Ecef>> rotation_at(const Point<Ecef>&) const;  // R_e^m at a point
///   static constexpr bool kIsCartesian;

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/frames/frame.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/vector.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/local_cartesian.hpp"

namespace iso::frames {

class LocalCartesianMapping {
 public:
  static constexpr bool kIsCartesian = true;

  explicit LocalCartesianMapping(const geodesy::LocalCartesian& frame) : frame_(frame) {}
  /// Frame at `origin` (lat, lon [rad], h [m]) on `ell`; out_of_domain for an invalid origin.
  static core::Result<LocalCartesianMapping> create(const geodesy::Ellipsoid& ell,
                                                    const geodesy::Geodetic<double>& origin) {
    auto lc = geodesy::LocalCartesian::create(ell, origin);
    if (!lc.ok()) return lc.status();
    return LocalCartesianMapping(*lc);
  }

  const geodesy::Ellipsoid& ellipsoid() const { return frame_.ellipsoid(); }
  const geodesy::LocalCartesian& local_cartesian() const { return frame_; }

  core::Result<Point<Mapping>> mapping_from_ecef(const Point<Ecef>& x) const {
    if (!x.xyz.allFinite()) return core::Status::invalid_argument("local Cartesian mapping: ECEF point is not finite");
    return Point<Mapping>(frame_.local_from_ecef(x.xyz));
  }
  core::Result<Point<Ecef>> ecef_from_mapping(const Point<Mapping>& x) const {
    if (!x.xyz.allFinite())
      return core::Status::invalid_argument("local Cartesian mapping: mapping-frame point is not finite");
    return Point<Ecef>(frame_.ecef_from_local(x.xyz));
  }
  /// R_e^m: constant (ENU at the origin).
  core::Result<Rotation<Mapping, Ecef>> rotation_at(const Point<Ecef>& /*x*/) const {
    return Rotation<Mapping, Ecef>(frame_.rotation_local_from_ecef());
  }

 private:
  geodesy::LocalCartesian frame_;
};

}  // namespace iso::frames
