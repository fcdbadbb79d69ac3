// IGN aerial block (micmac_ign_aerial_ucem3, H ~ 6.5 km above ground): the same ISO adjustment as
// ign_iso_test.cpp, once in Lambert-93 + heights (treated as Cartesian) and once in a local Cartesian
// ENU frame (tangent plane at the block centre), into which the projection centres, the GNSS/IMU
// attitudes and the GCP are converted rigorously (positions through WGS 84 geodetic coordinates,
// attitudes through the local NED axes at each point: meridian convergence and vertical deflection).
// Prediction, independent of the adjustment: in the projection frame horizontal bases are k times
// the true ones (k = Lambert-93 scale at the site), so intersected depths shrink by k and the ground
// comes out (1 - k) H too high; in the Cartesian frame this term vanishes. The projection frame also
// ignores the earth's curvature (the local verticals of images 3 km apart differ by 0.5 mrad, five
// times the IMU sigma, and the ground drops by d^2 / 2R), which adds to the height error.
// Measured (GCC 12, -O2): Lambert-93 check point 0.03 / -1.17 / +6.31 m, sigma0 0.483; local ENU
// 0.12 / -0.15 / -0.52 m, sigma0 0.447. The height changes by 6.83 m, of which (1 - k) H = 4.50 m is
// the scale term. The local result is within the expected height precision of this geometry
// (1 px ~ 0.21 m on the ground times H / B ~ 5.5, about 1.1 m).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/geodesy/crs.hpp"
#include "iso/io/micmac.hpp"
#include "tests/io/ign_block.hpp"
#include "iso/io/project.hpp"
#include "iso/method/orientation.hpp"
#include "tests/support/data.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_ign_local_frame_test {

namespace {

// Lambert-93 point scale factor from the projection itself: projected distance of a small step
// along the parallel over its length on the GRS80/WGS84 ellipsoid, N cos(lat) dlon.
double scale_factor(const iso::geodesy::Crs& crs, const iso::geodesy::Geodetic<double>& g) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2 - f);
  const double d = 1e-5;  // rad
  auto p = g, m = g;
  p.lon += d;
  m.lon -= d;
  const Eigen::Vector3d xp = *crs.from_wgs84(p), xm = *crs.from_wgs84(m);
  const double n = a / std::sqrt(1 - e2 * std::sin(g.lat) * std::sin(g.lat));
  return (xp - xm).head<2>().norm() / (2 * d * n * std::cos(g.lat));
}

}  // namespace

TEST_CASE("IGN block: in a local Cartesian frame the check-point height changes by the Lambert-93 scale term (1 - k) H") {
  const iso::test::IgnBlock ign = iso::test::load_ign_block();
  const auto* l93_block = &ign.block;

  const auto l93 = iso::geodesy::Crs::parse("EPSG:2154");
  REQUIRE(l93.ok());
  REQUIRE(l93_block->points.size() >= 1);
  int gcp = -1;
  for (std::size_t p = 0; p < l93_block->points.size(); ++p)
    if (l93_block->points[p].role == iso::method::PointRole::kCheck) gcp = static_cast<int>(p);
  REQUIRE(gcp >= 0);
  const Eigen::Vector3d gcp_l93 = l93_block->points[static_cast<std::size_t>(gcp)].reference_in_m;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& im : l93_block->images) centre += im.x0_in_m;
  centre /= static_cast<double>(l93_block->images.size());
  const double flying_height_m = centre.z() - gcp_l93.z();
  auto g_gcp = l93->to_wgs84(gcp_l93);
  auto g0 = l93->to_wgs84(Eigen::Vector3d(centre.x(), centre.y(), gcp_l93.z()));
  REQUIRE((g_gcp.ok() && g0.ok()));
  const double k = scale_factor(*l93, *g_gcp);
  const double predicted_dz_m = (1 - k) * flying_height_m;
  MESSAGE("Lambert-93 scale at the GCP k = " << k << ", flying height " << flying_height_m << " m, predicted (1 - k) H = "
                                            << predicted_dz_m << " m");
  CHECK(k == doctest::Approx(0.999307).epsilon(2e-6));  // closed-form LCC 2SP value at 45.216 N, 0.727 E

  const auto local = iso::geodesy::Crs::parse("local:" + std::to_string(g0->lat * 57.29577951308232) + "," +
                                              std::to_string(g0->lon * 57.29577951308232) + "," +
                                              std::to_string(g0->h));
  REQUIRE(local.ok());
  // local_from_l93 rotation at a point: m_from_ned(local) * m_from_ned(l93)^T.
  auto rotate_at = [&](const Eigen::Vector3d& x_l93, const Eigen::Vector3d& x_local) {
    auto a = iso::io::detail::m_from_ned_at(l93.value(), x_l93);
    auto b = iso::io::detail::m_from_ned_at(local.value(), x_local);
    REQUIRE((a.ok() && b.ok()));
    return Eigen::Matrix3d(*b * a->transpose());
  };
  auto to_local = [&](const Eigen::Vector3d& x) {
    auto c = iso::geodesy::convert(*l93, *local, x);
    REQUIRE(c.ok());
    return *c;
  };
  iso::method::ImageBlock enu = *l93_block;
  for (auto& im : enu.images) {
    const Eigen::Vector3d x = to_local(im.x0_in_m);
    const Eigen::Matrix3d R = rotate_at(im.x0_in_m, x) * iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    im.w_m_from_c = iso::lie::angle_axis_from_rotation<double>(R);
    im.x0_in_m = x;
  }
  for (auto& a : enu.aerial) {
    const Eigen::Vector3d x = to_local(a.position_in_m);
    a.m_from_b = rotate_at(a.position_in_m, x) * a.m_from_b;
    a.position_in_m = x;
  }
  for (auto& p : enu.points) {
    if (p.role == iso::method::PointRole::kTie) continue;
    p.reference_in_m = to_local(p.reference_in_m);
    p.x_in_m = p.reference_in_m;
  }

  auto config = iso::method::OrientationConfig::iso_full_aerial_control();
  config.covariance = false;
  config.redundancy_numbers = false;
  iso::solve::SolverOptions so;
  so.max_iterations = 50;
  so.function_tolerance = 1e-10;
  so.parameter_tolerance = 1e-10;
  auto r93 = iso::test::orient_lm(*l93_block, config, so);
  auto rl = iso::test::orient_lm(enu, config, so);
  REQUIRE_MESSAGE(r93.ok(), r93.status().to_string());
  REQUIRE_MESSAGE(rl.ok(), rl.status().to_string());
  REQUIRE(r93->checkpoints.count == 1);
  REQUIRE(rl->checkpoints.count == 1);
  const double dz93 = r93->checkpoints.mean_m.z(), dzl = rl->checkpoints.mean_m.z();
  MESSAGE("check point: Lambert-93 " << r93->checkpoints.mean_m.transpose() << " m (sigma0 " << r93->sigma0
                                     << "), local ENU " << rl->checkpoints.mean_m.transpose() << " m (sigma0 " << rl->sigma0
                                     << "); height change " << dz93 - dzl << " m, predicted " << predicted_dz_m << " m");
  // The Cartesian frame fits the observations better (curvature no longer strains the attitudes).
  CHECK(rl->sigma0 < r93->sigma0);
  // The height error drops by at least the projection-scale term (1 - k) H; what remains in the local
  // frame is within the height precision of the geometry, the horizontal error within 2 GSD.
  CHECK(dz93 - dzl > predicted_dz_m - 0.3);
  CHECK(std::abs(dzl) < 1.1);
  CHECK(rl->checkpoints.mean_m.head<2>().norm() < 0.45);
  CHECK(std::abs(dz93) > 5.0);  // the projection-frame set-up of ign_iso_test.cpp (regression value 6.31 m)
}
}  // namespace iso_tests_io_ign_local_frame_test
