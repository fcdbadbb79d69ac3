// The scale scenario `simulation::block_preset(strips, images_per_strip)`: its geometry from the
// simulated truth (image count, 80 % / 60 % overlap of the images' ground footprints, GCPs at the
// block corners, check points inside, tie points per image), the errors for invalid sizes, that the
// bucketed visibility test misses no visible point, and that a 3 x 6 block adjusts with sigma0 ~ 1
// and errors against the truth that match the a-posteriori sigmas.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "iso/lie/so3.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_simulation_block_preset_test {

namespace sim = iso::simulation;
namespace m = iso::method;

namespace {
struct Footprint {
  double x0, x1, y0, y1;  // extent on the plane z = 0 [m]
};
// The ground footprint of an image on z = 0 (the mean terrain): the four format corners (principal
// point centred) intersected with the plane through the true EO.
Footprint footprint(const m::Image& im, const sim::ScenarioOptions& o) {
  const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
  Footprint f{1e300, -1e300, 1e300, -1e300};
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d d = R * Eigen::Vector3d(sx * 0.5 * o.width_mm, sy * 0.5 * o.height_mm, -o.io[0]);
      const Eigen::Vector3d g = im.x0_in_m + (-im.x0_in_m.z() / d.z()) * d;
      f.x0 = std::min(f.x0, g.x()), f.x1 = std::max(f.x1, g.x());
      f.y0 = std::min(f.y0, g.y()), f.y1 = std::max(f.y1, g.y());
    }
  return f;
}
double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)) / (0.5 * ((a1 - a0) + (b1 - b0)));
}
double median(std::vector<double> v) {
  REQUIRE_FALSE(v.empty());
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

TEST_CASE("simulation block preset: S x K images in S strips, 80 % / 60 % footprint overlap, corner GCPs, inner check points") {
  const int S = 4, K = 12;
  auto o = sim::block_preset(S, K);
  REQUIRE_MESSAGE(o.ok(), o.status().to_string());
  CHECK(o->name == "block");
  auto s = sim::simulate(*o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  const auto& t = s->truth;
  REQUIRE(t.validate().ok());
  REQUIRE(s->block.validate().ok());
  REQUIRE(t.images.size() == static_cast<std::size_t>(S * K));
  CHECK(t.aerial.size() == t.images.size());  // GNSS/IMU on every image
  std::map<int, std::vector<int>> strips;      // strip id -> images in flight order
  for (std::size_t i = 0; i < t.images.size(); ++i) strips[t.images[i].strip].push_back(static_cast<int>(i));
  REQUIRE(strips.size() == static_cast<std::size_t>(S));
  for (const auto& [id, images] : strips) CHECK(images.size() == static_cast<std::size_t>(K));
  std::set<int> with_aerial;
  for (const auto& a : s->block.aerial) {
    CHECK(a.has_position);
    CHECK(a.has_attitude);
    with_aerial.insert(a.image);
  }
  CHECK(with_aerial.size() == t.images.size());

  // the nominal footprint at 120 m: 23.5 x 15.6 mm over c = 15.8352 mm
  const Eigen::Vector2d nominal = sim::nadir_footprint_m(*o);
  CHECK(nominal.x() == doctest::Approx(120.0 * 23.5 / 15.8352));
  CHECK(nominal.y() == doctest::Approx(120.0 * 15.6 / 15.8352));

  // forward overlap: consecutive images of a strip; side overlap: images of neighbouring strips
  // nearest along track. The footprints come from the true (slightly tilted) EO.
  std::vector<double> forward, side;
  std::vector<std::vector<Footprint>> fp;
  std::vector<std::vector<double>> xc;
  for (const auto& [id, images] : strips) {
    fp.emplace_back();
    xc.emplace_back();
    for (int i : images) {
      fp.back().push_back(footprint(t.images[static_cast<std::size_t>(i)], *o));
      xc.back().push_back(t.images[static_cast<std::size_t>(i)].x0_in_m.x());
    }
    for (std::size_t k = 1; k < fp.back().size(); ++k) {
      const Footprint &a = fp.back()[k - 1], &b = fp.back()[k];
      forward.push_back(overlap(a.x0, a.x1, b.x0, b.x1));
    }
  }
  for (std::size_t l = 1; l < fp.size(); ++l)
    for (std::size_t k = 0; k < fp[l].size(); ++k) {
      std::size_t j = 0;  // the image of strip l - 1 nearest along track
      for (std::size_t q = 1; q < xc[l - 1].size(); ++q)
        if (std::abs(xc[l - 1][q] - xc[l][k]) < std::abs(xc[l - 1][j] - xc[l][k])) j = q;
      CHECK(std::abs(xc[l - 1][j] - xc[l][k]) < 1e-6);  // the strips' exposures line up
      side.push_back(overlap(fp[l - 1][j].y0, fp[l - 1][j].y1, fp[l][k].y0, fp[l][k].y1));
    }
  double fmean = 0, smean = 0, fdev = 0, sdev = 0;
  for (double f : forward) fmean += f / static_cast<double>(forward.size()), fdev = std::max(fdev, std::abs(f - 0.8));
  for (double v : side) smean += v / static_cast<double>(side.size()), sdev = std::max(sdev, std::abs(v - 0.6));
  MESSAGE("forward overlap mean " << fmean << " (max |dev| " << fdev << ", " << forward.size() << " pairs), side mean "
                                  << smean << " (max |dev| " << sdev << ", " << side.size() << " pairs)");
  REQUIRE(forward.size() == static_cast<std::size_t>(S * (K - 1)));
  REQUIRE(side.size() == static_cast<std::size_t>((S - 1) * K));
  CHECK(fmean == doctest::Approx(0.8).epsilon(0.01));
  CHECK(smean == doctest::Approx(0.6).epsilon(0.01));
  // single pairs: roll/pitch of up to 0.03 rad move each footprint by up to 3.6 m (3 % of the
  // across-track footprint, 2 % along)
  CHECK(fdev < 0.1);
  CHECK(sdev < 0.1);

  // GCPs: exactly the four corners of the projection centres' rectangle; check points inside it
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& im : t.images) {
    xmin = std::min(xmin, im.x0_in_m.x()), xmax = std::max(xmax, im.x0_in_m.x());
    ymin = std::min(ymin, im.x0_in_m.y()), ymax = std::max(ymax, im.x0_in_m.y());
  }
  CHECK(xmax - xmin == doctest::Approx((K - 1) * 0.2 * nominal.x()));
  CHECK(ymax - ymin == doctest::Approx((S - 1) * 0.4 * nominal.y()));
  std::set<std::pair<int, int>> corners;
  int control = 0, check = 0;
  std::vector<int> rays(t.points.size(), 0);
  for (const auto& meas : t.measurements) ++rays[static_cast<std::size_t>(meas.point)];
  for (std::size_t p = 0; p < t.points.size(); ++p) {
    const auto& q = t.points[p];
    if (q.role == m::PointRole::kControl) {
      ++control;
      const bool at_x0 = std::abs(q.x_in_m.x() - xmin) < 1e-9, at_x1 = std::abs(q.x_in_m.x() - xmax) < 1e-9;
      const bool at_y0 = std::abs(q.x_in_m.y() - ymin) < 1e-9, at_y1 = std::abs(q.x_in_m.y() - ymax) < 1e-9;
      CHECK((at_x0 || at_x1));
      CHECK((at_y0 || at_y1));
      corners.insert({at_x1 ? 1 : 0, at_y1 ? 1 : 0});
      CHECK(rays[p] >= 4);  // two strips see every corner
    } else if (q.role == m::PointRole::kTie) {
      CHECK(rays[p] >= 2);  // min_tie_rays: no single-ray tie points
    } else if (q.role == m::PointRole::kCheck) {
      ++check;
      CHECK(q.x_in_m.x() > xmin);
      CHECK(q.x_in_m.x() < xmax);
      CHECK(q.x_in_m.y() > ymin);
      CHECK(q.x_in_m.y() < ymax);
      CHECK(rays[p] >= 2);
    }
  }
  CHECK(control == 4);
  CHECK(corners.size() == 4);
  CHECK(check == 10 + S * K / 50);
}

TEST_CASE("simulation block preset: each image measures about 100-300 tie points, each tie point about 6-7 rays") {
  auto o = sim::block_preset(6, 30);
  REQUIRE(o.ok());
  auto s = sim::simulate(*o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  const auto& t = s->truth;
  std::vector<double> per_image(t.images.size(), 0.0), per_point(t.points.size(), 0.0);
  for (const auto& meas : t.measurements)
    if (t.points[static_cast<std::size_t>(meas.point)].role == m::PointRole::kTie)
      per_image[static_cast<std::size_t>(meas.image)] += 1, per_point[static_cast<std::size_t>(meas.point)] += 1;
  std::vector<double> tie_rays;
  for (std::size_t p = 0; p < t.points.size(); ++p)
    if (t.points[p].role == m::PointRole::kTie && per_point[p] > 0) tie_rays.push_back(per_point[p]);
  const double in_range = static_cast<double>(std::count_if(per_image.begin(), per_image.end(),
                                                            [](double n) { return n >= 100 && n <= 300; })) /
                          static_cast<double>(per_image.size());
  MESSAGE("tie points per image: median " << median(per_image) << ", min "
                                          << *std::min_element(per_image.begin(), per_image.end()) << ", max "
                                          << *std::max_element(per_image.begin(), per_image.end()) << ", in [100, 300]: "
                                          << 100 * in_range << " %; rays per tie point: median " << median(tie_rays));
  CHECK(median(per_image) >= 150);
  CHECK(median(per_image) <= 250);
  CHECK(in_range > 0.9);
  CHECK(median(tie_rays) >= 5);
  CHECK(median(tie_rays) <= 10);
}

TEST_CASE("simulation block preset: invalid sizes are errors naming the value") {
  auto one = sim::block_preset(1, 10);
  REQUIRE_FALSE(one.ok());
  CHECK(one.status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(one.status().message().find("strips = 1 is below 2") != std::string::npos);
  auto two = sim::block_preset(5, 2);
  REQUIRE_FALSE(two.ok());
  CHECK(two.status().message().find("images_per_strip = 2 is below 3") != std::string::npos);
  auto negative = sim::block_preset(-4, 10);
  REQUIRE_FALSE(negative.ok());
  CHECK(negative.status().message().find("strips = -4") != std::string::npos);
  auto huge = sim::block_preset(200, 101);
  REQUIRE_FALSE(huge.ok());
  CHECK(huge.status().message().find("200 x 101 = 20200 images is above the limit of 20000") != std::string::npos);
  auto overflow = sim::block_preset(2000000000, 2000000000);  // no int overflow in the product
  REQUIRE_FALSE(overflow.ok());
  CHECK(overflow.status().message().find("above the limit") != std::string::npos);
  CHECK(sim::block_preset(2, 3).ok());
  CHECK(sim::block_preset(100, 200).ok());  // exactly 20000
  auto name = sim::preset("block");         // the named presets point to block_preset
  REQUIRE_FALSE(name.ok());
  CHECK(name.status().message().find("block_preset(strips, images_per_strip)") != std::string::npos);
  // the counts are for the plain block pattern only
  auto corridor = *sim::preset("fw1-corridor");
  corridor.images_per_strip = 10;
  auto c = sim::simulate(corridor);
  REQUIRE_FALSE(c.ok());
  CHECK(c.status().message().find("images_per_strip = 10") != std::string::npos);
  auto neg = *sim::block_preset(3, 5);
  neg.num_strips = -1;
  CHECK_FALSE(sim::simulate(neg).ok());
}

TEST_CASE("simulation block preset: every point inside an image's format is measured (the visibility buckets miss none)") {
  auto o = sim::block_preset(3, 8);
  REQUIRE(o.ok());
  o->tie_measurement_rate = 1.0;  // every visible point measured
  o->min_tie_rays = 0;            // and kept
  o->roll_pitch_amplitude_rad = 0.08;  // tilts of up to 4.6 deg
  auto s = sim::simulate(*o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  const auto& t = s->truth;
  std::set<std::pair<int, int>> measured;
  for (const auto& meas : t.measurements) measured.insert({meas.image, meas.point});
  // brute force over all pairs: the ideal image point (eq 4.2.1) inside the format less 0.2 mm
  int inside = 0, missed = 0, extra = 0;
  const double c = o->io[0];
  for (std::size_t i = 0; i < t.images.size(); ++i) {
    const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(t.images[i].w_m_from_c);
    for (std::size_t p = 0; p < t.points.size(); ++p) {
      const Eigen::Vector3d n = R.transpose() * (t.points[p].x_in_m - t.images[i].x0_in_m);
      const double x = o->io[1] - c * n.x() / n.z(), y = o->io[2] - c * n.y() / n.z();
      const double mx = 0.5 * o->width_mm - 0.2 - std::abs(x), my = 0.5 * o->height_mm - 0.2 - std::abs(y);
      const bool in = n.z() < 0 && mx > 1e-9 && my > 1e-9, out = n.z() >= 0 || mx < -1e-9 || my < -1e-9;
      const bool has = measured.count({static_cast<int>(i), static_cast<int>(p)}) > 0;
      inside += in ? 1 : 0;
      missed += in && !has ? 1 : 0;
      extra += out && has ? 1 : 0;
    }
  }
  MESSAGE(inside << " point-image pairs inside the format, " << t.measurements.size() << " measured");
  CHECK(inside > 3000);
  CHECK(missed == 0);
  CHECK(extra == 0);
}

TEST_CASE("simulation block preset: a 3 x 6 block adjusts with sigma0 ~ 1 and errors against the truth at its sigmas") {
  auto o = sim::block_preset(3, 6);
  REQUIRE(o.ok());
  auto s = sim::simulate(*o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  REQUIRE(s->block.images.size() == 18);
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;  // measured lever-arm, as iso_simulate writes it
  auto r = iso::test::orient_lm(s->block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  REQUIRE(r->summary.usable());
  REQUIRE(r->has_covariance);
  const double gsd = o->height_m * o->pixel_mm / o->io[0];  // 3.6 cm
  MESSAGE("3 x 6 block: sigma0 " << r->sigma0 << ", redundancy " << r->redundancy << ", check-point RMS "
                                 << r->checkpoints.rms_m.transpose() << " m (" << r->checkpoints.count
                                 << " points), GSD " << gsd << " m");
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.1));
  CHECK(r->checkpoints.count == o->num_check);
  CHECK(r->checkpoints.rms_m.head<2>().maxCoeff() < 1.0 * gsd);
  CHECK(r->checkpoints.rms_m.z() < 2.0 * gsd);
  CHECK(r->checkpoints.rms_m.minCoeff() > 0.05 * gsd);  // the noise is there

  // Errors against the simulated truth, normalised by the a-posteriori sigmas: projection centres
  // and tie points (each component's error / its sigma has RMS ~ 1 when the stochastic model is
  // the one simulated).
  const auto& adj = r->adjusted;
  const auto& truth = s->truth;
  REQUIRE(adj.images.size() == truth.images.size());
  REQUIRE(r->eo_precision.size() == adj.images.size());
  double eo_sum = 0, eo_max_m = 0;
  int eo_n = 0;
  for (std::size_t i = 0; i < adj.images.size(); ++i) {
    const Eigen::Vector3d e = adj.images[i].x0_in_m - truth.images[i].x0_in_m;
    const Eigen::Vector3d sigma = r->eo_precision[i].sigma_x0_m;
    REQUIRE(sigma.minCoeff() > 0);
    eo_sum += e.cwiseQuotient(sigma).squaredNorm();
    eo_n += 3;
    eo_max_m = std::max(eo_max_m, e.cwiseAbs().maxCoeff());
  }
  REQUIRE(adj.points.size() == truth.points.size());
  REQUIRE(r->point_precision.size() == adj.points.size());
  double pt_sum = 0;
  int pt_n = 0;
  for (std::size_t p = 0; p < adj.points.size(); ++p) {
    if (truth.points[p].role != m::PointRole::kTie) continue;
    const Eigen::Vector3d sigma = r->point_precision[p].sigma_m();
    if (!(sigma.minCoeff() > 0)) continue;  // excluded (fewer than 2 rays)
    pt_sum += (adj.points[p].x_in_m - truth.points[p].x_in_m).cwiseQuotient(sigma).squaredNorm();
    pt_n += 3;
  }
  const double eo_rms = std::sqrt(eo_sum / eo_n), pt_rms = std::sqrt(pt_sum / pt_n);
  MESSAGE("normalised errors against the truth: projection centres RMS " << eo_rms << " (" << eo_n
                                                                           << " components, max |e| " << eo_max_m
                                                                           << " m), tie points RMS " << pt_rms << " ("
                                                                           << pt_n << " components)");
  CHECK(pt_n > 1000);
  CHECK(eo_rms > 0.5);
  CHECK(eo_rms < 1.6);
  CHECK(pt_rms > 0.8);
  CHECK(pt_rms < 1.25);
  CHECK(eo_max_m < 0.1);

  // the boresight misalignment (free) recovered within 4 sigma of the truth
  int found = 0;
  for (const auto& prm : r->parameters) {
    for (int k = 0; k < 3; ++k) {
      const char* names[] = {"boresight_dx_rad", "boresight_dy_rad", "boresight_dz_rad"};
      if (prm.name != names[k]) continue;
      ++found;
      REQUIRE(prm.free);
      REQUIRE(prm.sigma > 0);
      CHECK(std::abs(prm.value - truth.system.boresight_delta[k]) < 4 * prm.sigma);
    }
  }
  CHECK(found == 3);
}
}  // namespace iso_tests_simulation_block_preset_test
