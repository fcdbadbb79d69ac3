#pragma once
/// \file
/// Camera file (JSON, comments allowed): one or more cameras with a model name of the camera
/// registry (`camera/registry.hpp`), named parameters and the sensor geometry (docs/formats.md).
///
///     {
///       "cameras": [{
///         "id": "cam0",
///         "model": "brown",            // = photogrammetric_brown, the thesis Brown model eq 4.3.1
///         "parameters": {"c_mm": 15.8352, "x0_mm": -0.0645, "y0_mm": 0.0609, "K1": -2.62e-4, "K2": 1.42e-6},
///         "sensor": {"width_px": 4912, "height_px": 3264, "pixel_size_mm": 0.00478},
///         "free": ["c_mm", "x0_mm", "y0_mm"],          // self-calibration subset (optional)
///         "prior_sigma": {"c_mm": 0.05}                 // weighted priors (optional)
///       }]
///     }
///
/// Models: every registered name is accepted and validated (its parameter names are those of the
/// registry); `to_camera_io` makes the block camera (`method::CameraIo`) of the models a block can
/// adjust: "brown" / "photogrammetric_brown" (c_mm, x0_mm, y0_mm [mm], K1 [mm^-2], K2 [mm^-4],
/// K3 [mm^-6], P1, P2 [mm^-1]; the short names c, x0, y0 are accepted too; absent parameters are
/// 0, c_mm is required), "photogrammetric_australis" (the same names, Fraser's K1..P2),
/// "photogrammetric_pinhole", and in pixels "opencv", "pinhole",
/// "kannala_brandt", "bal" (the model's parameter names); it names the models it cannot use. Sensor keys: width_mm, height_mm, width_px, height_px,
/// pixel_size_mm (square) or pixel_width_mm / pixel_height_mm; the pixel size is derived from
/// width_mm / width_px when not given, and contradictions (> 1e-6 relative) are errors.

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "iso/camera/registry.hpp"
#include "iso/camera/sensor.hpp"
#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/detail/json.hpp"
#include "iso/io/detail/text.hpp"
#include "iso/method/camera_model.hpp"
#include "iso/method/image_block.hpp"

namespace iso::io {

struct SensorGeometry {
  double width_mm = 0.0, height_mm = 0.0;  ///< 0: unknown
  int width_px = 0, height_px = 0;         ///< 0: unknown
  double pixel_width_mm = 0.0, pixel_height_mm = 0.0;  ///< 0: unknown
  bool has_pixels() const { return width_px > 0 && height_px > 0 && pixel_width_mm > 0 && pixel_height_mm > 0; }
};

struct CameraRecord {
  std::string id;
  std::string model;  ///< as written ("brown" or a registry name)
  std::vector<std::pair<std::string, double>> parameters;
  SensorGeometry sensor;
  std::vector<std::string> free;
  std::vector<std::pair<std::string, double>> prior_sigma;
};

namespace detail {
template <class Lazy = void>
bool is_brown(const std::string& m) { return m == "brown" || m == "photogrammetric_brown"; }
/// The mm models with the thesis parameter layout c x0 y0 K1 K2 K3 P1 P2 (names c_mm or c, ...).
template <class Lazy = void>
bool has_brown_names(const std::string& m) { return is_brown(m) || m == "photogrammetric_australis"; }
/// Index in CameraIo::kNames of a Brown parameter name (c_mm or c, ...), -1 if unknown.
template <class Lazy = void>
int brown_index(const std::string& n) {
  for (std::size_t k = 0; k < method::CameraIo::kNames.size(); ++k) {
    const std::string full(method::CameraIo::kNames[k]);
    if (n == full) return static_cast<int>(k);
    if (full.size() > 3 && full.compare(full.size() - 3, 3, "_mm") == 0 && n == full.substr(0, full.size() - 3))
      return static_cast<int>(k);
  }
  return -1;
}
template <class Lazy = void>
std::string brown_names() {
  std::string s;
  for (const auto& n : method::CameraIo::kNames) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}
template <class Lazy = void>
core::Status check_param_name(const JsonReader& jr, const std::string& model, const std::string& name,
                                     const std::string& path) {
  const Json shown(name);  // the offending value is the name itself
  if (has_brown_names(model)) {
    if (brown_index(name) >= 0) return {};
    return jr.error(path, &shown, "unknown parameter of model '" + model + "' (valid: " + brown_names() + ")",
                    core::StatusCode::kNotFound);
  }
  auto info = camera::find_model(model);
  if (!info.ok()) return jr.error(path, nullptr, info.status().message(), core::StatusCode::kNotFound);
  std::string valid;
  for (int k = 0; k < (*info)->num_params; ++k) {
    if ((*info)->param_names[k] == name) return {};
    valid += (valid.empty() ? "" : ", ") + std::string((*info)->param_names[k]);
  }
  return jr.error(path, &shown, "unknown parameter of model '" + model + "' (valid: " + valid + ")",
                  core::StatusCode::kNotFound);
}
/// The parameters that must be > 0: principal distance and focal lengths of the models.
template <class Lazy = void>
bool must_be_positive(const std::string& model, const std::string& name) {
  if (has_brown_names(model) || model == "photogrammetric_pinhole") return name == "c_mm" || name == "c";
  if (model == "bal") return name == "f";
  return name == "fx" || name == "fy";
}
}  // namespace detail

/// Cameras of a parsed JSON value: either {"cameras": [...]} or the array itself. `path` prefixes
/// the key paths in messages (e.g. "cameras" inside a project file).
template <class Lazy = void>
core::Result<std::vector<CameraRecord>> cameras_from_json(const detail::Json& j, const std::string& source,
                                                                 const std::string& path = "") {
  const detail::JsonReader jr{source};
  try {
    const detail::Json* list = &j;
    std::string lp = path;
    if (j.is_object()) {
      if (auto s = jr.object(j, path, {"cameras"}); !s.ok()) return s;
      if (!j.contains("cameras")) return jr.error(detail::join(path, "cameras"), nullptr, "required key is missing");
      list = &j.at("cameras");
      lp = detail::join(path, "cameras");
    }
    if (!list->is_array() || list->empty())
      return jr.error(lp, list, "expected a non-empty array of cameras");
    std::vector<CameraRecord> out;
    for (std::size_t k = 0; k < list->size(); ++k) {
      const detail::Json& c = (*list)[k];
      const std::string p = lp + "[" + core::to_text(k) + "]";
      if (auto s = jr.object(c, p, {"id", "model", "parameters", "sensor", "free", "prior_sigma"}); !s.ok()) return s;
      CameraRecord rec;
      if (auto s = jr.string(c, p, "id", &rec.id, true); !s.ok()) return s;
      for (const auto& o : out)
        if (o.id == rec.id) return jr.error(detail::join(p, "id"), &c.at("id"), "duplicate camera id");
      if (auto s = jr.string(c, p, "model", &rec.model, true); !s.ok()) return s;
      if (!detail::is_brown(rec.model)) {
        auto info = camera::find_model(rec.model);
        if (!info.ok())
          return jr.error(detail::join(p, "model"), &c.at("model"),
                          info.status().message() + "; 'brown' is an alias of photogrammetric_brown",
                          core::StatusCode::kNotFound);
      }
      if (c.contains("parameters")) {
        const auto& ps = c.at("parameters");
        const std::string pp = detail::join(p, "parameters");
        if (!ps.is_object()) return jr.error(pp, &ps, "expected an object {name: value}");
        for (auto it = ps.begin(); it != ps.end(); ++it) {
          const std::string kp = detail::join(pp, it.key());
          if (auto s = detail::check_param_name(jr, rec.model, it.key(), kp); !s.ok()) return s;
          double v = 0.0;
          const auto domain = detail::must_be_positive(rec.model, it.key()) ? detail::JsonReader::Domain::kPositive
                                                                            : detail::JsonReader::Domain::kAny;
          if (auto s = jr.number(ps, pp, it.key().c_str(), &v, domain); !s.ok()) return s;
          rec.parameters.emplace_back(it.key(), v);
        }
      }
      if (c.contains("sensor")) {
        const auto& s = c.at("sensor");
        const std::string sp = detail::join(p, "sensor");
        if (auto st = jr.object(s, sp, {"width_mm", "height_mm", "width_px", "height_px", "pixel_size_mm",
                                         "pixel_width_mm", "pixel_height_mm"});
            !st.ok())
          return st;
        using D = detail::JsonReader::Domain;
        SensorGeometry& g = rec.sensor;
        double pix = 0.0;
        for (auto [key, ptr] : {std::pair<const char*, double*>{"width_mm", &g.width_mm}, {"height_mm", &g.height_mm},
                                {"pixel_size_mm", &pix}, {"pixel_width_mm", &g.pixel_width_mm},
                                {"pixel_height_mm", &g.pixel_height_mm}})
          if (auto st = jr.number(s, sp, key, ptr, D::kPositive); !st.ok()) return st;
        if (auto st = jr.integer(s, sp, "width_px", &g.width_px, 1, 1000000); !st.ok()) return st;
        if (auto st = jr.integer(s, sp, "height_px", &g.height_px, 1, 1000000); !st.ok()) return st;
        if (pix > 0 && (g.pixel_width_mm > 0 || g.pixel_height_mm > 0))
          return jr.error(detail::join(sp, "pixel_size_mm"), &s.at("pixel_size_mm"),
                          "give either pixel_size_mm or pixel_width_mm / pixel_height_mm");
        if (pix > 0) g.pixel_width_mm = g.pixel_height_mm = pix;
        // Derive / check the remaining quantities from size = pixels * pixel size.
        auto reconcile = [&](double& mm, int px, double& pixel, const char* name) -> core::Status {
          if (px > 0 && mm > 0 && pixel > 0) {
            if (std::abs(px * pixel - mm) > 1e-6 * mm)
              return jr.error(detail::join(sp, name), nullptr,
                              "sensor size " + detail::format_double(mm) + " mm contradicts " + core::to_text(px) +
                                  " px * " + detail::format_double(pixel) + " mm");
          } else if (px > 0 && mm > 0) {
            pixel = mm / px;
          } else if (px > 0 && pixel > 0) {
            mm = px * pixel;
          }
          return {};
        };
        if (auto st = reconcile(g.width_mm, g.width_px, g.pixel_width_mm, "width_mm"); !st.ok()) return st;
        if (auto st = reconcile(g.height_mm, g.height_px, g.pixel_height_mm, "height_mm"); !st.ok()) return st;
      }
      auto names = [&](const char* key, bool with_values) -> core::Status {
        if (!c.contains(key)) return {};
        const auto& v = c.at(key);
        const std::string kp = detail::join(p, key);
        if (with_values) {
          if (!v.is_object()) return jr.error(kp, &v, "expected an object {parameter: sigma}");
          for (auto it = v.begin(); it != v.end(); ++it) {
            if (auto s = detail::check_param_name(jr, rec.model, it.key(), detail::join(kp, it.key())); !s.ok()) return s;
            double x = 0.0;
            if (auto s = jr.number(v, kp, it.key().c_str(), &x, detail::JsonReader::Domain::kPositive); !s.ok()) return s;
            rec.prior_sigma.emplace_back(it.key(), x);
          }
          return {};
        }
        if (!v.is_array()) return jr.error(kp, &v, "expected an array of parameter names");
        for (std::size_t q = 0; q < v.size(); ++q) {
          const std::string ip = kp + "[" + core::to_text(q) + "]";
          if (!v[q].is_string()) return jr.error(ip, &v[q], "expected a parameter name");
          const std::string n = v[q].get<std::string>();
          if (auto s = detail::check_param_name(jr, rec.model, n, ip); !s.ok()) return s;
          rec.free.push_back(n);
        }
        return {};
      };
      if (auto s = names("free", false); !s.ok()) return s;
      if (auto s = names("prior_sigma", true); !s.ok()) return s;
      out.push_back(std::move(rec));
    }
    return out;
  } catch (const std::exception& e) {
    return jr.error(path, nullptr, std::string("unexpected JSON content: ") + e.what());
  }
}

template <class Lazy = void>
core::Result<std::vector<CameraRecord>> parse_cameras(const std::string& text, const std::string& source) {
  auto j = detail::parse_json(text, source);
  if (!j.ok()) return j.status();
  return cameras_from_json(*j, source);
}

template <class Lazy = void>
core::Result<std::vector<CameraRecord>> read_cameras(const std::filesystem::path& file) {
  auto text = detail::read_file(file);
  if (!text.ok()) return text.status();
  return parse_cameras(*text, file.string());
}

/// The block camera of a record (`method::CameraIo`, any model of `method/camera_model.hpp`):
/// - "brown" / "photogrammetric_brown": the thesis model, c_mm x0_mm y0_mm [mm], K1 [mm^-2],
///   K2 [mm^-4], K3 [mm^-6], P1, P2 [mm^-1] (short names c, x0, y0 accepted; absent ones 0; c_mm
///   required and > 0); "photogrammetric_australis": the same names and units, Fraser's coefficients
///   (`method::CameraModel::kAustralis`); "photogrammetric_pinhole" (c, x0, y0) is the thesis model
///   without distortion;
/// - "opencv", "pinhole", "kannala_brandt": pixels, the model's names (fx fy cx cy required, fx, fy
///   > 0; distortion coefficients absent = 0); "bal": f (required, > 0), k1, k2;
///   the image size comes from sensor.width_px / height_px when given;
/// - other registry models: unsupported, naming the block models.
/// `where` names the camera in messages (file and key path). The free mask and the priors are
/// set by name.
template <class Lazy = void>
core::Result<method::CameraIo> to_camera_io(const CameraRecord& r, const std::string& where = "") {
  const std::string w = (where.empty() ? std::string() : where + ": ") + "camera '" + r.id + "'";
  const bool thesis = detail::has_brown_names(r.model) || r.model == "photogrammetric_pinhole";
  if (thesis) {
    method::CameraIo io;
    io.id = r.id;
    if (r.model == "photogrammetric_australis") io.model = method::CameraModel::kAustralis;
    bool has_c = false;
    for (const auto& [n, v] : r.parameters) {
      const int k = detail::brown_index(n);
      if (k < 0) return core::Status::not_found(w + ": unknown parameter '" + n + "' (valid: " + detail::brown_names() + ")");
      io.io[static_cast<std::size_t>(k)] = v;
      has_c = has_c || k == 0;
    }
    if (!has_c) return core::Status::invalid_argument(w + ": parameter c_mm (principal distance) is required");
    if (!(io.io[0] > 0))
      return core::Status::invalid_argument(w + ": principal distance c_mm = " + detail::format_double(io.io[0]) +
                                            " must be > 0");
    for (const auto& n : r.free) io.free[static_cast<std::size_t>(detail::brown_index(n))] = true;
    for (const auto& [n, v] : r.prior_sigma) io.prior_sigma[static_cast<std::size_t>(detail::brown_index(n))] = v;
    io.width_mm = r.sensor.width_mm;
    io.height_mm = r.sensor.height_mm;
    io.width_px = r.sensor.width_px;
    io.height_px = r.sensor.height_px;
    return io;
  }
  auto model = method::camera_model_from_name(r.model);
  if (!model.ok()) return core::Status::unsupported(w + ": " + model.status().message());
  method::CameraIo io = method::CameraIo::of_model(*model, r.id);
  std::vector<bool> given(io.io.size(), false);
  for (const auto& [n, v] : r.parameters) {
    auto k = io.index_of(n);
    if (!k.ok()) return k.status().with_context(w);
    io.io[static_cast<std::size_t>(*k)] = v;
    given[static_cast<std::size_t>(*k)] = true;
  }
  const std::vector<std::string> required =
      *model == method::CameraModel::kBal ? std::vector<std::string>{"f"} : std::vector<std::string>{"fx", "fy", "cx", "cy"};
  for (const auto& n : required)
    if (!given[static_cast<std::size_t>(*io.index_of(n))])
      return core::Status::invalid_argument(w + " (model " + r.model + "): parameter " + n + " is required");
  for (const auto& n : r.free) {
    auto k = io.index_of(n);
    if (!k.ok()) return k.status().with_context(w);
    io.free[static_cast<std::size_t>(*k)] = true;
  }
  for (const auto& [n, v] : r.prior_sigma) {
    auto k = io.index_of(n);
    if (!k.ok()) return k.status().with_context(w);
    io.prior_sigma[static_cast<std::size_t>(*k)] = v;
  }
  io.width_mm = r.sensor.width_mm;
  io.height_mm = r.sensor.height_mm;
  io.width_px = r.sensor.width_px;
  io.height_px = r.sensor.height_px;
  method::ImageBlock probe;
  probe.cameras.push_back(io);
  if (core::Status s = probe.validate(); !s.ok()) {
    // validate() names "camera 0 '<id>' (model <name>)": w names the camera already
    std::string msg = s.message();
    const std::string named = "camera 0 '" + r.id + "' (model " + std::string(io.info().name) + "): ";
    if (msg.compare(0, named.size(), named) == 0) msg = msg.substr(named.size());
    return core::Status::invalid_argument(w + " (model " + r.model + "): " + msg);
  }
  return io;
}

/// The record of a block camera (its model's file name, every parameter written).
template <class Lazy = void>
CameraRecord camera_record_from_io(const method::CameraIo& io, const SensorGeometry& sensor = {}) {
  CameraRecord r;
  r.id = io.id;
  r.model = io.model == method::CameraModel::kThesisBrown ? "brown" : std::string(io.info().name);
  for (std::size_t k = 0; k < io.io.size(); ++k) {
    const std::string name(io.param_name(static_cast<int>(k)));
    r.parameters.emplace_back(name, io.io[k]);
    if (io.free[k]) r.free.emplace_back(name);
    if (io.prior_sigma[k] > 0) r.prior_sigma.emplace_back(name, io.prior_sigma[k]);
  }
  r.sensor = sensor;
  if (r.sensor.width_mm == 0) r.sensor.width_mm = io.width_mm;
  if (r.sensor.height_mm == 0) r.sensor.height_mm = io.height_mm;
  if (r.sensor.width_px == 0) r.sensor.width_px = io.width_px;
  if (r.sensor.height_px == 0) r.sensor.height_px = io.height_px;
  return r;
}

template <class Lazy = void>
detail::Json cameras_to_json(const std::vector<CameraRecord>& cams) {
  detail::Json list = detail::Json::array();
  for (const auto& c : cams) {
    detail::Json j;
    j["id"] = c.id;
    j["model"] = c.model;
    detail::Json ps = detail::Json::object();
    for (const auto& [n, v] : c.parameters) ps[n] = v;
    j["parameters"] = ps;
    detail::Json s = detail::Json::object();
    if (c.sensor.width_mm > 0) s["width_mm"] = c.sensor.width_mm;
    if (c.sensor.height_mm > 0) s["height_mm"] = c.sensor.height_mm;
    if (c.sensor.width_px > 0) s["width_px"] = c.sensor.width_px;
    if (c.sensor.height_px > 0) s["height_px"] = c.sensor.height_px;
    if (c.sensor.pixel_width_mm > 0 && c.sensor.width_px == 0) s["pixel_width_mm"] = c.sensor.pixel_width_mm;
    if (c.sensor.pixel_height_mm > 0 && c.sensor.height_px == 0) s["pixel_height_mm"] = c.sensor.pixel_height_mm;
    if (!s.empty()) j["sensor"] = s;
    if (!c.free.empty()) j["free"] = c.free;
    if (!c.prior_sigma.empty()) {
      detail::Json pr = detail::Json::object();
      for (const auto& [n, v] : c.prior_sigma) pr[n] = v;
      j["prior_sigma"] = pr;
    }
    list.push_back(j);
  }
  return detail::Json{{"cameras", list}};
}

/// JSON text (2-space indent, doubles with round-trip precision).
template <class Lazy = void>
std::string format_cameras(const std::vector<CameraRecord>& cams) { return cameras_to_json(cams).dump(2) + "\n"; }

template <class Lazy = void>
core::Status write_cameras(const std::filesystem::path& file, const std::vector<CameraRecord>& cams) {
  return detail::write_file(file, format_cameras(cams));
}

/// The sensor as a camera::Sensor (for px <-> mm), or invalid_argument when the geometry is incomplete.
template <class Lazy = void>
core::Result<camera::Sensor> to_sensor(const CameraRecord& r,
                                              camera::PixelConvention convention = camera::PixelConvention::kIntegerCentres) {
  if (!r.sensor.has_pixels())
    return core::Status::invalid_argument("camera '" + r.id +
                                          "': pixel coordinates need sensor.width_px, sensor.height_px and a pixel size "
                                          "(pixel_size_mm, or width_mm and height_mm)");
  return camera::Sensor{r.sensor.width_px, r.sensor.height_px, r.sensor.pixel_width_mm, r.sensor.pixel_height_mm,
                        convention};
}

}  // namespace iso::io
