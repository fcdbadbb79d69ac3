#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "iso/report/svg_plot.hpp"
#include "xml_check.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_report_svg_plot_test {

namespace rep = iso::report;

TEST_CASE("svg writer: well-formed document with escaped text and split polylines") {
  rep::SvgDocument doc(200, 100);
  doc.line(0, 0, 10, 10);
  doc.text(5, 5, "a < b & \"c\" > 'd'", 10, rep::TextAnchor::kMiddle, -90);
  doc.begin_group("g1");
  doc.circle(50, 50, 3, rep::Style{"red", 1, "blue", 0.5});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  doc.polyline({{0, 0}, {1, 1}, {nan, nan}, {2, 2}, {3, 3}, {4, 4}, {nan, 0}, {5, 5}});
  doc.begin_group("unclosed");
  const std::string svg = doc.str();
  const auto x = iso::test::check_xml(svg);
  REQUIRE_MESSAGE(x.ok, x.error);
  CHECK(x.elements[0].name == "svg");
  CHECK(x.elements[0].attributes.at("width") == "200.00");
  CHECK(x.elements[0].attributes.at("viewBox") == "0 0 200.00 100.00");
  CHECK(x.count("line") == 1);
  CHECK(x.count("g") == 2);
  // two pieces of >= 2 points; the single point {5, 5} after the second gap is dropped
  const auto pl = x.in_group("g1", "polyline");
  REQUIRE(pl.size() == 2);
  CHECK(pl[0]->attributes.at("points") == "0.00,0.00 1.00,1.00");
  CHECK(pl[1]->attributes.at("points") == "2.00,2.00 3.00,3.00 4.00,4.00");
  const auto c = x.in_group("g1", "circle");
  REQUIRE(c.size() == 1);
  CHECK(c[0]->attributes.at("fill") == "blue");
  CHECK(c[0]->attributes.at("opacity") == "0.500");
  CHECK(svg.find("a &lt; b &amp; &quot;c&quot; &gt; &apos;d&apos;") != std::string::npos);
  CHECK(svg.find("rotate(-90.00 5.00 5.00)") != std::string::npos);
  // the checker itself rejects broken documents
  CHECK_FALSE(iso::test::check_xml("<svg><g></svg>").ok);
  CHECK_FALSE(iso::test::check_xml("<svg a=1/>").ok);
  CHECK_FALSE(iso::test::check_xml("<svg>a & b</svg>").ok);
  CHECK_FALSE(iso::test::check_xml("<svg/><svg/>").ok);
}

TEST_CASE("svg writer: arrows end exactly at the tip with the head inside the length") {
  rep::SvgDocument doc(100, 100);
  doc.arrow(10, 20, 40, 60, rep::Style{"black", 1, {}, 1}, 5);  // length 50, u = (0.6, 0.8)
  doc.arrow(0, 0, 0, 0);                                        // zero length: nothing
  const auto x = iso::test::check_xml(doc.str());
  REQUIRE(x.ok);
  REQUIRE(x.count("line") == 1);
  REQUIRE(x.count("polygon") == 1);
  for (const auto& e : x.elements) {
    if (e.name == "line") {
      CHECK(e.attributes.at("x1") == "10.00");
      CHECK(e.attributes.at("y1") == "20.00");
      CHECK(e.attributes.at("x2") == "37.00");  // tip - 5 u
      CHECK(e.attributes.at("y2") == "56.00");
    }
    if (e.name == "polygon") {
      // tip, then base +- 0.45 h n with n = (-0.8, 0.6): (37 - 1.8, 56 + 1.35), (37 + 1.8, 56 - 1.35)
      CHECK(e.attributes.at("points") == "40.00,60.00 35.20,57.35 38.80,54.65");
    }
  }
}

TEST_CASE("svg writer: plot frame maps data to pixels with y up, equal aspect keeps the centre") {
  rep::PlotFrame f{100, 50, 400, 200, -1.0, 3.0, 10.0, 20.0};
  CHECK(f.px(-1.0) == doctest::Approx(100));
  CHECK(f.px(3.0) == doctest::Approx(500));
  CHECK(f.py(20.0) == doctest::Approx(50));   // top
  CHECK(f.py(10.0) == doctest::Approx(250));  // bottom
  CHECK(f.py(15.0) == doctest::Approx(150));
  const auto e = f.equal_aspect();  // x: 100 px/unit, y: 20 px/unit -> 20 px/unit in both
  CHECK(e.x_scale() == doctest::Approx(20));
  CHECK(e.y_scale() == doctest::Approx(20));
  CHECK(e.px(1.0) == doctest::Approx(300));  // centre stays
  CHECK(e.py(15.0) == doctest::Approx(150));
  const auto d = rep::PlotFrame{0, 0, 10, 10, 2.0, 2.0, 0.0, 1.0}.normalised();
  CHECK(d.x_max > d.x_min);
}

TEST_CASE("svg writer: nice numbers and ticks") {
  CHECK(rep::nice_number(0.013) == doctest::Approx(0.02));
  CHECK(rep::nice_number(3.2) == doctest::Approx(5.0));
  CHECK(rep::nice_number(7.0, false) == doctest::Approx(10.0));
  CHECK(rep::nice_number(120.0, false) == doctest::Approx(100.0));
  auto t = rep::nice_ticks(0, 10, 5);
  REQUIRE(t.size() == 6);
  CHECK(t.front() == 0.0);
  CHECK(t[1] == doctest::Approx(2.0));
  CHECK(t.back() == doctest::Approx(10.0));
  t = rep::nice_ticks(-0.013, 0.027, 4);
  REQUIRE(t.size() == 4);
  CHECK(t[0] == doctest::Approx(-0.01));
  CHECK(t[1] == 0.0);
  CHECK(t[3] == doctest::Approx(0.02));
  CHECK(rep::tick_label(0.02, 0.01) == "0.02");
  CHECK(rep::tick_label(-0.0, 1.0) == "0");
  CHECK(rep::nice_ticks(1, 1).empty());
  rep::SvgDocument doc(640, 480);
  rep::draw_axes(doc, rep::PlotFrame{60, 40, 500, 380, 0, 10, -1, 1}, "x [s]", "y [mm]", "title & more");
  const auto x = iso::test::check_xml(doc.str());
  REQUIRE_MESSAGE(x.ok, x.error);
  int labels = 0;
  for (const auto& e : x.elements) labels += e.name == "text" ? 1 : 0;
  CHECK(labels == 6 + 5 + 3);  // x ticks 0..10 step 2, y ticks -1..1 step 0.5, 2 labels + title
}
}  // namespace iso_tests_report_svg_plot_test
