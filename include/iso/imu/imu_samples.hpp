#pragma once
/// \file
/// `ImuSamples`: a raw IMU log (time stamps, accelerometer and gyroscope triads sharing the time
/// stamps) and `validate_samples`, which names the first defect (size mismatch, too short, NaN/inf
/// sample with its index and axis, non-increasing time with both values).

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::imu {

/// Raw samples in the sensor axes (any unit: counts, m/s^2, rad/s). `gyro` may be empty when only
/// the accelerometers are calibrated.
struct ImuSamples {
  std::vector<double> time_s;          ///< strictly increasing [s]
  std::vector<Eigen::Vector3d> accel;  ///< raw accelerometer triad, one per time stamp
  std::vector<Eigen::Vector3d> gyro;   ///< raw gyroscope triad, one per time stamp (or empty)

  std::size_t size() const noexcept { return time_s.size(); }
};

namespace detail {
inline core::Status check_triads(const std::vector<Eigen::Vector3d>& v, const char* name) {
  static const char kAxis[3] = {'x', 'y', 'z'};
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(v[i](k))) {
        std::ostringstream os;
        os << "ImuSamples: " << name << " sample " << i << " axis " << kAxis[k] << " is not finite (value " << v[i](k)
           << ")";
        return core::Status::invalid_argument(os.str());
      }
    }
  }
  return core::Status();
}
}  // namespace detail

/// ok when: time, accel (and gyro unless `gyro_optional` and empty) have the same length
/// >= `min_samples`, every value is finite and time is strictly increasing.
inline core::Status validate_samples(const ImuSamples& s, std::size_t min_samples, bool gyro_optional = true) {
  const std::size_t n = s.time_s.size();
  if (s.accel.size() != n) {
    return core::Status::invalid_argument("ImuSamples: accel has " + core::to_text(s.accel.size()) +
                                          " samples but time_s has " + core::to_text(n));
  }
  if (!(gyro_optional && s.gyro.empty()) && s.gyro.size() != n) {
    return core::Status::invalid_argument("ImuSamples: gyro has " + core::to_text(s.gyro.size()) +
                                          " samples but time_s has " + core::to_text(n));
  }
  if (n < min_samples) {
    return core::Status::invalid_argument("ImuSamples: series too short: " + core::to_text(n) +
                                          " samples (need at least " + core::to_text(min_samples) + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.time_s[i])) {
      std::ostringstream os;
      os << "ImuSamples: time_s[" << i << "] is not finite (value " << s.time_s[i] << ")";
      return core::Status::invalid_argument(os.str());
    }
    if (i > 0 && !(s.time_s[i] > s.time_s[i - 1])) {
      std::ostringstream os;
      os.precision(15);
      os << "ImuSamples: time not strictly increasing at sample " << i << " (time_s[" << i - 1
         << "] = " << s.time_s[i - 1] << ", time_s[" << i << "] = " << s.time_s[i] << ")";
      return core::Status::invalid_argument(os.str());
    }
  }
  if (auto st = detail::check_triads(s.accel, "accel"); !st.ok()) return st;
  return detail::check_triads(s.gyro, "gyro");
}

}  // namespace iso::imu
