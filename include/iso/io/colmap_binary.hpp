#pragma once
/// \file
/// COLMAP binary model (`cameras.bin`, `images.bin`, `points3D.bin`, as COLMAP's
/// `Reconstruction::WriteBinary` writes them, 3.8 and later): parsers of the files' bytes and the
/// writer of their bytes. The folder-level functions (format detection) are in `io/colmap.hpp`.
///
/// **Layout.** Little-endian, no padding, doubles in IEEE 754 binary64:
///   cameras.bin  : u64 count, then per camera: u32 CAMERA_ID, i32 MODEL_ID, u64 WIDTH, u64 HEIGHT,
///                  f64 PARAMS[n(MODEL_ID)] (the count follows from the model, io/colmap_model.hpp)
///   images.bin   : u64 count, then per image: u32 IMAGE_ID, f64 QW QX QY QZ, f64 TX TY TZ,
///                  u32 CAMERA_ID, NAME (bytes up to a terminating 0 byte), u64 NUM_POINTS2D, then
///                  per 2D point: f64 X, f64 Y, u64 POINT3D_ID (2^64 - 1 = none; -1 in memory)
///   points3D.bin : u64 count, then per point: u64 POINT3D_ID, f64 X Y Z, u8 R G B, f64 ERROR,
///                  u64 TRACK_LENGTH, then per element: u32 IMAGE_ID, u32 POINT2D_IDX
/// (COLMAP 3.12+ also writes rigs.bin and frames.bin; they are not read: every image is its own rig.)
///
/// **Checks.** The same rules as the text reader (io/colmap.hpp): ids 1..2^31-1 (3D points
/// 1..2^33-4), known model ids, width and height 1..10^6, finite numbers, unit quaternions (1e-6),
/// error >= 0 or -1 (not computed), no duplicate ids, and nothing after the last record. A count is
/// checked against the bytes left before anything is allocated from it. Every error names the file,
/// the byte offset, the record and the field: `images.bin: byte 232: image record 1 (IMAGE_ID 3):
/// field 'NUM_POINTS2D': count exceeds the 19 bytes left (24 bytes each at least) (value '1')`.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/colmap_model.hpp"

namespace iso::io {

/// The three binary files' bytes.
struct ColmapBinary {
  std::string cameras, images, points3d;
};

namespace colmap_detail {

/// Bounds-checked little-endian reader over a file's bytes.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, const std::string& source) : b_(bytes), source_(source) {}
  std::size_t offset() const { return pos_; }
  std::size_t left() const { return b_.size() - pos_; }
  /// Context of the record being read ("image record 3 (IMAGE_ID 7)"), part of every message.
  void set_record(std::string r) { record_ = std::move(r); }

  core::Status error(std::size_t at, const std::string& field, const std::string& value, const std::string& what) const {
    std::string src = source_ + ": byte " + core::to_text(at);
    if (!record_.empty()) src += ": " + record_;
    return core::input_error(src, 0, 0, field, value, what).to_status();
  }
  core::Status truncated(const std::string& field, std::size_t need) const {
    return error(pos_, field, "",
                 "file truncated: " + core::to_text(need) + " bytes needed, " + core::to_text(left()) + " left");
  }

  core::Status u64(const std::string& field, std::uint64_t* v) { return uint(field, 8, v); }
  core::Status u32(const std::string& field, std::uint64_t* v) { return uint(field, 4, v); }
  core::Status u8(const std::string& field, std::uint64_t* v) { return uint(field, 1, v); }
  core::Status i32(const std::string& field, long long* v) {
    std::uint64_t u = 0;
    if (auto s = uint(field, 4, &u); !s.ok()) return s;
    *v = u >= 0x80000000ULL ? static_cast<long long>(u) - 0x100000000LL : static_cast<long long>(u);
    return {};
  }
  /// A finite double.
  core::Status f64(const std::string& field, double* v) {
    const std::size_t at = pos_;
    std::uint64_t u = 0;
    if (auto s = uint(field, 8, &u); !s.ok()) return s;
    std::memcpy(v, &u, sizeof u);
    if (!std::isfinite(*v)) return error(at, field, core::format_double(*v), "expected a finite number");
    return {};
  }
  /// A 0-terminated string (the terminator is consumed, not returned).
  core::Status c_string(const std::string& field, std::string* v) {
    const std::size_t end = b_.find('\0', pos_);
    if (end == std::string_view::npos)
      return error(pos_, field, "", "file truncated: no terminating 0 byte in the " + core::to_text(left()) + " bytes left");
    *v = std::string(b_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return {};
  }
  /// Checks that `count` records of at least `min_bytes` each fit in the bytes left.
  core::Status count_fits(std::size_t at, const std::string& field, std::uint64_t count, std::size_t min_bytes) const {
    if (count > left() / min_bytes)
      return error(at, field, core::to_text(count),
                   "count exceeds the " + core::to_text(left()) + " bytes left (" + core::to_text(min_bytes) +
                       " bytes each at least)");
    return {};
  }
  core::Status at_end() const {
    if (left() != 0)
      return core::input_error(source_ + ": byte " + core::to_text(pos_), 0, 0, "", "",
                               core::to_text(left()) + " bytes after the last record")
          .to_status();
    return {};
  }

 private:
  core::Status uint(const std::string& field, std::size_t n, std::uint64_t* v) {
    if (left() < n) return truncated(field, n);
    std::uint64_t u = 0;
    for (std::size_t k = 0; k < n; ++k) u |= static_cast<std::uint64_t>(static_cast<unsigned char>(b_[pos_ + k])) << (8 * k);
    pos_ += n;
    *v = u;
    return {};
  }
  std::string_view b_;
  std::string source_;
  std::string record_;
  std::size_t pos_ = 0;
};

/// Little-endian writer.
struct ByteWriter {
  std::string out;
  void uint(std::uint64_t v, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFFu));
  }
  void f64(double v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    uint(u, 8);
  }
};

/// An id read as unsigned, checked against [1, max].
template <class Lazy = void>
core::Status id_in_range(const ByteReader& r, std::size_t at, const std::string& field, std::uint64_t v, long long max,
                         long long* out) {
  if (v < 1 || v > static_cast<std::uint64_t>(max))
    return r.error(at, field, core::to_text(v), "expected an id in [1, " + core::to_text(max) + "]");
  *out = static_cast<long long>(v);
  return {};
}

constexpr std::uint64_t kNoPoint3D = ~std::uint64_t{0};

}  // namespace colmap_detail

/// Parses the bytes of cameras.bin (`source` names the file in messages).
template <class Lazy = void>
core::Result<std::vector<ColmapCamera>> parse_colmap_cameras_binary(std::string_view bytes, const std::string& source) {
  colmap_detail::ByteReader r(bytes, source);
  std::uint64_t n = 0;
  if (auto s = r.u64("NUM_CAMERAS", &n); !s.ok()) return s;
  if (auto s = r.count_fits(0, "NUM_CAMERAS", n, 24); !s.ok()) return s;
  std::vector<ColmapCamera> out;
  out.reserve(static_cast<std::size_t>(n));
  std::map<long long, std::size_t> seen;
  for (std::size_t i = 0; i < n; ++i) {
    r.set_record("camera record " + core::to_text(i));
    ColmapCamera c;
    std::size_t at = r.offset();
    std::uint64_t u = 0;
    if (auto s = r.u32("CAMERA_ID", &u); !s.ok()) return s;
    if (auto s = colmap_detail::id_in_range(r, at, "CAMERA_ID", u, colmap_detail::kMaxId, &c.id); !s.ok()) return s;
    r.set_record("camera record " + core::to_text(i) + " (CAMERA_ID " + core::to_text(c.id) + ")");
    if (auto it = seen.find(c.id); it != seen.end())
      return r.error(at, "CAMERA_ID", core::to_text(c.id), "duplicate camera id (first in record " + core::to_text(it->second) + ")");
    seen[c.id] = i;
    at = r.offset();
    long long model_id = 0;
    if (auto s = r.i32("MODEL_ID", &model_id); !s.ok()) return s;
    const ColmapModelInfo* info = find_colmap_model(model_id);
    if (info == nullptr)
      return r.error(at, "MODEL_ID", core::to_text(model_id),
                     "unknown COLMAP camera model id (known: 0.." + core::to_text(colmap_camera_models().size() - 1) + ")");
    c.model = std::string(info->name);
    at = r.offset();
    if (auto s = r.u64("WIDTH", &u); !s.ok()) return s;
    if (u < 1 || u > 1000000) return r.error(at, "WIDTH", core::to_text(u), "expected an integer in [1, 1000000]");
    c.width = static_cast<long long>(u);
    at = r.offset();
    if (auto s = r.u64("HEIGHT", &u); !s.ok()) return s;
    if (u < 1 || u > 1000000) return r.error(at, "HEIGHT", core::to_text(u), "expected an integer in [1, 1000000]");
    c.height = static_cast<long long>(u);
    c.params.resize(static_cast<std::size_t>(info->num_params));
    for (int k = 0; k < info->num_params; ++k)
      if (auto s = r.f64("PARAMS[" + core::to_text(k) + "]", &c.params[static_cast<std::size_t>(k)]); !s.ok()) return s;
    out.push_back(std::move(c));
  }
  r.set_record("");
  if (auto s = r.at_end(); !s.ok()) return s;
  return out;
}

/// Parses the bytes of images.bin.
template <class Lazy = void>
core::Result<std::vector<ColmapImage>> parse_colmap_images_binary(std::string_view bytes, const std::string& source) {
  colmap_detail::ByteReader r(bytes, source);
  std::uint64_t n = 0;
  if (auto s = r.u64("NUM_IMAGES", &n); !s.ok()) return s;
  if (auto s = r.count_fits(0, "NUM_IMAGES", n, 4 + 7 * 8 + 4 + 1 + 8); !s.ok()) return s;
  std::vector<ColmapImage> out;
  out.reserve(static_cast<std::size_t>(n));
  std::map<long long, std::size_t> seen;
  static constexpr const char* kNames[7] = {"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
  for (std::size_t i = 0; i < n; ++i) {
    r.set_record("image record " + core::to_text(i));
    ColmapImage im;
    std::size_t at = r.offset();
    std::uint64_t u = 0;
    if (auto s = r.u32("IMAGE_ID", &u); !s.ok()) return s;
    if (auto s = colmap_detail::id_in_range(r, at, "IMAGE_ID", u, colmap_detail::kMaxId, &im.id); !s.ok()) return s;
    r.set_record("image record " + core::to_text(i) + " (IMAGE_ID " + core::to_text(im.id) + ")");
    if (auto it = seen.find(im.id); it != seen.end())
      return r.error(at, "IMAGE_ID", core::to_text(im.id), "duplicate image id (first in record " + core::to_text(it->second) + ")");
    seen[im.id] = i;
    const std::size_t q_at = r.offset();
    double v[7];
    for (int k = 0; k < 7; ++k)
      if (auto s = r.f64(kNames[k], &v[k]); !s.ok()) return s;
    im.qvec = {v[0], v[1], v[2], v[3]};
    im.tvec = {v[4], v[5], v[6]};
    if (std::abs(im.qvec.norm() - 1.0) > 1e-6)
      return r.error(q_at, "QW QX QY QZ", core::format_double(im.qvec.norm()), "quaternion norm is not 1 (tolerance 1e-6)");
    at = r.offset();
    if (auto s = r.u32("CAMERA_ID", &u); !s.ok()) return s;
    if (auto s = colmap_detail::id_in_range(r, at, "CAMERA_ID", u, colmap_detail::kMaxId, &im.camera_id); !s.ok()) return s;
    at = r.offset();
    if (auto s = r.c_string("NAME", &im.name); !s.ok()) return s;
    if (im.name.empty()) return r.error(at, "NAME", "", "empty image name");
    at = r.offset();
    std::uint64_t np = 0;
    if (auto s = r.u64("NUM_POINTS2D", &np); !s.ok()) return s;
    if (auto s = r.count_fits(at, "NUM_POINTS2D", np, 24); !s.ok()) return s;
    im.points2d.resize(static_cast<std::size_t>(np));
    for (std::size_t k = 0; k < np; ++k) {
      ColmapPoint2D& p = im.points2d[k];
      const std::string f = "POINTS2D[" + core::to_text(k) + "]";
      if (auto s = r.f64(f + ".X", &p.x); !s.ok()) return s;
      if (auto s = r.f64(f + ".Y", &p.y); !s.ok()) return s;
      at = r.offset();
      if (auto s = r.u64(f + ".POINT3D_ID", &u); !s.ok()) return s;
      if (u == colmap_detail::kNoPoint3D) {
        p.point3d_id = -1;
      } else if (auto s = colmap_detail::id_in_range(r, at, f + ".POINT3D_ID", u, colmap_detail::kMaxPointId, &p.point3d_id);
                 !s.ok()) {
        return s;
      }
    }
    out.push_back(std::move(im));
  }
  r.set_record("");
  if (auto s = r.at_end(); !s.ok()) return s;
  return out;
}

/// Parses the bytes of points3D.bin.
template <class Lazy = void>
core::Result<std::vector<ColmapPoint3D>> parse_colmap_points3d_binary(std::string_view bytes, const std::string& source) {
  colmap_detail::ByteReader r(bytes, source);
  std::uint64_t n = 0;
  if (auto s = r.u64("NUM_POINTS3D", &n); !s.ok()) return s;
  if (auto s = r.count_fits(0, "NUM_POINTS3D", n, 8 + 3 * 8 + 3 + 8 + 8); !s.ok()) return s;
  std::vector<ColmapPoint3D> out;
  out.reserve(static_cast<std::size_t>(n));
  std::map<long long, std::size_t> seen;
  static constexpr const char* kXyz[3] = {"X", "Y", "Z"};
  static constexpr const char* kRgb[3] = {"R", "G", "B"};
  for (std::size_t i = 0; i < n; ++i) {
    r.set_record("point record " + core::to_text(i));
    ColmapPoint3D p;
    std::size_t at = r.offset();
    std::uint64_t u = 0;
    if (auto s = r.u64("POINT3D_ID", &u); !s.ok()) return s;
    if (auto s = colmap_detail::id_in_range(r, at, "POINT3D_ID", u, colmap_detail::kMaxPointId, &p.id); !s.ok()) return s;
    r.set_record("point record " + core::to_text(i) + " (POINT3D_ID " + core::to_text(p.id) + ")");
    if (auto it = seen.find(p.id); it != seen.end())
      return r.error(at, "POINT3D_ID", core::to_text(p.id), "duplicate point id (first in record " + core::to_text(it->second) + ")");
    seen[p.id] = i;
    for (int k = 0; k < 3; ++k)
      if (auto s = r.f64(kXyz[k], &p.xyz[k]); !s.ok()) return s;
    for (int k = 0; k < 3; ++k) {
      if (auto s = r.u8(kRgb[k], &u); !s.ok()) return s;
      p.rgb[static_cast<std::size_t>(k)] = static_cast<int>(u);
    }
    at = r.offset();
    if (auto s = r.f64("ERROR", &p.error); !s.ok()) return s;
    if (p.error < 0 && p.error != -1.0)
      return r.error(at, "ERROR", core::format_double(p.error), "expected a number >= 0, or -1 (not computed)");
    at = r.offset();
    std::uint64_t nt = 0;
    if (auto s = r.u64("TRACK_LENGTH", &nt); !s.ok()) return s;
    if (auto s = r.count_fits(at, "TRACK_LENGTH", nt, 8); !s.ok()) return s;
    p.track.resize(static_cast<std::size_t>(nt));
    for (std::size_t k = 0; k < nt; ++k) {
      const std::string f = "TRACK[" + core::to_text(k) + "]";
      at = r.offset();
      if (auto s = r.u32(f + ".IMAGE_ID", &u); !s.ok()) return s;
      if (auto s = colmap_detail::id_in_range(r, at, f + ".IMAGE_ID", u, colmap_detail::kMaxId, &p.track[k].image_id); !s.ok())
        return s;
      if (auto s = r.u32(f + ".POINT2D_IDX", &u); !s.ok()) return s;
      p.track[k].point2d_idx = static_cast<long long>(u);
    }
    out.push_back(std::move(p));
  }
  r.set_record("");
  if (auto s = r.at_end(); !s.ok()) return s;
  return out;
}

/// Parses the three files' bytes and checks their consistency (`check_colmap_model`); `sources`
/// names the files in messages.
template <class Lazy = void>
core::Result<ColmapModel> parse_colmap_binary(const ColmapBinary& b, const ColmapBinary& sources = {"cameras.bin", "images.bin",
                                                                                                    "points3D.bin"}) {
  auto c = parse_colmap_cameras_binary(b.cameras, sources.cameras);
  if (!c.ok()) return c.status();
  auto i = parse_colmap_images_binary(b.images, sources.images);
  if (!i.ok()) return i.status();
  auto p = parse_colmap_points3d_binary(b.points3d, sources.points3d);
  if (!p.ok()) return p.status();
  ColmapModel m{std::move(*c), std::move(*i), std::move(*p)};
  if (auto s = check_colmap_model(m, sources.images, sources.points3d); !s.ok()) return s;
  return m;
}

/// The three files' bytes. invalid_argument for what the format cannot hold: an unknown model, a
/// parameter count that does not match it, ids or sizes outside the fields' ranges, colours
/// outside 0..255, a name containing a 0 byte.
template <class Lazy = void>
core::Result<ColmapBinary> to_colmap_binary(const ColmapModel& m) {
  auto bad = [](const std::string& what) { return core::Status::invalid_argument("to_colmap_binary: " + what); };
  auto id_ok = [](long long v, long long max) { return v >= 1 && v <= max; };
  ColmapBinary out;
  colmap_detail::ByteWriter w;
  w.uint(m.cameras.size(), 8);
  for (const auto& c : m.cameras) {
    const ColmapModelInfo* info = find_colmap_model(std::string_view(c.model));
    if (info == nullptr) return bad("camera " + core::to_text(c.id) + ": unknown COLMAP model '" + c.model + "'");
    if (static_cast<int>(c.params.size()) != info->num_params)
      return bad("camera " + core::to_text(c.id) + ": model " + c.model + " has " + core::to_text(info->num_params) +
                 " parameters, found " + core::to_text(c.params.size()));
    if (!id_ok(c.id, colmap_detail::kMaxId)) return bad("camera id " + core::to_text(c.id) + " outside [1, 2^31-1]");
    if (c.width < 1 || c.height < 1) return bad("camera " + core::to_text(c.id) + ": image size must be >= 1 px");
    w.uint(static_cast<std::uint64_t>(c.id), 4);
    w.uint(static_cast<std::uint64_t>(info->id), 4);
    w.uint(static_cast<std::uint64_t>(c.width), 8);
    w.uint(static_cast<std::uint64_t>(c.height), 8);
    for (double v : c.params) w.f64(v);
  }
  out.cameras = std::move(w.out);
  w.out.clear();
  w.uint(m.images.size(), 8);
  for (const auto& im : m.images) {
    if (!id_ok(im.id, colmap_detail::kMaxId) || !id_ok(im.camera_id, colmap_detail::kMaxId))
      return bad("image " + core::to_text(im.id) + " (camera " + core::to_text(im.camera_id) + "): id outside [1, 2^31-1]");
    if (im.name.empty() || im.name.find('\0') != std::string::npos)
      return bad("image " + core::to_text(im.id) + ": the name is empty or contains a 0 byte");
    w.uint(static_cast<std::uint64_t>(im.id), 4);
    for (int k = 0; k < 4; ++k) w.f64(im.qvec[k]);
    for (int k = 0; k < 3; ++k) w.f64(im.tvec[k]);
    w.uint(static_cast<std::uint64_t>(im.camera_id), 4);
    w.out += im.name;
    w.out.push_back('\0');
    w.uint(im.points2d.size(), 8);
    for (const auto& p : im.points2d) {
      w.f64(p.x);
      w.f64(p.y);
      if (p.point3d_id < 0) w.uint(colmap_detail::kNoPoint3D, 8);
      else w.uint(static_cast<std::uint64_t>(p.point3d_id), 8);
    }
  }
  out.images = std::move(w.out);
  w.out.clear();
  w.uint(m.points.size(), 8);
  for (const auto& p : m.points) {
    if (!id_ok(p.id, colmap_detail::kMaxPointId)) return bad("point id " + core::to_text(p.id) + " outside [1, 2^33-4]");
    w.uint(static_cast<std::uint64_t>(p.id), 8);
    for (int k = 0; k < 3; ++k) w.f64(p.xyz[k]);
    for (int c : p.rgb) {
      if (c < 0 || c > 255) return bad("point " + core::to_text(p.id) + ": colour " + core::to_text(c) + " outside 0..255");
      w.uint(static_cast<std::uint64_t>(c), 1);
    }
    w.f64(p.error);
    w.uint(p.track.size(), 8);
    for (const auto& e : p.track) {
      if (!id_ok(e.image_id, colmap_detail::kMaxId) || e.point2d_idx < 0 || e.point2d_idx > 0xFFFFFFFFLL)
        return bad("point " + core::to_text(p.id) + ": track element (" + core::to_text(e.image_id) + ", " +
                   core::to_text(e.point2d_idx) + ") outside the u32 fields");
      w.uint(static_cast<std::uint64_t>(e.image_id), 4);
      w.uint(static_cast<std::uint64_t>(e.point2d_idx), 4);
    }
  }
  out.points3d = std::move(w.out);
  return out;
}

}  // namespace iso::io
