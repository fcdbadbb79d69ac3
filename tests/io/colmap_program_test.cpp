// COLMAP itself (Debian's colmap 3.8, a program nobody here wrote) reads iso's models: text and
// binary written by iso are converted by `colmap model_converter` and summarised by `colmap
// model_analyzer` (exit 0), and what COLMAP writes back (binary and text) reads in iso as the same
// model (exact; quaternions to 1e-15, COLMAP renormalises them). Skipped (code 77, "SKIPPED: ...")
// when CMake found no colmap executable (ISO_COLMAP_EXECUTABLE).
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "iso/io/colmap.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/data.hpp"

#ifndef ISO_COLMAP_EXECUTABLE
#define ISO_COLMAP_EXECUTABLE ""
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_colmap_program_test {

using namespace iso::io;
namespace fs = std::filesystem;

namespace {
std::string require_colmap() {
  const std::string exe = ISO_COLMAP_EXECUTABLE;
  if (exe.empty() || !fs::exists(exe)) {
    std::printf("SKIPPED: the colmap program was not found when CMake configured (apt-get install colmap; "
                "ISO_COLMAP_EXECUTABLE='%s')\n", exe.c_str());
    std::fflush(stdout);
    std::_Exit(iso::test::kSkipReturnCode);
  }
  return exe;
}

// Runs colmap with `args` (CLI only, no display, no GPU); returns the exit code, log in *log.
int run_colmap(const std::string& args, const fs::path& log_file, std::string* log) {
  const std::string cmd = "QT_QPA_PLATFORM=offscreen '" + require_colmap() + "' " + args + " > '" + log_file.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log_file);
  std::stringstream ss;
  ss << in.rdbuf();
  *log = ss.str();
  return rc;
}

// A simulated block in COLMAP form, with cameras of the 11 models COLMAP 3.8 knows; the images
// are spread over them.
ColmapModel model_for_colmap() {
  auto o = iso::simulation::preset("cr1");
  REQUIRE(o.ok());
  o->io[3] = o->io[4] = o->io[5] = o->io[6] = o->io[7] = 0.0;
  auto sim = iso::simulation::simulate(*o);
  REQUIRE(sim.ok());
  iso::method::ImageBlock b = sim->block;
  for (std::size_t p = 0; p < b.points.size(); ++p) {
    b.points[p].x_in_m = sim->truth.points[p].x_in_m;
    b.points[p].has_estimate = true;
  }
  auto m = to_colmap(b, {0.00478, 0.5});
  REQUIRE(m.ok());
  const ColmapCamera base = m->cameras.at(0);
  for (int id = 0; id < 11; ++id) {
    const ColmapModelInfo& info = colmap_camera_models()[static_cast<std::size_t>(id)];
    ColmapCamera c = base;
    c.id = 100 + id;
    c.model = std::string(info.name);
    c.params.assign(static_cast<std::size_t>(info.num_params), 0.0);
    const int nf = (c.model.rfind("SIMPLE", 0) == 0 || c.model == "RADIAL" || c.model == "RADIAL_FISHEYE") ? 1 : 2;
    c.params[0] = base.params[0] * (1 + 1e-3 * id);
    if (nf == 2) c.params[1] = base.params[1] * (1 - 1e-3 * id);
    c.params[static_cast<std::size_t>(nf)] = base.params[2] + 0.1 * id;
    c.params[static_cast<std::size_t>(nf + 1)] = base.params[3] - 0.1 * id;
    for (std::size_t k = static_cast<std::size_t>(nf + 2); k < c.params.size(); ++k)
      c.params[k] = (k % 2 ? 1 : -1) * 1e-3 * static_cast<double>(k) + 1.0 / 3.0 * 1e-4;
    if (c.model == "FOV") c.params[4] = 0.9;
    m->cameras.push_back(c);
  }
  for (std::size_t i = 0; i < m->images.size(); ++i)
    if (i % 2) m->images[i].camera_id = 100 + static_cast<long long>(i % 11);
  for (auto& p : m->points) {
    p.rgb = {static_cast<int>(p.id % 256), 7, 200};
    p.error = 0.25 + 1e-3 * static_cast<double>(p.id % 17);
  }
  REQUIRE(check_colmap_model(*m, "images", "points3D").ok());
  return *m;
}

// The same model up to the order of records (COLMAP writes its hash maps' order).
void check_same(const ColmapModel& a, const ColmapModel& b) {
  REQUIRE(a.cameras.size() == b.cameras.size());
  REQUIRE(a.images.size() == b.images.size());
  REQUIRE(a.points.size() == b.points.size());
  std::map<long long, const ColmapCamera*> cb;
  for (const auto& c : b.cameras) cb[c.id] = &c;
  for (const auto& c : a.cameras) {
    REQUIRE(cb.count(c.id) == 1);
    const ColmapCamera& o = *cb[c.id];
    CHECK(o.model == c.model);
    CHECK(o.width == c.width);
    CHECK(o.height == c.height);
    CHECK(o.params == c.params);
  }
  std::map<long long, const ColmapImage*> ib;
  for (const auto& im : b.images) ib[im.id] = &im;
  double dq = 0;
  std::size_t bad_points2d = 0;
  for (const auto& im : a.images) {
    REQUIRE(ib.count(im.id) == 1);
    const ColmapImage& o = *ib[im.id];
    dq = std::max(dq, (o.qvec - im.qvec).cwiseAbs().maxCoeff());
    CHECK(o.tvec == im.tvec);
    CHECK(o.camera_id == im.camera_id);
    CHECK(o.name == im.name);
    REQUIRE(o.points2d.size() == im.points2d.size());
    for (std::size_t k = 0; k < im.points2d.size(); ++k)
      if (o.points2d[k].x != im.points2d[k].x || o.points2d[k].y != im.points2d[k].y ||
          o.points2d[k].point3d_id != im.points2d[k].point3d_id)
        ++bad_points2d;
  }
  CHECK(dq <= 1e-15);  // COLMAP renormalises the quaternions (last bit)
  CHECK(bad_points2d == 0);
  std::map<long long, const ColmapPoint3D*> pb;
  for (const auto& p : b.points) pb[p.id] = &p;
  std::size_t bad_points = 0;
  for (const auto& p : a.points) {
    REQUIRE(pb.count(p.id) == 1);
    const ColmapPoint3D& o = *pb[p.id];
    std::map<std::pair<long long, long long>, int> ta, tb;  // COLMAP keeps tracks as sets of elements
    for (const auto& e : p.track) ++ta[{e.image_id, e.point2d_idx}];
    for (const auto& e : o.track) ++tb[{e.image_id, e.point2d_idx}];
    if (o.xyz != p.xyz || o.rgb != p.rgb || o.error != p.error || ta != tb) ++bad_points;
  }
  CHECK(bad_points == 0);
}
}  // namespace

TEST_CASE("colmap 3.8 reads iso's text and binary models, and iso reads what colmap writes: identical") {
  require_colmap();
  const fs::path root = fs::temp_directory_path() / "iso_colmap_program_test";
  fs::remove_all(root);
  for (const char* d : {"iso_txt", "iso_bin", "colmap_bin_from_txt", "colmap_txt_from_txt", "colmap_txt_from_bin"})
    fs::create_directories(root / d);
  const ColmapModel m = model_for_colmap();
  REQUIRE(write_colmap_model((root / "iso_txt").string(), m).ok());
  REQUIRE(write_colmap_model((root / "iso_bin").string(), m, ColmapFormat::kBinary).ok());
  std::string log;
  auto convert = [&](const char* in, const char* out, const char* type) {
    const std::string args = "model_converter --input_path '" + (root / in).string() + "' --output_path '" +
                             (root / out).string() + "' --output_type " + type;
    const int rc = run_colmap(args, root / "log.txt", &log);
    CHECK_MESSAGE(rc == 0, "colmap ", args, ":\n", log);
  };
  convert("iso_txt", "colmap_bin_from_txt", "BIN");
  convert("iso_txt", "colmap_txt_from_txt", "TXT");
  convert("iso_bin", "colmap_txt_from_bin", "TXT");
  for (const char* d : {"iso_txt", "iso_bin"}) {
    const int rc = run_colmap("model_analyzer --path '" + (root / d).string() + "'", root / "log.txt", &log);
    CHECK_MESSAGE(rc == 0, "colmap model_analyzer ", d, ":\n", log);
    CHECK(log.find("Cameras: " + std::to_string(m.cameras.size())) != std::string::npos);
    CHECK(log.find("Points: " + std::to_string(m.points.size())) != std::string::npos);
  }
  // What colmap wrote, read by iso: binary (as COLMAP writes it) and text.
  for (const char* d : {"colmap_bin_from_txt", "colmap_txt_from_txt", "colmap_txt_from_bin"}) {
    const std::string folder = d;
    CAPTURE(folder);
    auto back = read_colmap_model((root / d).string());
    REQUIRE_MESSAGE(back.ok(), back.status().message());
    check_same(m, *back);
  }
  CHECK(fs::exists(root / "colmap_bin_from_txt" / "images.bin"));
  fs::remove_all(root);
}
}  // namespace iso_tests_io_colmap_program_test
