// IGN / MicMac aerial block (micmac_ign_aerial_ucem3): readers checked against literal values of the
// files, the OPK convention checked on the data (the GCP 724046 reprojects near its five
// measurements only with R_c^m = Rx(O) Ry(P) Rz(K), camera z up), the conversion into an ImageBlock,
// error classes and a deterministic mutation test of every reader.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "iso/io/micmac.hpp"
#include "iso/lie/opk.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_ign_files_test {

namespace {
constexpr double kPi = 3.14159265358979323846;
const char* kDir = "micmac_ign_aerial_ucem3/";
std::string data(const std::string& f) { return ISO_REQUIRE_DATA(std::string(kDir) + f); }

// Pixel (column, row) of a ground point for the IGN camera, closed form (thesis eq 4.2.1 with
// c' = (x right, y up, z up)): x = -c X_c/Z_c, col = PPx + x/s, row = PPy - y/s.
Eigen::Vector2d project_px(const iso::io::IgnCamera& cam, const Eigen::Matrix3d& m_from_c, const Eigen::Vector3d& x0,
                           const Eigen::Vector3d& X) {
  const Eigen::Vector3d p = m_from_c.transpose() * (X - x0);
  return {cam.pp_x_px - cam.focal_px * p.x() / p.z(), cam.pp_y_px + cam.focal_px * p.y() / p.z()};
}
}  // namespace

TEST_CASE("IGN files: OPK lists with and without header, literal values") {
  auto t = iso::io::read_ign_opk(data("ExternalData/trajectograhie.opk"));
  REQUIRE(t.ok());
  CHECK(t->records.size() == 5856);
  CHECK(t->projection.empty());
  // Line 2: "21FD244720x00011_00001 516106.640 6518458.870 6747.580 0.44558 -0.13855 21.27599 UCE-M3-f120-s07"
  const auto& r0 = t->records[0];
  CHECK(r0.id == "21FD244720x00011_00001");
  CHECK(r0.x0_m.x() == 516106.640);
  CHECK(r0.x0_m.z() == 6747.580);
  CHECK(r0.opk_rad.z() == doctest::Approx(21.27599 * kPi / 180).epsilon(1e-15));
  CHECK(r0.camera == "UCE-M3-f120-s07");
  CHECK(r0.line == 2);
  auto a = iso::io::read_ign_opk(data("ExternalData/21FD2447_alt.OPK"));
  REQUIRE(a.ok());
  CHECK(a->records.size() == 5445);
  CHECK(a->projection == "LAMBERT93");
  CHECK(a->height_reference == "inconnu");
  CHECK(a->angle_unit == iso::core::AngleUnit::kDeg);
  CHECK(a->records[0].line == 6);
  CHECK(a->records[0].x0_m.y() == 6514890.397);
  CHECK(a->records[0].opk_rad.x() == doctest::Approx(0.058469777211 * kPi / 180).epsilon(1e-15));
}

TEST_CASE("IGN files: camera XML, image set, tie points, GCP") {
  auto cam = iso::io::read_ign_camera_xml(data("ExternalData/s07_UC_Eagle_M3_120.xml"));
  REQUIRE(cam.ok());
  CHECK(cam->name == "UCE-M3-f120-s07");
  CHECK(cam->focal_px == 30975);
  CHECK(cam->pp_x_px == 13230);
  CHECK(cam->pp_y_px == 8502);
  CHECK(cam->width_px == 26460);
  CHECK(cam->height_px == 17004);
  CHECK(cam->pixel_size_m == 0.000004);
  CHECK(cam->focal_px * cam->pixel_size_mm() == doctest::Approx(123.9).epsilon(1e-12));
  auto set = iso::io::read_mmvii_image_set(data("ImAerien.xml"));
  REQUIRE(set.ok());
  REQUIRE(set->size() == 20);
  CHECK(set->front() == "21FD244720x00015_00614.tif");
  CHECK(set->back() == "21FD244720x00017_00893.tif");
  auto ties = iso::io::read_micmac_measurements(data("ExternalData/Filtered_all_liaisons.mes"));
  REQUIRE(ties.ok());
  CHECK(ties->size() == 20207);
  CHECK(ties->front().point == "MES_950865");
  CHECK(ties->front().image == "21FD244720x00015_00619");
  CHECK(ties->front().x_px == 21638.32);
  CHECK(ties->front().y_px == 11922.15);
  auto app = iso::io::read_micmac_ground_points(data("ExternalData/Filtered_Terrain.APP"));
  REQUIRE(app.ok());
  REQUIRE(app->size() == 1);
  CHECK(app->front().id == "724046");
  CHECK(app->front().code == "13");
  CHECK(app->front().x_m == Eigen::Vector3d(521565.580, 6459960.990, 252.830));
  auto mes = iso::io::read_micmac_measurements(data("ExternalData/Filtered_Terrain.MES"));
  REQUIRE(mes.ok());
  REQUIRE(mes->size() == 5);
  CHECK(mes->at(2).image == "21FD244720x00016_00811");
  CHECK(mes->at(2).x_px == 5810.99);
  CHECK(mes->at(2).y_px == 14615.5);
}

TEST_CASE("IGN OPK convention: the GCP reprojects within 10 px with R_c^m = Rx(O) Ry(P) Rz(K), camera z up") {
  auto cam = iso::io::read_ign_camera_xml(data("ExternalData/s07_UC_Eagle_M3_120.xml"));
  auto traj = iso::io::read_ign_opk(data("ExternalData/trajectograhie.opk"));
  auto alt = iso::io::read_ign_opk(data("ExternalData/21FD2447_alt.OPK"));
  auto app = iso::io::read_micmac_ground_points(data("ExternalData/Filtered_Terrain.APP"));
  auto mes = iso::io::read_micmac_measurements(data("ExternalData/Filtered_Terrain.MES"));
  REQUIRE((cam.ok() && traj.ok() && alt.ok() && app.ok() && mes.ok()));
  const Eigen::Vector3d X = app->front().x_m;
  for (const auto& m : *mes) {
    const auto& r = traj->records[static_cast<std::size_t>(traj->find(m.image))];
    const Eigen::Vector2d px = project_px(*cam, r.m_from_c(), r.x0_m, X);
    const Eigen::Vector2d d = px - Eigen::Vector2d(m.x_px, m.y_px);
    CHECK(d.norm() < 10.0);  // measured 6.4 .. 9.8 px: direct georeferencing error of the trajectory
    // The transposed reading (R = c_from_m) is thousands of pixels off: the test discriminates.
    CHECK((project_px(*cam, r.m_from_c().transpose(), r.x0_m, X) - Eigen::Vector2d(m.x_px, m.y_px)).norm() > 1000.0);
    // The "_alt" heights (~52 m lower) are in another vertical system than the GCP: ~0.7 % scale.
    const auto& ra = alt->records[static_cast<std::size_t>(alt->find(m.image))];
    CHECK((project_px(*cam, ra.m_from_c(), ra.x0_m, X) - Eigen::Vector2d(m.x_px, m.y_px)).norm() > 50.0);
  }
}

TEST_CASE("IGN block conversion: 20 images, mm about the sensor centre, aerial observations from the OPK") {
  auto cam = iso::io::read_ign_camera_xml(data("ExternalData/s07_UC_Eagle_M3_120.xml"));
  auto traj = iso::io::read_ign_opk(data("ExternalData/trajectograhie.opk"));
  auto set = iso::io::read_mmvii_image_set(data("ImAerien.xml"));
  auto ties = iso::io::read_micmac_measurements(data("ExternalData/Filtered_all_liaisons.mes"));
  auto app = iso::io::read_micmac_ground_points(data("ExternalData/Filtered_Terrain.APP"));
  auto mes = iso::io::read_micmac_measurements(data("ExternalData/Filtered_Terrain.MES"));
  REQUIRE((cam.ok() && traj.ok() && set.ok() && ties.ok() && app.ok() && mes.ok()));
  iso::io::IgnBlockReport rep;
  auto b = iso::io::to_image_block(*cam, *traj, *set, *ties, *app, *mes, {}, &rep);
  REQUIRE(b.ok());
  CHECK(b->images.size() == 20);
  CHECK(b->aerial.size() == 20);
  CHECK(b->points.size() == 8537 + 1);
  CHECK(b->measurements.size() == 20207 + 5);
  CHECK(rep.measurements_outside_set == 0);
  CHECK(b->cameras[0].io[0] == doctest::Approx(123.9).epsilon(1e-12));
  CHECK(b->cameras[0].io[1] == 0.0);
  CHECK(b->cameras[0].io[2] == 0.0);
  CHECK(b->images[0].strip == 0);
  CHECK(b->images[7].strip == 1);
  CHECK(b->images[19].strip == 2);
  CHECK(b->images[0].time_s == 614);
  // First tie measurement: MES_950865 in 00619 at (21638.32, 11922.15) px.
  const auto& m0 = b->measurements[0];
  CHECK(b->images[static_cast<std::size_t>(m0.image)].id == "21FD244720x00015_00619");
  CHECK(m0.xy.x() == doctest::Approx((21638.32 - 13230) * 0.004).epsilon(1e-12));
  CHECK(m0.xy.y() == doctest::Approx(-(11922.15 - 8502) * 0.004).epsilon(1e-12));
  CHECK(m0.sigma == doctest::Approx(0.002));
  // EO and aerial attitude: R_b^m M^T = R_c^m = from_opk(O, P, K).
  const auto& r = traj->records[static_cast<std::size_t>(traj->find("21FD244720x00016_00810"))];
  const auto& im = b->images[10];
  CHECK(im.id == "21FD244720x00016_00810");
  const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
  CHECK((R - r.m_from_c()).norm() < 1e-12);
  CHECK((b->aerial[10].m_from_b * b->system.nominal_c_from_b.transpose() - R).norm() < 1e-12);
  CHECK(b->aerial[10].position_in_m == r.x0_m);
  CHECK(b->points.back().role == iso::method::PointRole::kControl);
}

TEST_CASE("IGN readers: error classes name file, line, column, field and text") {
  auto opk = [](const std::string& t) { return iso::io::parse_ign_opk(t, "l.opk").status().message(); };
  CHECK(opk("ID X Y Z O P K CAMERA\na 1 2 3 4 5 x6 c\n").find("l.opk:2:13: field 'K'") != std::string::npos);
  CHECK(opk("ID X Y Z O P K CAMERA\na 1 2 3 4 5\n").find("l.opk:2:") != std::string::npos);
  CHECK(opk("ID X Y Z W P K CAMERA\n").find("field 'column header'") != std::string::npos);
  CHECK(opk("UNITE ANGLE : furlong\n").find("field 'UNITE ANGLE'") != std::string::npos);
  CHECK(opk("ID X Y Z O P K\n").find("no OPK record") != std::string::npos);
  auto g = iso::io::parse_ign_opk("UNITE ANGLE : grade\nNOM X Y Z O P K CAMERA\na 1 2 3 100 0 0 c\n", "g.opk");
  REQUIRE(g.ok());
  CHECK(g->records[0].opk_rad.x() == doctest::Approx(kPi / 2));
  auto mes = [](const std::string& t) { return iso::io::parse_micmac_measurements(t, "m.mes").status().message(); };
  CHECK(mes("p1 im1 10.5 2e\n").find("m.mes:1:13: field 'y'") != std::string::npos);
  CHECK(mes("p1 im1 10.5\n").find("expected 4 fields") != std::string::npos);
  CHECK(mes("p1 im1 1 2\np1 im1 3 4\n").find("first on line 1") != std::string::npos);
  auto app = [](const std::string& t) { return iso::io::parse_micmac_ground_points(t, "g.APP").status().message(); };
  CHECK(app("724046 13 1 2 zz\n").find("g.APP:1:15: field 'Z'") != std::string::npos);
  CHECK(app("a 1 1 2 3\na 1 1 2 3\n").find("duplicate point") != std::string::npos);
  auto xml = [](const std::string& t) { return iso::io::parse_ign_camera_xml(t, "c.xml").status().message(); };
  CHECK(xml("<sensor><usefull-frame><w>10</w><h>5</h></usefull-frame></sensor>").find("field 'focal'") != std::string::npos);
  CHECK(xml("<usefull-frame><w>10</w><h>5</h></usefull-frame>\n<focal><x>1</x><y>q</y><z>3</z></focal>")
            .find("c.xml:2: field 'focal/y'") != std::string::npos);
  CHECK(iso::io::parse_mmvii_image_set("<el>\"a\"", "s.xml").status().message().find("unterminated") != std::string::npos);
  CHECK(iso::io::read_ign_opk("/nonexistent/x.opk").status().code() == iso::core::StatusCode::kIoError);
}

TEST_CASE("IGN readers: deterministic mutations never crash and name the file") {
  const std::string opk =
      "CHANTIER : x\nPROJECTION : LAMBERT93\nUNITE ANGLE  : degre\nNOM\tX\tY\tZ\tO\tP\tK\tCAMERA\n"
      "21FD244720x00011_00004 517506.277 6514890.397 6694.844 0.058469777211 -0.045214072777 21.650193798606 UCE\n"
      "21FD244720x00011_00006 518445.375 6512513.217 6695.139 -0.065039092941 -0.009328151740 21.654099196427 UCE\n";
  const std::string mes = "MES_0 21FD244720x00015_00614 20883.26 15593.04\nMES_1 21FD244720x00015_00615 2 3\n";
  const std::string app = "724046 13 521565.580 6459960.990 252.830\n724047 13 1 2 3\n";
  const std::string xml =
      "<sensor><name> s07 </name><usefull-frame><rect><w> 26460 </w><h> 17004 </h></rect></usefull-frame>"
      "<focal><pt3d><x> 13230 </x><y> 8502 </y><z> 30975 </z></pt3d></focal><pixel_size> 0.000004 </pixel_size></sensor>";
  std::mt19937 rng(4711);
  const std::string alphabet = "0123456789 .-:<>/\nxKNOM\t";
  auto mutate = [&](std::string t) {
    for (int e = 0; e < 1 + static_cast<int>(rng() % 3); ++e) {
      const std::size_t pos = rng() % t.size();
      if (rng() % 2) t[pos] = alphabet[rng() % alphabet.size()];
      else t.erase(pos, 1 + rng() % 6);
      if (t.empty()) t = " ";
    }
    return t;
  };
  int failures = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto r1 = iso::io::parse_ign_opk(mutate(opk), "mut.opk");
    if (!r1.ok()) { ++failures; CHECK(r1.status().message().rfind("mut.opk", 0) == 0); }
    auto r2 = iso::io::parse_micmac_measurements(mutate(mes), "mut.mes");
    if (!r2.ok()) { ++failures; CHECK(r2.status().message().rfind("mut.mes", 0) == 0); }
    auto r3 = iso::io::parse_micmac_ground_points(mutate(app), "mut.APP");
    if (!r3.ok()) { ++failures; CHECK(r3.status().message().rfind("mut.APP", 0) == 0); }
    auto r4 = iso::io::parse_ign_camera_xml(mutate(xml), "mut.xml");
    if (!r4.ok()) { ++failures; CHECK(r4.status().message().rfind("mut.xml", 0) == 0); }
  }
  CHECK(failures > 200);
}
}  // namespace iso_tests_io_ign_files_test
