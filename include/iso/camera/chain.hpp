#pragma once
/// \file
/// `Chain<S1, S2, ...>`: composition of stages, itself a stage (DESIGN.md section 4).
///   kIn = S1::kIn, kOut = Sn::kOut, kNumParams = sum of the stages' (parameters concatenate in
///   stage order, `kParamNames` too), project = Sn o ... o S1 with the chain rule at compile time:
///   d_out_d_in = J_n ... J_1 (kOut x kIn), d_out_d_params = [J_n..J_2 dS1/dp1, ..., dSn/dpn]
///   (kOut x kNumParams), both row-major. unproject runs the stages' unproject in reverse order
///   (value only).
/// Every stage is evaluated even after a domain violation (outputs stay numbers where defined); the
/// first non-ok status is returned, prefixed with the index and name of the stage.
/// Example (computer vision): Chain<projection::Perspective, distortion::OpenCv, intrinsics::FocalCentre>;
/// (photogrammetry): Chain<projection::PrincipalDistance, distortion::Brown<>, intrinsics::PrincipalPoint, Sensor>.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

#include "iso/camera/detail/small_matrix.hpp"
#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::camera {

namespace detail {
template <class... S>
constexpr auto concat_param_names() {
  std::array<std::string_view, (S::kNumParams + ... + 0)> out{};
  std::size_t k = 0;
  auto add = [&](const auto& names) {
    for (std::size_t i = 0; i < names.size(); ++i) out[k++] = names[i];
  };
  (add(S::kParamNames), ...);
  (void)add;
  return out;
}
template <class... S>
constexpr std::array<int, sizeof...(S)> param_offsets() {
  std::array<int, sizeof...(S)> off{};
  const int sizes[] = {S::kNumParams...};
  int acc = 0;
  for (std::size_t i = 0; i < sizeof...(S); ++i) {
    off[i] = acc;
    acc += sizes[i];
  }
  return off;
}
template <class... S>
constexpr bool sizes_match() {
  const int in[] = {S::kIn...};
  const int out[] = {S::kOut...};
  for (std::size_t i = 0; i + 1 < sizeof...(S); ++i)
    if (out[i] != in[i + 1]) return false;
  return true;
}
template <class... S>
constexpr Direction chain_direction() {
  const Direction d[] = {S::kDirection...};
  bool corr = false, dist = false;
  for (Direction x : d) {
    corr = corr || x == Direction::kCorrectsMeasurement;
    dist = dist || x == Direction::kDistortsPrediction;
  }
  return corr ? Direction::kCorrectsMeasurement : dist ? Direction::kDistortsPrediction : Direction::kExact;
}
template <class S, bool = kHasAxes<S>>
struct FirstAxes {};
template <class S>
struct FirstAxes<S, true> {
  static constexpr CameraAxes kAxes = S::kAxes;
};
inline core::Status stage_context(core::Status s, std::size_t index, std::string_view name) {
  s.with_context("stage " + core::to_text(index) + " (" + std::string(name) + ")");
  return s;
}
}  // namespace detail

/// A chain whose first stage is a projection declares that stage's `kAxes` (see stage.hpp).
template <class... S>
class Chain : public detail::FirstAxes<std::tuple_element_t<0, std::tuple<S...>>> {
  static_assert(sizeof...(S) >= 1, "a chain needs at least one stage");
  static_assert((kIsStage<S> && ...), "every element of a Chain must be a stage (see iso/camera/stage.hpp)");
  static_assert(detail::sizes_match<S...>(), "Chain: kOut of each stage must equal kIn of the next");
  using Stages = std::tuple<S...>;
  static constexpr std::size_t kN = sizeof...(S);
  template <std::size_t I>
  using StageAt = std::tuple_element_t<I, Stages>;

 public:
  static constexpr std::string_view kName = "chain";
  static constexpr int kIn = StageAt<0>::kIn;
  static constexpr int kOut = StageAt<kN - 1>::kOut;
  static constexpr int kNumParams = (S::kNumParams + ... + 0);
  static constexpr std::array<std::string_view, kNumParams> kParamNames = detail::concat_param_names<S...>();
  static constexpr std::array<int, kN> kParamOffsets = detail::param_offsets<S...>();
  /// kCorrectsMeasurement if any stage corrects the measurement, else kDistortsPrediction if any
  /// distorts the prediction, else kExact.
  static constexpr Direction kDirection = detail::chain_direction<S...>();

  Chain() = default;
  explicit Chain(S... stages) : stages_(std::move(stages)...) {}

  template <std::size_t I>
  const StageAt<I>& stage() const { return std::get<I>(stages_); }
  template <std::size_t I>
  StageAt<I>& stage() { return std::get<I>(stages_); }

  /// in (kIn) + params (kNumParams) -> out (kOut). d_out_d_in kOut x kIn, d_out_d_params kOut x kNumParams.
  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  core::Status project(const T* in, const T* params, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) const {
    core::Status first;
    if constexpr (core::kWantsJacobian<JIn> || core::kWantsJacobian<JPar>) {
      project_jac<0>(in, params, out, static_cast<const T*>(nullptr), static_cast<const T*>(nullptr), first,
                     d_out_d_in, d_out_d_params);
    } else {
      project_value<0>(in, params, out, first);
    }
    return first;
  }

  /// out (kOut) + params -> in (kIn), stage by stage in reverse (value only).
  template <class T>
  core::Status unproject(const T* out, const T* params, T* in) const {
    core::Status first;
    unproject_value<kN - 1>(out, params, in, first);
    return first;
  }

 private:
  template <class T>
  static void keep_first(core::Status& first, core::Status&& s, std::size_t i, std::string_view name) {
    if (!s.ok() && first.ok()) first = detail::stage_context(std::move(s), i, name);
  }

  template <std::size_t I, class T>
  void project_value(const T* x, const T* params, T* out, core::Status& first) const {
    using St = StageAt<I>;
    if constexpr (I + 1 == kN) {
      keep_first<T>(first, std::get<I>(stages_).project(x, params + kParamOffsets[I], out), I, St::kName);
    } else {
      T y[St::kOut]{};
      keep_first<T>(first, std::get<I>(stages_).project(x, params + kParamOffsets[I], y), I, St::kName);
      project_value<I + 1>(y, params, out, first);
    }
  }

  // a: d x / d chain-in (St::kIn x kIn), p: d x / d params (St::kIn x kNumParams, columns < offset valid).
  // The last stage writes straight into the caller's Jacobians when they are requested.
  template <std::size_t I, class T, class JIn, class JPar>
  void project_jac(const T* x, const T* params, T* out, const T* a, const T* p, core::Status& first, JIn d_out_d_in,
                   JPar d_out_d_params) const {
    using St = StageAt<I>;
    constexpr int kI = St::kIn, kO = St::kOut, kNp = St::kNumParams, kOff = kParamOffsets[I];
    constexpr int kPW = kNumParams > 0 ? kNumParams : 1;
    constexpr bool kLast = I + 1 == kN;
    T ybuf[kO];
    T* y = kLast ? out : ybuf;
    T ji[kO * kI]{};
    T jp[kO * (kNp > 0 ? kNp : 1)]{};
    if constexpr (kNp > 0) {
      keep_first<T>(first, std::get<I>(stages_).project(x, params + kOff, y, ji, jp), I, St::kName);
    } else {
      keep_first<T>(first, std::get<I>(stages_).project(x, params + kOff, y, ji), I, St::kName);
    }
    T a_buf[kO * kIn];
    T p_buf[kO * kPW];
    T* a2 = a_buf;
    T* p2 = p_buf;
    if constexpr (kLast) {
      if constexpr (core::kWantsJacobian<JIn>) {
        if (d_out_d_in != nullptr) a2 = d_out_d_in;
      }
      if constexpr (core::kWantsJacobian<JPar> && kNumParams > 0) {
        if (d_out_d_params != nullptr) p2 = d_out_d_params;
      }
    }
    if constexpr (I == 0) {
      detail::copy_block<kO, kIn>(ji, a2);
    } else {
      detail::mat_mul_fixed<kO, kI, kIn>(ji, a, a2);
      if constexpr (kOff > 0) detail::mat_mul_fixed<kO, kI, kOff, kPW, kPW>(ji, p, p2);
    }
    if constexpr (kNp > 0) detail::copy_block<kO, kNp, kNp, kPW>(jp, p2 + kOff);
    if constexpr (!kLast) {
      project_jac<I + 1>(y, params, out, a2, p2, first, d_out_d_in, d_out_d_params);
    } else {
      (void)d_out_d_in;
      (void)d_out_d_params;
    }
  }

  template <std::size_t I, class T>
  void unproject_value(const T* y, const T* params, T* in, core::Status& first) const {
    using St = StageAt<I>;
    if constexpr (I == 0) {
      keep_first<T>(first, std::get<I>(stages_).unproject(y, params + kParamOffsets[I], in), I, St::kName);
    } else {
      T x[St::kIn]{};
      keep_first<T>(first, std::get<I>(stages_).unproject(y, params + kParamOffsets[I], x), I, St::kName);
      unproject_value<I - 1>(x, params, in, first);
    }
  }

  Stages stages_{};
};

}  // namespace iso::camera
