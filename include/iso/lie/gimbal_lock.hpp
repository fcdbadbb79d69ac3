#pragma once
/// \file
/// What Euler-angle extraction (to_opk, to_rpy_ned) does at the gimbal lock, where the first and third
/// rotation axes coincide and only the sum or difference of the two angles is defined.

namespace iso::lie {

enum class GimbalLock {
  /// Return ok with the documented choice: the first angle (omega, resp. roll) is set to 0 and the
  /// third one (kappa, resp. yaw) carries the whole rotation about the common axis.
  kChooseZero,
  /// Fill the output with the same choice but return `StatusCode::kOutOfDomain`.
  kReportError,
};

/// Default tolerance on cos(middle angle): lock when cos(phi) resp. cos(pitch) < 1e-9, i.e. within
/// about 1e-9 rad of +-90 deg. Near the lock the outer angles are ill-conditioned: their error grows
/// as (rounding error of R) / cos(middle angle).
inline constexpr double kGimbalLockTolerance = 1e-9;

}  // namespace iso::lie
