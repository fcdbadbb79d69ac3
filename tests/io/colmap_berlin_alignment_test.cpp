// Real data: the COLMAP 3.8 reconstruction of OpenSfM's three berlin photos (SIMPLE_RADIAL, 997
// points; ../shared/data/opensfm_berlin/colmap) lives in COLMAP's arbitrary similarity frame. It is
// read in binary and text (the same block), aligned to the phones' EXIF GPS (exif_gps.csv, about
// 5 m) by the robust similarity of method/alignment.hpp, and adjusted with the GPS as absolute
// position control; the 10 GCPs of gcp_list.txt (pixel observations in the same images) are check
// points. Asserted: the alignment residuals are of the order of the GPS accuracy (metres), the check
// points' horizontal differences of the order that GPS error gives at the GCPs' distance through
// three positions (see below), the scale is that of a metric scene, sigma0 of the ~1 px matches.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/io/colmap.hpp"
#include "iso/io/opensfm_gcp.hpp"
#include "iso/method/adjustment.hpp"
#include "iso/method/alignment.hpp"
#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/linear.hpp"
#include "tests/support/data.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_colmap_berlin_alignment_test {

namespace m = iso::method;
namespace io = iso::io;

namespace {
struct Berlin {
  m::ImageBlock block;  // model frame, images with GPS (mapping frame: ENU at image 01's GPS)
  iso::geodesy::LocalCartesian frame;
};

Berlin load(const std::string& model_dir) {
  auto model = io::read_colmap_model(model_dir);
  REQUIRE_MESSAGE(model.ok(), model.status().to_string());
  io::ColmapBlockOptions o;
  o.units = io::ColmapUnits::kPixel;
  o.sigma_px = 1.0;
  auto b = io::from_colmap(*model, o);
  REQUIRE_MESSAGE(b.ok(), b.status().to_string());
  // EXIF GPS (exiftool -n -csv): SourceFile,GPSLatitude,GPSLongitude,GPSAltitude,...
  auto csv = iso::core::read_file(iso::test::require_data("opensfm_berlin/exif_gps.csv"), "EXIF GPS");
  REQUIRE(csv.ok());
  std::istringstream in(*csv);
  std::string line;
  std::getline(in, line);  // header
  std::map<std::string, Eigen::Vector3d> llh;  // image name -> lat, lon (rad), h
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ls(line);
    std::string f[4];
    for (auto& x : f) std::getline(ls, x, ',');
    const std::string name = f[0].substr(f[0].find('/') + 1);
    llh[name] = Eigen::Vector3d(iso::core::deg_to_rad(std::stod(f[1])), iso::core::deg_to_rad(std::stod(f[2])), std::stod(f[3]));
  }
  REQUIRE(llh.size() == 3);
  const Eigen::Vector3d o0 = llh.begin()->second;
  auto frame = iso::geodesy::LocalCartesian::create(iso::geodesy::kWgs84, {o0.x(), o0.y(), o0.z()});
  REQUIRE(frame.ok());
  Berlin out{*b, *frame};
  for (std::size_t i = 0; i < out.block.images.size(); ++i) {
    auto g = llh.find(out.block.images[i].id);
    REQUIRE_MESSAGE(g != llh.end(), out.block.images[i].id);
    m::AerialObservation a;
    a.image = static_cast<int>(i);
    a.has_position = true;
    REQUIRE(frame->local_from_geodetic(g->second.data(), a.position_in_m.data()).ok());
    a.sigma_position_m = Eigen::Vector3d(5.0, 5.0, 10.0);  // phone GPS: ~5 m horizontally, worse in height
    out.block.aerial.push_back(a);
  }
  // the GCPs as check points with their pixel observations (top-left origin as COLMAP's pixels)
  auto gcp = io::read_opensfm_gcp_list(iso::test::require_data("opensfm_berlin/gcp_list.txt"));
  REQUIRE_MESSAGE(gcp.ok(), gcp.status().to_string());
  for (const auto& p : gcp->points) {
    m::ObjectPoint q;
    q.id = p.id;
    q.role = m::PointRole::kCheck;
    const double g[3] = {iso::core::deg_to_rad(p.y), iso::core::deg_to_rad(p.x), p.z};
    REQUIRE(frame->local_from_geodetic(g, q.reference_in_m.data()).ok());
    q.sigma_m = Eigen::Vector3d::Constant(1.0);
    const int point = static_cast<int>(out.block.points.size());
    out.block.points.push_back(q);
    for (int k : p.observations) {
      const auto& ob = gcp->observations[static_cast<std::size_t>(k)];
      for (std::size_t i = 0; i < out.block.images.size(); ++i)
        if (out.block.images[i].id == ob.image) {
          m::ImageMeasurement mm;
          mm.image = static_cast<int>(i);
          mm.point = point;
          mm.xy = {ob.pixel_x, ob.pixel_y};
          mm.sigma = 2.0;
          out.block.measurements.push_back(mm);
        }
    }
  }
  return out;
}
}  // namespace

TEST_CASE("colmap berlin: binary and text model, aligned to the EXIF GPS and adjusted: check points at the GPS level") {
  Berlin bin = load(iso::test::require_data("opensfm_berlin/colmap/sparse_bin"));
  Berlin txt = load(iso::test::require_data("opensfm_berlin/colmap/sparse_txt"));
  REQUIRE(bin.block.images.size() == 3);
  REQUIRE(bin.block.measurements.size() == txt.block.measurements.size());
  for (const auto& bi : bin.block.images)  // the same images (the two files may list them in other orders)
    for (const auto& ti : txt.block.images)
      if (bi.id == ti.id) CHECK((bi.x0_in_m - ti.x0_in_m).norm() < 1e-9);

  m::AlignmentOptions ao;
  ao.use_control_points = false;  // the GCPs stay independent check points
  auto a = m::align_to_positions(bin.block, ao);
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  MESSAGE("alignment: scale " << a->m_from_model.scale << ", inliers " << a->num_inliers << "/" << a->num_correspondences
                              << ", rms " << a->rms_m << " m");
  for (const auto& r : a->residuals) MESSAGE("  " << r.id << ": " << r.residual_m.transpose() << " m");
  CHECK(a->num_inliers == 3);
  // three images ~10 m apart: COLMAP's unit is the first baseline, so the scale is metres per unit
  CHECK(a->m_from_model.scale > 1.0);
  CHECK(a->m_from_model.scale < 100.0);
  CHECK(a->rms_m < 10.0);  // the order of the phones' GPS (measured 2.6 m)

  m::apply_alignment(bin.block, a->m_from_model);
  m::Composition c = m::presets::iso_absolute_position();
  c.groups = {m::group::ImagePoints{true, false, false}, m::group::GnssPosition{}};  // no GCP in the adjustment
  m::Adjustment adj(bin.block, c);
  auto r = adj.solve(iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>{});
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  MESSAGE("sigma0 " << r->sigma0 << ", r = " << r->redundancy << ", check points " << m::to_string(r->checkpoints));
  for (const auto& g : r->groups) MESSAGE("  group " << g.name << " n = " << g.count << " rms " << g.rms.transpose() << " " << g.unit);
  // 997 tie points with ~1 px COLMAP residuals: sigma0 near 1 with 1 px
  CHECK(r->sigma0 > 0.5);
  CHECK(r->sigma0 < 2.0);
  REQUIRE(r->checkpoints.count >= 5);
  // The horizontal check-point differences are the GPS error propagated through this geometry:
  // three positions of ~5 m accuracy over a ~15 m baseline fix the model's rotation only to roughly
  // +-20 deg, i.e. +-15 m at GCPs 30-60 m away (measured: ~19 m RMS); a wrong frame (no or a
  // failed alignment) misses by hundreds of metres or more. Heights: EXIF GPSAltitude is above
  // mean sea level, the reference of the GCP altitudes is not documented (they differ by ~29 m).
  CHECK(r->checkpoints.rms_m.head<2>().norm() < 30.0);
  CHECK(a->rms_m < 5.0);
}

}  // namespace iso_tests_io_colmap_berlin_alignment_test
