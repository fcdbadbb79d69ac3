#pragma once
/// \file
/// The camera models a block camera may have (`CameraIo::model`): a closed set over module camera,
/// chosen at run time per camera (files), each with its image-point observation type, parameter
/// names and units, and the two model-generic operations the orientation methods need:
/// `ideal_ray_in_c` (a measurement -> its ray in the camera frame c, for start values) and
/// `image_residual` (the observation's residual and Jacobians, for intersection and resection).
///
/// | CameraModel      | file name                | image unit | parameters                                   | observation |
/// |------------------|--------------------------|------------|----------------------------------------------|-------------|
/// | kThesisBrown     | photogrammetric_brown    | mm         | c_mm x0_mm y0_mm K1 K2 K3 P1 P2 (eq 4.3.1)   | ImagePointBrown (fused) |
/// | kOpenCv          | opencv                   | px         | k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 fx fy cx cy | ImagePoint<camera::OpenCvCamera> |
/// | kPinhole         | pinhole                  | px         | fx fy cx cy                                  | ImagePoint<camera::PinholeCamera> |
/// | kKannalaBrandt   | kannala_brandt           | px         | k1 k2 k3 k4 fx fy cx cy                      | ImagePoint<camera::KannalaBrandtCamera> |
/// | kBal             | bal                      | px         | f k1 k2 (pixels from the image centre, y up) | ImagePoint<camera::BalCamera> |
/// | kAustralis       | photogrammetric_australis| mm         | c_mm x0_mm y0_mm K1 K2 K3 P1 P2 (Fraser)     | ImagePointAustralis (fused) |
///
/// The two mm models (`is_photogrammetric`) share the parameter layout c x0 y0 K1 K2 K3 P1 P2 and
/// units; Australis' coefficients are Fraser's (camera/distortion/australis.hpp: the same lens has
/// Australis (K, P1, P2) = -(thesis K, P2, P1)), both correct the measurement.
///
/// One frame convention for all of them (DESIGN §4): the EO is X0^m and R_c^m of the thesis camera
/// frame c (x right, y up, looking along -z). The computer-vision models (opencv, pinhole,
/// kannala_brandt: +z forward, y down) see c rotated 180 deg about x; `observation::ImagePoint`
/// applies that flip, nothing else does. An integrator's own model is used at compile time through
/// `observation::ImagePoint<Model>` and the solve module directly; the closed set is for files.

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "iso/camera/distortion/australis.hpp"
#include "iso/camera/distortion/brown.hpp"
#include "iso/camera/models.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/solve/observation.hpp"

namespace iso::method {

/// The camera models of a block (see the file comment).
enum class CameraModel { kThesisBrown, kOpenCv, kPinhole, kKannalaBrandt, kBal, kAustralis };

/// The photogrammetric models in mm (thesis Brown, Australis): parameters c x0 y0 K1 K2 K3 P1 P2,
/// the principal distance c_mm first, the principal point x0_mm y0_mm next.
constexpr bool is_photogrammetric(CameraModel m) noexcept {
  return m == CameraModel::kThesisBrown || m == CameraModel::kAustralis;
}

/// Unit of one camera parameter: what the reports print it in (never parsed from its name).
enum class ParameterUnit { kNone, kMetre, kMillimetre, kPixel, kRadian, kSecond, kMetrePerSecond, kPerMm, kPerMm2, kPerMm4, kPerMm6 };

/// Text of a unit ("mm", "px", "1/mm^2", "-" for dimensionless).
inline std::string_view to_string(ParameterUnit u) noexcept {
  switch (u) {
    case ParameterUnit::kNone: return "-";
    case ParameterUnit::kMetre: return "m";
    case ParameterUnit::kMillimetre: return "mm";
    case ParameterUnit::kPixel: return "px";
    case ParameterUnit::kRadian: return "rad";
    case ParameterUnit::kSecond: return "s";
    case ParameterUnit::kMetrePerSecond: return "m/s";
    case ParameterUnit::kPerMm: return "1/mm";
    case ParameterUnit::kPerMm2: return "1/mm^2";
    case ParameterUnit::kPerMm4: return "1/mm^4";
    case ParameterUnit::kPerMm6: return "1/mm^6";
  }
  return "?";
}

/// What the block knows of one camera model.
struct CameraModelInfo {
  CameraModel model = CameraModel::kThesisBrown;
  std::string_view name;         ///< file name (camera files, reports)
  std::string_view image_unit;   ///< unit of its image measurements and their sigmas: "mm" or "px"
  int num_params = 0;
  const std::string_view* param_names = nullptr;  ///< num_params entries, in the model's order
  const ParameterUnit* param_units = nullptr;     ///< num_params entries
  bool pixels() const { return image_unit == "px"; }
};

namespace detail {
inline constexpr std::array<std::string_view, 8> kThesisBrownNames{"c_mm", "x0_mm", "y0_mm", "K1", "K2", "K3", "P1", "P2"};
inline constexpr std::array<ParameterUnit, 8> kThesisBrownUnits{
    ParameterUnit::kMillimetre, ParameterUnit::kMillimetre, ParameterUnit::kMillimetre, ParameterUnit::kPerMm2,
    ParameterUnit::kPerMm4,     ParameterUnit::kPerMm6,     ParameterUnit::kPerMm,      ParameterUnit::kPerMm};
template <class M>
constexpr std::array<ParameterUnit, M::kNumParams> pixel_model_units() {
  std::array<ParameterUnit, M::kNumParams> u{};
  for (int k = 0; k < M::kNumParams; ++k) {
    const std::string_view n = M::kParamNames[static_cast<std::size_t>(k)];
    u[static_cast<std::size_t>(k)] = (n == "fx" || n == "fy" || n == "cx" || n == "cy" || n == "f") ? ParameterUnit::kPixel
                                                                                                        : ParameterUnit::kNone;
  }
  return u;
}
template <class M>
inline constexpr std::array<ParameterUnit, M::kNumParams> kPixelUnits = pixel_model_units<M>();
}  // namespace detail

/// Compile-time facts of each model: the image-point observation type and how to make one.
template <CameraModel M>
struct CameraModelTraits;
template <>
struct CameraModelTraits<CameraModel::kThesisBrown> {
  static constexpr CameraModel kModel = CameraModel::kThesisBrown;
  using Observation = observation::ImagePointBrown;
  static constexpr int kNumParams = Observation::kNumIo;
  static Observation make(const Eigen::Vector2d& xy) {
    Observation o;
    o.measured_mm = {xy.x(), xy.y()};
    return o;
  }
};
template <>
struct CameraModelTraits<CameraModel::kAustralis> {
  static constexpr CameraModel kModel = CameraModel::kAustralis;
  using Observation = observation::ImagePointAustralis;
  static constexpr int kNumParams = Observation::kNumIo;
  static Observation make(const Eigen::Vector2d& xy) {
    Observation o;
    o.measured_mm = {xy.x(), xy.y()};
    return o;
  }
};
template <CameraModel M, class Model>
struct PixelModelTraits {
  static constexpr CameraModel kModel = M;
  using Observation = observation::ImagePoint<Model>;
  static constexpr int kNumParams = Model::kNumParams;
  static Observation make(const Eigen::Vector2d& xy) {
    Observation o;
    o.measured = {xy.x(), xy.y()};
    return o;
  }
};
template <>
struct CameraModelTraits<CameraModel::kOpenCv> : PixelModelTraits<CameraModel::kOpenCv, camera::OpenCvCamera> {};
template <>
struct CameraModelTraits<CameraModel::kPinhole> : PixelModelTraits<CameraModel::kPinhole, camera::PinholeCamera> {};
template <>
struct CameraModelTraits<CameraModel::kKannalaBrandt>
    : PixelModelTraits<CameraModel::kKannalaBrandt, camera::KannalaBrandtCamera> {};
template <>
struct CameraModelTraits<CameraModel::kBal> : PixelModelTraits<CameraModel::kBal, camera::BalCamera> {};

/// Calls f(CameraModelTraits<m>{}) for the run-time model m (the closed variant's dispatch).
template <class F>
decltype(auto) visit_camera_model(CameraModel m, F&& f) {
  switch (m) {
    case CameraModel::kOpenCv: return f(CameraModelTraits<CameraModel::kOpenCv>{});
    case CameraModel::kPinhole: return f(CameraModelTraits<CameraModel::kPinhole>{});
    case CameraModel::kKannalaBrandt: return f(CameraModelTraits<CameraModel::kKannalaBrandt>{});
    case CameraModel::kBal: return f(CameraModelTraits<CameraModel::kBal>{});
    case CameraModel::kAustralis: return f(CameraModelTraits<CameraModel::kAustralis>{});
    case CameraModel::kThesisBrown: break;
  }
  return f(CameraModelTraits<CameraModel::kThesisBrown>{});
}

/// The models, in the order of `CameraModel`.
inline const std::array<CameraModelInfo, 6>& camera_models() {
  static const std::array<CameraModelInfo, 6> kInfos{
      CameraModelInfo{CameraModel::kThesisBrown, "photogrammetric_brown", "mm", 8, detail::kThesisBrownNames.data(),
                      detail::kThesisBrownUnits.data()},
      CameraModelInfo{CameraModel::kOpenCv, "opencv", "px", camera::OpenCvCamera::kNumParams,
                      camera::OpenCvCamera::kParamNames.data(), detail::kPixelUnits<camera::OpenCvCamera>.data()},
      CameraModelInfo{CameraModel::kPinhole, "pinhole", "px", camera::PinholeCamera::kNumParams,
                      camera::PinholeCamera::kParamNames.data(), detail::kPixelUnits<camera::PinholeCamera>.data()},
      CameraModelInfo{CameraModel::kKannalaBrandt, "kannala_brandt", "px", camera::KannalaBrandtCamera::kNumParams,
                      camera::KannalaBrandtCamera::kParamNames.data(), detail::kPixelUnits<camera::KannalaBrandtCamera>.data()},
      CameraModelInfo{CameraModel::kBal, "bal", "px", camera::BalCamera::kNumParams, camera::BalCamera::kParamNames.data(),
                      detail::kPixelUnits<camera::BalCamera>.data()},
      CameraModelInfo{CameraModel::kAustralis, "photogrammetric_australis", "mm", 8, detail::kThesisBrownNames.data(),
                      detail::kThesisBrownUnits.data()},
  };
  return kInfos;
}
inline const CameraModelInfo& camera_model_info(CameraModel m) { return camera_models()[static_cast<std::size_t>(m)]; }

/// The model of a file name: the names of `camera_models()`, and "brown" for photogrammetric_brown.
/// not_found lists the valid names.
inline core::Result<CameraModel> camera_model_from_name(std::string_view name) {
  if (name == "brown") return CameraModel::kThesisBrown;
  std::string valid = "brown";
  for (const auto& m : camera_models()) {
    if (m.name == name) return m.model;
    valid += ", " + std::string(m.name);
  }
  return core::Status::not_found("camera model '" + std::string(name) + "' cannot be adjusted (block camera models: " +
                                 valid + ")");
}

/// The ray of an image measurement `xy` (model units) in the camera frame c (x right, y up, looking
/// along -z), scaled to z = -1: q = (x/c, y/c, -1) for the mm models (reduced, Brown-corrected,
/// eq 2.6.3; Australis-corrected for kAustralis), the model's unprojection rotated into c for the others. `params` has the model's
/// parameter count. Errors: the model's domain (e.g. a fisheye ray at or beyond 90 degrees from the
/// axis, which has no z = -1 form), a non-positive principal distance.
inline core::Status ideal_ray_in_c(CameraModel model, const double* params, const Eigen::Vector2d& xy, Eigen::Vector3d* q) {
  if (is_photogrammetric(model)) {
    const double c = params[0];
    if (!(c > 0)) return core::Status::invalid_argument("principal distance c_mm = " + core::to_text(c) + " must be > 0");
    const double red[2] = {xy.x() - params[1], xy.y() - params[2]};
    double ideal[2] = {0.0, 0.0};
    const core::Status s = model == CameraModel::kAustralis
                               ? camera::distortion::Australis<>::closed_form(red, params + 3, ideal)
                               : camera::distortion::Brown<>::closed_form(red, params + 3, ideal);
    if (!s.ok()) return s;
    *q = Eigen::Vector3d(ideal[0] / c, ideal[1] / c, -1.0);
    return {};
  }
  Eigen::Vector3d ray;
  core::Status s = visit_camera_model(model, [&](auto traits) -> core::Status {
    using Obs = typename decltype(traits)::Observation;
    if constexpr (std::is_same_v<Obs, observation::ImagePointBrown> || std::is_same_v<Obs, observation::ImagePointAustralis>) {
      return core::Status::unsupported("ideal_ray_in_c: the mm models have their own branch");
    } else {
      const Obs o{};
      if (core::Status st = o.model.unproject(xy.data(), params, ray.data()); !st.ok()) return st;
      if constexpr (Obs::kFlip) ray = Eigen::Vector3d(ray.x(), -ray.y(), -ray.z());
      return {};
    }
  });
  if (!s.ok()) return s;
  if (!ray.allFinite() || !(ray.z() < -1e-9 * ray.norm()))
    return core::Status::out_of_domain("image point (" + core::to_text(xy.x()) + ", " + core::to_text(xy.y()) +
                                       ") " + std::string(camera_model_info(model).image_unit) +
                                       ": its ray is not in front of the camera (z of the ray in c = " +
                                       core::to_text(ray.z()) + ")");
  *q = ray / -ray.z();
  return {};
}

/// The exact image measurement `xy` (model units) of a point `n_in_c` given in the camera frame c
/// (x right, y up, looking along -z): the model's projection (with the computer-vision flip); for
/// the mm models, which correct the measurement, the measured point whose correction is the ideal
/// one, x0 + D^-1(-c N_xy / N_z) (the distortion's Newton inverse). Errors: a point on or behind the
/// image plane (N_z >= 0 for the mm models), outside the model's domain.
inline core::Status project_in_c(CameraModel model, const double* params, const Eigen::Vector3d& n_in_c,
                                 Eigen::Vector2d* xy) {
  if (is_photogrammetric(model)) {
    if (!(n_in_c.z() < 0))
      return core::Status::out_of_domain("point in c (" + core::to_text(n_in_c.x()) + ", " + core::to_text(n_in_c.y()) +
                                         ", " + core::to_text(n_in_c.z()) + ") is not in front of the camera (z < 0)");
    const double c = params[0];
    const double ideal[2] = {-c * n_in_c.x() / n_in_c.z(), -c * n_in_c.y() / n_in_c.z()};
    double red[2] = {0.0, 0.0};
    const core::Status s = model == CameraModel::kAustralis ? camera::distortion::Australis<>{}.project(ideal, params + 3, red)
                                                            : camera::distortion::Brown<>{}.project(ideal, params + 3, red);
    if (!s.ok()) return s;
    *xy = Eigen::Vector2d(params[1] + red[0], params[2] + red[1]);
    return {};
  }
  return visit_camera_model(model, [&](auto traits) -> core::Status {
    using Obs = typename decltype(traits)::Observation;
    if constexpr (std::is_same_v<Obs, observation::ImagePointBrown> || std::is_same_v<Obs, observation::ImagePointAustralis>) {
      return core::Status::unsupported("project_in_c: the mm models have their own branch");
    } else {
      const Obs o{};
      const double f = Obs::kFlip ? -1.0 : 1.0;
      const double n[3] = {n_in_c.x(), f * n_in_c.y(), f * n_in_c.z()};
      return o.model.project(n, params, xy->data());
    }
  });
}

/// Unwhitened image residual (model units) of a measurement `xy` with the model's observation, and
/// its Jacobians w.r.t. X0 (2x3), w (2x3, ambient angle-axis of R_c^m) and X (2x3), row-major; any
/// Jacobian may be nullptr. false: not evaluable (point behind the camera, outside the model's domain).
inline bool image_residual(CameraModel model, const double* params, const Eigen::Vector2d& xy, const double* x0,
                           const double* w, const double* point, double* r, double* d_r_d_x0, double* d_r_d_w,
                           double* d_r_d_point) {
  return visit_camera_model(model, [&](auto traits) {
    using Tr = decltype(traits);
    const auto o = Tr::make(xy);
    const double* p[4] = {x0, w, point, params};
    double* j[4] = {d_r_d_x0, d_r_d_w, d_r_d_point, nullptr};
    return solve::evaluate_observation(o, p, r, j);
  });
}

}  // namespace iso::method
