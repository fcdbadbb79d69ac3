#pragma once
// Private to module camera: the Brown-type corrections on reduced image coordinates shared by
// distortion::Brown (thesis eq 4.3.1) and distortion::Australis (Fraser's ordering).
//   L = K1 r^2 + K2 r^4 + K3 r^6
//   dx = xb L + Qx (r^2 + 2 xb^2) + 2 Qy xb yb [+ B1 xb + B2 yb]
//   dy = yb L + Qy (r^2 + 2 yb^2) + 2 Qx xb yb
// with (Qx, Qy) = (P2, P1) for the thesis and (P1, P2) for Australis; out = in + kSign * delta.
#include <array>
#include <string_view>

#include "iso/core/jacobian.hpp"
#include "iso/core/status.hpp"

namespace iso::camera::detail {

template <bool kAffinity, int kN>
constexpr std::array<std::string_view, kN> brown_names() {
  if constexpr (kAffinity) {
    return {"K1", "K2", "K3", "P1", "P2", "B1", "B2"};
  } else {
    return {"K1", "K2", "K3", "P1", "P2"};
  }
}

/// params: K1 K2 K3 P1 P2 [B1 B2]. d_out_d_in 2x2, d_out_d_p 2 x (5 or 7).
template <bool kSwapP, int kSign, bool kAffinity, class T, class JIn, class JPar>
inline core::Status brown_family(const T* in, const T* p, T* out, JIn d_out_d_in, JPar d_out_d_p) {
  constexpr int kNp = kAffinity ? 7 : 5;
  const T& xb = in[0];
  const T& yb = in[1];
  const T& k1 = p[0];
  const T& k2 = p[1];
  const T& k3 = p[2];
  const T& qx = kSwapP ? p[3] : p[4];
  const T& qy = kSwapP ? p[4] : p[3];
  const T r2 = xb * xb + yb * yb;
  const T r4 = r2 * r2;
  const T L = r2 * (k1 + r2 * (k2 + r2 * k3));
  const T xy2 = T(2) * xb * yb;
  T dx = xb * L + qx * (r2 + T(2) * xb * xb) + qy * xy2;
  T dy = yb * L + qy * (r2 + T(2) * yb * yb) + qx * xy2;
  if constexpr (kAffinity) dx = dx + p[5] * xb + p[6] * yb;
  const T sg = T(kSign);
  out[0] = xb + sg * dx;
  out[1] = yb + sg * dy;
  if constexpr (core::kWantsJacobian<JIn>) {
    if (d_out_d_in != nullptr) {
      const T lp2 = T(2) * (k1 + r2 * (T(2) * k2 + T(3) * k3 * r2));  // 2 dL/dr2
      T a = L + lp2 * xb * xb + T(6) * qx * xb + T(2) * qy * yb;
      T b = lp2 * xb * yb + T(2) * qx * yb + T(2) * qy * xb;
      T c = lp2 * xb * yb + T(2) * qy * xb + T(2) * qx * yb;
      T d = L + lp2 * yb * yb + T(6) * qy * yb + T(2) * qx * xb;
      if constexpr (kAffinity) {
        a = a + p[5];
        b = b + p[6];
      }
      d_out_d_in[0] = T(1) + sg * a;
      d_out_d_in[1] = sg * b;
      d_out_d_in[2] = sg * c;
      d_out_d_in[3] = T(1) + sg * d;
    }
  }
  if constexpr (core::kWantsJacobian<JPar>) {
    if (d_out_d_p != nullptr) {
      T* jx = d_out_d_p;
      T* jy = d_out_d_p + kNp;
      jx[0] = sg * xb * r2; jx[1] = sg * xb * r4; jx[2] = sg * xb * r4 * r2;
      jy[0] = sg * yb * r2; jy[1] = sg * yb * r4; jy[2] = sg * yb * r4 * r2;
      const T tx = sg * (r2 + T(2) * xb * xb), ty = sg * (r2 + T(2) * yb * yb), txy = sg * xy2;
      // columns 3, 4 are P1, P2
      jx[kSwapP ? 3 : 4] = tx;  jx[kSwapP ? 4 : 3] = txy;
      jy[kSwapP ? 4 : 3] = ty;  jy[kSwapP ? 3 : 4] = txy;
      if constexpr (kAffinity) {
        jx[5] = sg * xb; jx[6] = sg * yb;
        jy[5] = T(0); jy[6] = T(0);
      }
    }
  }
  return {};
}

}  // namespace iso::camera::detail
