#pragma once
/// \file
/// Direct georeferencing (eq 2.6.3): the ray of an image point and its intersection with the ground.
///
///   r_i^m = r_IMU^m + R_b^m [ s_i R_c^b r_i^c + a^b ],   r_i^c = (x - x0, y - y0, -c)
///
/// i.e. a ray with origin X0 = r_IMU^m + R_b^m a^b (the projection centre) and direction
/// R_c^m r_i^c, scaled by the unknown s_i (> 0 in front of the camera; s_i is the image scale number
/// when r_i^c and the mapping frame share a length unit). s_i follows from intersecting the ray with
/// a plane, a given height, or a DEM (`ElevationGrid`, bilinear), solved iteratively for the DEM.
/// The mapping frame must be Cartesian for straight rays (LocalCartesianMapping); in a projected
/// frame the result is an approximation (see projected_mapping.hpp).
/// Failures are statuses: ray parallel to the plane, ground behind the camera, ray missing or
/// leaving the DEM, no data, iteration not converging.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/frames/frame.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/transform.hpp"
#include "iso/frames/vector.hpp"

namespace iso::frames {

/// A ray in the mapping frame: origin + s * direction, s > 0.
template <class T = double>
struct Ray {
  Point<Mapping, T> origin;
  Vector<Mapping, T> direction;
  Point<Mapping, T> at(const T& s) const { return origin + s * direction; }
};

/// Result of an intersection: the ground point, the scale s_i and the iterations used (0 for closed forms).
template <class T = double>
struct GroundIntersection {
  Point<Mapping, T> point;
  T scale = T(0);
  int iterations = 0;
};

/// r^c = (x - x0, y - y0, -c) from image coordinates, principal point and principal distance
/// (one length unit, e.g. mm; thesis §4.2, camera frame c).
template <class T>
Vector<Camera, T> image_vector(const T& x, const T& y, const T& x0, const T& y0, const T& c) {
  return Vector<Camera, T>(x - x0, y - y0, -c);
}

/// The ray of r^c for an exterior orientation (R_c^m, X0).
template <class T>
Ray<T> image_ray(const Transform<Mapping, Camera, T>& mapping_from_camera, const Vector<Camera, T>& r_c) {
  return Ray<T>{mapping_from_camera.origin_of_from(), mapping_from_camera * r_c};
}

/// The ray of eq 2.6.3 from the navigation quantities: IMU position r_IMU^m, attitude R_b^m,
/// boresight R_b^c and lever-arm a^b (IMU centre -> projection centre, in b).
template <class T>
Ray<T> image_ray(const Point<Mapping, T>& imu_in_mapping, const Rotation<Mapping, Body, T>& mapping_from_body,
                 const Rotation<Camera, Body, T>& camera_from_body, const Vector<Body, T>& imu_to_camera_in_body,
                 const Vector<Camera, T>& r_c) {
  return Ray<T>{imu_in_mapping + mapping_from_body * imu_to_camera_in_body,
                mapping_from_body * (camera_from_body.inverse() * r_c)};
}

/// Intersection with the plane through `on_plane` with normal `normal`: s = n.(P0 - X0) / n.d.
template <class T>
core::Result<GroundIntersection<T>> intersect_plane(const Ray<T>& ray, const Point<Mapping, T>& on_plane,
                                                    const Vector<Mapping, T>& normal) {
  using std::abs;
  const T nd = normal.xyz.dot(ray.direction.xyz);
  const T scale_ref = normal.xyz.norm() * ray.direction.xyz.norm();
  if (!core::is_finite(nd) || !core::is_finite(scale_ref) || !(core::value_of(scale_ref) > 0))
    return core::Status::invalid_argument("intersect_plane: ray direction or plane normal is zero or not finite");
  if (core::value_of(abs(nd)) <= 1e-12 * core::value_of(scale_ref))
    return core::Status::out_of_domain("intersect_plane: the ray is parallel to the plane");
  const T s = normal.xyz.dot(on_plane.xyz - ray.origin.xyz) / nd;
  if (!(core::value_of(s) > 0))
    return core::Status::out_of_domain("intersect_plane: the plane is behind the camera (s = " +
                                       core::to_text(static_cast<double>(core::value_of(s))) + ")");
  GroundIntersection<T> g;
  g.point = ray.at(s);
  g.scale = s;
  return g;
}

/// Intersection with the horizontal plane z = height (mapping frame).
template <class T>
core::Result<GroundIntersection<T>> intersect_height(const Ray<T>& ray, const T& height) {
  return intersect_plane(ray, Point<Mapping, T>(T(0), T(0), height), Vector<Mapping, T>(T(0), T(0), T(1)));
}

/// How the DEM intersection is solved.
enum class DemIntersection {
  /// March along the ray from the camera in steps of a quarter cell and refine the first crossing
  /// with the terrain by safeguarded false position (Illinois). Finds the first visible surface.
  kFirstSurface,
  /// Classical iteration of the scale: Z_0 = DEM height below X0, s_k = (Z_k - Z_X0) / d_z,
  /// Z_{k+1} = DEM(X0 + s_k d). Converges when the terrain slope along the ray is below the ray's
  /// steepness; may otherwise diverge or return a hidden point (then a status).
  kIterativeScale,
};

struct DemIntersectionOptions {
  DemIntersection method = DemIntersection::kFirstSurface;
  double tolerance_m = 1e-9;  ///< |ray height - DEM height| at the solution [m]
  int max_iterations = 200;
};

namespace detail {
inline std::string xy_text(double x, double y) { return "(" + core::to_text(x) + ", " + core::to_text(y) + ")"; }

inline core::Result<GroundIntersection<double>> dem_iterative_scale(const Ray<double>& ray, const ElevationGrid& dem,
                                                                    const DemIntersectionOptions& opt) {
  const Eigen::Vector3d o = ray.origin.xyz, d = ray.direction.xyz;
  if (!(d.z() < 0))
    return core::Status::out_of_domain("intersect_dem: the ray does not point downwards (d_z = " +
                                       core::to_text(d.z()) + "), the iterative scale needs d_z < 0");
  auto z0 = dem.height_at(o.x(), o.y());
  double z = z0.ok() ? *z0 : 0.5 * (dem.min_height() + dem.max_height());
  double last_change = std::numeric_limits<double>::infinity();
  int growing = 0;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    const double s = (z - o.z()) / d.z();
    if (!(s > 0))
      return core::Status::out_of_domain("intersect_dem: the terrain is above the camera (s = " + core::to_text(s) + ")");
    const Eigen::Vector3d p = o + s * d;
    auto h = dem.height_at(p.x(), p.y());
    if (!h.ok()) return core::Status(h.status()).with_context("intersect_dem: the iterated ray left the DEM");
    const double change = std::abs(*h - z);
    z = *h;
    if (change <= opt.tolerance_m) {
      GroundIntersection<double> g;
      g.scale = (z - o.z()) / d.z();
      g.point = ray.at(g.scale);
      g.iterations = it;
      return g;
    }
    growing = change > last_change ? growing + 1 : 0;
    if (growing >= 5)
      return core::Status::numerical_failure("intersect_dem: the iterative scale diverges (height change " +
                                             core::to_text(change) + " m growing for 5 iterations): terrain slope "
                                             "steeper than the ray; use DemIntersection::kFirstSurface");
    last_change = change;
  }
  return core::Status::not_converged("intersect_dem: iterative scale not converged after " +
                                     core::to_text(opt.max_iterations) + " iterations (last height change " +
                                     core::to_text(last_change) + " m)");
}

inline core::Result<GroundIntersection<double>> dem_first_surface(const Ray<double>& ray, const ElevationGrid& dem,
                                                                  const DemIntersectionOptions& opt) {
  const Eigen::Vector3d o = ray.origin.xyz, d = ray.direction.xyz;
  const double inf = std::numeric_limits<double>::infinity();
  // Clip s >= 0 to the grid's xy box (slabs) and to the DEM's height range.
  double s_a = 0, s_b = inf;
  const double lo[2] = {dem.x_min(), dem.y_min()}, hi[2] = {dem.x_max(), dem.y_max()};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (o[k] < lo[k] || o[k] > hi[k])
        return core::Status::out_of_domain("intersect_dem: the ray misses the DEM area (origin " +
                                           xy_text(o.x(), o.y()) + ")");
    } else {
      double t1 = (lo[k] - o[k]) / d[k], t2 = (hi[k] - o[k]) / d[k];
      if (t1 > t2) std::swap(t1, t2);
      s_a = std::max(s_a, t1);
      s_b = std::min(s_b, t2);
    }
  }
  if (o.z() < dem.min_height())
    return core::Status::out_of_domain("intersect_dem: the ray origin (z = " + core::to_text(o.z()) +
                                       " m) is below the lowest terrain (" + core::to_text(dem.min_height()) +
                                       " m): are DEM and ray in the same mapping frame?");
  if (d.z() < 0) {
    s_a = std::max(s_a, (dem.max_height() - o.z()) / d.z());
    s_b = std::min(s_b, (dem.min_height() - o.z()) / d.z());
  } else if (o.z() > dem.max_height()) {
    return core::Status::out_of_domain("intersect_dem: the ray does not point downwards (d_z = " +
                                       core::to_text(d.z()) + ") and starts above the highest terrain");
  }
  if (!(s_a <= s_b) || !std::isfinite(s_b))
    return core::Status::out_of_domain("intersect_dem: the ray misses the DEM (no part of it above the grid "
                                       "between the terrain's lowest and highest heights)");
  auto g_of = [&](double s, double* g) -> core::Status {
    const Eigen::Vector3d p = o + s * d;
    auto h = dem.height_at(p.x(), p.y());
    if (!h.ok()) return h.status();
    *g = p.z() - *h;
    return {};
  };
  const double horizontal = std::hypot(d.x(), d.y());
  const double cell = std::min(dem.dx(), std::abs(dem.dy()));
  double ds = (horizontal > 0) ? 0.25 * cell / horizontal : (s_b - s_a);
  if (!(ds > 0)) ds = std::max(s_b - s_a, 1e-12);
  double sp = s_a, gp = 0;
  if (core::Status st = g_of(sp, &gp); !st.ok()) return st.with_context("intersect_dem");
  if (gp < 0)
    return core::Status::out_of_domain(s_a == 0 ? "intersect_dem: the ray origin is below the terrain"
                                                : "intersect_dem: the ray enters the DEM area below the terrain at " +
                                                      xy_text(o.x() + s_a * d.x(), o.y() + s_a * d.y()));
  int evaluations = 1;
  double sq = sp, gq = gp;
  bool bracket = (gp == 0);
  while (!bracket) {
    if (sp >= s_b) {
      const Eigen::Vector3d p = o + s_b * d;
      return core::Status::out_of_domain("intersect_dem: the ray leaves the DEM at " + xy_text(p.x(), p.y()) +
                                         " above the terrain");
    }
    sq = std::min(sp + ds, s_b);
    if (core::Status st = g_of(sq, &gq); !st.ok()) return st.with_context("intersect_dem");
    ++evaluations;
    if (gq <= 0) {
      bracket = true;
    } else {
      sp = sq, gp = gq;
    }
  }
  // Illinois false position on [sp, sq] with g(sp) >= 0 >= g(sq).
  double s = (gp == 0) ? sp : sq, gs = (gp == 0) ? gp : gq;
  int side = 0;
  for (int it = 0; it < opt.max_iterations && std::abs(gs) > opt.tolerance_m; ++it) {
    if (std::abs(sq - sp) <= 4 * std::numeric_limits<double>::epsilon() * std::max(std::abs(sp), std::abs(sq))) break;
    s = (sp * gq - sq * gp) / (gq - gp);
    if (!(s > std::min(sp, sq) && s < std::max(sp, sq))) s = 0.5 * (sp + sq);
    if (core::Status st = g_of(s, &gs); !st.ok()) return st.with_context("intersect_dem");
    ++evaluations;
    if (gs > 0) {
      sp = s, gp = gs;
      if (side == +1) gq *= 0.5;
      side = +1;
    } else {
      sq = s, gq = gs;
      if (side == -1) gp *= 0.5;
      side = -1;
    }
  }
  if (std::abs(gs) > opt.tolerance_m &&
      std::abs(sq - sp) > 4 * std::numeric_limits<double>::epsilon() * std::max(std::abs(sp), std::abs(sq)))
    return core::Status::not_converged("intersect_dem: refinement not converged after " +
                                       core::to_text(opt.max_iterations) + " iterations (height residual " +
                                       core::to_text(gs) + " m)");
  GroundIntersection<double> g;
  g.scale = s;
  g.point = ray.at(s);
  g.iterations = evaluations;
  return g;
}
}  // namespace detail

/// Intersection of a ray with a DEM in the mapping frame (double precision).
inline core::Result<GroundIntersection<double>> intersect_dem(const Ray<double>& ray, const ElevationGrid& dem,
                                                              const DemIntersectionOptions& options = {}) {
  if (!ray.origin.xyz.allFinite() || !ray.direction.xyz.allFinite() || ray.direction.xyz.norm() == 0)
    return core::Status::invalid_argument("intersect_dem: ray origin or direction is not finite or zero");
  if (options.method == DemIntersection::kIterativeScale) return detail::dem_iterative_scale(ray, dem, options);
  return detail::dem_first_surface(ray, dem, options);
}

}  // namespace iso::frames
