#include <doctest/doctest.h>

#include <string>

#include "fixture.hpp"
#include "iso/report/text_report.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_report_text_report_test {

namespace rep = iso::report;

namespace {
bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }
}  // namespace

TEST_CASE("text report: Markdown tables carry the closed-form numbers of the hand-built result") {
  const auto r = iso::test::hand_result();
  rep::TextReportOptions o;
  o.format = rep::TextFormat::kMarkdown;
  o.pixel_mm = 0.00478;
  const std::string md = rep::text_report(r, o);
  CHECK(has(md, "# Orientation report: iso_full_aerial_control\n"));
  CHECK(has(md, "converged after 7 iterations (6 successful), 1.250 s"));
  CHECK(has(md, "sigma0 = 1.0500"));
  CHECK(has(md, "r = n - u = 1000 - 400 = 600"));
  // check points (Tab. 7.2 layout), mm: mean -10/-10/10, RMS sqrt(5e-4) = 22.4 -> 22, 14, 22; max 30/20/30
  CHECK(has(md, "at 2 check points"));
  CHECK(has(md, "| Mean              |    -10 |    -10 |     10 |"));
  CHECK(has(md, "| RMS               |     22 |     14 |     22 |"));
  CHECK(has(md, "| Max \\|d\\|         |     30 |     20 |     30 |"));  // pipes escaped in Markdown
  // image residuals: 4.78 / 2.39 um = 1.00 / 0.50 px at 4.78 um pixels; attitude 1 deg
  CHECK(has(md, "4.78 / 2.39 µm = 1.00 / 0.50 px"));
  CHECK(has(md, "absolute_attitude residuals RMS = 1.0000 / 0.0000 / 0.0000 deg"));
  // parameters in display units: delay in ms, boresight in deg, K1 in scientific notation
  CHECK(has(md, "| delay_s          |      -9.20 |     0.20 |     ms |"));
  CHECK(has(md, "| boresight_dx_rad |    -0.0210 |   0.0010 |    deg |"));
  CHECK(has(md, "| K1               | -2.620e-04 | 6.81e-07 | 1/mm^2 |"));  // by its unit, not its name
  CHECK(has(md, "Fixed: lever_arm_x_m = 0.120000 m"));
  CHECK_FALSE(has(md, "| lever_arm_x_m"));
  o.show_fixed_parameters = true;
  CHECK(has(rep::text_report(r, o), "| lever_arm_x_m    |   0.120000 |    fixed |      m |"));
  // correlations in percent (Tab. 6.8 style), rejections, Tab. 7.10 rows, notes
  CHECK(has(md, "| P2 - x0_mm   |              91 |"));
  CHECK(has(md, "| c_mm - y0_mm |             -75 |"));
  CHECK(has(md, "1 observations rejected"));
  CHECK(has(md, "| 1     | image_point |     5 |  img1 |    t7 |         1 | 4.20 |"));
  CHECK(has(md, "| RMS of aerial position residuals (n=3) | 0.138 | 0.016 | 0.000 |"));
  CHECK(has(md, "| Mean precision on object points (n=2)  | 0.020 | 0.015 | 0.020 |"));
  // 2 of 3 images (the third has no omega-phi-kappa): 1e-4 / 2e-4 / 3e-4 rad in degrees
  CHECK(has(md, "Mean EO precision over 2 images: X0 / Y0 / Z0 0.010 / 0.010 / 0.020 m, omega / phi / kappa "
                "0.0057 / 0.0115 / 0.0172 deg"));
  CHECK(has(md, "| Poorest precision on object points     | 0.030 | 0.020 | 0.030 |"));
  CHECK(has(md, "| Poorest precision on control points    | 0.001 | 0.002 | 0.004 |"));
  CHECK(has(md, "- 2 tie points with fewer than 2 rays excluded"));
  CHECK(md.back() == '\n');
}

TEST_CASE("text report: plain text aligns the same numbers in columns and omits empty sections") {
  auto r = iso::test::hand_result();
  const std::string txt = rep::text_report(r);
  CHECK(has(txt, "Orientation report: iso_full_aerial_control\n==="));
  CHECK(has(txt, "\nMean                  -10     -10      10\n"));
  CHECK(has(txt, "\ndelay_s                -9.20      0.20      ms\n"));
  CHECK_FALSE(has(txt, "px"));  // no pixel size given
  CHECK_FALSE(has(txt, "| Mean"));
  // an empty result: no correlations/snooping/precision sections, a note on check points
  iso::method::OrientationResult e;
  e.method = "indirect_so";
  const std::string t2 = rep::text_report(e);
  CHECK(has(t2, "No check points evaluated."));
  CHECK_FALSE(has(t2, "Significant correlations"));
  CHECK_FALSE(has(t2, "Data snooping"));
  CHECK_FALSE(has(t2, "object-point precision"));
  CHECK(has(t2, "failure"));  // default summary termination
  // correlation filter
  rep::TextReportOptions o;
  o.min_abs_correlation = 0.8;
  const std::string t3 = rep::text_report(r, o);
  CHECK(has(t3, "P2 - x0_mm"));
  CHECK_FALSE(has(t3, "c_mm - y0_mm"));
}

TEST_CASE("text report: parameter display units follow the parameter's unit, not its name") {
  using U = iso::method::ParameterUnit;
  auto d = rep::display_parameter({"lever_arm_z_m", -0.2345678, 0.0012, true, U::kMetre});
  CHECK(d.value == "-0.2346");
  CHECK(d.sigma == "0.0012");
  CHECK(d.unit == "m");
  d = rep::display_parameter({"gnss_shift_strip3_z_m", 0.05, 0.0, true, U::kMetre});
  CHECK(d.sigma == "-");  // free but no covariance
  d = rep::display_parameter({"boresight_dz_rad", 3.14159265358979323846 / 180.0 * 0.942, 0.0, false, U::kRadian});
  CHECK(d.unit == "deg");
  CHECK(d.value == "0.942000");
  CHECK(d.sigma == "fixed");
  d = rep::display_parameter({"x0_mm", -0.0645, 0.0004, true, U::kMillimetre});
  CHECK(d.value == "-0.06450");
  CHECK(d.unit == "mm");
  // a drift in m/s is shown in mm/s (before: its "_s" suffix made it "ms", x1000 as milliseconds)
  d = rep::display_parameter({"gnss_drift_strip0_x_m_per_s", 0.0021, 0.0001, true, U::kMetrePerSecond});
  CHECK(d.unit == "mm/s");
  CHECK(d.value == "2.10");
  // pixels and dimensionless coefficients of a computer-vision camera
  d = rep::display_parameter({"fx", 3313.25, 0.5, true, U::kPixel});
  CHECK(d.unit == "px");
  CHECK(d.value == "3313.25");
  d = rep::display_parameter({"k1", -0.072, 0.001, true, U::kNone});
  CHECK(d.unit == "-");
  // a name with a misleading suffix is not converted: only the unit counts
  d = rep::display_parameter({"weird_rad", 1.0, 0.1, true, U::kNone});
  CHECK(d.unit == "-");
  CHECK(d.value == "1.00");
}

TEST_CASE("text report: writing to an impossible path returns an io error naming path and cause") {
  const auto r = iso::test::hand_result();
  const std::string bad = "/nonexistent-dir-of-iso-tests/report.txt";
  auto s = rep::write_text_report(r, bad);
  REQUIRE_FALSE(s.ok());
  CHECK(s.code() == iso::core::StatusCode::kIoError);
  CHECK(has(s.message(), bad));
  CHECK(has(s.message(), "No such file or directory"));
}
}  // namespace iso_tests_report_text_report_test
