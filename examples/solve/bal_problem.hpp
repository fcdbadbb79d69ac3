#pragma once
// BAL ("Bundle Adjustment in the Large", Agarwal et al. 2010) problems for the solve examples,
// tests and benchmarks: file reader, the Snavely camera model as an iso observation type, and the
// Problem set-up that matches Ceres' bundle_adjuster (angle-axis as a plain Euclidean block,
// residual = predicted - observed in pixels, cost = ½ Σ r²).
//
// Written here (not in module camera) because solve knows nothing of cameras; the camera module's
// own BAL projection can replace `BalReprojection::evaluate` when it is available.
#include <cstdio>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "iso/core/parameter_block.hpp"
#include "iso/core/status.hpp"
#include "iso/lie/so3.hpp"
#include "iso/solve/problem.hpp"

namespace iso_examples {

/// One BAL image observation: camera [w(3) angle-axis, t(3), f, k1, k2], point X(3), pixel (u, v).
/// P = R(w) X + t, p = -P_xy / P_z, d = 1 + k1 |p|² + k2 |p|⁴, prediction f d p (pixels).
struct BalReprojection {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<9>, iso::core::Block<3>>;
  double u = 0, v = 0;

  template <class T>
  bool operator()(const T* camera, const T* point, T* residuals) const {
    T P[3];
    iso::lie::so3_rotate(camera, point, P);
    P[0] += camera[3];
    P[1] += camera[4];
    P[2] += camera[5];
    const T x = -P[0] / P[2], y = -P[1] / P[2];
    const T r2 = x * x + y * y;
    const T d = T(1.0) + r2 * (camera[7] + camera[8] * r2);
    residuals[0] = camera[6] * d * x - T(u);
    residuals[1] = camera[6] * d * y - T(v);
    return true;
  }

  /// Analytic Jacobians (2x9 and 2x3, row-major), each may be nullptr.
  bool evaluate(const double* camera, const double* point, double* residuals, double* d_r_d_camera,
                double* d_r_d_point) const {
    if (d_r_d_camera == nullptr && d_r_d_point == nullptr) return (*this)(camera, point, residuals);
    double P[3], dP_dw[9], dP_dX[9];
    iso::lie::so3_rotate(camera, point, P, dP_dw, dP_dX);
    P[0] += camera[3];
    P[1] += camera[4];
    P[2] += camera[5];
    const double iz = 1.0 / P[2];
    const double x = -P[0] * iz, y = -P[1] * iz;
    const double f = camera[6], k1 = camera[7], k2 = camera[8];
    const double r2 = x * x + y * y;
    const double d = 1.0 + r2 * (k1 + k2 * r2);
    residuals[0] = f * d * x - u;
    residuals[1] = f * d * y - v;
    // d(res)/d(x, y)
    const double dd = 2.0 * (k1 + 2.0 * k2 * r2);
    const double a00 = f * (d + x * x * dd), a01 = f * x * y * dd;
    const double a10 = a01, a11 = f * (d + y * y * dd);
    // d(x, y)/dP = [[-iz, 0, -x iz], [0, -iz, -y iz]]
    const double dres_dP[6] = {-a00 * iz, -a01 * iz, -(a00 * x + a01 * y) * iz,
                               -a10 * iz, -a11 * iz, -(a10 * x + a11 * y) * iz};
    if (d_r_d_camera) {
      for (int i = 0; i < 2; ++i) {
        const double* g = dres_dP + 3 * i;
        double* J = d_r_d_camera + 9 * i;
        for (int c = 0; c < 3; ++c) J[c] = g[0] * dP_dw[c] + g[1] * dP_dw[3 + c] + g[2] * dP_dw[6 + c];
        J[3] = g[0];
        J[4] = g[1];
        J[5] = g[2];
      }
      d_r_d_camera[6] = d * x;
      d_r_d_camera[15] = d * y;
      d_r_d_camera[7] = f * x * r2;
      d_r_d_camera[16] = f * y * r2;
      d_r_d_camera[8] = f * x * r2 * r2;
      d_r_d_camera[17] = f * y * r2 * r2;
    }
    if (d_r_d_point) {
      for (int i = 0; i < 2; ++i) {
        const double* g = dres_dP + 3 * i;
        for (int c = 0; c < 3; ++c)
          d_r_d_point[3 * i + c] = g[0] * dP_dX[c] + g[1] * dP_dX[3 + c] + g[2] * dP_dX[6 + c];
      }
    }
    return true;
  }
};

/// A BAL data set (values of the file; the Problem points into cameras / points).
struct BalData {
  int num_cameras = 0, num_points = 0;
  std::vector<int> camera_index, point_index;
  std::vector<double> observations;  // u, v per observation
  std::vector<double> cameras;       // 9 per camera
  std::vector<double> points;        // 3 per point
};

/// Read a BAL text file.
inline iso::core::Result<BalData> read_bal(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return iso::core::Status::io_error("cannot open BAL file '" + path + "'");
  BalData d;
  int nobs = 0;
  auto fail = [&](const std::string& what) {
    std::fclose(f);
    return iso::core::Status::parse_error(path + ": " + what);
  };
  if (std::fscanf(f, "%d %d %d", &d.num_cameras, &d.num_points, &nobs) != 3 || d.num_cameras <= 0 ||
      d.num_points <= 0 || nobs <= 0)
    return fail("bad header (expected: num_cameras num_points num_observations)");
  d.camera_index.resize(static_cast<std::size_t>(nobs));
  d.point_index.resize(static_cast<std::size_t>(nobs));
  d.observations.resize(2 * static_cast<std::size_t>(nobs));
  for (int i = 0; i < nobs; ++i) {
    if (std::fscanf(f, "%d %d %lf %lf", &d.camera_index[static_cast<std::size_t>(i)], &d.point_index[static_cast<std::size_t>(i)],
                    &d.observations[2 * static_cast<std::size_t>(i)], &d.observations[2 * static_cast<std::size_t>(i) + 1]) != 4)
      return fail("observation " + std::to_string(i) + " unreadable");
    if (d.camera_index[static_cast<std::size_t>(i)] < 0 || d.camera_index[static_cast<std::size_t>(i)] >= d.num_cameras ||
        d.point_index[static_cast<std::size_t>(i)] < 0 || d.point_index[static_cast<std::size_t>(i)] >= d.num_points)
      return fail("observation " + std::to_string(i) + " has an index out of range");
  }
  d.cameras.resize(9 * static_cast<std::size_t>(d.num_cameras));
  for (double& x : d.cameras)
    if (std::fscanf(f, "%lf", &x) != 1) return fail("camera parameters truncated");
  d.points.resize(3 * static_cast<std::size_t>(d.num_points));
  for (double& x : d.points)
    if (std::fscanf(f, "%lf", &x) != 1) return fail("point coordinates truncated");
  std::fclose(f);
  return d;
}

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
