#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "fixture.hpp"
#include "iso/report/residual_plots.hpp"
#include "xml_check.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_report_residual_plots_test {

namespace rep = iso::report;

namespace {
double num(const iso::test::XmlElement* e, const char* a) { return std::stod(e->attributes.at(a)); }
}  // namespace

TEST_CASE("residual plots: image residual vectors land where the hand-computed sensor map puts them") {
  const auto r = iso::test::hand_result();
  rep::ImageResidualPlotOptions o;
  o.plot.width_px = 800;
  o.plot.height_px = 600;
  o.plot.margin_px = 50;  // frame 700 x 500 px for a 20 x 10 mm sensor: 35 px/mm in both axes
  o.image = 0;            // only m0 (2, 1) mm with v = (3, -4) um; m2 is a check point (NaN)
  o.scale = 1000;
  auto svg = rep::image_residual_plot(r, o);
  REQUIRE_MESSAGE(svg.ok(), svg.status().message());
  const auto x = iso::test::check_xml(*svg);
  REQUIRE_MESSAGE(x.ok, x.error);
  const auto lines = x.in_group("residuals", "line");
  const auto heads = x.in_group("residuals", "polygon");
  REQUIRE(lines.size() == 1);
  REQUIRE(heads.size() == 1);
  // px = 400 + 35 x, py = 300 - 35 y: start (470, 265), tip (470 + 105, 265 + 140) = (575, 405)
  CHECK(num(lines[0], "x1") == doctest::Approx(470.0));
  CHECK(num(lines[0], "y1") == doctest::Approx(265.0));
  CHECK(heads[0]->attributes.at("points").rfind("575.00,405.00 ", 0) == 0);
  // the line stops at the head base: tip - 4 px along (0.6, 0.8)
  CHECK(num(lines[0], "x2") == doctest::Approx(572.6));
  CHECK(num(lines[0], "y2") == doctest::Approx(401.8));
  // scale arrow: 10 um at 1000 x = 10 mm on the sensor = 350 px
  const auto scale = x.in_group("scale", "polygon");
  REQUIRE(scale.size() == 1);
  CHECK(scale[0]->attributes.at("points").rfind("400.00,", 0) == 0);  // 50 + 350
  CHECK(svg->find("10 µm (vectors exaggerated 1000 x)") != std::string::npos);
  // the sensor outline: 20 x 10 mm = 700 x 350 px centred on (400, 300)
  bool outline = false;
  for (const auto& e : x.elements)
    if (e.name == "rect" && e.attributes.count("stroke") != 0 && e.attributes.at("stroke") == "#888888")
      outline = e.attributes.at("x") == "50.00" && e.attributes.at("y") == "125.00" &&
                e.attributes.at("width") == "700.00" && e.attributes.at("height") == "350.00";
  CHECK(outline);
  // all images of camera 0: three arrows; automatic scale is a nice number
  o.image = -1;
  o.scale = 0;
  svg = rep::image_residual_plot(r, o);
  REQUIRE(svg.ok());
  CHECK(iso::test::check_xml(*svg).in_group("residuals", "line").size() == 3);
  o.image = 7;
  CHECK_FALSE(rep::image_residual_plot(r, o).ok());
  CHECK_FALSE(rep::image_residual_plot(iso::method::OrientationResult{}).ok());
}

TEST_CASE("residual plots: check-point map arrows and height circles follow the differences") {
  const auto r = iso::test::hand_result();
  rep::CheckPointMapOptions o;
  o.plot.margin_px = 50;
  o.scale = 500;
  auto svg = rep::checkpoint_map_plot(r, o);
  REQUIRE_MESSAGE(svg.ok(), svg.status().message());
  const auto x = iso::test::check_xml(*svg);
  REQUIRE_MESSAGE(x.ok, x.error);
  const auto arrows = x.in_group("planimetric", "line");
  const auto circles = x.in_group("height", "circle");
  REQUIRE(arrows.size() == 2);  // chp2 (50, 30) d = (10, -20, 30) mm; chp3 (-20, 10) d = (-30, 0, -10) mm
  REQUIRE(circles.size() == 2);
  REQUIRE(x.in_group("control", "polygon").size() == 1);
  // metres -> pixels from the two check points (70 m apart in X, 20 m in Y; y axis flipped)
  const double s = (num(arrows[0], "x1") - num(arrows[1], "x1")) / 70.0;
  CHECK(s > 0);
  CHECK(num(arrows[1], "y1") - num(arrows[0], "y1") == doctest::Approx(20.0 * s).epsilon(1e-3));
  // the centre of the bounding box (15, 15) m is the centre of the frame (400, 300) px
  CHECK(num(arrows[0], "x1") == doctest::Approx(400 + 35 * s).epsilon(1e-3));
  CHECK(num(arrows[0], "y1") == doctest::Approx(300 - 15 * s).epsilon(1e-3));
  // height circles: |dZ| * scale * s, red for up (chp2), blue for down (chp3)
  CHECK(num(circles[0], "r") == doctest::Approx(0.030 * 500 * s).epsilon(1e-3));
  CHECK(num(circles[1], "r") == doctest::Approx(0.010 * 500 * s).epsilon(1e-3));
  CHECK(circles[0]->attributes.at("fill") == "#d62728");
  CHECK(circles[1]->attributes.at("fill") == "#1f77b4");
  // arrow of chp3 points west (-X) with length 0.030 * 500 * s (the line stops 6 px before the tip)
  const double len = num(arrows[1], "x1") - num(arrows[1], "x2");
  CHECK(len + 6.0 == doctest::Approx(0.030 * 500 * s).epsilon(1e-3));
  CHECK(num(arrows[1], "y1") == doctest::Approx(num(arrows[1], "y2")));
  CHECK(svg->find("vectors exaggerated 500 x") != std::string::npos);
  auto empty = r;
  empty.checkpoint_residuals.clear();
  CHECK_FALSE(rep::checkpoint_map_plot(empty).ok());
}

TEST_CASE("residual plots: position residuals with the eq 7.5.1 slope and the delay v = V dt") {
  const auto r = iso::test::hand_result();
  rep::PositionPlotOptions o;
  o.axis = rep::PositionAxis::kVelocity;
  auto svg = rep::position_residual_plot(r, o);
  REQUIRE_MESSAGE(svg.ok(), svg.status().message());
  const auto x = iso::test::check_xml(*svg);
  REQUIRE_MESSAGE(x.ok, x.error);
  CHECK(x.in_group("residuals_X", "circle").size() == 3);
  CHECK(x.in_group("residuals_Z", "circle").size() == 3);
  // residual X [mm] = V_x [m/s] * -9.2 ms: the slope is the delay
  CHECK(svg->find("X: a0 = -9.20 ± 0.00 ms (slope = dt)") != std::string::npos);
  CHECK(svg->find("dt from v = V dt: -9.20 ± 0.00 ms") != std::string::npos);
  o.axis = rep::PositionAxis::kTime;
  svg = rep::position_residual_plot(r, o);
  REQUIRE(svg.ok());
  CHECK(iso::test::check_xml(*svg).ok);
  CHECK(svg->find("time since first event [s]") != std::string::npos);
  CHECK_FALSE(rep::position_residual_plot(iso::method::OrientationResult{}).ok());
}

TEST_CASE("residual plots: radial plot and the standard set written to a directory") {
  const auto r = iso::test::hand_result();
  auto svg = rep::radial_residual_plot(r);
  REQUIRE(svg.ok());
  const auto x = iso::test::check_xml(*svg);
  REQUIRE_MESSAGE(x.ok, x.error);
  CHECK(x.in_group("radial", "circle").size() == 3);
  CHECK(x.in_group("tangential", "circle").size() == 3);
  CHECK(x.count("polyline") >= 2);
  rep::RadialPlotOptions ro;
  ro.camera = 3;
  CHECK_FALSE(rep::radial_residual_plot(r, ro).ok());

  const auto dir = std::filesystem::temp_directory_path() / "iso_report_plots_test";
  std::filesystem::create_directories(dir);
  auto w = rep::write_residual_plots(r, dir.string());
  REQUIRE_MESSAGE(w.ok(), w.status().message());
  CHECK(w->size() == 5);
  for (const auto& p : *w) CHECK(std::filesystem::file_size(p) > 500);
  auto few = r;
  few.position_residuals_m.clear();
  few.checkpoint_residuals.clear();
  w = rep::write_residual_plots(few, dir.string());
  REQUIRE(w.ok());
  CHECK(w->size() == 2);
  std::filesystem::remove_all(dir);
  CHECK_FALSE(rep::write_residual_plots(r, "/nonexistent-dir-of-iso-tests").ok());
}
TEST_CASE("residual plots: the radial plot is in the cameras' unit and never mixes mm and px") {
  auto r = iso::test::hand_result();
  auto mm = rep::radial_residual_plot(r);
  REQUIRE(mm.ok());
  CHECK(mm->find("radial distance [mm]") != std::string::npos);
  CHECK(mm->find("residual [µm]") != std::string::npos);
  // image 2 by a px camera: the default selection mixes units and is refused, a unit selects
  iso::method::CameraIo px = iso::method::CameraIo::of_model(iso::method::CameraModel::kPinhole, "px");
  px.io = {1000.0, 1000.0, 0.0, 0.0};
  r.adjusted.cameras.push_back(px);
  r.adjusted.images[2].camera = 1;
  auto mixed = rep::radial_residual_plot(r);
  REQUIRE_FALSE(mixed.ok());
  CHECK(mixed.status().message().find("mix image units (mm and px)") != std::string::npos);
  rep::RadialPlotOptions o;
  o.unit = "px";
  auto p = rep::radial_residual_plot(r, o);
  REQUIRE_MESSAGE(p.ok(), p.status().message());
  const auto x = iso::test::check_xml(*p);
  REQUIRE_MESSAGE(x.ok, x.error);
  CHECK(x.in_group("radial", "circle").size() == 1);  // measurement 3 only
  CHECK(p->find("radial distance [px]") != std::string::npos);
  CHECK(p->find("residual [px]") != std::string::npos);
  o.unit = "mm";
  p = rep::radial_residual_plot(r, o);
  REQUIRE(p.ok());
  CHECK(iso::test::check_xml(*p).in_group("radial", "circle").size() == 2);
  o.camera = 1;  // the px camera asked for with unit mm: nothing to plot
  CHECK_FALSE(rep::radial_residual_plot(r, o).ok());
  o.unit = "inch";
  CHECK(rep::radial_residual_plot(r, o).status().message().find("'inch' is not an image unit") != std::string::npos);
  // the standard set writes one radial plot per unit
  const auto dir = std::filesystem::temp_directory_path() / "iso_report_plots_mixed_test";
  std::filesystem::create_directories(dir);
  auto w = rep::write_residual_plots(r, dir.string());
  REQUIRE_MESSAGE(w.ok(), w.status().message());
  CHECK(std::filesystem::exists(dir / "radial_residuals_mm.svg"));
  CHECK(std::filesystem::exists(dir / "radial_residuals_px.svg"));
  CHECK_FALSE(std::filesystem::exists(dir / "radial_residuals.svg"));
  std::filesystem::remove_all(dir);
}
}  // namespace iso_tests_report_residual_plots_test
