#pragma once
/// \file
/// Image geotags: the per-image GNSS position and attitude that drone programs write next to the
/// images (senseFly geoinfo, ODM geo.txt, exiftool exports of DJI metadata; docs/formats.md,
/// section "Drone metadata"), the attitude conventions they use, and their conversion to the
/// exterior-orientation records that load_project turns into the block.
///
/// Attitude conventions (angles in radians here; the files give degrees):
/// - **Vehicle body** (`ImageGeotag::body_ypr_rad`): yaw (heading), pitch, roll of the vehicle body
///   b (x forward, y right wing, z down) w.r.t. the local NED frame, applied as
///   R_b^NED = Rz(yaw) Ry(pitch) Rx(roll) (`lie::from_rpy_ned(roll, pitch, yaw)`): yaw clockwise
///   from north seen from above, pitch nose-up positive, roll right-wing-down positive.
/// - **DJI gimbal** (`ImageGeotag::gimbal_ypr_rad`, `camera_ned_from_dji_gimbal`): the camera's
///   gimbal frame g has x along the viewing direction, y to the image right, z to the image bottom;
///   R_g^NED = Rz(yaw) Ry(pitch) Rx(roll) with yaw clockwise from north, pitch 0 = horizontal view,
///   -90 deg = nadir, roll about the viewing direction (right side down positive). The thesis camera
///   frame c (x right, y up in the image, looking along -z) is c_x = g_y, c_y = -g_z, c_z = -g_x, so
///   R_c^NED = R_g^NED G with G = g_from_c = [[0,0,-1],[1,0,0],[0,-1,0]].
///   Nadir with yaw 0: image top north, image right east, R_c^ENU = I (omega = phi = kappa = 0);
///   nadir with yaw 90 deg: image top east, R_c^ENU = Rz(-90 deg) (kappa = -90 deg).
///
/// Conversion to `ExteriorOrientationRecord` (`exterior_orientations_from_geotags`): the position in
/// the file's CRS (iso axis order: EPSG:4326 is lat_deg, lon_deg, h_m), the sigmas along east,
/// north, up (the mapping frames of iso are east-north-up; the sigmas are not rotated by the
/// meridian convergence), and the attitude as roll/pitch/yaw of a body w.r.t. NED
/// (`AttitudeConvention::kRpyNed`): the vehicle body itself, or for a gimbal the camera-carrying
/// body R_b^NED = R_c^NED M with the nominal mounting M = c_from_b (`system.mounting`), so that the
/// approximate EO of load_project, R_c^m = R_NED^m R_b^NED M^T, is the gimbal camera's.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/io/exterior_orientations.hpp"
#include "iso/lie/rpy.hpp"

namespace iso::io {

/// One image's geotag as read (radians; the position in the file's CRS with iso's axis order).
struct ImageGeotag {
  std::string image;  ///< image id: the file name as the program wrote it (exiftool: without folders)
  int line = 0;       ///< 1-based line of the record in its file
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< EPSG:4326: lat_deg, lon_deg, h_m; projected: E, N, h
  Eigen::Vector3d sigma_enu_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< NaN: not given
  bool has_body = false;
  Eigen::Vector3d body_ypr_rad = Eigen::Vector3d::Zero();  ///< vehicle yaw, pitch, roll w.r.t. NED
  bool has_gimbal = false;
  Eigen::Vector3d gimbal_ypr_rad = Eigen::Vector3d::Zero();  ///< DJI gimbal yaw, pitch, roll
};

/// The records of one file and the CRS of their positions.
struct ImageGeotags {
  std::string source;             ///< the file, for messages
  std::string crs = "EPSG:4326";  ///< a geodesy::Crs text
  std::vector<ImageGeotag> images;
};

/// Which attitude of the geotags becomes the attitude observation (project key
/// `observations.exterior_orientations.attitude`).
enum class GeotagAttitude { kNone, kBody, kGimbal };

template <class Lazy = void>
const char* to_string(GeotagAttitude a) {
  return a == GeotagAttitude::kBody ? "body" : a == GeotagAttitude::kGimbal ? "gimbal" : "none";
}

/// R_c^NED of the thesis camera frame c from DJI gimbal yaw, pitch, roll (rad); see the file comment.
template <class T>
Eigen::Matrix<T, 3, 3> camera_ned_from_dji_gimbal(const T& yaw, const T& pitch, const T& roll) {
  Eigen::Matrix<T, 3, 3> g_from_c;
  g_from_c << T(0), T(0), T(-1), T(1), T(0), T(0), T(0), T(-1), T(0);
  return lie::from_rpy_ned(roll, pitch, yaw) * g_from_c;
}

/// The inverse of camera_ned_from_dji_gimbal: yaw, pitch, roll (rad) of R_c^NED (yaw, roll in
/// (-pi, pi], pitch in [-pi/2, pi/2]; at pitch -90 deg the split between yaw and roll is
/// lie::to_rpy_ned's documented choice).
template <class Lazy = void>
Eigen::Vector3d dji_gimbal_from_camera_ned(const Eigen::Matrix3d& ned_from_c) {
  Eigen::Matrix3d g_from_c;
  g_from_c << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> ned_from_g = ned_from_c * g_from_c.transpose();
  lie::RpyNed<double> a{};
  (void)lie::to_rpy_ned(ned_from_g.data(), &a);
  return {a.yaw, a.pitch, a.roll};
}

/// Exterior-orientation records of the geotags: attitude `use` (see the file comment), the nominal
/// mounting `c_from_b` for gimbal attitudes. An image without the chosen attitude is an error
/// naming its file and line (set the attitude to "none" to use the positions only).
template <class Lazy = void>
core::Result<std::vector<ExteriorOrientationRecord>> exterior_orientations_from_geotags(
    const ImageGeotags& tags, GeotagAttitude use, const Eigen::Matrix3d& c_from_b) {
  std::vector<ExteriorOrientationRecord> out;
  out.reserve(tags.images.size());
  for (const auto& g : tags.images) {
    ExteriorOrientationRecord r;
    r.image = g.image;
    r.line = g.line;
    r.nav.position = g.position;
    r.nav.sigma_position = g.sigma_enu_m;
    if (use != GeotagAttitude::kNone) {
      const bool body = use == GeotagAttitude::kBody;
      if (body ? !g.has_body : !g.has_gimbal)
        return core::input_error(tags.source, g.line, 0, "", "",
                                 std::string("image '") + g.image + "' has no " +
                                     (body ? "vehicle body" : "gimbal") +
                                     " attitude (the project asks for attitude \"" + to_string(use) +
                                     "\"; set \"attitude\": \"none\" to use the positions only)",
                                 core::StatusCode::kInvalidArgument)
            .to_status();
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> ned_from_b;
      if (body)
        ned_from_b = lie::from_rpy_ned(g.body_ypr_rad[2], g.body_ypr_rad[1], g.body_ypr_rad[0]);
      else
        ned_from_b = camera_ned_from_dji_gimbal(g.gimbal_ypr_rad[0], g.gimbal_ypr_rad[1], g.gimbal_ypr_rad[2]) * c_from_b;
      lie::RpyNed<double> a{};
      (void)lie::to_rpy_ned(ned_from_b.data(), &a);  // kChooseZero: from_rpy_ned(to_rpy_ned(R)) == R
      r.nav.attitude = AttitudeConvention::kRpyNed;
      r.nav.angles_rad = Eigen::Vector3d(a.roll, a.pitch, a.yaw);
    }
    out.push_back(std::move(r));
  }
  return out;
}

namespace detail {

/// A degree field of a geotag file: finite, optionally in [lo, hi]; the error names file, line,
/// column, field and value.
inline core::Status geotag_number(const std::string& source, int line, int column, const std::string& field,
                                  std::string_view text, double* out, double lo = -std::numeric_limits<double>::max(),
                                  double hi = std::numeric_limits<double>::max(), const char* range = nullptr) {
  auto v = core::parse_double(text);
  if (!v)
    return core::input_error(source, line, column, field, std::string(text), v.status().message()).to_status();
  if (*v < lo || *v > hi)
    return core::input_error(source, line, column, field, std::string(text), std::string("out of range ") + range,
                             core::StatusCode::kOutOfDomain)
        .to_status();
  *out = *v;
  return {};
}

}  // namespace detail
}  // namespace iso::io
