// COLMAP binary model: the byte layout against hand-written bytes, round trips of every camera
// model, one test per error class (file, byte offset, record, field in every message), truncation
// at every offset and random byte flips (never a crash: an error, or a valid model that writes back
// the same bytes), the text/binary detection of read_colmap_model, and the real models of
// ../shared/data (skipped without ISO_DATA_DIR).
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "iso/camera/registry.hpp"
#include "iso/io/colmap.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_colmap_binary_test {

using namespace iso::io;

namespace {
// A small model with one camera of every COLMAP model, 2D points with and without 3D points.
ColmapModel small_model() {
  ColmapModel m;
  long long id = 1;
  for (const auto& info : colmap_camera_models()) {
    ColmapCamera c;
    c.id = id++;
    c.model = std::string(info.name);
    c.width = 640 + c.id;
    c.height = 480;
    for (int k = 0; k < info.num_params; ++k) c.params.push_back(k < 4 ? 500.0 + k + 0.25 : 1e-3 * (k - 3) - 0.0031);
    m.cameras.push_back(c);
  }
  m.images.push_back({1, {0.5, 0.5, 0.5, 0.5}, {1, 2, 3}, 7, "a.jpg", {{1.5, 2.5, 1}, {3, 4, -1}, {10.25, 11.5, 2}}, 0});
  m.images.push_back({3, {1, 0, 0, 0}, {0.1, -0.2, 0.3}, 11, "dir/b.jpg", {{5, 6, 1}}, 0});
  ColmapPoint3D p;
  p.id = 1;
  p.xyz = {1, 2, 3};
  p.rgb = {255, 0, 17};
  p.error = 0.5;
  p.track = {{1, 0}, {3, 0}};
  m.points.push_back(p);
  p.id = 2;
  p.xyz = {-1.5, 0.25, 7};
  p.error = -1;  // not computed
  p.track = {{1, 2}};
  m.points.push_back(p);
  return m;
}
std::string msg_of(const ColmapBinary& b) { return parse_colmap_binary(b).status().message(); }
void put_u64(std::string* s, std::size_t at, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) (*s)[at + static_cast<std::size_t>(k)] = static_cast<char>((v >> (8 * k)) & 0xFF);
}
void put_f64(std::string* s, std::size_t at, double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  put_u64(s, at, u);
}
bool same(const ColmapModel& a, const ColmapModel& b) {
  return to_colmap_text(a).cameras == to_colmap_text(b).cameras && to_colmap_text(a).images == to_colmap_text(b).images &&
         to_colmap_text(a).points3d == to_colmap_text(b).points3d;
}
}  // namespace

TEST_CASE("COLMAP binary: byte layout of the three files") {
  ColmapModel m;
  m.cameras.push_back({2, "SIMPLE_RADIAL", 640, 480, {500, 320, 240, -0.1}, 0});
  m.images.push_back({5, {1, 0, 0, 0}, {0, 0, 0}, 2, "x.jpg", {{1.5, 2.5, -1}}, 0});
  ColmapPoint3D p;
  p.id = 9;
  p.rgb = {1, 2, 3};
  p.track = {};
  m.points.push_back(p);
  m.images[0].points2d[0].point3d_id = -1;
  auto b = to_colmap_binary(m);
  REQUIRE(b.ok());
  auto le = [](std::uint64_t v, int n) {
    std::string s;
    for (int k = 0; k < n; ++k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
    return s;
  };
  auto f64 = [&](double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    return le(u, 8);
  };
  // cameras.bin: u64 count, u32 id, i32 model id (SIMPLE_RADIAL = 2), u64 width, u64 height, 4 doubles.
  CHECK(b->cameras == le(1, 8) + le(2, 4) + le(2, 4) + le(640, 8) + le(480, 8) + f64(500) + f64(320) + f64(240) + f64(-0.1));
  // images.bin: u64 count, u32 id, 7 doubles, u32 camera id, name + NUL, u64 n, (x, y, u64 id = 2^64-1).
  CHECK(b->images == le(1, 8) + le(5, 4) + f64(1) + f64(0) + f64(0) + f64(0) + f64(0) + f64(0) + f64(0) + le(2, 4) +
                         std::string("x.jpg") + std::string(1, '\0') + le(1, 8) + f64(1.5) + f64(2.5) + le(~0ULL, 8));
  // points3D.bin: u64 count, u64 id, 3 doubles, 3 bytes, double error, u64 track length.
  CHECK(b->points3d == le(1, 8) + le(9, 8) + f64(0) + f64(0) + f64(0) + "\x01\x02\x03" + f64(0) + le(0, 8));
  CHECK(b->cameras.size() == 8 + 24 + 32);
}

TEST_CASE("COLMAP binary: round trip of every camera model, bitwise, and through the text") {
  const ColmapModel m = small_model();
  REQUIRE(check_colmap_model(m, "images", "points3D").ok());
  auto b = to_colmap_binary(m);
  REQUIRE(b.ok());
  auto back = parse_colmap_binary(*b);
  REQUIRE_MESSAGE(back.ok(), back.status().message());
  CHECK(same(*back, m));
  REQUIRE(back->cameras.size() == 17);
  CHECK(back->cameras[10].model == "THIN_PRISM_FISHEYE");
  CHECK(back->images[0].points2d[1].point3d_id == -1);
  CHECK(back->points[1].error == -1.0);
  auto again = to_colmap_binary(*back);
  REQUIRE(again.ok());
  CHECK(again->images == b->images);
  CHECK(again->points3d == b->points3d);
  // Text -> binary -> text.
  const ColmapText t = to_colmap_text(m);
  auto c = parse_colmap_cameras(t.cameras, "cameras.txt");
  REQUIRE(c.ok());
  CHECK(to_colmap_binary({*c, m.images, m.points})->cameras == b->cameras);
}

TEST_CASE("COLMAP binary: errors name the file, the byte offset, the record and the field") {
  const ColmapModel m = small_model();
  const ColmapBinary good = *to_colmap_binary(m);
  {  // a count far beyond the file: no allocation, an error at byte 0
    ColmapBinary b = good;
    put_u64(&b.cameras, 0, 1ULL << 60);
    const std::string e = msg_of(b);
    CHECK(e.find("cameras.bin: byte 0: field 'NUM_CAMERAS': count exceeds the") != std::string::npos);
    CHECK(e.find("1152921504606846976") != std::string::npos);
  }
  {  // unknown model id in the second camera record (offset 8 + 24 + 3*8)
    ColmapBinary b = good;
    b.cameras[8 + 24 + 24 + 4] = 99;
    CHECK(msg_of(b).find("cameras.bin: byte 60: camera record 1 (CAMERA_ID 2): field 'MODEL_ID': unknown COLMAP camera model id") !=
          std::string::npos);
  }
  {  // non-finite parameter
    ColmapBinary b = good;
    put_f64(&b.cameras, 8 + 24, std::nan(""));
    CHECK(msg_of(b).find("cameras.bin: byte 32: camera record 0 (CAMERA_ID 1): field 'PARAMS[0]': expected a finite number") !=
          std::string::npos);
  }
  {  // duplicate camera id
    ColmapBinary b = good;
    b.cameras[8 + 24 + 24] = 1;
    CHECK(msg_of(b).find("camera record 1 (CAMERA_ID 1): field 'CAMERA_ID': duplicate camera id (first in record 0)") !=
          std::string::npos);
  }
  {  // truncated inside a record
    ColmapBinary b = good;
    b.images.resize(b.images.size() - 5);
    CHECK(msg_of(b).find("images.bin: byte ") != std::string::npos);
    CHECK(msg_of(b).find("image record 1 (IMAGE_ID 3): field 'NUM_POINTS2D': count exceeds the 19 bytes left") !=
          std::string::npos);
    b = good;
    b.cameras.resize(b.cameras.size() - 3);  // the last camera, EUCM (16), has 6 parameters
    CHECK(msg_of(b).find("camera record 16 (CAMERA_ID 17): field 'PARAMS[5]': file truncated: 8 bytes needed, 5 left") !=
          std::string::npos);
  }
  {  // number of 2D points beyond the file
    ColmapBinary b = good;
    const std::size_t at = 8 + 4 + 56 + 4 + 6;  // after "a.jpg\0"
    put_u64(&b.images, at, 1000000);
    CHECK(msg_of(b).find("images.bin: byte 78: image record 0 (IMAGE_ID 1): field 'NUM_POINTS2D': count exceeds") !=
          std::string::npos);
  }
  {  // a name without its terminating 0 byte
    ColmapBinary b;
    b.cameras = good.cameras;
    b.images = std::string("\x01\0\0\0\0\0\0\0", 8) + std::string("\x01\0\0\0", 4) + std::string(56, '\0') +
               std::string("\x01\0\0\0", 4) + std::string(30, 'n');
    b.images[12 + 7] = '\x3f';  // QW = 1.0 (little-endian 0x3ff0000000000000)
    b.images[12 + 6] = '\xf0';
    const std::string e = parse_colmap_images_binary(b.images, "images.bin").status().message();
    CHECK(e.find("field 'NAME': file truncated: no terminating 0 byte") != std::string::npos);
  }
  {  // trailing bytes
    ColmapBinary b = good;
    b.points3d += "xx";
    CHECK(msg_of(b).find("points3D.bin: byte " + std::to_string(good.points3d.size()) + ": 2 bytes after the last record") !=
          std::string::npos);
  }
  {  // a track pointing at a missing image, and a 2D point at a missing 3D point
    ColmapModel bad = m;
    bad.points[0].track[1].image_id = 42;
    CHECK(msg_of(*to_colmap_binary(bad)).find("points3D.bin: point record 0: field 'TRACK[1].IMAGE_ID': no such image") !=
          std::string::npos);
    bad = m;
    bad.images[1].points2d[0].point3d_id = 77;
    bad.points[0].track.pop_back();
    CHECK(msg_of(*to_colmap_binary(bad)).find("images.bin: image record 1: field 'POINTS2D[0].POINT3D_ID': no such point") !=
          std::string::npos);
    bad = m;
    bad.images[0].camera_id = 99;
    CHECK(msg_of(*to_colmap_binary(bad)).find("images.bin: image record 0: field 'CAMERA_ID': no such camera") != std::string::npos);
  }
  {  // non-unit quaternion, point id 0, negative error other than -1
    ColmapBinary b = good;
    put_f64(&b.images, 12, 2.0);
    CHECK(msg_of(b).find("images.bin: byte 12: image record 0 (IMAGE_ID 1): field 'QW QX QY QZ': quaternion norm is not 1") !=
          std::string::npos);
    b = good;
    put_u64(&b.points3d, 8, 0);
    CHECK(msg_of(b).find("points3D.bin: byte 8: point record 0: field 'POINT3D_ID': expected an id in [1, ") != std::string::npos);
    b = good;
    put_f64(&b.points3d, 8 + 8 + 24 + 3, -0.5);
    CHECK(msg_of(b).find("field 'ERROR': expected a number >= 0, or -1 (not computed) (value '-0.5')") != std::string::npos);
  }
  // What the format cannot hold is refused on writing.
  ColmapModel w = m;
  w.cameras[0].params.pop_back();
  CHECK(to_colmap_binary(w).status().code() == iso::core::StatusCode::kInvalidArgument);
  w = m;
  w.cameras[0].model = "FISHY";
  CHECK(to_colmap_binary(w).status().message().find("unknown COLMAP model 'FISHY'") != std::string::npos);
}

TEST_CASE("COLMAP binary fuzz: truncation at every offset and random byte flips never crash") {
  const ColmapModel m = small_model();
  const ColmapBinary good = *to_colmap_binary(m);
  int errors = 0;
  for (int file = 0; file < 3; ++file) {
    std::string ColmapBinary::*member = file == 0 ? &ColmapBinary::cameras : file == 1 ? &ColmapBinary::images : &ColmapBinary::points3d;
    const std::string& full = good.*member;
    for (std::size_t n = 0; n < full.size(); ++n) {
      ColmapBinary b = good;
      (b.*member).resize(n);
      auto r = parse_colmap_binary(b);
      CHECK_FALSE(r.ok());  // a strict prefix always misses a record
      if (!r.ok()) ++errors;
    }
  }
  CHECK(errors == static_cast<int>(good.cameras.size() + good.images.size() + good.points3d.size()));
  std::mt19937 rng(2024);
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    ColmapBinary b = good;
    std::string& f = trial % 3 == 0 ? b.cameras : trial % 3 == 1 ? b.images : b.points3d;
    for (int e = 0; e < 1 + static_cast<int>(rng() % 3); ++e) {
      const std::size_t pos = rng() % f.size();
      if (rng() % 4 == 0) f[pos] = static_cast<char>(rng() & 0xFF);
      else f[pos] = static_cast<char>(f[pos] ^ (1 << (rng() % 8)));
    }
    auto r = parse_colmap_binary(b);
    if (!r.ok()) {
      ++invalid;
      const std::string s = r.status().message();
      CHECK_MESSAGE((s.rfind("cameras.bin", 0) == 0 || s.rfind("images.bin", 0) == 0 || s.rfind("points3D.bin", 0) == 0), s);
      continue;
    }
    ++valid;  // a valid model is consistent and writes back the same bytes
    CHECK(check_colmap_model(*r, "images.bin", "points3D.bin").ok());
    auto again = to_colmap_binary(*r);
    REQUIRE(again.ok());
    CHECK(again->cameras == b.cameras);
    CHECK(again->images == b.images);
    CHECK(again->points3d == b.points3d);
  }
  CHECK(invalid > 1000);
  CHECK(valid > 100);  // flips of coordinates and colours keep a model valid
}

TEST_CASE("COLMAP folder: binary preferred when both sets exist, explicit format, incomplete folder") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "iso_colmap_detect_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ColmapModel text_model = small_model(), bin_model = small_model();
  bin_model.points[0].xyz.x() = 42.0;
  REQUIRE(write_colmap_model(dir.string(), text_model).ok());
  auto only_text = read_colmap_model(dir.string());
  REQUIRE(only_text.ok());
  CHECK(same(*only_text, text_model));
  REQUIRE(write_colmap_model(dir.string(), bin_model, ColmapFormat::kBinary).ok());
  auto a = read_colmap_model(dir.string());
  REQUIRE(a.ok());
  CHECK(a->points[0].xyz.x() == 42.0);
  auto t = read_colmap_model(dir.string(), ColmapFormat::kText);
  REQUIRE(t.ok());
  CHECK(t->points[0].xyz.x() == 1.0);
  fs::remove(dir / "points3D.bin");
  auto fallback = read_colmap_model(dir.string());  // incomplete binary set: the text one
  REQUIRE(fallback.ok());
  CHECK(fallback->points[0].xyz.x() == 1.0);
  fs::remove(dir / "points3D.txt");
  auto none = read_colmap_model(dir.string());
  CHECK(none.status().code() == iso::core::StatusCode::kIoError);
  CHECK(none.status().message().find("found: cameras.bin, images.bin, cameras.txt, images.txt") != std::string::npos);
  CHECK(read_colmap_model(dir.string(), ColmapFormat::kBinary).status().message().find("points3D.bin") != std::string::npos);
  // Text cannot hold names with white space; binary can.
  ColmapModel spaced = small_model();
  spaced.images[0].name = "a b.jpg";
  CHECK(write_colmap_model(dir.string(), spaced).code() == iso::core::StatusCode::kInvalidArgument);
  REQUIRE(write_colmap_model(dir.string(), spaced, ColmapFormat::kBinary).ok());
  fs::remove_all(dir);
}

namespace {
// Mean reprojection error of each point over its track, recomputed with iso's camera of the
// COLMAP camera (registry), against the ERROR that COLMAP stored: checks the model mapping and
// the pixel convention on a real reconstruction.
void check_real_model(const std::string& bin_dir, const std::string& txt_dir, std::size_t n_images, std::size_t n_points,
                      std::size_t n_obs) {
  auto b = read_colmap_model(bin_dir);
  REQUIRE_MESSAGE(b.ok(), b.status().message());
  auto t = read_colmap_model(txt_dir);
  REQUIRE_MESSAGE(t.ok(), t.status().message());
  CHECK(b->images.size() == n_images);
  CHECK(b->points.size() == n_points);
  std::size_t obs = 0;
  for (const auto& p : b->points) obs += p.track.size();
  CHECK(obs == n_obs);
  // The binary files write back byte for byte.
  auto bytes = to_colmap_binary(*b);
  REQUIRE(bytes.ok());
  CHECK(bytes->cameras == *iso::core::read_file(bin_dir + "/cameras.bin"));
  CHECK(bytes->images == *iso::core::read_file(bin_dir + "/images.bin"));
  CHECK(bytes->points3d == *iso::core::read_file(bin_dir + "/points3D.bin"));
  // The converter's text holds the same model (17 digits; quaternions renormalised by COLMAP).
  std::map<long long, const ColmapImage*> ti;
  for (const auto& im : t->images) ti[im.id] = &im;
  REQUIRE(t->images.size() == b->images.size());
  double dq = 0;
  for (const auto& im : b->images) {
    const ColmapImage& o = *ti.at(im.id);
    dq = std::max(dq, (o.qvec - im.qvec).cwiseAbs().maxCoeff());
    CHECK(o.tvec == im.tvec);
    CHECK(o.name == im.name);
    REQUIRE(o.points2d.size() == im.points2d.size());
    for (std::size_t k = 0; k < im.points2d.size(); ++k) {
      CHECK(o.points2d[k].x == im.points2d[k].x);
      CHECK(o.points2d[k].point3d_id == im.points2d[k].point3d_id);
    }
  }
  CHECK(dq < 1e-15);
  std::map<long long, const ColmapCamera*> cams;
  for (const auto& c : b->cameras) cams[c.id] = &c;
  std::map<long long, const ColmapImage*> ims;
  for (const auto& im : b->images) ims[im.id] = &im;
  double worst = 0, mean_iso = 0, mean_colmap = 0;
  for (const auto& p : b->points) {
    double sum = 0;
    for (const auto& e : p.track) {
      const ColmapImage& im = *ims.at(e.image_id);
      auto iso_cam = to_iso_registry_camera(*cams.at(im.camera_id));
      REQUIRE(iso_cam.ok());
      auto model = iso::camera::find_model(iso_cam->model);
      REQUIRE(model.ok());
      const Eigen::Vector3d xc = im.cam_from_world_rotation() * p.xyz + im.tvec;
      double px[2];
      REQUIRE((*model)->project(iso_cam->params.data(), nullptr, xc.data(), px).ok());
      const ColmapPoint2D& q = im.points2d[static_cast<std::size_t>(e.point2d_idx)];
      sum += std::hypot(px[0] - q.x, px[1] - q.y);
    }
    const double err = sum / static_cast<double>(p.track.size());
    worst = std::max(worst, std::abs(err - p.error));
    mean_iso += err;
    mean_colmap += p.error;
  }
  MESSAGE(bin_dir, ": mean reprojection error ", mean_colmap / n_points, " px (COLMAP), ", mean_iso / n_points,
          " px (iso), largest difference per point ", worst, " px");
  CHECK(worst < 1e-6);
}
}  // namespace

TEST_CASE("COLMAP real models (shared data): opensfm_berlin, SIMPLE_RADIAL, 3 images") {
  const std::string d = ISO_REQUIRE_DATA("opensfm_berlin/colmap/sparse_bin/cameras.bin");
  const std::string root = std::filesystem::path(d).parent_path().parent_path().string();
  check_real_model(root + "/sparse_bin", root + "/sparse_txt", 3, 997, 2764);
}

TEST_CASE("COLMAP real models (shared data): sensefly_ebee_snowpeak model a and b, OPENCV") {
  const std::string d = ISO_REQUIRE_DATA("sensefly_ebee_snowpeak/colmap/model_a_bin/cameras.bin");
  const std::string root = std::filesystem::path(d).parent_path().parent_path().string();
  check_real_model(root + "/model_a_bin", root + "/model_a_txt", 4, 3605, 9249);
  check_real_model(root + "/model_b_bin", root + "/model_b_txt", 3, 2511, 5675);
}
}  // namespace iso_tests_io_colmap_binary_test
