#pragma once
/// \file
/// The stage interface of module camera (DESIGN.md section 4: "camera = composition of stages").
///
/// A stage is a small value type mapping R^kIn -> R^kOut with kNumParams named parameters:
/// \code
///   struct MyStage {
///     static constexpr std::string_view kName = "my_stage";
///     static constexpr int kIn = 2, kOut = 2, kNumParams = 1;
///     static constexpr std::array<std::string_view, 1> kParamNames{"k"};
///     static constexpr Direction kDirection = Direction::kDistortsPrediction;
///     // Prediction direction (object -> image). Jacobians row-major: d_out_d_in kOut x kIn,
///     // d_out_d_params kOut x kNumParams; pass nothing (NoJac) for value-only calls.
///     template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
///     core::Status project(const T* in, const T* params, T* out, JIn d_out_d_in = {},
///                          JPar d_out_d_params = {}) const;
///     // Measurement direction (image -> object/ideal): for projections value only, giving a ray
///     // (3 values) for a 3->2 stage; 2D distortion stages take the same optional Jacobians as
///     // project (d_in_d_out 2x2, d_in_d_params 2 x kNumParams), because the correction of a
///     // measurement is their closed form (distortion::Brown) or an implicit-function inverse.
///     template <class T>
///     core::Status unproject(const T* out, const T* params, T* in) const;
///   };
/// \endcode
/// `params` may be nullptr when kNumParams == 0. Stages are templated on the scalar T (float,
/// double, ceres::Jet) and branch only on `core::value_of`. Outputs are written whenever they are
/// finite numbers, even if the status reports a domain violation (e.g. a point behind the camera),
/// so that a solver may continue; the status names the cause, the offending value and the domain.
///
/// Every stage states its `kDirection`: which of its two directions is the closed form.
/// - kExact: both directions are closed form (projections, affine maps, sensor geometry).
/// - kDistortsPrediction: the model maps ideal -> observed coordinates (OpenCV, Kannala-Brandt,
///   BAL). `project` is closed form; the inverse (undistortion) is iterative.
/// - kCorrectsMeasurement: the model maps observed (measured) -> ideal coordinates (the thesis'
///   Brown eq 4.3.1, Australis). `unproject` is closed form; `project` is iterative.
/// An observation should apply each stage in its closed-form direction: distort the prediction,
/// or correct the measurement (see `iso/camera/distortion/brown.hpp`).

#include <array>
#include <string_view>
#include <type_traits>

#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera {

/// Which direction of a stage is the closed form (see file comment).
enum class Direction { kExact, kDistortsPrediction, kCorrectsMeasurement };

constexpr std::string_view to_string(Direction d) noexcept {
  switch (d) {
    case Direction::kExact: return "exact";
    case Direction::kDistortsPrediction: return "distorts_prediction";
    case Direction::kCorrectsMeasurement: return "corrects_measurement";
  }
  return "?";
}

/// Axes of the camera frame a projection (3 -> 2 stage) works in. Module camera knows no poses: this
/// only says which way the projection looks, so that an observation can relate it to the one camera
/// frame of the block (module observation, `ImagePoint`).
/// - kPhotogrammetric: the thesis camera frame c, x right, y up, looking along -z (eq 4.2.1).
/// - kComputerVision: x right, y down, looking along +z (OpenCV, COLMAP); c rotated 180 deg about x.
/// A projection stage declares `static constexpr CameraAxes kAxes`; a Chain takes its first stage's.
enum class CameraAxes { kPhotogrammetric, kComputerVision };

template <class S, class = void>
struct HasAxes : std::false_type {};
template <class S>
struct HasAxes<S, std::void_t<decltype(S::kAxes)>> : std::true_type {};
/// True when S declares the axes of its camera frame (`S::kAxes`).
template <class S>
inline constexpr bool kHasAxes = HasAxes<S>::value;

/// Controls of the iterative inverses (Newton on the 2D map, Jacobian from the closed form).
/// Convergence: the Newton step falls below `tolerance * (1 + |x|)` (units of the stage input).
struct InverseOptions {
  int max_iterations = 30;
  double tolerance = 1e-13;
};

/// True when S looks like a stage (sizes and parameter names declared).
template <class S, class = void>
struct IsStage : std::false_type {};
template <class S>
struct IsStage<S, std::void_t<decltype(S::kIn), decltype(S::kOut), decltype(S::kNumParams), decltype(S::kParamNames),
                              decltype(S::kDirection), decltype(S::kName)>> : std::true_type {};
template <class S>
inline constexpr bool kIsStage = IsStage<S>::value;

}  // namespace iso::camera
