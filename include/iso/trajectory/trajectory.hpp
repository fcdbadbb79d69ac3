#pragma once
/// \file
/// `Trajectory`: a validated time series of `NavSample`s with interpolation to camera events.
///
/// Interpolation between the two bracketing epochs t_i <= t <= t_{i+1}, h = t_{i+1} - t_i,
/// s = (t - t_i) / h:
/// - position: cubic Hermite with the epoch velocities when both epochs have velocity
///   p(s) = h00 p_i + h10 h v_i + h01 p_{i+1} + h11 h v_{i+1}
///   (h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2, h11 = s^3 - s^2),
///   and its derivative as the interpolated velocity; linear otherwise (velocity = finite difference).
/// - attitude: geodesic (SLERP) R(s) = R_i exp(s log(R_i^T R_{i+1})), right perturbation as in lie.
/// - angular rate and all sigmas: linear.
/// Cost: O(log n) per query (binary search).
///
/// Delay convention (used by every spatio-temporal model in iso): the synchronisation delay is
/// dt = t_exposure - t_mark, the true exposure time minus the registered time mark. Re-interpolating a
/// camera event at t_mark + dt gives the navigation state at the true exposure (thesis Fig. 7.23).

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/trajectory/nav_sample.hpp"

namespace iso::trajectory {

class Trajectory {
 public:
  /// Validates and takes the samples: at least 2, strictly increasing finite times, finite values,
  /// attitudes proper rotations (|R^T R - I| < 1e-6, det > 0), sigmas finite and > 0 or NaN.
  /// Errors name the sample index and the offending value.
  static core::Result<Trajectory> create(std::vector<NavSample> samples) {
    if (samples.size() < 2)
      return core::Status::invalid_argument("a trajectory needs at least 2 samples (got " +
                                            core::to_text(samples.size()) + ")");
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const NavSample& s = samples[i];
      const std::string where = "trajectory sample " + core::to_text(i) + " (t = " + core::to_text(s.time_s) + " s)";
      if (!std::isfinite(s.time_s)) return core::Status::invalid_argument(where + ": time is not finite");
      if (i > 0 && !(s.time_s > samples[i - 1].time_s))
        return core::Status::invalid_argument(where + ": time not strictly increasing (previous " +
                                              core::to_text(samples[i - 1].time_s) + " s)");
      if (!s.position_in_n.allFinite()) return core::Status::invalid_argument(where + ": position is not finite");
      if (s.has_velocity && !s.velocity_in_n.allFinite())
        return core::Status::invalid_argument(where + ": velocity is not finite");
      if (s.has_angular_rate && !s.angular_rate_in_b.allFinite())
        return core::Status::invalid_argument(where + ": angular rate is not finite");
      if (s.has_attitude) {
        const double ortho = (s.n_from_b.transpose() * s.n_from_b - Eigen::Matrix3d::Identity()).norm();
        if (!s.n_from_b.allFinite() || !(ortho < 1e-6) || !(s.n_from_b.determinant() > 0))
          return core::Status::invalid_argument(where + ": attitude is not a proper rotation (|R^T R - I| = " +
                                                core::to_text(ortho) + ")");
      }
      for (const auto* sig : {&s.sigma_position_m, &s.sigma_velocity_mps, &s.sigma_attitude_rad,
                              &s.sigma_angular_rate_radps})
        for (int k = 0; k < 3; ++k) {
          const double v = (*sig)[k];
          if (!std::isnan(v) && !(std::isfinite(v) && v > 0))
            return core::Status::invalid_argument(where + ": sigma must be > 0 or absent (value " +
                                                  core::to_text(v) + ")");
        }
    }
    Trajectory t;
    t.samples_ = std::move(samples);
    return t;
  }

  const std::vector<NavSample>& samples() const noexcept { return samples_; }
  double start_time() const noexcept { return samples_.front().time_s; }
  double end_time() const noexcept { return samples_.back().time_s; }

  /// The navigation state at time t (interpolated as documented above). Out of [start, end]:
  /// out_of_domain naming t and the covered interval (no extrapolation).
  core::Result<NavSample> at(double t) const {
    if (!std::isfinite(t) || t < start_time() || t > end_time())
      return core::Status::out_of_domain("time " + core::to_text(t) + " s outside the trajectory [" +
                                         core::to_text(start_time()) + ", " + core::to_text(end_time()) + "] s");
    auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                               [](double v, const NavSample& s) { return v < s.time_s; });
    std::size_t i1 = static_cast<std::size_t>(it - samples_.begin());
    if (i1 >= samples_.size()) i1 = samples_.size() - 1;
    const std::size_t i0 = i1 - 1;
    return interpolate(samples_[i0], samples_[i1], t);
  }

  /// States at the camera events `t_mark + delay_s` (delay convention above). Fails on the first
  /// event outside the trajectory, naming its index.
  core::Result<std::vector<NavSample>> at_events(const std::vector<double>& t_mark, double delay_s = 0.0) const {
    std::vector<NavSample> out;
    out.reserve(t_mark.size());
    for (std::size_t k = 0; k < t_mark.size(); ++k) {
      auto s = at(t_mark[k] + delay_s);
      if (!s.ok()) {
        auto st = s.status();
        st.with_context("camera event " + core::to_text(k));
        return st;
      }
      out.push_back(std::move(*s));
    }
    return out;
  }

 private:
  static NavSample interpolate(const NavSample& a, const NavSample& b, double t) {
    const double h = b.time_s - a.time_s;
    const double s = (t - a.time_s) / h;
    NavSample r;
    r.time_s = t;
    if (a.has_velocity && b.has_velocity) {
      const double s2 = s * s, s3 = s2 * s;
      const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      r.position_in_n = h00 * a.position_in_n + h10 * h * a.velocity_in_n + h01 * b.position_in_n +
                        h11 * h * b.velocity_in_n;
      const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
      r.velocity_in_n = (d00 * a.position_in_n + d01 * b.position_in_n) / h + d10 * a.velocity_in_n +
                        d11 * b.velocity_in_n;
      r.has_velocity = true;
    } else {
      r.position_in_n = (1 - s) * a.position_in_n + s * b.position_in_n;
      r.velocity_in_n = (b.position_in_n - a.position_in_n) / h;
      r.has_velocity = a.has_velocity || b.has_velocity;  // finite-difference velocity
    }
    if (a.has_attitude && b.has_attitude) {
      const Eigen::Matrix3d rel = a.n_from_b.transpose() * b.n_from_b;
      const Eigen::Vector3d w = lie::angle_axis_from_rotation<double>(rel);
      r.n_from_b = a.n_from_b * lie::rotation_from_angle_axis<double>(Eigen::Vector3d(s * w));
      r.has_attitude = true;
    }
    if (a.has_angular_rate && b.has_angular_rate) {
      r.angular_rate_in_b = (1 - s) * a.angular_rate_in_b + s * b.angular_rate_in_b;
      r.has_angular_rate = true;
    }
    r.sigma_position_m = (1 - s) * a.sigma_position_m + s * b.sigma_position_m;
    r.sigma_velocity_mps = (1 - s) * a.sigma_velocity_mps + s * b.sigma_velocity_mps;
    r.sigma_attitude_rad = (1 - s) * a.sigma_attitude_rad + s * b.sigma_attitude_rad;
    r.sigma_angular_rate_radps = (1 - s) * a.sigma_angular_rate_radps + s * b.sigma_angular_rate_radps;
    return r;
  }

  std::vector<NavSample> samples_;
};

}  // namespace iso::trajectory
