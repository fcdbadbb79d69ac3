#pragma once
/// \file
/// The per-image GNSS/IMU input of a project (private to io): iso's exterior-orientation table or a
/// drone program's metadata file (`observations.exterior_orientations.format`), read into
/// exterior-orientation records with the CRS of their positions.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/units.hpp"
#include "iso/io/exiftool_dji.hpp"
#include "iso/io/exterior_orientations.hpp"
#include "iso/io/image_geotags.hpp"
#include "iso/io/odm_geo.hpp"
#include "iso/io/sensefly_geoinfo.hpp"

namespace iso::io::detail {

inline constexpr const char* kEoFormats = "iso, senseFly, odm_geo, exiftool_dji";

/// What the project asks for.
struct EoInputSpec {
  std::string format = "iso";  ///< one of kEoFormats
  std::string attitude;        ///< "", none, body, gimbal (empty: the format's default)
};

struct EoInput {
  std::vector<ExteriorOrientationRecord> records;
  std::string crs;  ///< the CRS the file itself fixes (drone formats); empty: the project's `crs` key
};

/// Empty when `spec` is valid, else the message (which key is wrong is the caller's business).
template <class Lazy = void>
std::string check_eo_input_spec(const EoInputSpec& spec, bool* format_wrong) {
  *format_wrong = false;
  if (spec.format != "iso" && spec.format != "senseFly" && spec.format != "odm_geo" && spec.format != "exiftool_dji") {
    *format_wrong = true;
    return std::string("unknown format (valid: ") + kEoFormats + ")";
  }
  if (spec.attitude.empty()) return {};
  if (spec.format == "iso")
    return "only for the drone formats (senseFly, odm_geo, exiftool_dji); the iso table names its attitude columns";
  if (spec.attitude != "none" && spec.attitude != "body" && spec.attitude != "gimbal")
    return "expected none, body (the vehicle's yaw/pitch/roll) or gimbal (the camera's DJI gimbal angles)";
  if (spec.format == "senseFly" && spec.attitude == "gimbal") return "a senseFly geoinfo has no gimbal angles (use body or none)";
  return {};
}

/// Reads the input (spec checked by check_eo_input_spec). `unit`: the angle unit of iso tables;
/// `c_from_b`: the nominal mounting (gimbal attitudes).
template <class Lazy = void>
core::Result<EoInput> read_eo_input(const EoInputSpec& spec, const std::filesystem::path& file, core::AngleUnit unit,
                                    const Eigen::Matrix3d& c_from_b) {
  EoInput in;
  if (spec.format == "iso") {
    auto r = read_exterior_orientations(file, unit);
    if (!r.ok()) return r.status();
    in.records = std::move(*r);
    return in;
  }
  std::string attitude = spec.attitude;
  if (attitude.empty()) attitude = spec.format == "senseFly" ? "body" : spec.format == "exiftool_dji" ? "gimbal" : "none";
  const GeotagAttitude use =
      attitude == "body" ? GeotagAttitude::kBody : attitude == "gimbal" ? GeotagAttitude::kGimbal : GeotagAttitude::kNone;
  core::Result<ImageGeotags> tags = core::Status::not_found("unknown format");
  if (spec.format == "senseFly") tags = read_sensefly_geoinfo(file);
  else if (spec.format == "exiftool_dji") tags = read_exiftool_dji(file);
  else
    tags = read_odm_geo(file, use == GeotagAttitude::kBody     ? OdmGeoAngles::kBody
                              : use == GeotagAttitude::kGimbal ? OdmGeoAngles::kGimbal
                                                               : OdmGeoAngles::kIgnore);
  if (!tags.ok()) return tags.status();
  auto r = exterior_orientations_from_geotags(*tags, use, c_from_b);
  if (!r.ok()) return r.status();
  in.records = std::move(*r);
  in.crs = tags->crs;
  return in;
}

}  // namespace iso::io::detail
