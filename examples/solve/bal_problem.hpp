#pragma once
// BAL ("Bundle Adjustment in the Large", Agarwal et al. 2010) problems for the solve examples,
// tests and benchmarks: the file reader/writer is `iso/io/bal.hpp`, the camera model is
// `iso::camera::BalSnavely`; this header wraps the model as an iso observation type and sets up the
// Problem that matches Ceres' bundle_adjuster (angle-axis as a plain Euclidean block, residual =
// predicted - observed in pixels, cost = ½ Σ r²).
#include <cstdio>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "iso/camera/bal_snavely.hpp"
#include "iso/core/parameter_block.hpp"
#include "iso/core/status.hpp"
#include "iso/io/bal.hpp"
#include "iso/solve/problem.hpp"

namespace iso_examples {

/// One BAL image observation: camera [w(3) angle-axis, t(3), f, k1, k2], point X(3), pixel (u, v);
/// residual = camera::BalSnavely::residual (prediction f d p - (u, v), p = -P_xy / P_z,
/// d = 1 + k1 |p|² + k2 |p|⁴, P = R(w) X + t). Points behind a camera are evaluated as they are
/// (BAL / Ceres convention: no domain check), so the status of the camera model is not used.
struct BalReprojection {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<9>, iso::core::Block<3>>;
  double u = 0, v = 0;

  template <class T>
  bool operator()(const T* camera, const T* point, T* residuals) const {
    const T observed[2] = {T(u), T(v)};
    iso::camera::BalSnavely::residual(camera, point, observed, residuals).ignore();
    return true;
  }

  /// Analytic Jacobians (2x9 and 2x3, row-major), each may be nullptr.
  bool evaluate(const double* camera, const double* point, double* residuals, double* d_r_d_camera,
                double* d_r_d_point) const {
    const double observed[2] = {u, v};
    if (d_r_d_camera == nullptr && d_r_d_point == nullptr) {
      iso::camera::BalSnavely::residual(camera, point, observed, residuals).ignore();
    } else {
      iso::camera::BalSnavely::residual(camera, point, observed, residuals, d_r_d_camera, d_r_d_point).ignore();
    }
    return true;
  }
};

/// A BAL data set (values of the file; the Problem points into cameras / points).
using BalData = iso::io::BalProblem;

/// Read a BAL text file (errors name file:line:column, field and value).
inline iso::core::Result<BalData> read_bal(const std::string& path) { return iso::io::read_bal(path); }

/// A small synthetic BAL-like data set (cameras on a circle looking at a point cloud), with noise
/// on the observations and perturbed initial values; deterministic for a seed.
inline BalData simulate_bal(int num_cameras, int num_points, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  BalData d;
  d.num_cameras = num_cameras;
  d.num_points = num_points;
  d.points.resize(3 * static_cast<std::size_t>(num_points));
  for (double& x : d.points) x = u01(rng);
  std::vector<double> truth_cam(9 * static_cast<std::size_t>(num_cameras));
  for (int c = 0; c < num_cameras; ++c) {
    double* cam = truth_cam.data() + 9 * c;
    // camera looks along -z of its frame; rotate about y so that it faces the origin from distance 6
    const double a = 2.0 * 3.141592653589793 * c / num_cameras * 0.25;
    cam[0] = 0.0;
    cam[1] = a;
    cam[2] = 0.0;
    cam[3] = 0.0;
    cam[4] = 0.0;
    cam[5] = -6.0;
    cam[6] = 500.0;
    cam[7] = 0.01;
    cam[8] = -0.001;
  }
  BalReprojection model;
  for (int p = 0; p < num_points; ++p)
    for (int c = 0; c < num_cameras; ++c) {
      double r[2];
      model(truth_cam.data() + 9 * c, d.points.data() + 3 * p, r);
      d.camera_index.push_back(c);
      d.point_index.push_back(p);
      d.observations.push_back(r[0] + 0.5 * n01(rng));
      d.observations.push_back(r[1] + 0.5 * n01(rng));
    }
  d.cameras = truth_cam;
  for (std::size_t i = 0; i < d.cameras.size(); ++i) {
    const int k = static_cast<int>(i % 9);
    d.cameras[i] += (k < 3 ? 0.01 : k < 6 ? 0.05 : 0.0) * n01(rng);
  }
  for (double& x : d.points) x += 0.05 * n01(rng);
  return d;
}

/// Adds one BalReprojection per observation (unit weights, no loss, as Ceres' bundle_adjuster).
inline iso::core::Status build_bal_problem(BalData& d, iso::solve::Problem& problem) {
  for (std::size_t i = 0; i < d.camera_index.size(); ++i) {
    BalReprojection o;
    o.u = d.observations[2 * i];
    o.v = d.observations[2 * i + 1];
    auto id = problem.add_residual_block(o, d.cameras.data() + 9 * d.camera_index[i], d.points.data() + 3 * d.point_index[i]);
    if (!id.ok()) return id.status();
  }
  return {};
}

}  // namespace iso_examples
