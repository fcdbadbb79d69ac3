#pragma once
/// \file
/// Direct georeferencing / DiSO (thesis §2.6.3, Tab. 7.13 "DiSO"): no adjustment of the EO. The
/// projection centre and attitude of each image follow from its GNSS/IMU observation and the system
/// calibration (lever-arm, boresight, nominal mounting):
///   R_c^m = R_b^m (R_b^c)^T with R_b^c = exp(delta) M,   X0 = X_gnss - R_c^m A^c,
/// then object points (check points) are intersected from these EO.

#include <string>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"

namespace iso::method {

struct DirectResult {
  ImageBlock block;  ///< EO replaced by the directly georeferenced ones (set 0 observations)
  CheckPointStats checkpoints;
  std::vector<std::string> notes;
};

/// Uses the first aerial observation (set 0) with position and attitude of every image; images
/// without one keep no EO (has_eo = false) and are listed in `notes`.
template <class Lazy = void>
core::Result<DirectResult> direct_georeferencing(const ImageBlock& input) {
  if (core::Status s = input.validate(); !s.ok()) return s.with_context("direct_georeferencing");
  DirectResult r;
  r.block = input;
  for (auto& im : r.block.images) im.has_eo = false;
  const Eigen::Matrix3d c_from_b =
      lie::rotation_from_angle_axis<double>(input.system.boresight_delta) * input.system.nominal_c_from_b;
  for (const auto& a : input.aerial) {
    if (a.set != 0 || !a.has_position || !a.has_attitude) continue;
    auto& im = r.block.images[static_cast<std::size_t>(a.image)];
    const Eigen::Matrix3d m_from_c = a.m_from_b * c_from_b.transpose();
    im.w_m_from_c = lie::angle_axis_from_rotation<double>(m_from_c);
    im.x0_in_m = a.position_in_m - m_from_c * input.system.lever_arm_in_c;
    im.has_eo = true;
  }
  int missing = 0;
  for (const auto& im : r.block.images) missing += im.has_eo ? 0 : 1;
  if (missing > 0) r.notes.push_back(core::to_text(missing) + " images without GNSS/IMU position and attitude: no EO");
  // check points seen only in images with EO
  ImageBlock with_eo = r.block;
  with_eo.measurements.clear();
  for (const auto& m : r.block.measurements)
    if (r.block.images[static_cast<std::size_t>(m.image)].has_eo) with_eo.measurements.push_back(m);
  r.checkpoints = check_point_stats(with_eo, &r.notes);
  return r;
}

}  // namespace iso::method
