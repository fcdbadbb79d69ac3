#pragma once
/// \file
/// Module `trajectory`: GNSS/IMU navigation time series and their interpolation to camera events.
///
/// - `NavSample` (`nav_sample.hpp`): time, position and velocity in a navigation/mapping frame n,
///   attitude `n_from_b`, body angular rates, and sigmas.
/// - `Trajectory` (`trajectory.hpp`): validated samples; `at(t)` interpolates (cubic Hermite with
///   velocities for position, SLERP for attitude, linear for rates and sigmas); `at_events(t_mark,
///   delay_s)` samples camera events at t_mark + dt.
/// - `iterate_delay` (`delay_iteration.hpp`): the re-interpolation loop of thesis Fig. 7.23.
///
/// Delay convention (binding for the whole library): dt = t_exposure - t_mark. The thesis' flash-pulse
/// case is a delay of magnitude 6.2 ms.
///
/// Example:
/// \code
///   auto traj = iso::trajectory::Trajectory::create(samples);  // Result<Trajectory>
///   if (!traj.ok()) return traj.status();
///   auto at_exposure = traj->at(t_mark + 0.0062);               // Result<NavSample>
/// \endcode

#include "iso/trajectory/delay_iteration.hpp"
#include "iso/trajectory/nav_sample.hpp"
#include "iso/trajectory/trajectory.hpp"
