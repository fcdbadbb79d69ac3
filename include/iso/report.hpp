#pragma once
/// \file
/// Module `report`: adjustment reports of an orientation (`method::OrientationResult`) for people
/// and programs. Library code never prints: every function returns a string (or a `Result` of one)
/// and every `write_*` writes a file, returning a `core::Status` naming the path and the errno text.
///
/// - `text_report(result, {format})` (`text_report.hpp`): plain text or Markdown — convergence,
///   sigma0 and redundancy, residual RMS per observation type (image residuals in mm, µm, px),
///   check-point table (mean / RMS / max in X, Y, Z, mm; thesis Tabs. 7.2-7.19), named parameters
///   with sigmas (IO, lever-arm, boresight, dt, GNSS shifts), significant correlations (Tabs. 6.8,
///   7.7), data-snooping rejections with w_i, GNSS/IMU quality and object-point precision
///   (Tab. 7.10), notes.
/// - `to_json(result)` / `json_report(result)` (`json_report.hpp`): the stable JSON keys documented
///   in docs/report.md (`sigma0`, `redundancy`, `iterations`, `converged`, `checkpoints`,
///   `parameters`, `rejected`, `seconds`, ...); SI units unless the name says otherwise; non-finite
///   numbers as null.
/// - SVG pictures (`residual_plots.hpp`, drawn with the tiny writer of `svg_plot.hpp`): image
///   residual vectors on the sensor, residuals vs radial distance (Fig. 6.17), GNSS position
///   residuals along time or velocity with the eq 7.5.1 trend (Fig. 7.24), check-point map;
///   `write_residual_plots(result, dir)` writes the set.
/// - `ply_export(result, {scale})` (`ply_export.hpp`): cameras, points and error ellipsoids
///   (eigen-decomposition of the point covariances, as meshes or as semi-axis properties; Fig. 4.6).
/// - `statistics.hpp`: the derived numbers (precision summaries, residual statistics, the straight
///   line of eq 7.5.1, the delay seen in position residuals v = V dt).
///
/// Conventions: residuals v = model - observation (as `OrientationResult`); mapping-frame metres;
/// image coordinates in c' (mm, x right, y up).
///
/// Example:
/// \code
///   auto r = iso::method::orient(block, iso::method::OrientationConfig::iso_full_aerial_control(), backend);
///   if (r.ok()) {
///     std::string md = iso::report::text_report(*r, {iso::report::TextFormat::kMarkdown});
///     iso::core::Status s = iso::report::write_json_report(*r, "report.json");
///     auto svgs = iso::report::write_residual_plots(*r, "plots");
///     s = iso::report::write_ply(*r, "block.ply", {/*ellipsoid_scale=*/70.0});
///   }
/// \endcode

#include "iso/report/json_report.hpp"
#include "iso/report/ply_export.hpp"
#include "iso/report/residual_plots.hpp"
#include "iso/report/statistics.hpp"
#include "iso/report/svg_plot.hpp"
#include "iso/report/text_report.hpp"
#include "iso/report/write_file.hpp"
