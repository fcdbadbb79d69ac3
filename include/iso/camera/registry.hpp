#pragma once
/// \file
/// Runtime registry of the ready-made camera models (name -> model), for I/O only: readers and
/// writers of camera files look up a model by name, learn its parameter names and can evaluate it
/// (double, value only). Kernels and solvers use the compile-time types of `iso/camera/models.hpp`.
/// Names: "photogrammetric_brown", "photogrammetric_australis", "photogrammetric_pinhole",
/// "opencv", "pinhole", "kannala_brandt", "bal", "fov", "thin_prism_fisheye".

#include <array>
#include <string>
#include <string_view>
#include <type_traits>

#include "iso/camera/models.hpp"
#include "iso/camera/sensor.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/status.hpp"

namespace iso::camera {

/// What the registry knows about one model.
struct ModelInfo {
  std::string_view name;
  std::string_view description;
  int num_params = 0;
  const std::string_view* param_names = nullptr;  ///< num_params entries
  Direction direction = Direction::kExact;
  bool needs_sensor = false;  ///< the model ends in a Sensor stage (pixel conversion)
  /// point_in_cam (3) -> pixels (2); `sensor` is used (and required) when needs_sensor.
  core::Status (*project)(const double* params, const Sensor* sensor, const double* point_in_cam, double* px) = nullptr;
  /// pixels (2) -> ray in the camera frame (3).
  core::Status (*unproject)(const double* params, const Sensor* sensor, const double* px, double* ray) = nullptr;
};

namespace detail {
template <class M>
M configured(const Sensor* sensor) {
  M m{};
  if constexpr (std::is_same_v<M, PhotogrammetricBrown> || std::is_same_v<M, PhotogrammetricAustralis>) {
    m.template stage<3>() = *sensor;
  } else if constexpr (std::is_same_v<M, PhotogrammetricPinhole>) {
    m.template stage<1>() = *sensor;
  }
  (void)sensor;
  return m;
}
template <class M, bool kNeedsSensor>
inline ModelInfo make_info(std::string_view name, std::string_view description) {
  ModelInfo info;
  info.name = name;
  info.description = description;
  info.num_params = M::kNumParams;
  info.param_names = M::kParamNames.data();
  info.direction = M::kDirection;
  info.needs_sensor = kNeedsSensor;
  info.project = [](const double* params, const Sensor* sensor, const double* p, double* px) -> core::Status {
    if (kNeedsSensor && sensor == nullptr)
      return core::Status::invalid_argument(std::string(M::kName) + ": this model needs a Sensor (image size, pixel size)");
    return configured<M>(sensor).project(p, params, px);
  };
  info.unproject = [](const double* params, const Sensor* sensor, const double* px, double* ray) -> core::Status {
    if (kNeedsSensor && sensor == nullptr)
      return core::Status::invalid_argument(std::string(M::kName) + ": this model needs a Sensor (image size, pixel size)");
    return configured<M>(sensor).unproject(px, params, ray);
  };
  return info;
}
}  // namespace detail

/// All registered models.
inline const std::array<ModelInfo, 9>& registered_models() {
  static const std::array<ModelInfo, 9> kModels{
      detail::make_info<PhotogrammetricBrown, true>(
          "photogrammetric_brown", "collinearity (-z) + thesis Brown eq 4.3.1 (corrects the measurement) + sensor; mm"),
      detail::make_info<PhotogrammetricAustralis, true>(
          "photogrammetric_australis", "collinearity (-z) + Australis/Fraser Brown (corrects the measurement) + sensor; mm"),
      detail::make_info<PhotogrammetricPinhole, true>("photogrammetric_pinhole", "collinearity eq 4.2.1 (-z) + sensor; mm"),
      detail::make_info<OpenCvCamera, false>("opencv", "perspective (+z) + OpenCV k1..k6 p1 p2 s1..s4 + fx fy cx cy; px"),
      detail::make_info<PinholeCamera, false>("pinhole", "perspective (+z) + fx fy cx cy; px"),
      detail::make_info<KannalaBrandtCamera, false>("kannala_brandt", "equidistant (+z) + Kannala-Brandt k1..k4 + fx fy cx cy; px"),
      detail::make_info<BalCamera, false>("bal", "BAL/Bundler: -z, f k1 k2, pixels from the image centre, y up"),
      detail::make_info<FovCamera, false>("fov", "perspective (+z) + FOV omega (Devernay-Faugeras, COLMAP FOV) + fx fy cx cy; px"),
      detail::make_info<ThinPrismFisheyeCamera, false>(
          "thin_prism_fisheye", "equidistant (+z) + COLMAP thin-prism fisheye k1 k2 p1 p2 k3 k4 sx1 sy1 + fx fy cx cy; px"),
  };
  return kModels;
}

/// The model called `name`, or not_found listing the registered names.
inline core::Result<const ModelInfo*> find_model(std::string_view name) {
  std::string valid;
  for (const auto& m : registered_models()) {
    if (m.name == name) return &m;
    valid += (valid.empty() ? "" : ", ") + std::string(m.name);
  }
  return core::Status::not_found("camera model '" + std::string(name) + "' is not registered (valid: " + valid + ")");
}

}  // namespace iso::camera
