// The only report test that runs an adjustment (through the shared iso::test::orient_lm, so this TU
// does not instantiate orient<> itself).
// A CR1-like block with an injected synchronisation delay dt = 20 ms is adjusted with GCPs and very
// weakly weighted GNSS positions (sigma 1 m, so they do not pull the block: "method I" of §7.5.4),
// then every report is produced from the result and checked against the simulated truth.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "iso/camera/models.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/orientation.hpp"
#include "iso/report.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"
#include "xml_check.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_report_simulated_block_test {

namespace m = iso::method;
namespace rep = iso::report;
namespace sim = iso::simulation;

TEST_CASE("simulated block: every report of a real adjustment is consistent and sees the injected delay") {
  constexpr double kDelay = 0.02;
  auto o = *sim::preset("cr1");
  o.delay_s = kDelay;
  o.speed_mps = 10;
  o.speed_variation_mps = 4;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  for (auto& a : s->block.aerial) a.sigma_position_m = Eigen::Vector3d::Constant(1.0);
  auto r = iso::test::orient_lm(s->block, m::OrientationConfig::iso_absolute_position());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  REQUIRE(r->checkpoints.count > 0);

  // Delay from the position residuals v = V dt (Fig. 7.24, Tab. 7.18 method I).
  REQUIRE(!r->position_residuals_m.empty());
  auto d = rep::delay_from_position_residuals(*r);
  REQUIRE_MESSAGE(d.ok(), d.status().message());
  MESSAGE("dt from residuals " << 1e3 * d->delay_s << " +- " << 1e3 * d->sigma_s << " ms (true 20 ms)");
  CHECK(d->sigma_s < 3e-3);
  CHECK(std::abs(d->delay_s - kDelay) < std::max(2.5e-3, 3.0 * d->sigma_s));

  // JSON mirrors the result.
  const auto j = nlohmann::json::parse(rep::json_report(*r));
  CHECK(j.at("sigma0").get<double>() == doctest::Approx(r->sigma0));
  CHECK(j.at("redundancy") == r->redundancy);
  CHECK(j.at("iterations") == r->summary.iterations);
  CHECK(j.at("checkpoints").at("count") == r->checkpoints.count);
  CHECK(j.at("checkpoints").at("rms_m")[2].get<double>() == doctest::Approx(r->checkpoints.rms_m.z()));
  CHECK(j.at("parameters").size() == r->parameters.size());
  if (r->num_observations > 0) CHECK(r->redundancy == r->num_observations - r->num_unknowns);
  for (const auto& p : r->parameters) CHECK(j.at("parameters").contains(p.name));
  if (!r->parameters.empty()) {
    // IO fixed at the simulated camera: c_mm is reported with its value
    REQUIRE(j.at("parameters").contains("c_mm"));
    CHECK(j.at("parameters").at("c_mm").at("value").get<double>() == doctest::Approx(o.io[0]));
  }

  // Text: the check-point table carries the RMS in mm.
  const std::string md = rep::text_report(*r, {rep::TextFormat::kMarkdown, {}, o.pixel_mm});
  char rms_z[32];
  std::snprintf(rms_z, sizeof rms_z, "%.0f |\n", 1e3 * r->checkpoints.rms_m.z());
  const auto row = md.find("| RMS ");
  REQUIRE(row != std::string::npos);
  CHECK(md.substr(row, md.find('\n', row) - row + 1).find(rms_z) != std::string::npos);
  if (!r->groups.empty()) {
    CHECK(md.find("Image residuals RMS vx / vy") != std::string::npos);
    CHECK(md.find(" px") != std::string::npos);
  }

  // SVG: well-formed, one arrow per finite residual of image 0.
  int finite0 = 0;
  for (std::size_t k = 0; k < r->adjusted.measurements.size() && k < r->image_residuals.size(); ++k)
    if (r->adjusted.measurements[k].image == 0 && r->image_residuals[k].allFinite()) ++finite0;
  if (finite0 > 0) {
    rep::ImageResidualPlotOptions io;
    io.image = 0;
    auto svg = rep::image_residual_plot(*r, io);
    REQUIRE(svg.ok());
    const auto x = iso::test::check_xml(*svg);
    REQUIRE_MESSAGE(x.ok, x.error);
    CHECK(static_cast<int>(x.in_group("residuals", "line").size()) == finite0);
  }
  for (auto pv : {rep::PositionAxis::kTime, rep::PositionAxis::kVelocity}) {
    rep::PositionPlotOptions po;
    po.axis = pv;
    auto svg = rep::position_residual_plot(*r, po);
    REQUIRE(svg.ok());
    CHECK(iso::test::check_xml(*svg).ok);
  }
  auto map = rep::checkpoint_map_plot(*r);
  if (!r->checkpoint_residuals.empty()) {
    REQUIRE(map.ok());
    const auto x = iso::test::check_xml(*map);
    REQUIRE_MESSAGE(x.ok, x.error);
    CHECK(x.in_group("planimetric", "line").size() <= r->checkpoint_residuals.size());
  }

  // PLY: one ellipsoid (18 vertices, 32 faces) per estimated point with a covariance and per camera.
  auto ply = rep::ply_export(*r);
  REQUIRE_MESSAGE(ply.ok(), ply.status().message());
  int with_cov = 0;
  for (std::size_t p = 0; p < r->point_precision.size() && p < r->adjusted.points.size(); ++p)
    if (r->adjusted.points[p].role != m::PointRole::kCheck && !r->point_precision[p].covariance_m2.isZero(0.0)) ++with_cov;
  int cams_cov = 0;
  for (const auto& e : r->eo_precision) cams_cov += e.sigma_x0_m.maxCoeff() > 0 ? 1 : 0;
  CHECK(ply->find("element face " + std::to_string(32 * (with_cov + cams_cov)) + "\n") != std::string::npos);
  if (with_cov > 0) {
    const auto tie = rep::point_precision_summary(*r, m::PointRole::kTie);
    MESSAGE("tie-point precision mean " << tie.mean_sigma_m.transpose() << " poorest " << tie.max_sigma_m.transpose());
    CHECK(tie.count > 0);
    CHECK(tie.mean_sigma_m.z() > tie.mean_sigma_m.x());  // nadir block: height is the weakest
    CHECK(tie.max_sigma_m.z() >= tie.mean_sigma_m.z());
  }
}
TEST_CASE("simulated block: the reports of an OpenCV (px) block say px and give the residual RMS computed here") {
  auto o = *sim::preset("cr1");
  o.seed = 4;
  m::CameraIo cam = m::CameraIo::of_model(m::CameraModel::kOpenCv, "drone");
  cam.width_px = 4912;
  cam.height_px = 3264;
  cam.io[12] = 3313.0, cam.io[13] = 3314.2, cam.io[14] = 2469.5, cam.io[15] = 1619.4;  // fx fy cx cy
  cam.io[0] = -0.072, cam.io[1] = 0.081;                                                // k1 k2
  o.camera = cam;
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  auto r = iso::test::orient_lm(s->block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());

  // independent truth: v = OpenCV projection of the adjusted point from the adjusted EO - measured (px),
  // over the measurements that entered the adjustment
  const m::ImageBlock& b = r->adjusted;
  const iso::camera::OpenCvCamera model{};
  Eigen::Vector2d sum2 = Eigen::Vector2d::Zero(), vmax = Eigen::Vector2d::Zero();
  int n = 0;
  for (std::size_t k = 0; k < b.measurements.size(); ++k) {
    if (!r->image_residuals[k].allFinite()) continue;
    const auto& mm = b.measurements[k];
    const auto& im = b.images[static_cast<std::size_t>(mm.image)];
    const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    const Eigen::Vector3d nc = R.transpose() * (b.points[static_cast<std::size_t>(mm.point)].x_in_m - im.x0_in_m);
    const double ncv[3] = {nc.x(), -nc.y(), -nc.z()};  // c rotated 180 deg about x
    double uv[2];
    REQUIRE(model.project(ncv, b.cameras[0].io.data(), uv).ok());
    const Eigen::Vector2d v(uv[0] - mm.xy.x(), uv[1] - mm.xy.y());
    sum2 += v.cwiseProduct(v);
    vmax = vmax.cwiseMax(v.cwiseAbs());
    ++n;
  }
  REQUIRE(n > 500);
  const Eigen::Vector2d rms = (sum2 / n).cwiseSqrt();
  MESSAGE("image residual RMS " << rms.transpose() << " px over " << n << " measurements");
  CHECK(rms.x() == doctest::Approx(o.image_sigma_px).epsilon(0.15));  // near the simulated 1 px

  // statistics and JSON: unit px, the values above
  const auto st = rep::image_residual_stats(*r);
  CHECK(st.unit == "px");
  CHECK(st.count == n);
  CHECK(st.rms.x() == doctest::Approx(rms.x()).epsilon(1e-6));
  CHECK(st.rms.y() == doctest::Approx(rms.y()).epsilon(1e-6));
  CHECK(st.max_abs.y() == doctest::Approx(vmax.y()).epsilon(1e-6));
  const auto j = nlohmann::json::parse(rep::json_report(*r));
  const auto& ji = j.at("image_residuals");
  CHECK(ji.at("unit") == "px");
  CHECK(ji.at("count") == n);
  CHECK(ji.at("rms")[0].get<double>() == doctest::Approx(rms.x()).epsilon(1e-6));
  CHECK(ji.at("rms")[1].get<double>() == doctest::Approx(rms.y()).epsilon(1e-6));
  CHECK(ji.at("max")[0].get<double>() == doctest::Approx(vmax.x()).epsilon(1e-6));
  CHECK_FALSE(ji.contains("rms_mm"));
  bool group = false;
  for (const auto& g : j.at("groups"))
    if (g.at("type") == "image_point") {
      group = true;
      CHECK(g.at("unit") == "px");
      CHECK(g.at("rms")[0].get<double>() == doctest::Approx(rms.x()).epsilon(1e-6));
      CHECK(g.at("rms")[1].get<double>() == doctest::Approx(rms.y()).epsilon(1e-6));
    }
  CHECK(group);

  // text: the image residual line in px (no micrometres for a px camera, whatever the pixel pitch)
  const std::string txt = rep::text_report(*r, {rep::TextFormat::kPlain, {}, o.pixel_mm});
  char line[96];
  std::snprintf(line, sizeof line, "Image residuals RMS vx / vy = %.2f / %.2f px", rms.x(), rms.y());
  CHECK_MESSAGE(txt.find(line) != std::string::npos, line);
  CHECK(txt.find("µm") == std::string::npos);

  // plots: px axes and the RMS of |v| in px
  auto radial = rep::radial_residual_plot(*r);
  REQUIRE_MESSAGE(radial.ok(), radial.status().message());
  CHECK(iso::test::check_xml(*radial).ok);
  CHECK(radial->find("radial distance [px]") != std::string::npos);
  CHECK(radial->find("residual [px]") != std::string::npos);
  CHECK(radial->find("µm") == std::string::npos);
  rep::RadialPlotOptions mm_only;
  mm_only.unit = "mm";
  CHECK_FALSE(rep::radial_residual_plot(*r, mm_only).ok());  // no mm camera in the block
  auto sensor = rep::image_residual_plot(*r);
  REQUIRE(sensor.ok());
  std::snprintf(line, sizeof line, "RMS %.2f px)", std::sqrt((sum2.x() + sum2.y()) / n));
  CHECK_MESSAGE(sensor->find(line) != std::string::npos, line);
}
}  // namespace iso_tests_report_simulated_block_test
