#pragma once
/// \file
/// Automatic detection of static intervals in a multi-position IMU recording (Tedaldi, Pretto and
/// Menegatti 2014): the accelerometer variance over a sliding window is compared with a threshold.
///
/// For each sample i, v_i = |(var_x, var_y, var_z)| is the norm of the per-axis variances of the raw
/// accelerometer over the centred window of `window_s` seconds. The reference v_ref is the same norm
/// computed over the whole initial static interval [t_0, t_0 + init_static_s] (the protocol starts
/// at rest); the sample is static when v_i < threshold_factor * v_ref. With init_static_s = 0 the
/// threshold is `absolute_threshold` (unit of the raw accelerometer, squared). Consecutive static
/// samples form an interval; intervals shorter than `min_interval_s` are dropped.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/imu/imu_samples.hpp"

namespace iso::imu {

/// Defaults follow the IMU-TK protocol at ~100 Hz: 1 s window, 50 s initial rest, factor 6
/// (IMU-TK scans factors 1..10; `calibrate_multi_position` can do the same), intervals >= 1 s.
struct StaticDetectorOptions {
  double window_s = 1.0;           ///< sliding-window length for the variance [s]
  double init_static_s = 50.0;     ///< initial rest used as reference [s]; 0 = use absolute_threshold
  double threshold_factor = 6.0;   ///< static if v_i < factor * v_ref
  double absolute_threshold = 0.0; ///< used when init_static_s == 0 [raw unit^2]
  double min_interval_s = 1.0;     ///< shortest static interval kept [s]
};

/// A static interval [begin, end) of sample indices and its mean raw accelerometer (and gyroscope,
/// when present) vector.
struct StaticInterval {
  std::size_t begin = 0;
  std::size_t end = 0;  ///< one past the last static sample
  Eigen::Vector3d mean_accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_gyro = Eigen::Vector3d::Zero();
  std::size_t size() const noexcept { return end - begin; }
};

/// Result of the detection with the thresholds actually used (for reports).
struct StaticDetection {
  std::vector<StaticInterval> intervals;
  double reference_variance = 0.0;  ///< v_ref [raw unit^2]
  double threshold = 0.0;           ///< threshold on v_i [raw unit^2]
  int window_samples = 0;
};

/// Detect the static intervals. Errors name the value: invalid samples (see `validate_samples`),
/// window/interval lengths not positive, initial interval longer than the record or shorter than
/// the window, or a perfectly noise-free reference (v_ref = 0: use absolute_threshold).
template <class Lazy = void>
core::Result<StaticDetection> detect_static_intervals(const ImuSamples& s,
                                                             const StaticDetectorOptions& opt = {}) {
  if (auto st = validate_samples(s, 3); !st.ok()) return st.with_context("detect_static_intervals");
  const std::size_t n = s.size();
  if (!(opt.window_s > 0.0) || !(opt.min_interval_s >= 0.0) || !(opt.init_static_s >= 0.0) ||
      !(opt.threshold_factor > 0.0)) {
    std::ostringstream os;
    os << "detect_static_intervals: options must be positive (window_s " << opt.window_s << ", init_static_s "
       << opt.init_static_s << ", threshold_factor " << opt.threshold_factor << ", min_interval_s "
       << opt.min_interval_s << ")";
    return core::Status::invalid_argument(os.str());
  }
  const double dt = (s.time_s.back() - s.time_s.front()) / static_cast<double>(n - 1);
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * opt.window_s / dt)));
  StaticDetection out;
  out.window_samples = 2 * half + 1;
  if (static_cast<std::size_t>(out.window_samples) > n) {
    return core::Status::invalid_argument("detect_static_intervals: window of " + core::to_text(out.window_samples) +
                                          " samples longer than the series (" + core::to_text(n) + " samples)");
  }
  // Prefix sums of the centred data (numerically stable variances).
  const Eigen::Vector3d c = s.accel.front();
  std::vector<Eigen::Vector3d> s1(n + 1, Eigen::Vector3d::Zero()), s2(n + 1, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = s.accel[i] - c;
    s1[i + 1] = s1[i] + d;
    s2[i + 1] = s2[i] + d.cwiseProduct(d);
  }
  auto var_norm = [&](std::size_t a, std::size_t b) {  // [a, b)
    const double m = static_cast<double>(b - a);
    const Eigen::Vector3d mu = (s1[b] - s1[a]) / m;
    const Eigen::Vector3d var = ((s2[b] - s2[a]) / m - mu.cwiseProduct(mu)).cwiseMax(0.0);
    return var.norm();
  };
  if (opt.init_static_s > 0.0) {
    const double t_end = s.time_s.front() + opt.init_static_s;
    if (t_end > s.time_s.back()) {
      std::ostringstream os;
      os << "detect_static_intervals: initial static interval init_static_s = " << opt.init_static_s
         << " s is longer than the record (" << s.time_s.back() - s.time_s.front() << " s)";
      return core::Status::invalid_argument(os.str());
    }
    const std::size_t e = static_cast<std::size_t>(
        std::upper_bound(s.time_s.begin(), s.time_s.end(), t_end) - s.time_s.begin());
    if (e < static_cast<std::size_t>(out.window_samples)) {
      return core::Status::invalid_argument("detect_static_intervals: initial static interval holds " +
                                            core::to_text(e) + " samples, fewer than the window (" +
                                            core::to_text(out.window_samples) + ")");
    }
    out.reference_variance = var_norm(0, e);
    if (!(out.reference_variance > 0.0)) {
      return core::Status::invalid_argument(
          "detect_static_intervals: the initial static interval has zero variance (noise-free data); set "
          "init_static_s = 0 and an absolute_threshold");
    }
    out.threshold = opt.threshold_factor * out.reference_variance;
  } else {
    if (!(opt.absolute_threshold > 0.0)) {
      std::ostringstream os;
      os << "detect_static_intervals: init_static_s = 0 needs absolute_threshold > 0 (value " << opt.absolute_threshold
         << ")";
      return core::Status::invalid_argument(os.str());
    }
    out.threshold = opt.absolute_threshold;
  }
  std::vector<char> is_static(n, 0);
  for (std::size_t i = static_cast<std::size_t>(half); i + static_cast<std::size_t>(half) < n; ++i) {
    is_static[i] = var_norm(i - half, i + half + 1) < out.threshold ? 1 : 0;
  }
  for (std::size_t i = 0; i < n;) {
    if (!is_static[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && is_static[j]) ++j;
    if (s.time_s[j - 1] - s.time_s[i] >= opt.min_interval_s && j - i >= 2) {
      StaticInterval iv;
      iv.begin = i;
      iv.end = j;
      for (std::size_t k = i; k < j; ++k) iv.mean_accel += s.accel[k];
      iv.mean_accel /= static_cast<double>(j - i);
      if (s.gyro.size() == n) {
        for (std::size_t k = i; k < j; ++k) iv.mean_gyro += s.gyro[k];
        iv.mean_gyro /= static_cast<double>(j - i);
      }
      out.intervals.push_back(iv);
    }
    i = j;
  }
  return out;
}

}  // namespace iso::imu
