#pragma once
/// \file
/// ENU <-> NED axis swap of local-level frames (Tab. 2.2): with E = [0 1 0; 1 0 0; 0 0 -1]
/// (E = Eᵀ = E⁻¹, det E = +1, a rotation by π about the horizontal bisector of north and east),
///
///     p_ned = E p_enu,   p_enu = E p_ned,   R_x^ned = E R_x^enu,   R_ned^x = R_enu^x E.

namespace iso::lie {

/// The constant swap matrix E (row-major); ned_from_enu == enu_from_ned == E.
template <class T>
void enu_ned_swap_matrix(T* E) {
  for (int i = 0; i < 9; ++i) E[i] = T(0);
  E[1] = T(1);
  E[3] = T(1);
  E[8] = T(-1);
}

/// p_ned = (n, e, d) from p_enu = (e, n, u). out may alias p.
template <class T>
void ned_from_enu(const T* p_enu, T* p_ned) {
  const T e = p_enu[0], n = p_enu[1], u = p_enu[2];
  p_ned[0] = n;
  p_ned[1] = e;
  p_ned[2] = -u;
}

/// p_enu = (e, n, u) from p_ned = (n, e, d). out may alias p.
template <class T>
void enu_from_ned(const T* p_ned, T* p_enu) {
  ned_from_enu(p_ned, p_enu);  // E is its own inverse
}

/// Change the target frame of a rotation: R_x^ned = E R_x^enu (also R_x^enu = E R_x^ned).
/// out may not alias R.
template <class T>
void swap_enu_ned_target(const T* to_from_x, T* out) {
  for (int j = 0; j < 3; ++j) {
    out[j] = to_from_x[3 + j];
    out[3 + j] = to_from_x[j];
    out[6 + j] = -to_from_x[6 + j];
  }
}

/// Change the source frame of a rotation: R_ned^x = R_enu^x E (also R_enu^x = R_ned^x E).
/// out may not alias R.
template <class T>
void swap_enu_ned_source(const T* x_from_from, T* out) {
  for (int i = 0; i < 3; ++i) {
    out[3 * i] = x_from_from[3 * i + 1];
    out[3 * i + 1] = x_from_from[3 * i];
    out[3 * i + 2] = -x_from_from[3 * i + 2];
  }
}

}  // namespace iso::lie
