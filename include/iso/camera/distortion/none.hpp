#pragma once
/// \file
/// `None`: no distortion (identity on 2D coordinates, no parameters). Direction: exact.

#include <array>
#include <string_view>

#include "iso/camera/stage.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::distortion {

struct None {
  static constexpr std::string_view kName = "none";
  static constexpr int kIn = 2, kOut = 2, kNumParams = 0;
  static constexpr std::array<std::string_view, 0> kParamNames{};
  static constexpr Direction kDirection = Direction::kExact;

  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status project(const T* in, const T* /*params*/, T* out, JIn d_out_d_in = {}, JPar = {}) {
    out[0] = in[0];
    out[1] = in[1];
    if constexpr (core::kWantsJacobian<JIn>) {
      if (d_out_d_in != nullptr) {
        d_out_d_in[0] = T(1); d_out_d_in[1] = T(0); d_out_d_in[2] = T(0); d_out_d_in[3] = T(1);
      }
    }
    return {};
  }

  template <class T, class JIn = core::NoJac, class JPar = core::NoJac>
  static core::Status unproject(const T* in, const T* params, T* out, JIn d_out_d_in = {}, JPar jp = {}) {
    return project(in, params, out, d_out_d_in, jp);
  }
};

}  // namespace iso::camera::distortion
