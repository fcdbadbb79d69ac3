// COLMAP text model: a simulated block written as COLMAP text and read back (identical to 1e-12),
// the pose convention against a hand-computed case, camera-model mapping, one test per error class
// and a deterministic mutation test.
#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "iso/io/colmap.hpp"
#include "iso/lie/so3.hpp"
#include "iso/simulation/block_simulator.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_colmap_io_test {

using namespace iso::io;

namespace {
iso::method::ImageBlock simulated_block() {
  auto o = iso::simulation::preset("cr1");
  REQUIRE(o.ok());
  o->io[3] = o->io[4] = o->io[5] = o->io[6] = o->io[7] = 0.0;  // COLMAP PINHOLE: no thesis distortion
  auto sim = iso::simulation::simulate(*o);
  REQUIRE(sim.ok());
  iso::method::ImageBlock b = sim->block;
  for (std::size_t p = 0; p < b.points.size(); ++p) {  // every point with an estimate (the truth)
    b.points[p].x_in_m = sim->truth.points[p].x_in_m;
    b.points[p].has_estimate = true;
  }
  return b;
}
ColmapModel parse_all(const ColmapText& t) {
  auto c = parse_colmap_cameras(t.cameras, "cameras.txt");
  auto i = parse_colmap_images(t.images, "images.txt");
  auto p = parse_colmap_points3d(t.points3d, "points3D.txt");
  REQUIRE(c.ok());
  REQUIRE(i.ok());
  REQUIRE(p.ok());
  ColmapModel m{*c, *i, *p};
  REQUIRE(check_colmap_model(m, "images.txt", "points3D.txt").ok());
  return m;
}
}  // namespace

TEST_CASE("COLMAP round trip of a simulated block through the text files is identical to 1e-12") {
  const iso::method::ImageBlock b = simulated_block();
  REQUIRE(b.images.size() > 10);
  const double s = 0.00478;
  auto m = to_colmap(b, {s, 0.5});
  REQUIRE(m.ok());
  const std::string dir = (std::filesystem::temp_directory_path() / "iso_colmap_roundtrip_test").string();
  std::filesystem::create_directories(dir);
  REQUIRE(write_colmap_model(dir, *m).ok());
  auto back_model = read_colmap_model(dir);
  REQUIRE(back_model.ok());
  auto back = from_colmap(*back_model, {s, 0.5});
  REQUIRE(back.ok());
  REQUIRE(back->images.size() == b.images.size());
  REQUIRE(back->points.size() == b.points.size());
  REQUIRE(back->measurements.size() == b.measurements.size());
  for (int k = 0; k < 3; ++k) CHECK(std::abs(back->cameras[0].io[static_cast<std::size_t>(k)] - b.cameras[0].io[static_cast<std::size_t>(k)]) < 1e-12);
  CHECK(std::abs(back->cameras[0].width_mm - b.cameras[0].width_mm) < s);  // format rounded to whole pixels
  double max_x0 = 0, max_w = 0, max_pt = 0, max_xy = 0;
  for (std::size_t i = 0; i < b.images.size(); ++i) {
    CHECK(back->images[i].id == b.images[i].id);
    max_x0 = std::max(max_x0, (back->images[i].x0_in_m - b.images[i].x0_in_m).cwiseAbs().maxCoeff());
    const Eigen::Matrix3d Ra = iso::lie::rotation_from_angle_axis<double>(back->images[i].w_m_from_c);
    const Eigen::Matrix3d Rb = iso::lie::rotation_from_angle_axis<double>(b.images[i].w_m_from_c);
    max_w = std::max(max_w, (Ra - Rb).cwiseAbs().maxCoeff());
  }
  for (std::size_t p = 0; p < b.points.size(); ++p)
    max_pt = std::max(max_pt, (back->points[p].x_in_m - b.points[p].x_in_m).cwiseAbs().maxCoeff());
  std::map<std::pair<int, int>, Eigen::Vector2d> xy;
  for (const auto& mm : b.measurements) xy[{mm.image, mm.point}] = mm.xy;
  for (const auto& mm : back->measurements) {
    auto it = xy.find({mm.image, mm.point});
    REQUIRE(it != xy.end());
    max_xy = std::max(max_xy, (mm.xy - it->second).cwiseAbs().maxCoeff());
  }
  CHECK(max_x0 < 1e-12);
  CHECK(max_w < 1e-12);
  CHECK(max_pt < 1e-12);
  CHECK(max_xy < 1e-12);
  // The model itself round-trips bitwise through the text.
  const ColmapModel again = parse_all(to_colmap_text(*back_model));
  CHECK(to_colmap_text(again).images == to_colmap_text(*back_model).images);
  std::filesystem::remove_all(dir);
}

TEST_CASE("COLMAP pose convention: qvec/tvec = cam_from_world, camera y down, z viewing") {
  // A nadir camera 100 m above the origin, thesis R_c^m = I (x east, y north, z up).
  iso::method::ImageBlock b;
  iso::method::CameraIo c;
  c.io[0] = 10.0;
  c.width_mm = 10.0;
  c.height_mm = 8.0;
  b.cameras.push_back(c);
  iso::method::Image im;
  im.id = "a.jpg";
  im.x0_in_m = {1, 2, 100};
  im.has_eo = true;
  b.images.push_back(im);
  iso::method::ObjectPoint p;
  p.x_in_m = {11, 2, 0};  // 10 m east of nadir: x_mm = 10 * 10/100 = 1 mm, to the right
  p.has_estimate = true;
  b.points.push_back(p);
  iso::method::ImageMeasurement mm;
  mm.xy = {1.0, 0.0};
  b.measurements.push_back(mm);
  auto m = to_colmap(b, {0.01, 0.5});
  REQUIRE(m.ok());
  const ColmapImage& ci = m->images[0];
  // R_cam_from_world = diag(1, -1, -1): a 180 deg rotation about x, q = (0, 1, 0, 0).
  CHECK(std::abs(ci.qvec[0]) < 1e-15);
  CHECK(std::abs(std::abs(ci.qvec[1]) - 1.0) < 1e-15);
  CHECK(ci.tvec.isApprox(Eigen::Vector3d(-1, 2, 100), 1e-15));
  // x_cam = R X + t: the point is 100 m in front (z > 0), u = fx X/Z + cx.
  const Eigen::Vector3d xc = ci.cam_from_world_rotation() * p.x_in_m + ci.tvec;
  CHECK(xc.z() == doctest::Approx(100));
  const auto& cc = m->cameras[0];
  CHECK(cc.params[0] * xc.x() / xc.z() + cc.params[2] == doctest::Approx(ci.points2d[0].x));
  CHECK(ci.points2d[0].x == doctest::Approx(500 + 100));
  CHECK(ci.points2d[0].y == doctest::Approx(400));
  CHECK(ci.projection_centre().isApprox(im.x0_in_m, 1e-14));
}

TEST_CASE("COLMAP camera models map onto the iso registry types") {
  ColmapCamera c{1, "OPENCV", 100, 80, {500, 510, 50, 40, 0.1, -0.01, 0.001, 0.002}, 1};
  auto m = to_iso_camera(c);
  REQUIRE(m.ok());
  CHECK(m->model == "opencv");
  CHECK(m->params.size() == 16);
  CHECK(m->params[0] == 0.1);
  CHECK(m->params[3] == 0.002);
  CHECK(m->params[12] == 500);
  CHECK(m->params[15] == 40);
  auto sr = to_iso_camera({2, "SIMPLE_RADIAL", 100, 80, {500, 50, 40, 0.2}, 1});
  REQUIRE(sr.ok());
  CHECK(sr->params[0] == 0.2);
  CHECK(sr->params[13] == 500);
  auto pin = to_iso_camera({3, "SIMPLE_PINHOLE", 100, 80, {500, 50, 40}, 1});
  REQUIRE(pin.ok());
  CHECK(pin->model == "pinhole");
  CHECK(pin->params == std::vector<double>{500, 500, 50, 40});
  CHECK(to_iso_camera({4, "FOV", 100, 80, {1, 2, 3, 4, 5}, 1}).status().code() == iso::core::StatusCode::kUnsupported);
  // The fisheye models with fewer coefficients are Kannala-Brandt with the others 0.
  auto srf = to_iso_camera({5, "SIMPLE_RADIAL_FISHEYE", 100, 80, {500, 50.5, 40.5, 0.02}, 1});
  REQUIRE(srf.ok());
  CHECK(srf->model == "kannala_brandt");
  CHECK(srf->params == std::vector<double>{0.02, 0, 0, 0, 500, 500, 50.5, 40.5});
  auto rf = to_iso_camera({6, "RADIAL_FISHEYE", 100, 80, {500, 50.5, 40.5, 0.02, -0.003}, 1});
  REQUIRE(rf.ok());
  CHECK(rf->params == std::vector<double>{0.02, -0.003, 0, 0, 500, 500, 50.5, 40.5});
  // FOV and THIN_PRISM_FISHEYE: iso cameras of the registry, but no block models.
  const ColmapCamera fov{7, "FOV", 100, 80, {500, 510, 50.5, 40.5, 0.9}, 1};
  const ColmapCamera tp{8, "THIN_PRISM_FISHEYE", 100, 80, {500, 510, 50.5, 40.5, 1, 2, 3, 4, 5, 6, 7, 8}, 1};
  auto st = to_iso_camera(fov).status();
  CHECK(st.code() == iso::core::StatusCode::kUnsupported);
  CHECK(st.message().find("COLMAP model 'FOV' of camera 7 is unsupported for adjustment") != std::string::npos);
  CHECK(to_iso_camera(tp).status().message().find("'THIN_PRISM_FISHEYE' of camera 8 is unsupported for adjustment") !=
        std::string::npos);
  auto rfov = to_iso_registry_camera(fov);
  REQUIRE(rfov.ok());
  CHECK(rfov->model == "fov");
  CHECK(rfov->params == std::vector<double>{0.9, 500, 510, 50.5, 40.5});
  auto rtp = to_iso_registry_camera(tp);
  REQUIRE(rtp.ok());
  CHECK(rtp->params == std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 500, 510, 50.5, 40.5});
  CHECK(to_iso_registry_camera({9, "EUCM", 100, 80, {1, 2, 3, 4, 5, 6}, 1}).status().code() ==
        iso::core::StatusCode::kUnsupported);
  // ... and the block conversion stops there, naming the model.
  ColmapModel m1;
  m1.cameras.push_back(fov);
  ColmapBlockOptions px;
  px.units = ColmapUnits::kPixel;
  CHECK(from_colmap(m1, px).status().message().find("'FOV'") != std::string::npos);
  // A block of a RADIAL_FISHEYE camera reads in pixels as kannala_brandt.
  m1.cameras[0] = {1, "RADIAL_FISHEYE", 100, 80, {500, 50.5, 40.5, 0.02, -0.003}, 1};
  auto b = from_colmap(m1, px);
  REQUIRE(b.ok());
  CHECK(b->cameras[0].model == iso::method::CameraModel::kKannalaBrandt);
}

TEST_CASE("COLMAP errors: cameras.txt") {
  auto msg = [](const std::string& t) { return parse_colmap_cameras(t, "cameras.txt").status().message(); };
  CHECK(msg("1 PINHOLE 100 80 500 500 50\n").find("cameras.txt:1:") != std::string::npos);
  CHECK(msg("1 PINHOLE 100 80 500 500 50\n").find("has 4 parameters, found 3") != std::string::npos);
  CHECK(msg("1 FISHY 100 80 1\n").find("cameras.txt:1:3: field 'MODEL'") != std::string::npos);
  CHECK(msg("x PINHOLE 100 80 1 1 1 1\n").find("field 'CAMERA_ID'") != std::string::npos);
  CHECK(msg("1 PINHOLE -5 80 1 1 1 1\n").find("field 'WIDTH'") != std::string::npos);
  CHECK(msg("1 PINHOLE 100 80 1 1 q 1\n").find("field 'PARAMS[2]'") != std::string::npos);
  CHECK(msg("# c\n1 PINHOLE 100 80 1 1 1 1\n1 PINHOLE 100 80 1 1 1 1\n").find("cameras.txt:3:1") != std::string::npos);
}

TEST_CASE("COLMAP errors: images.txt") {
  auto msg = [](const std::string& t) { return parse_colmap_images(t, "images.txt").status().message(); };
  CHECK(msg("1 1 0 0 0 0 0 0 1 a.jpg\n1 2\n").find("images.txt:2:") != std::string::npos);
  CHECK(msg("1 1 0 0 0 0 0 0 1 a.jpg\n1 2 0\n").find("POINT3D_ID") != std::string::npos);
  CHECK(msg("1 1 0 0 0 0 0 0 1 a.jpg\n1 y 5\n").find("images.txt:2:3: field 'POINTS2D[0].Y'") != std::string::npos);
  CHECK(msg("1 2 0 0 0 0 0 0 1 a.jpg\n\n").find("quaternion norm") != std::string::npos);
  CHECK(msg("1 1 0 0 0 0 0 0 1 a b.jpg\n\n").find("expected 10 fields") != std::string::npos);
  CHECK(msg("1 1 0 0 0 0 0 0 1 a.jpg\n").find("missing the POINTS2D line") != std::string::npos);
  CHECK(msg("1 1 0 0 0 0 0 0 1 a.jpg\n\n1 1 0 0 0 0 0 0 1 b.jpg\n\n").find("duplicate image id") != std::string::npos);
}

TEST_CASE("COLMAP errors: points3D.txt and cross-file consistency") {
  auto msg = [](const std::string& t) { return parse_colmap_points3d(t, "points3D.txt").status().message(); };
  CHECK(msg("1 0 0 0 255 0 0 0.5 1\n").find("points3D.txt:1:") != std::string::npos);
  CHECK(msg("1 0 0 0 256 0 0 0.5\n").find("field 'R'") != std::string::npos);
  CHECK(msg("1 0 0 0 0 0 0 -2\n").find("field 'ERROR'") != std::string::npos);
  CHECK(parse_colmap_points3d("1 0 0 0 0 0 0 -1\n", "p").ok());  // -1: error not computed (COLMAP's default)
  CHECK(msg("1 0 nan 0 0 0 0 0\n").find("points3D.txt:1:5: field 'Y'") != std::string::npos);
  ColmapModel m;
  m.cameras.push_back({1, "PINHOLE", 10, 10, {1, 1, 5, 5}, 1});
  m.images.push_back({1, {1, 0, 0, 0}, {0, 0, 0}, 2, "a.jpg", {{1, 2, 7}}, 5});
  CHECK(check_colmap_model(m, "images.txt", "points3D.txt").message().find("images.txt:5: field 'CAMERA_ID'") != std::string::npos);
  m.images[0].camera_id = 1;
  CHECK(check_colmap_model(m, "images.txt", "points3D.txt").message().find("images.txt:6: field 'POINTS2D[0].POINT3D_ID'") !=
        std::string::npos);
  ColmapPoint3D p;
  p.id = 7;
  p.track = {{1, 3}};
  p.line = 4;
  m.points.push_back(p);
  CHECK(check_colmap_model(m, "images.txt", "points3D.txt").message().find("points3D.txt:4: field 'TRACK[0].POINT2D_IDX'") !=
        std::string::npos);
  m.points[0].track[0].point2d_idx = 0;
  CHECK(check_colmap_model(m, "images.txt", "points3D.txt").ok());
  CHECK(read_colmap_model("/nonexistent-dir").status().code() == iso::core::StatusCode::kIoError);
}

TEST_CASE("COLMAP readers: deterministic mutations never crash and name the file") {
  ColmapModel m;
  m.cameras.push_back({1, "OPENCV", 100, 80, {500, 510, 50, 40, 0.1, -0.01, 0.001, 0.002}, 1});
  m.images.push_back({1, {0.5, 0.5, 0.5, 0.5}, {1, 2, 3}, 1, "a.jpg", {{1.5, 2.5, 1}, {3, 4, -1}}, 0});
  m.images.push_back({2, {1, 0, 0, 0}, {0, 0, 0}, 1, "b.jpg", {{5, 6, 1}}, 0});
  ColmapPoint3D p;
  p.id = 1;
  p.xyz = {1, 2, 3};
  p.track = {{1, 0}, {2, 0}};
  m.points.push_back(p);
  const ColmapText good = to_colmap_text(m);
  std::mt19937 rng(99);
  const std::string alphabet = "0123456789 .-e\n#xP";
  auto mutate = [&](std::string t) {
    for (int e = 0; e < 1 + static_cast<int>(rng() % 3); ++e) {
      const std::size_t pos = rng() % t.size();
      if (rng() % 2) t[pos] = alphabet[rng() % alphabet.size()];
      else t.erase(pos, 1 + rng() % 6);
      if (t.empty()) t = "#";
    }
    return t;
  };
  int failures = 0;
  for (int trial = 0; trial < 300; ++trial) {
    auto c = parse_colmap_cameras(mutate(good.cameras), "mut_cameras.txt");
    auto i = parse_colmap_images(mutate(good.images), "mut_images.txt");
    auto q = parse_colmap_points3d(mutate(good.points3d), "mut_points3D.txt");
    if (!c.ok()) { ++failures; CHECK(c.status().message().rfind("mut_cameras.txt", 0) == 0); }
    if (!i.ok()) { ++failures; CHECK(i.status().message().rfind("mut_images.txt", 0) == 0); }
    if (!q.ok()) { ++failures; CHECK(q.status().message().rfind("mut_points3D.txt", 0) == 0); }
    if (c.ok() && i.ok() && q.ok()) {
      ColmapModel mm{*c, *i, *q};
      auto s = check_colmap_model(mm, "mut_images.txt", "mut_points3D.txt");
      if (!s.ok()) CHECK(s.message().rfind("mut_", 0) == 0);
      else (void)from_colmap(mm, {0.01, 0.5});
    }
  }
  CHECK(failures > 150);
}
}  // namespace iso_tests_io_colmap_io_test
