// Drone metadata (senseFly geoinfo, ODM geo.txt, exiftool -n -csv DJI): values read against the
// text, the DJI gimbal convention against hand-computed matrices, the senseFly attitude convention
// against the real eBee flight (course from the positions, relative rotations of COLMAP models),
// every error class with file, line, field and value, and the project inputs: the fixture's GNSS/IMU
// table rewritten in each format gives the same block and the same adjustment (1e-6).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "iso/geodesy/crs.hpp"
#include "iso/io/colmap.hpp"
#include "iso/io/exiftool_dji.hpp"
#include "iso/io/odm_geo.hpp"
#include "iso/io/project.hpp"
#include "iso/io/sensefly_geoinfo.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/rpy.hpp"
#include "iso/lie/so3.hpp"
#include "tests/support/data.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_drone_metadata_test {

namespace io = iso::io;
namespace fs = std::filesystem;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
const Matrix3d kEnuFromNed = (Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();

template <class R>
std::string error_of(const R& r) {
  return r.ok() ? std::string("(no error)") : r.status().message();
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

double angle_deg(const Matrix3d& R) { return std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0)) / kDeg; }
}  // namespace

// ---- DJI gimbal convention ----------------------------------------------------------------------

TEST_CASE("DJI gimbal: nadir with yaw 0 and 90 deg, and an oblique view computed by hand") {
  // Nadir, yaw 0: image top north, image right east, camera z up: R_c^ENU = I (omega = phi = kappa = 0).
  Matrix3d c0 = kEnuFromNed * io::camera_ned_from_dji_gimbal(0.0, -90 * kDeg, 0.0);
  CHECK((c0 - Matrix3d::Identity()).norm() < 1e-15);
  // Nadir, yaw 90 deg (aircraft heading east): image top east, image right south:
  // c_x = (0, -1, 0), c_y = (1, 0, 0), c_z = (0, 0, 1) in ENU = Rz(-90 deg), kappa = -90 deg.
  Matrix3d c90 = kEnuFromNed * io::camera_ned_from_dji_gimbal(90 * kDeg, -90 * kDeg, 0.0);
  Matrix3d expected90;
  expected90 << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  CHECK((c90 - expected90).norm() < 1e-15);
  iso::lie::Opk<double> opk{};
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r90 = c90;
  REQUIRE(iso::lie::to_opk(r90.data(), &opk).ok());
  CHECK(opk.omega == doctest::Approx(0.0));
  CHECK(opk.phi == doctest::Approx(0.0));
  CHECK(opk.kappa == doctest::Approx(-90 * kDeg));
  // Yaw 30 deg, pitch -60 deg (30 deg off nadir toward azimuth 30), roll 0. By hand in NED:
  // view g_x = Rz(30) (cos 60, 0, sin 60) = (0.5 cos 30, 0.5 sin 30, sin 60); image right
  // g_y = (-sin 30, cos 30, 0); image bottom g_z = Rz(30) (-sin 60, 0, cos 60). The camera frame
  // c_x = g_y, c_y = -g_z, c_z = -g_x, in ENU (swap the first two, negate the third):
  const double s30 = 0.5, c30 = std::sqrt(3.0) / 2, s60 = c30, c60 = 0.5;
  Matrix3d expected;
  expected.col(0) = Vector3d(c30, -s30, 0);                    // g_y = (-s30, c30, 0) NED
  expected.col(1) = Vector3d(s60 * s30, s60 * c30, c60);      // -g_z = (s60 c30, s60 s30, -c60) NED
  expected.col(2) = Vector3d(-c60 * s30, -c60 * c30, s60);    // -g_x = (-c60 c30, -c60 s30, -s60) NED
  Matrix3d oblique = kEnuFromNed * io::camera_ned_from_dji_gimbal(30 * kDeg, -60 * kDeg, 0.0);
  CHECK((oblique - expected).norm() < 1e-15);
  CHECK(expected.col(0).cross(expected.col(1)).isApprox(expected.col(2), 1e-15));
  // The numbers: c_z = (-0.25, -0.4330127, 0.8660254) ENU: the camera looks toward azimuth 30 deg,
  // 60 deg below the horizon.
  CHECK(oblique(0, 2) == doctest::Approx(-0.25));
  CHECK(oblique(1, 2) == doctest::Approx(-0.4330127019));
  CHECK(oblique(2, 2) == doctest::Approx(0.8660254038));
  // Roll turns the image about the viewing direction: nadir, yaw 0, roll 10 deg gives
  // g_y = Ry(-90) (0, cos 10, sin 10) = cos 10 east + sin 10 south: the image right turns from east
  // toward south, R_c^ENU = Rz(-10 deg) (kappa = -10 deg; at nadir roll and yaw act alike).
  Matrix3d rolled = kEnuFromNed * io::camera_ned_from_dji_gimbal(0.0, -90 * kDeg, 10 * kDeg);
  CHECK((rolled - iso::lie::from_opk(0.0, 0.0, -10 * kDeg)).norm() < 1e-15);
  // And the inverse.
  for (auto ypr : {Vector3d(30, -60, 0), Vector3d(-170, -45, 5), Vector3d(12, -10, -3)}) {
    const Vector3d rad = ypr * kDeg;
    const Vector3d back = io::dji_gimbal_from_camera_ned(io::camera_ned_from_dji_gimbal(rad[0], rad[1], rad[2]));
    CHECK((back - rad).norm() < 1e-13);
  }
}

TEST_CASE("geotags -> EO records: gimbal attitude through the mounting, body attitude as roll pitch yaw") {
  io::ImageGeotags tags;
  tags.source = "dji.csv";
  io::ImageGeotag g;
  g.image = "DJI_0001.JPG";
  g.line = 2;
  g.position = Vector3d(46.5, 6.5, 500);
  g.has_gimbal = true;
  g.gimbal_ypr_rad = Vector3d(90, -90, 0) * kDeg;
  g.has_body = true;
  g.body_ypr_rad = Vector3d(80, 5, -2) * kDeg;
  tags.images.push_back(g);
  const Matrix3d M = (Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();  // frames::nadir_mounting()
  auto gim = io::exterior_orientations_from_geotags(tags, io::GeotagAttitude::kGimbal, M);
  REQUIRE(gim.ok());
  const auto& a = (*gim)[0].nav.angles_rad;
  CHECK((*gim)[0].nav.attitude == io::AttitudeConvention::kRpyNed);
  // R_b^NED M^T is the gimbal camera's R_c^NED.
  const Matrix3d c = iso::lie::from_rpy_ned(a[0], a[1], a[2]) * M.transpose();
  CHECK((c - io::camera_ned_from_dji_gimbal(90 * kDeg, -90 * kDeg, 0.0)).norm() < 1e-14);
  // With the nadir mounting (image x forward) a nadir gimbal is a level body whose nose is the image
  // x axis: gimbal yaw 90 deg puts the image top east and the image x south, so the body yaw is 180 deg.
  CHECK(a[0] == doctest::Approx(0.0));
  CHECK(a[1] == doctest::Approx(0.0));
  CHECK(std::abs(a[2]) == doctest::Approx(180 * kDeg));
  auto body = io::exterior_orientations_from_geotags(tags, io::GeotagAttitude::kBody, M);
  REQUIRE(body.ok());
  CHECK(((*body)[0].nav.angles_rad - Vector3d(-2, 5, 80) * kDeg).norm() < 1e-14);
  auto none = io::exterior_orientations_from_geotags(tags, io::GeotagAttitude::kNone, M);
  REQUIRE(none.ok());
  CHECK((*none)[0].nav.attitude == io::AttitudeConvention::kNone);
  tags.images[0].has_gimbal = false;
  auto missing = io::exterior_orientations_from_geotags(tags, io::GeotagAttitude::kGimbal, M);
  CHECK(error_of(missing) ==
        "dji.csv:2: image 'DJI_0001.JPG' has no gimbal attitude (the project asks for attitude \"gimbal\"; set "
        "\"attitude\": \"none\" to use the positions only)");
}

// ---- senseFly geoinfo ---------------------------------------------------------------------------

const char* kGeoinfo =
    "#Rev: sensefly/geoinfo/2\n"
    "fileName\tlatitude\tlongitude\taltitude_amsl\taltitude_wgs84\theading\tpitch\troll\n"
    "IMG_2166.JPG\t37.5448893000\t139.0398406000\t216.5906524658\t255.8478698730\t149.4499511719\t5.2157397270\t3.9811384678\t\n"
    "IMG_2167.JPG\t37.5445143000\t139.0402505000\t219.6874542236\t260.0406799316\t149.0682983398\t0.1262618601\t-3.5062153339\t\n";

TEST_CASE("senseFly geoinfo: values, trailing tab, body attitude") {
  auto r = io::parse_sensefly_geoinfo(kGeoinfo, "g.txt");
  REQUIRE_MESSAGE(r.ok(), error_of(r));
  CHECK(r->crs == "EPSG:4326");
  REQUIRE(r->images.size() == 2);
  const auto& g = r->images[1];
  CHECK(g.image == "IMG_2167.JPG");
  CHECK(g.line == 4);
  CHECK(g.position == Vector3d(37.5445143000, 139.0402505000, 260.0406799316));  // altitude_wgs84
  CHECK(g.has_body);
  CHECK_FALSE(g.has_gimbal);
  CHECK(g.body_ypr_rad[0] == doctest::Approx(149.0682983398 * kDeg).epsilon(1e-15));
  CHECK(g.body_ypr_rad[1] == doctest::Approx(0.1262618601 * kDeg).epsilon(1e-15));
  CHECK(g.body_ypr_rad[2] == doctest::Approx(-3.5062153339 * kDeg).epsilon(1e-15));
  CHECK(std::isnan(g.sigma_enu_m[0]));
  // Blank-separated and columns in another order are read as well.
  auto b = io::parse_sensefly_geoinfo("#Rev: sensefly/geoinfo/2\nfileName heading pitch roll latitude longitude altitude_wgs84\n"
                                      "a.jpg 10 1 2 46 7 500\n",
                                      "b.txt");
  REQUIRE_MESSAGE(b.ok(), error_of(b));
  CHECK(b->images[0].position == Vector3d(46, 7, 500));
  CHECK((b->images[0].body_ypr_rad - Vector3d(10, 1, 2) * kDeg).norm() < 1e-16);
}

TEST_CASE("senseFly geoinfo: errors name the file, line, field and value") {
  const std::string head = "#Rev: sensefly/geoinfo/2\nfileName\tlatitude\tlongitude\taltitude_amsl\taltitude_wgs84\theading\tpitch\troll\n";
  auto e = [](const std::string& text) { return error_of(io::parse_sensefly_geoinfo(text, "g.txt")); };
  CHECK(e("fileName\tlatitude\n") ==
        "g.txt:1: not a senseFly geoinfo file: line 1 must be '#Rev: sensefly/geoinfo/<revision>' (value 'fileName\tlatitude')");
  CHECK(e("#Rev: sensefly/geoinfo/2\nfileName\tlatitude\tlongitude\taltitude_wgs84\theading\tpitch\n") ==
        "g.txt:2: missing required column 'roll' in the geoinfo header (valid: fileName, latitude, longitude, "
        "altitude_amsl (optional), altitude_wgs84, heading, pitch, roll)");
  CHECK(contains(e("#Rev: sensefly/geoinfo/2\nfileName\tlatitude\tlongitud\n"), "g.txt:2:19: unknown column in the geoinfo header"));
  CHECK(e(head + "a.jpg\t46\t7\t400\t450\t10\t1\n") ==
        "g.txt:3: 7 fields, expected 8 (tab-separated, as the header on line 2)");
  CHECK(e(head + "a.jpg\t46\t7\t400\t450\t1O\t1\t2\n") ==
        "g.txt:3:20: field 'heading': not a number (unexpected 'O' after '1') (value '1O')");
  CHECK(e(head + "a.jpg\t46\t7\t400\tnan\t10\t1\t2\n") ==
        "g.txt:3:16: field 'altitude_wgs84': not a finite number (NaN and infinity are not accepted) (value 'nan')");
  CHECK(e(head + "a.jpg\t96\t7\t400\t450\t10\t1\t2\n") ==
        "g.txt:3:7: field 'latitude': out of range [-90, 90] deg (value '96')");
  CHECK(e(head + "a.jpg\t46\t7\t400\t450\t10\t1\t2\nb.jpg\t46\t7\t400\t450\t10\t1\t2\na.jpg\t46\t7\t400\t450\t10\t1\t2\n") ==
        "g.txt:5:1: field 'fileName': duplicate image (first on line 3) (value 'a.jpg')");
  CHECK(contains(error_of(io::read_sensefly_geoinfo("/nonexistent/g.txt")), "/nonexistent/g.txt"));
}

TEST_CASE("senseFly geoinfo (shared data): the eBee snowpeak flight, heading along the course, attitude convention") {
  const std::string file = ISO_REQUIRE_DATA("sensefly_ebee_snowpeak/snowpea1_geoinfo.txt");
  auto r = io::read_sensefly_geoinfo(file);
  REQUIRE_MESSAGE(r.ok(), error_of(r));
  REQUIRE(r->images.size() == 140);
  CHECK(r->images[0].image == "IMG_2166.JPG");
  CHECK(r->images[0].position == Vector3d(37.5448893000, 139.0398406000, 255.8478698730));
  // Heading vs the course from the neighbouring positions (strips only: spacing below 130 m).
  auto crs = iso::geodesy::Crs::parse("local:37.545,139.04,250");
  REQUIRE(crs.ok());
  auto wgs = iso::geodesy::Crs::parse("EPSG:4326");
  std::vector<Vector3d> enu;
  for (const auto& g : r->images) enu.push_back(*iso::geodesy::convert(*wgs, *crs, g.position));
  double sum_se = 0, sum_nw = 0, pitch = 0;
  int n_se = 0, n_nw = 0;
  for (std::size_t i = 1; i + 1 < enu.size(); ++i) {
    const Vector3d d = enu[i + 1] - enu[i - 1];
    pitch += r->images[i].body_ypr_rad[1] / kDeg;
    if (d.head<2>().norm() > 130) continue;
    const double course = std::atan2(d.x(), d.y()) / kDeg;  // clockwise from north
    double crab = r->images[i].body_ypr_rad[0] / kDeg - course;
    crab = std::remainder(crab, 360.0);
    if (std::abs(crab) > 30) continue;  // strip ends and turns (a counter-clockwise heading: all of them)
    if (course > 90 && course < 180) sum_se += crab, ++n_se;
    else sum_nw += crab, ++n_nw;
  }
  const double crab_se = sum_se / n_se, crab_nw = sum_nw / n_nw;
  MESSAGE("crab angle: south-east strips " << crab_se << " deg (" << n_se << "), north-west " << crab_nw << " deg ("
                                           << n_nw << "), mean pitch " << pitch / double(enu.size() - 2) << " deg");
  CHECK(n_se + n_nw >= 120);  // of 138 images with both neighbours
  CHECK(crab_se == doctest::Approx(12.4).epsilon(0.02));
  CHECK(crab_nw == doctest::Approx(-10.5).epsilon(0.02));
  CHECK(std::abs((crab_se + crab_nw) / 2) < 2.0);  // true north (the magnetic declination there is ~ -8 deg)
  CHECK(pitch / double(enu.size() - 2) == doctest::Approx(3.2).epsilon(0.05));  // nose up
  // Relative rotations of the COLMAP models vs the autopilot's, for the documented convention and
  // the camera mounted with the image x along the right wing (image top toward the nose).
  const std::string root = fs::path(file).parent_path().string() + "/colmap";
  const Matrix3d M = (Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();  // c_from_b
  const Matrix3d F = (Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();  // COLMAP camera from c
  auto mean_error = [&](double roll_sign, double pitch_sign) {
    double sum = 0;
    int n = 0;
    for (const char* model : {"model_a_bin", "model_b_bin"}) {
      auto m = io::read_colmap_model(root + "/" + model);
      REQUIRE_MESSAGE(m.ok(), error_of(m));
      for (std::size_t i = 0; i < m->images.size(); ++i)
        for (std::size_t j = i + 1; j < m->images.size(); ++j) {
          auto ned_from_b = [&](const std::string& name) {
            for (const auto& g : r->images)
              if (g.image == name)
                return iso::lie::from_rpy_ned(roll_sign * g.body_ypr_rad[2], pitch_sign * g.body_ypr_rad[1],
                                              g.body_ypr_rad[0]);
            FAIL("image not in the geoinfo: " << name);
            return Matrix3d(Matrix3d::Identity());
          };
          const Matrix3d predicted = F * M * ned_from_b(m->images[i].name).transpose() * ned_from_b(m->images[j].name) *
                                     M.transpose() * F;
          const Matrix3d colmap = m->images[i].cam_from_world_rotation() * m->images[j].cam_from_world_rotation().transpose();
          sum += angle_deg(predicted.transpose() * colmap);
          ++n;
        }
    }
    return sum / n;
  };
  const double documented = mean_error(1, 1), pitch_flipped = mean_error(1, -1), roll_flipped = mean_error(-1, 1);
  MESSAGE("mean relative-rotation discrepancy: documented " << documented << " deg, pitch flipped " << pitch_flipped
                                                            << " deg, roll flipped " << roll_flipped << " deg");
  CHECK(documented < 10.0);
  CHECK(documented + 2.0 < pitch_flipped);
  CHECK(documented + 8.0 < roll_flipped);
}

// ---- ODM geo.txt --------------------------------------------------------------------------------

TEST_CASE("ODM geo.txt: coordinate systems, x = longitude, accuracies, angles as the caller says") {
  auto r = io::parse_odm_geo("EPSG:4326\nDJI_0028.JPG -91.9942096111111 46.84252125 198.609\n"
                             "DJI_0032.JPG -91.9938293055556 46.8424584444444 198.609 12 -90 0.5 0.03 0.05 label\n",
                             "geo.txt");
  REQUIRE_MESSAGE(r.ok(), error_of(r));
  CHECK(r->crs == "EPSG:4326");
  REQUIRE(r->images.size() == 2);
  CHECK(r->images[0].position == Vector3d(46.84252125, -91.9942096111111, 198.609));  // lat, lon, h
  CHECK(std::isnan(r->images[0].sigma_enu_m[0]));
  CHECK(r->images[1].sigma_enu_m == Vector3d(0.03, 0.03, 0.05));
  CHECK(r->images[1].line == 3);
  CHECK_FALSE(r->images[1].has_gimbal);  // ignored by default
  CHECK_FALSE(r->images[1].has_body);
  auto gim = io::parse_odm_geo("EPSG:4326\na.jpg 7 46 500 12 -90 0.5\n", "geo.txt", io::OdmGeoAngles::kGimbal);
  REQUIRE(gim.ok());
  CHECK(gim->images[0].has_gimbal);
  CHECK((gim->images[0].gimbal_ypr_rad - Vector3d(12, -90, 0.5) * kDeg).norm() < 1e-16);
  auto body = io::parse_odm_geo("EPSG:4326\na.jpg 7 46 500 12 -90 0.5\n", "geo.txt", io::OdmGeoAngles::kBody);
  REQUIRE(body.ok());
  CHECK(body->images[0].has_body);
  for (auto [text, name] : {std::pair<const char*, const char*>{"WGS84 UTM 32N", "EPSG:32632"},
                            {"WGS84 UTM 5s", "EPSG:32705"},
                            {"+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs", "EPSG:32632"},
                            {"+proj=utm +zone=18 +south +datum=WGS84", "EPSG:32718"},
                            {"EPSG:2056", "EPSG:2056"}}) {
    auto u = io::parse_odm_geo(std::string(text) + "\nimg.jpg 2600000.5 1200000.25 450\n", "geo.txt");
    REQUIRE_MESSAGE(u.ok(), text << ": " << error_of(u));
    CHECK(u->crs == name);
    CHECK(u->images[0].position == Vector3d(2600000.5, 1200000.25, 450));  // projected: x = E, y = N
  }
  auto ll = io::parse_odm_geo("+proj=longlat +datum=WGS84 +no_defs\nimg.jpg 7.25 46.5 450\n", "geo.txt");
  REQUIRE_MESSAGE(ll.ok(), error_of(ll));
  CHECK(ll->crs == "EPSG:4326");
  CHECK(ll->images[0].position == Vector3d(46.5, 7.25, 450));
}

TEST_CASE("ODM geo.txt: errors name the file, line, field and value") {
  auto e = [](const std::string& text) { return error_of(io::parse_odm_geo(text, "geo.txt")); };
  CHECK(contains(e("EPSG:3857\na.jpg 1 2 3\n"), "geo.txt:1:1: field 'coordinate system': unknown CRS 'EPSG:3857'"));
  CHECK(contains(e("+proj=merc +datum=WGS84\na.jpg 1 2 3\n"),
                 "geo.txt:1:1: field 'coordinate system': this PROJ string is not a WGS 84 geographic or UTM system"));
  CHECK(contains(e("WGS84 UTM 61N\na.jpg 1 2 3\n"), "UTM zone 61 out of range [1, 60] (value 'WGS84 UTM 61N')"));
  CHECK(e("") == "geo.txt:1: empty geo.txt: the first line must name the coordinate system (e.g. EPSG:4326)");
  CHECK(contains(e("EPSG:4326\na.jpg 7 46\n"), "geo.txt:2: 3 fields: geo_z is missing"));
  CHECK(contains(e("EPSG:4326\na.jpg 7 46 500 10\n"), "geo.txt:2: 5 fields, expected 4, 7, 9 or more"));
  CHECK(contains(e("EPSG:4326\na.jpg 7 46 500 10 -90 0 0.02\n"), "geo.txt:2: 8 fields, expected 4, 7, 9 or more"));
  CHECK(e("EPSG:4326\na.jpg 7 46 5OO\n") == "geo.txt:2:12: field 'geo_z': not a number (unexpected 'OO' after '5') (value '5OO')");
  CHECK(e("EPSG:4326\na.jpg 7 NaN 500\n") ==
        "geo.txt:2:9: field 'geo_y': not a finite number (NaN and infinity are not accepted) (value 'NaN')");
  CHECK(e("EPSG:4326\na.jpg 46 97 500\n") ==
        "geo.txt:2:10: field 'geo_y': out of range [-90, 90] deg (geo_y is the latitude) (value '97')");
  CHECK(e("EPSG:4326\na.jpg 7 46 500 0 0 0 0 0.05\n") ==
        "geo.txt:2:22: field 'horizontal_accuracy': must be > 0 (a standard deviation) (value '0')");
  CHECK(e("EPSG:4326\na.jpg 7 46 500\n# comment\nb.jpg 7 46 500\na.jpg 7 46 501\n") ==
        "geo.txt:5:1: field 'image_name': duplicate image (first on line 2) (value 'a.jpg')");
}

// ---- exiftool -n -csv (DJI) ---------------------------------------------------------------------

TEST_CASE("exiftool DJI CSV: columns in any order, quoting, extra columns, group prefixes, RTK sigmas") {
  const std::string text =
      "SourceFile,Model,XMP:GimbalPitchDegree,GPSLongitude,GPSLatitude,AbsoluteAltitude,RelativeAltitude,"
      "GimbalYawDegree,GimbalRollDegree,RtkStdLon,RtkStdLat,RtkStdHgt,FlightYawDegree,FlightPitchDegree,FlightRollDegree\n"
      "images/DJI_0001.JPG,\"FC6310R, \"\"RTK\"\"\",-90.0,6.5660002,46.5190001,512.337,+60.1,+90.00,+0.00,0.011,0.012,0.02,"
      "88.5,-3.2,1.5\n"
      "\"C:\\flight\\DJI,0002.JPG\",\"multi\nline\",-89.9,6.5661,46.5191,512.5,60.3,90.1,0.1,,,,,,\n";
  auto r = io::parse_exiftool_dji(text, "dji.csv");
  REQUIRE_MESSAGE(r.ok(), error_of(r));
  REQUIRE(r->images.size() == 2);
  const auto& a = r->images[0];
  CHECK(a.image == "DJI_0001.JPG");
  CHECK(a.line == 2);
  CHECK(a.position == Vector3d(46.5190001, 6.5660002, 512.337));
  CHECK(a.sigma_enu_m == Vector3d(0.011, 0.012, 0.02));  // east = RtkStdLon, north = RtkStdLat
  CHECK(a.has_gimbal);
  CHECK((a.gimbal_ypr_rad - Vector3d(90, -90, 0) * kDeg).norm() < 1e-16);
  CHECK(a.has_body);
  CHECK((a.body_ypr_rad - Vector3d(88.5, -3.2, 1.5) * kDeg).norm() < 1e-16);
  const auto& b = r->images[1];
  CHECK(b.image == "DJI,0002.JPG");  // quoted comma; folders (also '\\') dropped
  CHECK(b.line == 3);
  CHECK(std::isnan(b.sigma_enu_m[0]));  // empty RtkStd*: the project's default
  CHECK_FALSE(b.has_body);
  CHECK((b.gimbal_ypr_rad - Vector3d(90.1, -89.9, 0.1) * kDeg).norm() < 1e-16);
  // GPSAltitude when AbsoluteAltitude is absent; CR LF.
  auto g = io::parse_exiftool_dji("SourceFile,GPSLatitude,GPSLongitude,GPSAltitude\r\nx/a.jpg,-33.5,151.25,-12.5\r\n", "e.csv");
  REQUIRE_MESSAGE(g.ok(), error_of(g));
  CHECK(g->images[0].position == Vector3d(-33.5, 151.25, -12.5));
  CHECK_FALSE(g->images[0].has_gimbal);
}

TEST_CASE("exiftool DJI CSV: errors name the file, line, field and value") {
  auto e = [](const std::string& text) { return error_of(io::parse_exiftool_dji(text, "dji.csv")); };
  const std::string head = "SourceFile,GPSLatitude,GPSLongitude,AbsoluteAltitude,GimbalYawDegree,GimbalPitchDegree,GimbalRollDegree\n";
  CHECK(contains(e("SourceFile,GPSLongitude,AbsoluteAltitude\na.jpg,7,500\n"),
                 "dji.csv:1: missing required column 'GPSLatitude' in the exiftool header"));
  CHECK(e("SourceFile,GPSLatitude,GPSLongitude,RelativeAltitude\na.jpg,46,7,60\n") ==
        "dji.csv:1: missing required column 'AbsoluteAltitude' or 'GPSAltitude' (RelativeAltitude is above the take-off "
        "point, not a height of the image position)");
  CHECK(e("SourceFile,GPSLatitude,GPSLongitude,AbsoluteAltitude,GimbalYawDegree\na.jpg,46,7,500,3\n") ==
        "dji.csv:1: columns GimbalYawDegree, GimbalPitchDegree, GimbalRollDegree must all be present or all absent");
  CHECK(e("SourceFile,GPSLatitude,GPSLatitude,AbsoluteAltitude\n") ==
        "dji.csv:1:24: column 'GPSLatitude' appears twice (value 'GPSLatitude')");
  CHECK(e(head + "a.jpg,46,7,500,0,-90\n") == "dji.csv:2: 6 fields, expected 7 (as the header on line 1)");
  CHECK(e(head + "a.jpg,46 deg 31' 8.40\" N,7,500,0,-90,0\n") ==
        "dji.csv:2:7: field 'GPSLatitude': not a number (unexpected ' deg 31' 8.40\" N' after '46') (value '46 deg 31' 8.40\" N')");
  CHECK(e(head + "a.jpg,46,7,nan,0,-90,0\n") ==
        "dji.csv:2:12: field 'AbsoluteAltitude': not a finite number (NaN and infinity are not accepted) (value 'nan')");
  CHECK(e(head + "a.jpg,46,187,500,0,-90,0\n") == "dji.csv:2:10: field 'GPSLongitude': out of range [-180, 180] deg (value '187')");
  CHECK(e(head + "a.jpg,,7,500,0,-90,0\n") == "dji.csv:2:7: field 'GPSLatitude': empty field in a required column (value '')");
  CHECK(e(head + "a.jpg,46,7,500,0,,0\n") ==
        "dji.csv:2:18: field 'GimbalPitchDegree': empty field in a required column (value '')");
  CHECK(e(head + "\"a.jpg,46,7,500,0,-90,0\n") == "dji.csv:2:1: unterminated quoted field (a '\"' opens it, none closes it)");
  CHECK(e(head + "a/x.jpg,46,7,500,0,-90,0\nb/x.jpg,46,7,500,0,-90,0\n") ==
        "dji.csv:3:1: field 'SourceFile': duplicate image 'x.jpg' (first on line 2) (value 'b/x.jpg')");
  CHECK(e("SourceFile,GPSLatitude,GPSLongitude,AbsoluteAltitude,RtkStdLon,RtkStdLat,RtkStdHgt\na.jpg,46,7,500,0.01,0,0.03\n") ==
        "dji.csv:2:21: field 'RtkStdLat': must be > 0 (a standard deviation) (value '0')");
  CHECK(e("") == "dji.csv:1: empty file: expected a header record SourceFile,GPSLatitude,...");
}

// ---- Project inputs -----------------------------------------------------------------------------

namespace {
const fs::path kFixture = fs::path(__FILE__).parent_path() / "data" / "demo";

fs::path drone_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("iso_io_drone_" + name);
  std::error_code ec;
  fs::remove_all(d, ec);
  fs::create_directories(d);
  for (const char* f : {"cameras.json", "image_observations.txt", "control_points.csv"})
    fs::copy_file(kFixture / f, d / f);
  return d;
}
void put(const fs::path& f, const std::string& text) {
  std::ofstream o(f, std::ios::binary);
  o << text;
}
/// The fixture's project.json with the EO section replaced by `eo` (and gnss sigmas set); the
/// fixture's other tables as `tables` + name.
void put_project(const fs::path& file, const io::detail::Json& eo, const std::string& tables) {
  auto text = iso::core::read_file(kFixture / "project.json");
  REQUIRE(text.ok());
  auto j = io::detail::parse_json(*text, "project.json");
  REQUIRE(j.ok());
  io::detail::Json p = *j;
  p["name"] = "io fixture, GNSS/IMU input as " + eo.value("format", std::string("iso"));
  p["cameras"] = tables + "cameras.json";
  p["observations"]["image"]["file"] = tables + "image_observations.txt";
  p["observations"]["control_points"]["file"] = tables + "control_points.csv";
  p["observations"]["exterior_orientations"] = eo;
  p["observations"]["gnss"] = io::detail::Json{{"use", true}, {"sigma_m", {0.02, 0.02, 0.04}}};
  p.erase("outputs");
  put(file, p.dump(2) + "\n");
}
void put_project(const fs::path& d, const io::detail::Json& eo) { put_project(d / "project.json", eo, ""); }
const fs::path kDroneData = fs::path(__FILE__).parent_path() / "data" / "drone";
std::string num(double v) { return iso::core::format_double(v); }
}  // namespace

TEST_CASE("project inputs: the fixture's GNSS/IMU table as senseFly, geo.txt and DJI CSV gives the same block and adjustment") {
  // The fixture: local frame at 47, 8, 500; omega phi kappa of the camera-aligned body.
  auto base = io::load_project(kFixture / "project.json");
  REQUIRE_MESSAGE(base.ok(), error_of(base));
  auto recs = io::read_exterior_orientations(kFixture / "exterior_orientations.txt", iso::core::AngleUnit::kDeg);
  REQUIRE(recs.ok());
  auto mapping = iso::geodesy::Crs::parse(base->frame.crs);
  auto wgs = iso::geodesy::Crs::parse("EPSG:4326");
  REQUIRE(mapping.ok());
  const Matrix3d M = base->block.system.nominal_c_from_b;
  // The reference: the iso table without time and strip (the drone formats have neither).
  std::vector<io::ExteriorOrientationRecord> plain = *recs;
  for (auto& r : plain) r.has_time = false, r.strip = -1;
  std::string sensefly = "#Rev: sensefly/geoinfo/2\nfileName\tlatitude\tlongitude\taltitude_amsl\taltitude_wgs84\theading\tpitch\troll\n";
  std::string geo = "EPSG:4326\n", dji = "SourceFile,GPSLatitude,GPSLongitude,AbsoluteAltitude,RtkStdLon,RtkStdLat,RtkStdHgt,"
                                         "GimbalYawDegree,GimbalPitchDegree,GimbalRollDegree\n";
  for (const auto& r : *recs) {
    auto llh = iso::geodesy::convert(*mapping, *wgs, r.nav.position);
    REQUIRE(llh.ok());
    auto m_from_ned = io::detail::m_from_ned_at(std::optional<iso::geodesy::Crs>(*mapping), r.nav.position);
    REQUIRE(m_from_ned.ok());
    const Matrix3d m_from_c = iso::lie::from_opk(r.nav.angles_rad[0], r.nav.angles_rad[1], r.nav.angles_rad[2]);
    const Matrix3d ned_from_c = m_from_ned->transpose() * m_from_c;
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> ned_from_b = ned_from_c * M;
    iso::lie::RpyNed<double> rpy{};
    REQUIRE(iso::lie::to_rpy_ned(ned_from_b.data(), &rpy).ok());
    const Vector3d gimbal = io::dji_gimbal_from_camera_ned(ned_from_c) / kDeg;
    const Vector3d& s = r.nav.sigma_position;
    sensefly += r.image + "\t" + num((*llh)[0]) + "\t" + num((*llh)[1]) + "\t0\t" + num((*llh)[2]) + "\t" +
                num(rpy.yaw / kDeg) + "\t" + num(rpy.pitch / kDeg) + "\t" + num(rpy.roll / kDeg) + "\t\n";
    geo += r.image + " " + num((*llh)[1]) + " " + num((*llh)[0]) + " " + num((*llh)[2]) + " " + num(gimbal[0]) + " " +
           num(gimbal[1]) + " " + num(gimbal[2]) + " " + num(s[0]) + " " + num(s[2]) + "\n";
    dji += "photos/" + r.image + "," + num((*llh)[0]) + "," + num((*llh)[1]) + "," + num((*llh)[2]) + "," + num(s[0]) + "," +
           num(s[1]) + "," + num(s[2]) + "," + num(gimbal[0]) + "," + num(gimbal[1]) + "," + num(gimbal[2]) + "\n";
  }
  struct Variant {
    std::string name, file, text;
    io::detail::Json eo;
  };
  std::vector<Variant> variants{
      {"iso", "eo.txt", io::format_exterior_orientations(plain, iso::core::AngleUnit::kDeg), io::detail::Json{{"file", "eo.txt"}}},
      {"senseFly", "geoinfo.txt", sensefly, io::detail::Json{{"file", "geoinfo.txt"}, {"format", "senseFly"}}},
      {"odm_geo", "geo.txt", geo, io::detail::Json{{"file", "geo.txt"}, {"format", "odm_geo"}, {"attitude", "gimbal"}}},
      {"exiftool_dji", "dji.csv", dji, io::detail::Json{{"file", "dji.csv"}, {"format", "exiftool_dji"}, {"crs", "EPSG:4326"}}},
  };
  std::vector<iso::method::ImageBlock> blocks;
  std::vector<iso::method::OrientationResult> results;
  for (const auto& v : variants) {
    const fs::path d = drone_dir(v.name);
    put(d / v.file, v.text);
    put_project(d, v.eo);
    auto p = io::load_project(d / "project.json");
    REQUIRE_MESSAGE(p.ok(), v.name << ": " << error_of(p));
    auto res = iso::test::orient_lm(p->block, p->config);
    REQUIRE_MESSAGE(res.ok(), v.name << ": " << error_of(res));
    blocks.push_back(p->block);
    results.push_back(*res);
  }
  for (std::size_t k = 1; k < variants.size(); ++k) {
    INFO(variants[k].name);
    const auto& A = blocks[0];
    const auto& B = blocks[k];
    REQUIRE(B.aerial.size() == A.aerial.size());
    REQUIRE(B.images.size() == A.images.size());
    for (std::size_t i = 0; i < A.aerial.size(); ++i) {
      CHECK((B.aerial[i].position_in_m - A.aerial[i].position_in_m).norm() < 1e-6);
      CHECK((B.aerial[i].sigma_position_m - A.aerial[i].sigma_position_m).norm() < 1e-12);
      CHECK(B.aerial[i].has_attitude);
      CHECK((B.aerial[i].m_from_b - A.aerial[i].m_from_b).norm() < 1e-9);
      CHECK((B.images[i].w_m_from_c - A.images[i].w_m_from_c).norm() < 1e-9);
    }
    const auto& ra = results[0];
    const auto& rb = results[k];
    CHECK(rb.sigma0 == doctest::Approx(ra.sigma0).epsilon(1e-6));
    CHECK(rb.redundancy == ra.redundancy);
    for (std::size_t i = 0; i < ra.adjusted.images.size(); ++i) {
      CHECK((rb.adjusted.images[i].x0_in_m - ra.adjusted.images[i].x0_in_m).norm() < 1e-6);
      CHECK((rb.adjusted.images[i].w_m_from_c - ra.adjusted.images[i].w_m_from_c).norm() < 1e-6);
    }
    for (std::size_t i = 0; i < ra.adjusted.points.size(); ++i)
      CHECK((rb.adjusted.points[i].x_in_m - ra.adjusted.points[i].x_in_m).norm() < 1e-6);
    REQUIRE(rb.parameters.size() == ra.parameters.size());
    for (std::size_t i = 0; i < ra.parameters.size(); ++i) CHECK(std::abs(rb.parameters[i].value - ra.parameters[i].value) < 1e-6);
  }
  // The same projects in tests/io/data/drone (read by the iso_adjust CTest
  // "example: iso_adjust reads the GNSS/IMU input as ..."): written from here when the environment
  // has ISO_WRITE_DRONE_DATA=1, otherwise checked to give the reference block.
  const bool write = std::getenv("ISO_WRITE_DRONE_DATA") != nullptr;
  for (const auto& v : variants) {
    const std::string stem = v.name == "senseFly" ? "sensefly" : v.name;
    if (write) {
      fs::create_directories(kDroneData);
      put(kDroneData / v.file, v.text);
      put_project(kDroneData / ("project_" + stem + ".json"), v.eo, "../demo/");
    }
    auto p = io::load_project(kDroneData / ("project_" + stem + ".json"));
    REQUIRE_MESSAGE(p.ok(), error_of(p));
    REQUIRE(p->block.aerial.size() == blocks[0].aerial.size());
    for (std::size_t i = 0; i < blocks[0].aerial.size(); ++i) {
      CHECK((p->block.aerial[i].position_in_m - blocks[0].aerial[i].position_in_m).norm() < 1e-6);
      CHECK((p->block.aerial[i].m_from_b - blocks[0].aerial[i].m_from_b).norm() < 1e-9);
    }
  }
  // Positions only (geo.txt's default): the same positions, no attitude observations.
  const fs::path d = drone_dir("geo_positions");
  put(d / "geo.txt", geo);
  put_project(d, io::detail::Json{{"file", "geo.txt"}, {"format", "odm_geo"}});
  auto p = io::load_project(d / "project.json");
  REQUIRE_MESSAGE(p.ok(), error_of(p));
  for (std::size_t i = 0; i < p->block.aerial.size(); ++i) {
    CHECK_FALSE(p->block.aerial[i].has_attitude);
    CHECK((p->block.aerial[i].position_in_m - blocks[0].aerial[i].position_in_m).norm() < 1e-6);
  }
}

TEST_CASE("project inputs: format, attitude and crs errors name the key") {
  const fs::path d = drone_dir("errors");
  put(d / "geo.txt", "EPSG:4326\nimg0 8.0 47.0 560 0 -90 0\n");
  auto err = [&](const io::detail::Json& eo) {
    put_project(d, eo);
    return error_of(io::load_project(d / "project.json"));
  };
  const std::string pj = (d / "project.json").string();
  CHECK(contains(err(io::detail::Json{{"file", "geo.txt"}, {"format", "odm"}}),
                 pj + ": field 'observations.exterior_orientations.format': unknown format (valid: iso, senseFly, odm_geo, exiftool_dji)"));
  CHECK(contains(err(io::detail::Json{{"file", "geo.txt"}, {"attitude", "gimbal"}}),
                 "field 'observations.exterior_orientations.attitude': only for the drone formats"));
  CHECK(contains(err(io::detail::Json{{"file", "geo.txt"}, {"format", "odm_geo"}, {"attitude", "camera"}}),
                 "field 'observations.exterior_orientations.attitude': expected none, body"));
  CHECK(contains(err(io::detail::Json{{"file", "geo.txt"}, {"format", "senseFly"}, {"attitude", "gimbal"}}),
                 "a senseFly geoinfo has no gimbal angles"));
  CHECK(contains(err(io::detail::Json{{"file", "geo.txt"}, {"format", "odm_geo"}, {"crs", "EPSG:32632"}}),
                 "field 'observations.exterior_orientations.crs': the odm_geo file's positions are in EPSG:4326"));
  CHECK(contains(err(io::detail::Json{{"file", "geo.txt"}, {"format", "exiftool_dji"}}),
                 "geo.txt:1: missing required column 'SourceFile' in the exiftool header"));
  put(d / "geo.txt", "EPSG:4326\nimg0 8.0 47.0 560\n");
  CHECK(contains(err(io::detail::Json{{"file", "geo.txt"}, {"format", "odm_geo"}, {"attitude", "gimbal"}}),
                 "geo.txt:2: image 'img0' has no gimbal attitude"));
}

}  // namespace iso_tests_io_drone_metadata_test
