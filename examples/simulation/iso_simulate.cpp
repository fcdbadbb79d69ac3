// iso_simulate: writes a simulated block with known truth as an iso project (io::write_project).
//
//   iso_simulate --scenario NAME --out DIR [--seed N] [--delay-ms X] [--gnss-bias-m X]
//                [--boresight-deg R P Y] [--lever-arm-m X Y Z] [--dem FILE.asc [--dem-centre-m E N]]
//                [--camera brown|opencv|pinhole|kannala_brandt|photogrammetric_australis]
//   iso_simulate --scenario block --strips S --images-per-strip K --out DIR [options above]
//
// What the written project estimates: the EO of every image, the tie points, the boresight
// misalignment (free) with absolute GNSS position and IMU attitude control and the GCPs
// (method preset iso_full_aerial_control); with --delay-ms the spatio_temporal preset (method IV:
// absolute position with velocity + attitude with angular rates, eqs 4.7.1-4.7.4) so that
// iso_adjust on the project reports the recovered delay_s. Fixed: the camera IO (thesis Tab. 7.9),
// the nominal camera mounting and the lever-arm, written with its true value as if measured by
// tachymetry (§6.2, eqs 6.2.1-6.2.4); the boresight misalignment and the delay are written as 0 and
// estimated. Observations: noisy image points of ties, GCPs and check points, GCP coordinates,
// GNSS positions, IMU attitudes, velocities and body rates per exposure. Backend: lm-schur-dense.
// The truth (delay, lever-arm, boresight, GNSS bias) is printed to stdout.
//
// Scenario options (iso::simulation::ScenarioOptions): --delay-ms -> delay_s (|X| <= 1000 ms);
// --gnss-bias-m -> gnss_bias_m = (0, 0, X) on all strips (a vertical bias as in a float-ambiguity
// period, |X| <= 100 m); --boresight-deg -> boresight_delta_rad, the misalignment delta as an
// angle-axis in the camera frame given in degrees (for these small angles the rotations about the
// camera x, y, z axes; |.| <= 10 deg each, default Tab. 7.9); --lever-arm-m -> lever_arm_in_c (m,
// camera frame, |.| <= 100 m each). --seed -> seed (0 .. 4294967295). --dem -> the terrain is the DEM
// of an ESRI ASCII grid in a metric (projected) CRS (io::read_esri_ascii_grid, Terrain::kGrid), with
// the block centre at the grid point --dem-centre-m E N (grid coordinates, m; default the grid's
// centre); the written points stay in the local frame (E - E0, N - N0, h - h(E0, N0)).
// --camera -> the camera model (ScenarioOptions::camera): the same 4912 x 3264 px sensor with a
// 16 mm lens as the thesis camera, as an OpenCV (fx = fy = 3313 px, k1 k2 p1 p2), pinhole or
// Kannala-Brandt (k1..k4) calibration in pixels: the image table of the project is then in px and
// the camera file names the model (default brown: the thesis camera in mm); photogrammetric_australis
// is the thesis camera in mm with its distortion in Fraser's terms (K1, K2 negated).
// --scenario block (the scale scenario, iso::simulation::block_preset): a nadir block of S parallel
// strips (--strips, 2 ..) with K images each (--images-per-strip, 3 ..; S x K <= 20000), 80 % forward
// and 60 % side overlap from the camera's footprint at 120 m, GNSS/IMU on every image, GCPs at the
// four block corners, check points inside, about 180 tie points per image. --strips and
// --images-per-strip are required with block and rejected with the other scenarios.
// Every bad argument prints one line naming the option and the value and exits with code 1.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "iso/core/text.hpp"
#include "iso/io/elevation_grid.hpp"
#include "iso/io/project.hpp"
#include "iso/method/camera_model.hpp"
#include "iso/simulation/block_simulator.hpp"

namespace {

constexpr double kDegToRad = 0.017453292519943295;

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "iso_simulate: %s\n", message.c_str());
  std::exit(1);
}

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: iso_simulate --scenario NAME --out DIR [--seed N] [--delay-ms X] [--gnss-bias-m X]\n"
               "                    [--boresight-deg R P Y] [--lever-arm-m X Y Z] [--dem FILE.asc [--dem-centre-m E N]]\n"
               "                    [--camera brown|opencv|pinhole|kannala_brandt|photogrammetric_australis]\n"
               "       iso_simulate --scenario block --strips S --images-per-strip K --out DIR [options above]\n"
               "scenarios: cr1, fw1, fw2, fw1-corridor (thesis data sets in miniature);\n"
               "           block: S parallel strips (S >= 2) of K images (K >= 3, S x K <= 20000), 80 %% / 60 %% overlap,\n"
               "           GNSS/IMU on every image, GCPs at the 4 corners, check points inside (scale tests)\n");
}

/// A finite number with |value| <= max_abs; `range` is the domain for the message.
double parse_double(const std::string& option, const char* text, double max_abs, const char* range) {
  const std::string s(text);
  const auto parsed = iso::core::parse_double(s);  // locale independent, the whole text
  if (!parsed) fail("option " + option + ": value '" + s + "' is not a finite number (" + parsed.status().message() + ")");
  const double v = *parsed;
  if (std::abs(v) > max_abs) fail("option " + option + ": value '" + s + "' out of range " + range);
  return v;
}

/// An integer in [lo, hi] (the range of the message) for option `option`.
int parse_int(const std::string& option, const char* text, int lo, int hi) {
  const std::string_view s(text);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec == std::errc::invalid_argument || ptr != s.data() + s.size())
    fail("option " + option + ": value '" + std::string(s) + "' is not an integer");
  if (ec != std::errc() || v < lo || v > hi)
    fail("option " + option + ": value '" + std::string(s) + "' out of range [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  return static_cast<int>(v);
}

unsigned parse_seed(const std::string& option, const char* text) {
  const std::string_view s(text);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size())
    fail("option " + option + ": value '" + std::string(s) + "' is not an integer");
  if (v < 0 || v > static_cast<long long>(std::numeric_limits<unsigned>::max()))
    fail("option " + option + ": value '" + std::string(s) + "' out of range [0, " +
         std::to_string(std::numeric_limits<unsigned>::max()) + "]");
  return static_cast<unsigned>(v);
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<std::string> scenario, out, dem, camera_model;
  std::optional<Eigen::Vector2d> dem_centre_m;
  std::string dem_centre_text;
  std::optional<unsigned> seed;
  std::optional<int> strips, images_per_strip;
  std::string strips_text, images_text;
  std::optional<double> delay_ms, bias_m;
  std::optional<Eigen::Vector3d> boresight_deg, lever_arm_m;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    if (opt == "--help" || opt == "-h") {
      usage(stdout);
      return 0;
    }
    int values = 0;
    if (opt == "--scenario" || opt == "--out" || opt == "--seed" || opt == "--delay-ms" || opt == "--gnss-bias-m" ||
        opt == "--dem" || opt == "--camera" || opt == "--strips" || opt == "--images-per-strip")
      values = 1;
    else if (opt == "--dem-centre-m")
      values = 2;
    else if (opt == "--boresight-deg" || opt == "--lever-arm-m")
      values = 3;
    else
      fail("unknown option '" + opt + "' (see --help)");
    if (!seen.insert(opt).second) fail("option " + opt + " given twice");
    if (i + values >= argc)
      fail("option " + opt + " needs " + std::to_string(values) + (values == 1 ? " value" : " values"));
    for (int k = 1; k <= values; ++k)
      if (std::string_view(argv[i + k]).rfind("--", 0) == 0)  // numbers never start with "--"
        fail("option " + opt + " needs " + std::to_string(values) + (values == 1 ? " value" : " values") +
             " (got option '" + argv[i + k] + "')");
    const char* v = argv[i + 1];
    if (opt == "--scenario") {
      if (*v == '\0') fail("option --scenario: empty value");
      scenario = v;
    } else if (opt == "--out") {
      if (*v == '\0') fail("option --out: empty value");
      out = v;
    } else if (opt == "--camera") {
      const std::string c = v;
      if (c != "brown" && c != "opencv" && c != "pinhole" && c != "kannala_brandt" && c != "photogrammetric_australis")
        fail("option --camera: value '" + c +
             "' is not a camera model (brown, opencv, pinhole, kannala_brandt, photogrammetric_australis)");
      camera_model = c;
    } else if (opt == "--dem") {
      if (*v == '\0') fail("option --dem: empty value");
      dem = v;
    } else if (opt == "--dem-centre-m") {
      dem_centre_m = Eigen::Vector2d(parse_double(opt, argv[i + 1], 1e8, "[-1e8, 1e8] m"),
                                     parse_double(opt, argv[i + 2], 1e8, "[-1e8, 1e8] m"));
      dem_centre_text = std::string(argv[i + 1]) + " " + argv[i + 2];
    } else if (opt == "--strips") {
      strips = parse_int(opt, v, 2, static_cast<int>(iso::simulation::kMaxBlockImages / 3));
      strips_text = v;
    } else if (opt == "--images-per-strip") {
      images_per_strip = parse_int(opt, v, 3, static_cast<int>(iso::simulation::kMaxBlockImages / 2));
      images_text = v;
    } else if (opt == "--seed") {
      seed = parse_seed(opt, v);
    } else if (opt == "--delay-ms") {
      delay_ms = parse_double(opt, v, 1000.0, "[-1000, 1000] ms");
    } else if (opt == "--gnss-bias-m") {
      bias_m = parse_double(opt, v, 100.0, "[-100, 100] m");
    } else if (opt == "--boresight-deg") {
      boresight_deg = Eigen::Vector3d(parse_double(opt, argv[i + 1], 10.0, "[-10, 10] deg"), parse_double(opt, argv[i + 2], 10.0, "[-10, 10] deg"),
                                      parse_double(opt, argv[i + 3], 10.0, "[-10, 10] deg"));
    } else {
      lever_arm_m = Eigen::Vector3d(parse_double(opt, argv[i + 1], 100.0, "[-100, 100] m"), parse_double(opt, argv[i + 2], 100.0, "[-100, 100] m"),
                                    parse_double(opt, argv[i + 3], 100.0, "[-100, 100] m"));
    }
    i += values;
  }
  if (!scenario) fail("missing required option --scenario NAME (cr1, fw1, fw2, fw1-corridor, block)");
  if (!out) fail("missing required option --out DIR");
  if (dem_centre_m && !dem) fail("option --dem-centre-m: value '" + dem_centre_text + "' needs --dem FILE.asc");

  const bool block = *scenario == "block";
  if (!block && strips)
    fail("option --strips: value '" + strips_text + "' is only for --scenario block (not '" + *scenario + "')");
  if (!block && images_per_strip)
    fail("option --images-per-strip: value '" + images_text + "' is only for --scenario block (not '" + *scenario + "')");
  if (block && !strips) fail("missing required option --strips S for --scenario block (number of parallel strips, >= 2)");
  if (block && !images_per_strip)
    fail("missing required option --images-per-strip K for --scenario block (images per strip, >= 3)");
  auto preset = block ? iso::simulation::block_preset(*strips, *images_per_strip) : iso::simulation::preset(*scenario);
  if (!preset.ok() && block)
    fail("options --strips " + strips_text + " --images-per-strip " + images_text + ": " + preset.status().message());
  if (!preset.ok()) fail("option --scenario: " + preset.status().message());
  iso::simulation::ScenarioOptions o = *preset;
  if (seed) o.seed = *seed;
  if (delay_ms) o.delay_s = *delay_ms * 1e-3;
  if (bias_m) {
    o.gnss_bias_m = Eigen::Vector3d(0, 0, *bias_m);
    o.gnss_bias_strips.clear();  // all strips
  }
  if (boresight_deg) o.boresight_delta_rad = *boresight_deg * kDegToRad;
  if (camera_model && *camera_model == "photogrammetric_australis") {
    // the thesis camera (Tab. 7.9) in Australis' terms: (K, P1, P2) = -(thesis K, P2, P1)
    iso::method::CameraIo cam = iso::method::CameraIo::of_model(iso::method::CameraModel::kAustralis, "cam0");
    cam.io = {o.io[0], o.io[1], o.io[2], -o.io[3], -o.io[4], -o.io[5], -o.io[7], -o.io[6]};
    cam.width_mm = o.width_mm;
    cam.height_mm = o.height_mm;
    o.camera = cam;
  } else if (camera_model && *camera_model != "brown") {
    // the thesis camera's sensor and lens in the model's own terms (pixels)
    namespace m = iso::method;
    const m::CameraModel model = *m::camera_model_from_name(*camera_model);
    m::CameraIo cam = m::CameraIo::of_model(model, "cam0");
    cam.width_px = 4912;
    cam.height_px = 3264;
    auto set = [&](const char* n, double x) { cam.io[static_cast<std::size_t>(*cam.index_of(n))] = x; };
    set("fx", 3313.0), set("fy", 3313.0), set("cx", 2469.5), set("cy", 1619.4);
    if (model == m::CameraModel::kOpenCv) set("k1", -0.072), set("k2", 0.081), set("p1", 3.1e-4), set("p2", -2.4e-4);
    if (model == m::CameraModel::kKannalaBrandt) set("k1", 0.021), set("k2", -0.013), set("k3", 0.004), set("k4", -0.0011);
    o.camera = cam;
  }
  if (lever_arm_m) o.lever_arm_in_c = *lever_arm_m;
  if (dem) {
    auto grid = iso::io::read_esri_ascii_grid(*dem);
    if (!grid.ok()) fail("option --dem: value '" + *dem + "': " + grid.status().message());
    o.terrain = iso::simulation::Terrain::kGrid;
    o.terrain_grid = std::make_shared<const iso::frames::ElevationGrid>(*grid);
    if (dem_centre_m) o.terrain_grid_origin = *dem_centre_m;
  }

  auto sim = iso::simulation::simulate(o);
  if (!sim.ok() && dem && sim.status().code() == iso::core::StatusCode::kOutOfDomain)
    fail("option " + std::string(dem_centre_m ? "--dem-centre-m: value '" + dem_centre_text + "'"
                                              : "--dem: value '" + *dem + "' (block at the grid centre)") +
         ": the block does not fit on the DEM: " + sim.status().message());
  if (!sim.ok()) fail("simulation of scenario '" + *scenario + "' failed: " + sim.status().to_string());

  iso::io::Project p;
  p.block = sim->block;
  p.block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;  // measured lever-arm (§6.2), fixed
  p.config = delay_ms ? iso::method::OrientationConfig::spatio_temporal()
                      : iso::method::OrientationConfig::iso_full_aerial_control();
  p.backend = "auto";
  p.name = "simulated " + *scenario + (block ? " " + strips_text + " x " + images_text : std::string()) + " (seed " +
           std::to_string(o.seed) + ")";
  if (auto s = iso::io::write_project(*out, p); !s.ok()) fail("writing the project to '" + *out + "': " + s.to_string());

  const auto& t = sim->truth.system;
  std::printf("iso_simulate: scenario %s, seed %u: %zu images, %zu points, %zu image observations, %zu aerial events\n",
              scenario->c_str(), o.seed, p.block.images.size(), p.block.points.size(), p.block.measurements.size(),
              p.block.aerial.size());
  std::printf("  method %s, backend %s, written to %s/project.json\n", p.config.name.c_str(), p.backend.c_str(),
              out->c_str());
  std::printf("  truth: delay_s %.6f, lever_arm_m %.4f %.4f %.4f, boresight_deg %.4f %.4f %.4f, gnss_bias_m %.3f %.3f %.3f\n",
              t.delay_s, t.lever_arm_in_c.x(), t.lever_arm_in_c.y(), t.lever_arm_in_c.z(),
              t.boresight_delta.x() / kDegToRad, t.boresight_delta.y() / kDegToRad, t.boresight_delta.z() / kDegToRad,
              o.gnss_bias_m.x(), o.gnss_bias_m.y(), o.gnss_bias_m.z());
  if (dem) {
    const Eigen::Vector2d e0 = iso::simulation::terrain_grid_origin(o);
    double zmin = 1e300, zmax = -1e300;
    for (const auto& q : sim->truth.points) zmin = std::min(zmin, q.x_in_m.z()), zmax = std::max(zmax, q.x_in_m.z());
    std::printf("  terrain: DEM %s, block centre at grid E %.3f N %.3f (height %.3f m), ground heights %.2f .. %.2f m\n",
                dem->c_str(), e0.x(), e0.y(), *o.terrain_grid->height_at(e0.x(), e0.y()), zmin, zmax);
  }
  return 0;
}
