#pragma once
/// \file
/// ASCII PLY export of an adjusted block for 3D viewers (MeshLab, CloudCompare; thesis Fig. 4.6,
/// 7.16, 7.21): camera projection centres (coloured by strip), object points (tie grey, control
/// green, optional check points blue at their surveyed coordinates) and error ellipsoids.
///
/// Error ellipsoid of a point with covariance C (m^2), scaled by k (`ellipsoid_scale`, the thesis
/// shows k = 30 and 70): C = V diag(l1, l2, l3) V^T (l1 >= l2 >= l3, V right-handed), semi-axes
/// a_i = k sqrt(l_i) along the columns v_i (1-sigma ellipsoid x^T C^-1 x = k^2).
/// Two encodings (`EllipsoidMode`):
/// - kMesh (default): every ellipsoid is a triangle mesh, the unit sphere of a subdivided octahedron
///   (6 vertices / 8 faces, 18 / 32 after one subdivision, ...) mapped by x = c + V diag(a) u; the
///   octahedron corners u = +-e_i land exactly on c +- a_i v_i. Cameras get axis-aligned ellipsoids
///   from their EO sigmas. Elements: `vertex` (x, y, z double; red, green, blue uchar) and `face`.
/// - kSemiAxes: one vertex per camera / point with 9 extra float properties `a1x a1y a1z a2x ... a3z`,
///   the scaled semi-axis vectors a_i v_i (zeros without covariance); no faces.
/// Vertex order: cameras (images in order), points (in order), then the ellipsoid vertices.
/// Points whose covariance is exactly zero (not estimated) get no ellipsoid; any other covariance
/// must be finite, symmetric and positive semi-definite.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/report/detail/format.hpp"
#include "iso/report/write_file.hpp"

namespace iso::report {

/// Semi-axes (descending) and unit axis directions (columns, right-handed) of k * the 1-sigma ellipsoid.
struct ErrorEllipsoid {
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

/// Eigen-decomposition of a symmetric positive semi-definite covariance (m^2), semi-axes scaled by
/// `scale`. Eigenvalues down to -1e-12 max|l| are treated as 0 (round-off). Errors (kOutOfDomain):
/// non-finite or non-symmetric covariance, a clearly negative eigenvalue, scale <= 0.
template <class Lazy = void>
core::Result<ErrorEllipsoid> error_ellipsoid(const Eigen::Matrix3d& covariance_m2, double scale = 1.0) {
  if (!(scale > 0) || !std::isfinite(scale))
    return core::Status::out_of_domain("error_ellipsoid: scale " + core::to_text(scale) + " must be finite and > 0");
  if (!covariance_m2.allFinite()) return core::Status::out_of_domain("error_ellipsoid: non-finite covariance");
  const double amax = covariance_m2.cwiseAbs().maxCoeff();
  if ((covariance_m2 - covariance_m2.transpose()).cwiseAbs().maxCoeff() > 1e-9 * amax)
    return core::Status::out_of_domain("error_ellipsoid: covariance is not symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(covariance_m2);
  if (es.info() != Eigen::Success) return core::Status::numerical_failure("error_ellipsoid: eigen-decomposition failed");
  const Eigen::Vector3d l = es.eigenvalues();  // ascending
  const double lmax = std::max(std::abs(l(0)), std::abs(l(2)));
  if (l(0) < -1e-12 * lmax)
    return core::Status::out_of_domain("error_ellipsoid: covariance not positive semi-definite (eigenvalue " +
                                       detail::fmt("%.3e", l(0)) + " m^2)");
  ErrorEllipsoid e;
  for (int k = 0; k < 3; ++k) {
    e.semi_axes_m(k) = scale * std::sqrt(std::max(0.0, l(2 - k)));
    e.axes.col(k) = es.eigenvectors().col(2 - k);
  }
  if (e.axes.determinant() < 0) e.axes.col(2) = -e.axes.col(2);
  return e;
}

enum class EllipsoidMode { kMesh, kSemiAxes };

struct PlyOptions {
  double ellipsoid_scale = 30.0;  ///< k: semi-axes = k sigma
  EllipsoidMode mode = EllipsoidMode::kMesh;
  int subdivisions = 1;           ///< kMesh: octahedron subdivisions, 0..3
  bool cameras = true;
  bool points = true;
  bool check_points = true;       ///< at their surveyed coordinates (they are not adjusted)
  bool point_ellipsoids = true;
  bool camera_ellipsoids = true;  ///< from eo_precision (axis-aligned sigma X0)
};

namespace detail {
struct SphereMesh {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
};
template <class Lazy = void>
SphereMesh unit_sphere(int subdivisions) {
  SphereMesh m;
  m.v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.v.push_back((m.v[static_cast<std::size_t>(a)] + m.v[static_cast<std::size_t>(b)]).normalized());
      const int id = static_cast<int>(m.v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> nf;
    for (const auto& t : m.f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      nf.push_back({t[0], ab, ca});
      nf.push_back({ab, t[1], bc});
      nf.push_back({ca, bc, t[2]});
      nf.push_back({ab, bc, ca});
    }
    m.f = std::move(nf);
  }
  return m;
}
struct PlyVertex {
  Eigen::Vector3d x;
  std::array<int, 3> rgb;
  Eigen::Matrix3d semi = Eigen::Matrix3d::Zero();  // columns a_i v_i
};
template <class Lazy = void>
std::array<int, 3> strip_colour(int strip) {
  static constexpr std::array<std::array<int, 3>, 8> kPalette{{{31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                                                               {214, 39, 40}, {148, 103, 189}, {140, 86, 75},
                                                               {227, 119, 194}, {188, 189, 34}}};
  if (strip < 0) return {214, 39, 40};
  return kPalette[static_cast<std::size_t>(strip) % kPalette.size()];
}
}  // namespace detail

/// The PLY text. Errors: subdivisions outside 0..3, scale <= 0, a covariance that is not PSD (the
/// message names the point).
template <class Lazy = void>
core::Result<std::string> ply_export(const method::OrientationResult& r, const PlyOptions& o = {}) {
  if (o.subdivisions < 0 || o.subdivisions > 3)
    return core::Status::out_of_domain("ply_export: subdivisions " + core::to_text(o.subdivisions) + " not in 0..3");
  if (!(o.ellipsoid_scale > 0) || !std::isfinite(o.ellipsoid_scale))
    return core::Status::out_of_domain("ply_export: ellipsoid_scale " + core::to_text(o.ellipsoid_scale) + " must be > 0");
  const auto& b = r.adjusted;
  std::vector<detail::PlyVertex> verts;
  std::vector<std::pair<Eigen::Vector3d, ErrorEllipsoid>> ellipsoids;  // centre, ellipsoid (mesh mode)
  std::vector<std::array<int, 3>> ellipsoid_rgb;
  const bool mesh = o.mode == EllipsoidMode::kMesh;
  if (o.cameras)
    for (std::size_t i = 0; i < b.images.size(); ++i) {
      const auto& im = b.images[i];
      if (!im.x0_in_m.allFinite()) continue;
      detail::PlyVertex v{im.x0_in_m, detail::strip_colour(im.strip)};
      if (o.camera_ellipsoids && i < r.eo_precision.size() && r.eo_precision[i].sigma_x0_m.allFinite() &&
          r.eo_precision[i].sigma_x0_m.maxCoeff() > 0) {
        const Eigen::Vector3d s = r.eo_precision[i].sigma_x0_m;
        auto e = error_ellipsoid(Eigen::Matrix3d(s.cwiseProduct(s).asDiagonal()), o.ellipsoid_scale);
        if (!e.ok()) {
          core::Status st = e.status();
          return st.with_context("ply_export: image '" + im.id + "'");
        }
        v.semi = e->axes * e->semi_axes_m.asDiagonal();
        ellipsoids.emplace_back(im.x0_in_m, *e);
        ellipsoid_rgb.push_back({227, 119, 194});
      }
      verts.push_back(v);
    }
  if (o.points)
    for (std::size_t p = 0; p < b.points.size(); ++p) {
      const auto& pt = b.points[p];
      const bool check = pt.role == method::PointRole::kCheck;
      if (check && !o.check_points) continue;
      if (!check && !pt.has_estimate) continue;
      const Eigen::Vector3d x = check ? pt.reference_in_m : pt.x_in_m;
      if (!x.allFinite()) continue;
      const std::array<int, 3> rgb = check ? std::array<int, 3>{31, 119, 180}
                                     : pt.role == method::PointRole::kControl ? std::array<int, 3>{44, 160, 44}
                                                                              : std::array<int, 3>{160, 160, 160};
      detail::PlyVertex v{x, rgb};
      if (o.point_ellipsoids && !check && p < r.point_precision.size() &&
          !r.point_precision[p].covariance_m2.isZero(0.0)) {
        auto e = error_ellipsoid(r.point_precision[p].covariance_m2, o.ellipsoid_scale);
        if (!e.ok()) {
          core::Status st = e.status();
          return st.with_context("ply_export: point '" + pt.id + "'");
        }
        v.semi = e->axes * e->semi_axes_m.asDiagonal();
        ellipsoids.emplace_back(x, *e);
        ellipsoid_rgb.push_back({255, 127, 14});
      }
      verts.push_back(v);
    }
  std::vector<std::array<int, 3>> faces;
  const std::size_t base_count = verts.size();
  if (mesh && !ellipsoids.empty()) {
    const detail::SphereMesh s = detail::unit_sphere(o.subdivisions);
    for (std::size_t k = 0; k < ellipsoids.size(); ++k) {
      const int first = static_cast<int>(verts.size());
      const Eigen::Matrix3d a = ellipsoids[k].second.axes * ellipsoids[k].second.semi_axes_m.asDiagonal();
      for (const auto& u : s.v) verts.push_back({ellipsoids[k].first + a * u, ellipsoid_rgb[k]});
      for (const auto& t : s.f) faces.push_back({first + t[0], first + t[1], first + t[2]});
    }
  }
  std::string out = "ply\nformat ascii 1.0\ncomment iso report: cameras, object points";
  out += mesh ? ", error ellipsoid meshes" : ", error ellipsoid semi-axes as vertex properties";
  out += detail::fmt(" (scale %g, 1 sigma)\n", o.ellipsoid_scale);
  out += detail::fmt("comment %zu cameras/points, %zu ellipsoid vertices\n", base_count, verts.size() - base_count);
  out += "element vertex " + core::to_text(verts.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!mesh)
    for (int a = 1; a <= 3; ++a)
      for (char c : {'x', 'y', 'z'}) out += "property float a" + core::to_text(a) + c + "\n";
  if (mesh) out += "element face " + core::to_text(faces.size()) + "\nproperty list uchar int vertex_indices\n";
  out += "end_header\n";
  for (const auto& v : verts) {
    out += detail::fmt("%.6f %.6f %.6f %d %d %d", v.x.x(), v.x.y(), v.x.z(), v.rgb[0], v.rgb[1], v.rgb[2]);
    if (!mesh)
      for (int a = 0; a < 3; ++a)
        out += detail::fmt(" %.6g %.6g %.6g", v.semi(0, a), v.semi(1, a), v.semi(2, a));
    out += '\n';
  }
  for (const auto& f : faces) out += detail::fmt("3 %d %d %d\n", f[0], f[1], f[2]);
  return out;
}

/// Writes `ply_export(r, o)` to `path`. Errors: those of ply_export, kIoError naming path and errno.
template <class Lazy = void>
core::Status write_ply(const method::OrientationResult& r, const std::string& path, const PlyOptions& o = {}) {
  auto s = ply_export(r, o);
  if (!s.ok()) return s.status();
  return write_file(path, *s);
}

}  // namespace iso::report
