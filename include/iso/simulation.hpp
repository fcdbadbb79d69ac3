#pragma once
/// \file
/// Module `simulation`: photogrammetric blocks with known truth for tests, examples, benchmarks and
/// accuracy prediction. `simulate(options)` returns the observed block (noisy image and GNSS/IMU
/// observations, approximate EO) and the truth; `preset("cr1" | "fw1" | "fw2" | "fw1-corridor")`
/// gives options mirroring the thesis data sets (Tab. 6.1) at reduced size. With
/// `navigation_rate_hz > 0` the result also holds the navigation solution (`navigation`, samples for
/// `trajectory::Trajectory`) to re-interpolate the events at t_mark + dt (delay calibration).
///
/// Example:
/// \code
///   auto opts = iso::simulation::preset("fw1-corridor");
///   opts->delay_s = 0.0062;                       // a 6.2 ms synchronisation delay
///   auto sim = iso::simulation::simulate(*opts);  // Result<SimulatedBlock>
/// \endcode

#include "iso/simulation/block_simulator.hpp"
