#pragma once
/// \file
/// Accuracy prediction for a planned mission (thesis §8.3 "Simulations of Achievable Accuracy",
/// §2.8.3-2.8.4, Fig. 2.18): the planned block is built without noise, adjusted once with the chosen
/// orientation method (GCP layout and aerial-control quality = an `method::OrientationConfig` preset
/// of Tab. 4.1 and the observation sigmas stored in the block), and the object-point precision is read
/// from the adjustment's cofactor matrix (eq 4.10.10, sigma = sigma0 sqrt(q_ii) with the a-priori
/// sigma0 = 1 of whitened observations) [m, m^2]:
///   C_xx = sigma0^2 Q_xx,  Q_xx = (A^T P A)^-1 evaluated at the true geometry.
/// The adjustment is any callable `orient_fn(const ImageBlock&, const OrientationConfig&) ->
/// Result<OrientationResult>`, typically `[&](const auto& b, const auto& c) { return
/// method::orient(b, c, backend); }` with the backend of the user's choice (module planning does not
/// pick a solver). Nothing random enters the prediction; `monte_carlo_accuracy` validates it by adjusting noisy copies
/// of the same block (noise drawn from the same sigmas) and measuring the realised errors, and the
/// precision map bins the predicted sigmas of the points on a grid.
///
/// The adjustment runs with `OrientationConfig::sigmas_from_a_priori`, so `orient` returns the
/// covariances with the a-priori sigma0 = 1 (C = Q_xx) instead of the a-posteriori s0_hat^2 Q_xx,
/// which on a noise-free block would be ~0. The a-posteriori s0_hat is still checked: a block whose
/// s0_hat exceeds 1e-3 is not noise free (the prediction would be evaluated at a wrong geometry).
///
/// Typical use (the corridor lesson of Fig. 2.18 / Tab. 7.11):
/// \code
///   auto o = iso::simulation::preset("fw1-corridor");
///   auto sim = iso::simulation::simulate(*o);
///   auto nf = iso::planning::noise_free_block(*sim);
///   iso::planning::set_control_layout(nf, {{x0, y0}, {x0, y1}, {x1, y0}, {x1, y1}},  // GCP pairs at both ends
///                                     Eigen::Vector3d::Constant(0.01), 40.0);
///   auto adjust = [](const auto& b, const auto& c) {
///     return iso::method::orient(b, c, iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>{}); };
///   auto gcp_only = iso::planning::predict_accuracy(nf, iso::method::OrientationConfig::indirect_so(), adjust);
///   auto with_att = iso::planning::predict_accuracy(nf, iso::method::OrientationConfig::iso_full_aerial_control(), adjust);
///   // gcp_only->rms_sigma_m vs with_att->rms_sigma_m
/// \endcode

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/simulation/block_simulator.hpp"

namespace iso::planning {

/// The block an adjustment would see if every observation were exact: the simulator's true
/// geometry and observations, the approximate EO equal to the true EO, the true system calibration
/// (a calibrated system), tie and check points unknown, control points at their true coordinates.
/// The sigmas (image, GCP, GNSS, IMU) are those of the scenario: they define the prediction.
inline method::ImageBlock noise_free_block(const simulation::SimulatedBlock& sim) {
  method::ImageBlock b = sim.truth;
  for (auto& p : b.points) {
    p.reference_in_m = p.x_in_m;
    if (p.role != method::PointRole::kControl) {
      p.has_estimate = false;
    }
  }
  for (auto& im : b.images) im.has_eo = true;
  return b;
}

/// The GCP layout of a prediction (Fig. 2.18: e.g. pairs across the strip at both corridor ends).
/// For each wanted horizontal position `wanted_xy` (mission frame [m]) the nearest object point of
/// `block` measured in >= 2 images becomes a control point at its coordinates `x_in_m` (the truth in
/// a `noise_free_block`) with the survey sigmas `sigma_m` (X, Y, Z [m]); every other control point
/// of the block becomes an unknown tie point. Errors (block unchanged): an empty layout, a sigma that
/// is not finite and > 0, a wanted position with no such point within `max_distance_m` (names the
/// position and the distance of the nearest candidate), two positions choosing the same point.
inline core::Status set_control_layout(method::ImageBlock& block, const std::vector<Eigen::Vector2d>& wanted_xy,
                                       const Eigen::Vector3d& sigma_m, double max_distance_m) {
  if (wanted_xy.empty()) return core::Status::invalid_argument("control layout: no GCP position given");
  if (!sigma_m.allFinite() || !(sigma_m.minCoeff() > 0))
    return core::Status::invalid_argument("control layout: GCP sigmas (" + core::to_text(sigma_m.x()) + ", " +
                                          core::to_text(sigma_m.y()) + ", " + core::to_text(sigma_m.z()) +
                                          ") m must be finite and > 0");
  std::vector<int> rays(block.points.size(), 0);
  for (const auto& m : block.measurements)
    if (m.point >= 0 && static_cast<std::size_t>(m.point) < rays.size()) ++rays[static_cast<std::size_t>(m.point)];
  std::vector<int> chosen;
  for (std::size_t k = 0; k < wanted_xy.size(); ++k) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < block.points.size(); ++p) {
      if (rays[p] < 2 || block.points[p].role == method::PointRole::kCheck) continue;
      const double d = (block.points[p].x_in_m.head<2>() - wanted_xy[k]).norm();
      if (d < best_d) best_d = d, best = static_cast<int>(p);
    }
    if (best < 0 || !(best_d <= max_distance_m))
      return core::Status::out_of_domain(
          "control layout: GCP " + core::to_text(k) + " wanted at (" + core::to_text(wanted_xy[k].x()) + ", " +
          core::to_text(wanted_xy[k].y()) + ") m: nearest point measured in >= 2 images is " +
          (best < 0 ? std::string("none") : core::to_text(best_d) + " m away") + " (limit " +
          core::to_text(max_distance_m) + " m)");
    if (std::find(chosen.begin(), chosen.end(), best) != chosen.end())
      return core::Status::invalid_argument("control layout: GCPs " + core::to_text(k) + " and an earlier one choose the same point '" +
                                            block.points[static_cast<std::size_t>(best)].id + "'");
    chosen.push_back(best);
  }
  for (std::size_t p = 0; p < block.points.size(); ++p) {
    auto& pt = block.points[p];
    const bool gcp = std::find(chosen.begin(), chosen.end(), static_cast<int>(p)) != chosen.end();
    if (gcp) {
      pt.role = method::PointRole::kControl;
      pt.reference_in_m = pt.x_in_m;
      pt.sigma_m = sigma_m;
      pt.has_estimate = true;
    } else if (pt.role == method::PointRole::kControl) {
      pt.role = method::PointRole::kTie;
      pt.has_estimate = false;
    }
  }
  return {};
}

/// A copy of `noise_free` with Gaussian noise of each observation's own sigma on the image
/// measurements, control-point coordinates, GNSS positions, IMU attitudes (right perturbation
/// exp(sigma n) in the body frame), velocities and body rates. EO approximations stay at the truth.
inline method::ImageBlock noisy_block(const method::ImageBlock& noise_free, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  auto n3 = [&]() { return Eigen::Vector3d(g(rng), g(rng), g(rng)); };
  method::ImageBlock b = noise_free;
  for (auto& m : b.measurements) m.xy += m.sigma * Eigen::Vector2d(g(rng), g(rng));
  for (auto& p : b.points)
    if (p.role == method::PointRole::kControl) {
      p.reference_in_m += p.sigma_m.cwiseProduct(n3());
      p.x_in_m = p.reference_in_m;
    }
  for (auto& a : b.aerial) {
    a.position_in_m += a.sigma_position_m.cwiseProduct(n3());
    a.m_from_b = a.m_from_b * lie::rotation_from_angle_axis<double>(Eigen::Vector3d(a.sigma_attitude_rad.cwiseProduct(n3())));
    a.velocity_in_m += a.sigma_velocity_mps.cwiseProduct(n3());
    a.angular_rate_in_b += a.sigma_angular_rate_radps.cwiseProduct(n3());
  }
  return b;
}

/// Predicted precision of one adjusted object point (mapping frame).
struct PointPrediction {
  int point = -1;  ///< index in block.points
  std::string id;
  method::PointRole role = method::PointRole::kTie;
  Eigen::Vector3d x_in_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();  ///< a-priori sigma0 = 1
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Zero();         ///< sigma X, Y, Z
};

/// Precision map: the RMS of the predicted sigma X, Y, Z of the points falling in each cell
/// (row-major, row 0 at y_min; NaN where a cell holds no point).
struct PrecisionMap {
  double x_min = 0, y_min = 0, cell_m = 0;
  int cols = 0, rows = 0;
  std::vector<Eigen::Vector3d> sigma_m;
  std::vector<int> count;
  const Eigen::Vector3d& at(int col, int row) const { return sigma_m[static_cast<std::size_t>(row * cols + col)]; }
};

struct AccuracyPrediction {
  std::string method;
  std::vector<PointPrediction> points;  ///< tie and control points that entered the adjustment
  Eigen::Vector3d rms_sigma_m = Eigen::Vector3d::Zero();  ///< sqrt(mean sigma^2) over the tie points
  Eigen::Vector3d max_sigma_m = Eigen::Vector3d::Zero();  ///< over the tie points
  int num_tie_points = 0;
  int redundancy = 0;
  PrecisionMap map;
};

/// Bins per-point sigmas on a grid of `cell_m` covering the points (see PrecisionMap).
inline core::Result<PrecisionMap> precision_map(const std::vector<PointPrediction>& points, double cell_m) {
  if (!(cell_m > 0)) return core::Status::invalid_argument("precision map: cell size " + core::to_text(cell_m) + " m must be > 0");
  if (points.empty()) return core::Status::invalid_argument("precision map: no points");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x_in_m.x()), x1 = std::max(x1, p.x_in_m.x());
    y0 = std::min(y0, p.x_in_m.y()), y1 = std::max(y1, p.x_in_m.y());
  }
  PrecisionMap m;
  m.x_min = x0, m.y_min = y0, m.cell_m = cell_m;
  m.cols = static_cast<int>(std::floor((x1 - x0) / cell_m)) + 1;
  m.rows = static_cast<int>(std::floor((y1 - y0) / cell_m)) + 1;
  if (static_cast<double>(m.cols) * m.rows > 1e7)
    return core::Status::invalid_argument("precision map: " + core::to_text(m.cols) + " x " + core::to_text(m.rows) +
                                          " cells (cell " + core::to_text(cell_m) + " m is too small, limit 1e7 cells)");
  const std::size_t n = static_cast<std::size_t>(m.cols) * static_cast<std::size_t>(m.rows);
  std::vector<Eigen::Vector3d> sum2(n, Eigen::Vector3d::Zero());
  m.count.assign(n, 0);
  for (const auto& p : points) {
    const int c = std::min(m.cols - 1, static_cast<int>((p.x_in_m.x() - x0) / cell_m));
    const int r = std::min(m.rows - 1, static_cast<int>((p.x_in_m.y() - y0) / cell_m));
    const std::size_t k = static_cast<std::size_t>(r * m.cols + c);
    sum2[k] += p.sigma_m.cwiseProduct(p.sigma_m);
    ++m.count[k];
  }
  m.sigma_m.assign(n, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t k = 0; k < n; ++k)
    if (m.count[k] > 0) m.sigma_m[k] = (sum2[k] / m.count[k]).cwiseSqrt();
  return m;
}

/// Predicts the object-point precision of `noise_free` adjusted with `config` (one adjustment,
/// covariances on). `map_cell_m` <= 0 picks 1/10 of the block's
/// larger extent. Errors: those of `orient` (no datum, ...), an adjustment without covariance, a
/// block that is not noise free enough to rescale (see the file comment).
template <class OrientFn>
core::Result<AccuracyPrediction> predict_accuracy(const method::ImageBlock& noise_free, method::OrientationConfig config,
                                                  OrientFn&& orient_fn, double map_cell_m = 0) {
  config.covariance = true;
  config.sigmas_from_a_priori = true;
  config.data_snooping = false;
  core::Result<method::OrientationResult> r = orient_fn(noise_free, config);
  if (!r.ok()) return r.status().with_context("accuracy prediction");
  if (!r->has_covariance || r->point_precision.size() != noise_free.points.size()) {
    std::string why;
    for (const auto& n : r->notes)
      if (n.rfind("covariances not computed", 0) == 0) why = ": " + n;
    return core::Status::unsupported("accuracy prediction (" + config.name + "): the adjustment returned no point covariances" + why);
  }
  const double s0 = r->sigma0;
  if (!std::isfinite(s0))
    return core::Status::numerical_failure("accuracy prediction (" + config.name + "): a-posteriori sigma0 = " +
                                           core::to_text(s0) + " is not finite");
  if (s0 > 1e-3)
    return core::Status::invalid_argument("accuracy prediction (" + config.name + "): sigma0 = " + core::to_text(s0) +
                                          " (expected ~0): the block is not noise free (use noise_free_block)");
  AccuracyPrediction out;
  out.method = config.name;
  out.redundancy = r->redundancy;
  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < noise_free.points.size(); ++p) {
    const auto& pt = noise_free.points[p];
    if (pt.role == method::PointRole::kCheck || !r->adjusted.points[p].has_estimate) continue;
    const Eigen::Matrix3d c = r->point_precision[p].covariance_m2;  // sigma0 = 1 (a priori)
    if (c.isZero(0.0)) continue;  // not in the adjustment
    PointPrediction pp;
    pp.point = static_cast<int>(p);
    pp.id = pt.id;
    pp.role = pt.role;
    pp.x_in_m = r->adjusted.points[p].x_in_m;
    pp.covariance_m2 = c;
    pp.sigma_m = c.diagonal().cwiseMax(0.0).cwiseSqrt();
    if (pt.role == method::PointRole::kTie) {
      sum2 += pp.sigma_m.cwiseProduct(pp.sigma_m);
      out.max_sigma_m = out.max_sigma_m.cwiseMax(pp.sigma_m);
      ++out.num_tie_points;
    }
    out.points.push_back(pp);
  }
  if (out.num_tie_points > 0) out.rms_sigma_m = (sum2 / out.num_tie_points).cwiseSqrt();
  if (out.points.empty())
    return core::Status::invalid_argument("accuracy prediction (" + config.name + "): no object point was adjusted");
  if (!(map_cell_m > 0)) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : out.points)
      x0 = std::min(x0, p.x_in_m.x()), x1 = std::max(x1, p.x_in_m.x()), y0 = std::min(y0, p.x_in_m.y()),
      y1 = std::max(y1, p.x_in_m.y());
    map_cell_m = std::max(1.0, std::max(x1 - x0, y1 - y0) / 10.0);
  }
  auto m = precision_map(out.points, map_cell_m);
  if (!m.ok()) return m.status();
  out.map = std::move(*m);
  return out;
}

/// Realised accuracy of `runs` noisy adjustments (`noisy_block` with a fixed seed).
struct MonteCarloAccuracy {
  int runs = 0;
  Eigen::Vector3d rms_error_m = Eigen::Vector3d::Zero();  ///< over the tie points and runs, X, Y, Z
  std::vector<int> points;                                ///< tie points used (indices in block.points)
  std::vector<Eigen::Vector3d> point_rms_error_m;         ///< per point over the runs
};

template <class OrientFn>
core::Result<MonteCarloAccuracy> monte_carlo_accuracy(const method::ImageBlock& noise_free, method::OrientationConfig config,
                                                      OrientFn&& orient_fn, int runs, unsigned seed = 1) {
  if (runs < 2) return core::Status::invalid_argument("Monte Carlo: runs = " + core::to_text(runs) + " (need >= 2)");
  config.covariance = false;
  config.redundancy_numbers = false;
  config.data_snooping = false;
  std::mt19937_64 rng(seed);
  const std::size_t np = noise_free.points.size();
  std::vector<Eigen::Vector3d> sum2(np, Eigen::Vector3d::Zero());
  std::vector<int> hits(np, 0);
  for (int k = 0; k < runs; ++k) {
    core::Result<method::OrientationResult> r = orient_fn(noisy_block(noise_free, rng), config);
    if (!r.ok()) return r.status().with_context("Monte Carlo run " + core::to_text(k));
    for (std::size_t p = 0; p < np; ++p) {
      if (noise_free.points[p].role != method::PointRole::kTie || !r->adjusted.points[p].has_estimate) continue;
      const Eigen::Vector3d d = r->adjusted.points[p].x_in_m - noise_free.points[p].x_in_m;
      sum2[p] += d.cwiseProduct(d);
      ++hits[p];
    }
  }
  MonteCarloAccuracy mc;
  mc.runs = runs;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t p = 0; p < np; ++p) {
    if (hits[p] != runs) continue;  // only points adjusted in every run
    mc.points.push_back(static_cast<int>(p));
    mc.point_rms_error_m.push_back((sum2[p] / runs).cwiseSqrt());
    total += sum2[p];
    n += runs;
  }
  if (n == 0) return core::Status::invalid_argument("Monte Carlo: no tie point adjusted in every run");
  mc.rms_error_m = (total / n).cwiseSqrt();
  return mc;
}

}  // namespace iso::planning
