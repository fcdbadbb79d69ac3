#pragma once
/// \file
/// GPS satellite positions from broadcast ephemerides and from almanacs (IS-GPS-200, §20.3.3.4.3,
/// Table 20-IV "Elements of Coordinate Systems"), in the ECEF frame (WGS 84 / ITRF-aligned).
///
/// With t_k = t - t_oe (the week cross-over is handled by using continuous GPS seconds):
///   A = sqrt_a^2, n = sqrt(mu / A^3) + delta_n, M = M0 + n t_k, M = E - e sin E (Kepler, Newton),
///   nu = atan2(sqrt(1 - e^2) sin E, cos E - e), Phi = nu + omega,
///   u = Phi + cus sin 2Phi + cuc cos 2Phi, r = A (1 - e cos E) + crs sin 2Phi + crc cos 2Phi,
///   i = i0 + idot t_k + cis sin 2Phi + cic cos 2Phi,
///   Omega = Omega0 + (Omega_dot - Omega_e_dot) t_k - Omega_e_dot t_oe,
///   x = r (cos u cos Omega - sin u cos i sin Omega), y = r (cos u sin Omega + sin u cos i cos Omega),
///   z = r sin u sin i,
/// with mu = 3.986005e14 m^3/s^2, Omega_e_dot = 7.2921151467e-5 rad/s and pi = 3.1415926535898 as
/// the ICD prescribes. The almanac is the same model with delta_n = idot = 0, no harmonic terms,
/// t_oe = t_oa and the inclination given in full (YUMA).
///
/// Frames and times. `ecef_from_*(eph, t)` is the satellite position at GPS time t, expressed in the
/// ECEF frame *of the same instant t* (what an SP3 precise orbit tabulates at its epoch). For a
/// receiver at time t_r the signal left the satellite at t_t = t_r - tau, tau = |x_sat - x_rx| / c;
/// the position to use in the receiver's ECEF frame is R3(Omega_e_dot tau) x(t_t) (Earth rotation
/// during the signal travel, "Sagnac" correction, up to ~30 m at the horizon): `ecef_at_reception`.
/// Satellite clock: dt_sv = af0 + af1 (t - toc) + af2 (t - toc)^2 + F e sqrt_a sin E - TGD.

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/time.hpp"
#include "iso/planning/almanac.hpp"
#include "iso/planning/rinex_nav.hpp"

namespace iso::planning {

inline constexpr double kGpsMu = 3.986005e14;               ///< WGS 84 mu for GPS [m^3/s^2]
inline constexpr double kOmegaEarthDot = 7.2921151467e-5;   ///< Earth rotation rate [rad/s]
inline constexpr double kGpsPi = 3.1415926535898;           ///< the ICD's pi
inline constexpr double kSpeedOfLight = 299792458.0;        ///< [m/s]
inline constexpr double kRelativisticF = -4.442807633e-10;  ///< F [s/m^1/2]

/// Keplerian elements of one orbit evaluation (both sources map to this).
struct KeplerElements {
  double sqrt_a = 0, e = 0, delta_n = 0, m0 = 0, omega = 0, i0 = 0, idot = 0, omega0 = 0, omega_dot = 0;
  double cuc = 0, cus = 0, crc = 0, crs = 0, cic = 0, cis = 0;
  double toe_sow = 0;  ///< reference time, seconds of week (enters Omega)
};

struct OrbitState {
  Eigen::Vector3d x_in_ecef = Eigen::Vector3d::Zero();  ///< [m], ECEF of the evaluation instant
  double eccentric_anomaly = 0;                         ///< E [rad]
};

/// Position for elapsed time t_k [s] since the reference epoch. Errors: Kepler's equation not
/// converging (e outside [0, 1) cannot reach here: the readers check it).
inline core::Result<OrbitState> kepler_position(const KeplerElements& k, double t_k) {
  if (!(k.sqrt_a > 0) || !(k.e >= 0 && k.e < 1) || !std::isfinite(t_k))
    return core::Status::out_of_domain("orbit: sqrt_a = " + core::to_text(k.sqrt_a) + " (> 0), e = " +
                                       core::to_text(k.e) + " (in [0, 1)), t_k = " + core::to_text(t_k) + " s");
  const double a = k.sqrt_a * k.sqrt_a;
  const double n = std::sqrt(kGpsMu / (a * a * a)) + k.delta_n;
  const double m = k.m0 + n * t_k;
  double e_anom = m;
  bool converged = false;
  for (int it = 0; it < 30; ++it) {
    const double d = (e_anom - k.e * std::sin(e_anom) - m) / (1 - k.e * std::cos(e_anom));
    e_anom -= d;
    if (std::abs(d) < 1e-14) {
      converged = true;
      break;
    }
  }
  if (!converged)
    return core::Status::not_converged("orbit: Kepler's equation did not converge (M = " + core::to_text(m) +
                                       " rad, e = " + core::to_text(k.e) + ")");
  const double nu = std::atan2(std::sqrt(1 - k.e * k.e) * std::sin(e_anom), std::cos(e_anom) - k.e);
  const double phi = nu + k.omega;
  const double s2 = std::sin(2 * phi), c2 = std::cos(2 * phi);
  const double u = phi + k.cus * s2 + k.cuc * c2;
  const double r = a * (1 - k.e * std::cos(e_anom)) + k.crs * s2 + k.crc * c2;
  const double inc = k.i0 + k.idot * t_k + k.cis * s2 + k.cic * c2;
  const double om = k.omega0 + (k.omega_dot - kOmegaEarthDot) * t_k - kOmegaEarthDot * k.toe_sow;
  const double xp = r * std::cos(u), yp = r * std::sin(u);
  OrbitState s;
  s.x_in_ecef = Eigen::Vector3d(xp * std::cos(om) - yp * std::cos(inc) * std::sin(om),
                                xp * std::sin(om) + yp * std::cos(inc) * std::cos(om), yp * std::sin(inc));
  s.eccentric_anomaly = e_anom;
  return s;
}

inline KeplerElements kepler_elements(const GpsEphemeris& e) {
  KeplerElements k;
  k.sqrt_a = e.sqrt_a, k.e = e.e, k.delta_n = e.delta_n, k.m0 = e.m0, k.omega = e.omega, k.i0 = e.i0;
  k.idot = e.idot, k.omega0 = e.omega0, k.omega_dot = e.omega_dot;
  k.cuc = e.cuc, k.cus = e.cus, k.crc = e.crc, k.crs = e.crs, k.cic = e.cic, k.cis = e.cis;
  k.toe_sow = e.toe_sow;
  return k;
}

inline KeplerElements kepler_elements(const AlmanacEntry& a) {
  KeplerElements k;
  k.sqrt_a = a.sqrt_a, k.e = a.e, k.m0 = a.m0_rad, k.omega = a.argp_rad, k.i0 = a.i0_rad;
  k.omega0 = a.omega0_rad, k.omega_dot = a.omega_dot_radps, k.toe_sow = a.toa_s;
  return k;
}

/// Satellite position at GPS time t from a broadcast ephemeris (ECEF of the instant t). The
/// ephemeris is valid within its fit interval (nominally |t - toe| <= 2 h); beyond `max_age_s`
/// (default 4 h) the call fails with out_of_domain naming the age.
inline core::Result<Eigen::Vector3d> ecef_from_ephemeris(const GpsEphemeris& eph, core::GpsSeconds t,
                                                          double max_age_s = 14400.0) {
  const double tk = t - eph.toe;
  if (!(std::abs(tk) <= max_age_s))
    return core::Status::out_of_domain("ephemeris of G" + core::to_text(eph.prn) + ": t - toe = " + core::to_text(tk) +
                                       " s beyond the allowed +-" + core::to_text(max_age_s) + " s");
  auto s = kepler_position(kepler_elements(eph), tk);
  if (!s.ok()) return s.status();
  return s->x_in_ecef;
}

/// Satellite clock offset dt_sv [s] at GPS time t (IS-GPS-200 20.3.3.3.3.1, with the relativistic
/// term and the L1 group delay TGD).
inline core::Result<double> clock_offset(const GpsEphemeris& eph, core::GpsSeconds t) {
  auto s = kepler_position(kepler_elements(eph), t - eph.toe);
  if (!s.ok()) return s.status();
  const double dt = t - eph.toc;
  return eph.af0 + eph.af1 * dt + eph.af2 * dt * dt + kRelativisticF * eph.e * eph.sqrt_a * std::sin(s->eccentric_anomaly) -
         eph.tgd_s;
}

/// Satellite position at GPS time t from an almanac entry (ECEF of the instant t). `full_week` is
/// the GPS week of t_oa (see `resolve_gps_week`). Almanacs are meant for planning: the error grows
/// from ~1 km at t_oa to several km after a week.
inline core::Result<Eigen::Vector3d> ecef_from_almanac(const AlmanacEntry& alm, int full_week, core::GpsSeconds t) {
  const double toa = full_week * core::kSecondsPerWeek + alm.toa_s;
  auto s = kepler_position(kepler_elements(alm), t.s - toa);
  if (!s.ok()) return s.status();
  return s->x_in_ecef;
}

/// Position of the satellite as seen by a receiver at `x_rx_in_ecef` at reception time t_r,
/// expressed in the ECEF frame of t_r: x = R3(Omega_e_dot tau) x_sat(t_r - tau) with the light time
/// tau = |x - x_rx| / c iterated to < 1e-12 s. `position_at(t)` returns the ECEF of the instant t.
template <class PositionAt>
core::Result<Eigen::Vector3d> ecef_at_reception(PositionAt&& position_at, core::GpsSeconds t_r,
                                                const Eigen::Vector3d& x_rx_in_ecef) {
  double tau = 0.075;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int it = 0; it < 10; ++it) {
    core::Result<Eigen::Vector3d> xs = position_at(t_r + (-tau));
    if (!xs.ok()) return xs.status();
    const double th = kOmegaEarthDot * tau;
    x = Eigen::Vector3d(std::cos(th) * xs->x() + std::sin(th) * xs->y(), -std::sin(th) * xs->x() + std::cos(th) * xs->y(),
                        xs->z());
    const double tau_new = (x - x_rx_in_ecef).norm() / kSpeedOfLight;
    if (std::abs(tau_new - tau) < 1e-12) return x;
    tau = tau_new;
  }
  return x;
}

}  // namespace iso::planning
