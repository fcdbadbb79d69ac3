#pragma once
/// \file
/// `Camera<Model, T>`: a camera model (any stage or Chain) with its parameter values, their names
/// (`kParamNames`) and a per-parameter fixed/free mask for self-calibration (e.g. estimate only
/// c, x0, y0, K1, K2 as in the thesis' Tab. 7.6: `cam.free_only({"c", "x0", "y0", "K1", "K2"})`).
/// A solver reads `free_mask()` / `free_indices()` (e.g. for a subset manifold); the camera itself
/// never changes fixed parameters.

#include <array>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera {

template <class Model, class T = double>
class Camera {
 public:
  static constexpr int kNumParams = Model::kNumParams;
  static constexpr int kIn = Model::kIn;
  static constexpr int kOut = Model::kOut;
  static constexpr std::array<std::string_view, kNumParams> kParamNames = Model::kParamNames;
  using Params = std::array<T, (kNumParams > 0 ? kNumParams : 1)>;

  Camera() { free_.fill(true); params_.fill(T(0)); }
  explicit Camera(Model model, const Params& params = {}) : model_(std::move(model)), params_(params) { free_.fill(true); }

  const Model& model() const { return model_; }
  Model& model() { return model_; }
  const T* params() const { return params_.data(); }
  T* params() { return params_.data(); }
  const Params& param_array() const { return params_; }

  /// Index of a parameter name, or not_found listing the valid names.
  static core::Result<int> index_of(std::string_view name) {
    for (int i = 0; i < kNumParams; ++i)
      if (kParamNames[i] == name) return i;
    std::string valid;
    for (int i = 0; i < kNumParams; ++i) valid += (i ? ", " : "") + std::string(kParamNames[i]);
    return core::Status::not_found("camera parameter '" + std::string(name) + "' does not exist (valid: " + valid + ")");
  }
  core::Result<T> get(std::string_view name) const {
    auto i = index_of(name);
    if (!i) return i.status();
    return params_[*i];
  }
  core::Status set(std::string_view name, const T& value) {
    auto i = index_of(name);
    if (!i) return i.status();
    params_[*i] = value;
    return {};
  }

  /// Fixed/free mask.
  core::Status set_fixed(std::string_view name, bool fixed = true) {
    auto i = index_of(name);
    if (!i) return i.status();
    free_[*i] = !fixed;
    return {};
  }
  void fix_all() { free_.fill(false); }
  void free_all() { free_.fill(true); }
  /// Free exactly the named parameters, fix all others (not_found on an unknown name, mask unchanged).
  core::Status free_only(std::initializer_list<std::string_view> names) {
    std::array<bool, (kNumParams > 0 ? kNumParams : 1)> mask{};
    for (auto n : names) {
      auto i = index_of(n);
      if (!i) return i.status();
      mask[*i] = true;
    }
    free_ = mask;
    return {};
  }
  bool is_free(int i) const { return free_[i]; }
  const std::array<bool, (kNumParams > 0 ? kNumParams : 1)>& free_mask() const { return free_; }
  std::vector<int> free_indices() const {
    std::vector<int> out;
    for (int i = 0; i < kNumParams; ++i)
      if (free_[i]) out.push_back(i);
    return out;
  }
  int num_free() const { return static_cast<int>(free_indices().size()); }

  /// Model::project with this camera's parameters. d_out_d_in kOut x kIn, d_out_d_params kOut x kNumParams
  /// (all parameters; pick the free columns with free_indices()).
  template <class JIn = core::NoJac, class JPar = core::NoJac>
  core::Status project(const T* in, T* out, JIn d_out_d_in = {}, JPar d_out_d_params = {}) const {
    return model_.project(in, params_.data(), out, d_out_d_in, d_out_d_params);
  }
  /// Model::unproject (a ray for 3 -> 2 models).
  core::Status unproject(const T* out, T* in) const { return model_.unproject(out, params_.data(), in); }

 private:
  Model model_{};
  Params params_{};
  std::array<bool, (kNumParams > 0 ? kNumParams : 1)> free_{};
};

}  // namespace iso::camera
