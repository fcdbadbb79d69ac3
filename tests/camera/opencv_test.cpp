// OpenCV compatibility: OpenCvCamera (Perspective -> OpenCv -> FocalCentre) equals cv::projectPoints
// to 1e-9 px on the grid of tests/camera/opencv_reference.txt (generated once with Debian's
// python3-opencv by generate_opencv_reference.py; the test reads the table, not OpenCV).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "iso/camera/models.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_opencv_test {

TEST_CASE("opencv fisheye: Kannala-Brandt camera equals cv::fisheye::projectPoints to 1e-9 px") {
  const auto path = std::filesystem::path(__FILE__).parent_path() / "opencv_reference.txt";
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open ", path.string());
  std::map<int, std::array<double, 8>> sets;  // our order: k1..k4 then fx fy cx cy
  const iso::camera::KannalaBrandtCamera cam;
  int n_points = 0;
  double worst = 0, worst_inv = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    int id = 0;
    ls >> tag >> id;
    if (tag == "fisheye") {
      std::array<double, 8> p{};
      ls >> p[4] >> p[5] >> p[6] >> p[7] >> p[0] >> p[1] >> p[2] >> p[3];
      REQUIRE(!ls.fail());
      sets[id] = p;
    } else if (tag == "fpt") {
      double X[3], ref[2];
      ls >> X[0] >> X[1] >> X[2] >> ref[0] >> ref[1];
      REQUIRE(!ls.fail());
      REQUIRE(sets.count(id) == 1);
      double px[2]{};
      REQUIRE(cam.project(X, sets[id].data(), px).ok());
      worst = std::max({worst, std::abs(px[0] - ref[0]), std::abs(px[1] - ref[1])});
      double ray[3]{};
      REQUIRE(cam.unproject(ref, sets[id].data(), ray).ok());
      const double nx = std::sqrt(X[0] * X[0] + X[1] * X[1] + X[2] * X[2]);
      for (int k = 0; k < 3; ++k) worst_inv = std::max(worst_inv, std::abs(ray[k] - X[k] / nx));
      ++n_points;
    }
  }
  CHECK(sets.size() == 2);
  CHECK(n_points == 70);
  MESSAGE("max |ours - cv::fisheye::projectPoints| = ", worst, " px; max unit-ray error ", worst_inv);
  CHECK(worst < 1e-9);
  CHECK(worst_inv < 1e-11);
}

TEST_CASE("opencv: projection equals cv::projectPoints to 1e-9 px, undistortion inverts it") {
  const auto path = std::filesystem::path(__FILE__).parent_path() / "opencv_reference.txt";
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open ", path.string());
  std::map<int, std::array<double, 16>> sets;  // our order: 12 distortion then fx fy cx cy
  const iso::camera::OpenCvCamera cam;
  int n_points = 0;
  double worst = 0, worst_inv = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string tag;
    int id = 0;
    ls >> tag >> id;
    if (tag == "set") {
      std::array<double, 16> p{};
      ls >> p[12] >> p[13] >> p[14] >> p[15];
      for (int i = 0; i < 12; ++i) ls >> p[i];
      REQUIRE(!ls.fail());
      sets[id] = p;
    } else if (tag == "pt") {
      double X[3], ref[2];
      ls >> X[0] >> X[1] >> X[2] >> ref[0] >> ref[1];
      REQUIRE(!ls.fail());
      REQUIRE(sets.count(id) == 1);
      double px[2]{};
      REQUIRE(cam.project(X, sets[id].data(), px).ok());
      worst = std::max({worst, std::abs(px[0] - ref[0]), std::abs(px[1] - ref[1])});
      // Undistortion (Newton) returns the normalised point X/Z.
      double ray[3]{};
      REQUIRE(cam.unproject(ref, sets[id].data(), ray).ok());
      worst_inv = std::max({worst_inv, std::abs(ray[0] / ray[2] - X[0] / X[2]), std::abs(ray[1] / ray[2] - X[1] / X[2])});
      ++n_points;
    }
  }
  CHECK(sets.size() == 3);
  CHECK(n_points == 105);
  MESSAGE("max |ours - cv::projectPoints| = ", worst, " px; max undistortion error ", worst_inv);
  CHECK(worst < 1e-9);
  CHECK(worst_inv < 1e-11);
}
}  // namespace iso_tests_camera_opencv_test
