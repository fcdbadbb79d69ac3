#pragma once
/// \file
/// Module `simulation`: photogrammetric blocks with known truth for tests, examples, benchmarks and
/// accuracy prediction. `simulate(options)` returns the observed block (noisy image and GNSS/IMU
/// observations, approximate EO) and the truth; `preset("cr1" | "fw1" | "fw2" | "fw1-corridor")`
/// gives options mirroring the thesis data sets (Tab. 6.1) at reduced size;
/// `block_preset(strips, images_per_strip)` the scale scenario, a nadir block of any size (2 .. 20000
/// images, 80 % / 60 % overlap, GNSS/IMU on every image, corner GCPs, ~180 tie points per image). With
/// `navigation_rate_hz > 0` the result also holds the navigation solution (`navigation`, samples for
/// `trajectory::Trajectory`) to re-interpolate the events at t_mark + dt (delay calibration).
/// Terrain: plane, analytic hills, or a DEM (`Terrain::kGrid` with `terrain_grid`, a
/// `frames::ElevationGrid`, e.g. from io::read_esri_ascii_grid): the local frame origin sits at the
/// grid point `terrain_grid_origin` (E0, N0) (default the grid centre), x east / y north along the
/// grid axes, heights relative to h(E0, N0); ground points outside the grid or in no-data cells are
/// an out_of_domain error.
///
/// Example:
/// \code
///   auto opts = iso::simulation::preset("fw1-corridor");
///   opts->delay_s = 0.0062;                       // a 6.2 ms synchronisation delay
///   auto sim = iso::simulation::simulate(*opts);  // Result<SimulatedBlock>
///
///   auto big = iso::simulation::block_preset(50, 100);  // 5000 images in 50 strips
///
///   auto dem = iso::io::read_esri_ascii_grid("olinda_dem_utm25s.asc");    // module io
///   opts->terrain = iso::simulation::Terrain::kGrid;
///   opts->terrain_grid = std::make_shared<const iso::frames::ElevationGrid>(*dem);
///   opts->terrain_grid_origin = {292000.0, 9117000.0};  // UTM 25S E, N under the block centre
/// \endcode

#include "iso/simulation/block_simulator.hpp"
