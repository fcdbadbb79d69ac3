#pragma once
/// \file
/// Module `lie`: rotations and rigid motions for photogrammetry, as raw-pointer kernels templated on
/// the scalar (float, double, ceres::Jet) plus thin Eigen conveniences.
///
/// Conventions (binding for the whole library):
/// - Rotation vector (angle-axis) w: θ = |w| rad, axis w/θ, R(w) = exp([w]x), active (p' = R p).
///   This is also Ceres' AngleAxisRotatePoint and the BAL convention (bal.hpp).
/// - Matrices row-major R[3*row+col]; Jacobians d_out_d_in row-major (rows = outputs).
/// - Manifold kSO3: right perturbation, plus(w, δ) = log(exp(w) exp(δ)); log returns |w| in [0, π].
///   kSE3AngleAxis: pose (w, t), x_a = R(w) x_b + t, rotation and translation perturbed separately.
/// - Quaternions (w, x, y, z), Hamilton, q and -q equal.
/// - Named Euler conventions, never bare triplets: `from_opk(omega, phi, kappa)` = R_c^m
///   (eq 4.2.2) and `from_rpy_ned(roll, pitch, yaw)` = R_b^l(NED) (eqs 2.6.1-2.6.2); their inverses
///   `to_opk`, `to_rpy_ned` return a Status and follow a documented gimbal-lock choice.
/// - Kernels are safe near θ = 0 (Taylor series with exact Jet derivatives) and near θ = π.
///
/// Headers:
/// - `so3.hpp`: skew, exp/log, rotate (+ Jacobians), compose/inverse, plus/minus, right Jacobians.
/// - `se3.hpp`: pose act (+ Jacobians), compose, inverse, group exp/log, manifold plus/minus.
/// - `quaternion.hpp`: product, conversions to/from angle-axis and rotation matrices (Shepperd).
/// - `bal.hpp`: BAL / Ceres camera_from_world pose <-> photogrammetric EO (R_c^m, X0).
/// - `elementary.hpp`, `mat3.hpp`: rot_x/rot_y/rot_z (active), small 3x3 helpers.
/// - `opk.hpp`, `rpy.hpp`, `gimbal_lock.hpp`: named Euler conventions.
/// - `enu_ned.hpp`: ENU <-> NED axis swap of vectors and rotations.
/// - `rotation_mean.hpp`: weighted chordal and geodesic (Karcher) means.
/// - `interpolation.hpp`: geodesic interpolation (slerp).
///
/// Example:
/// \code
///   #include <iso/lie.hpp>
///   namespace lie = iso::lie;
///   double w[3] = {0, 0, 1.5707963267948966};       // 90 deg about z
///   double p[3] = {1, 0, 0}, q[3], d_q_d_w[9];
///   lie::so3_rotate(w, p, q, d_q_d_w);               // q = (0, 1, 0), d_q_d_w 3x3
///   double R[9];
///   lie::from_opk(0.0, 0.0, 0.5, R);                 // R_c^m, kappa = 0.5 rad
///   lie::Opk<double> opk;
///   iso::core::Status s = lie::to_opk(R, &opk);      // opk.kappa == 0.5
/// \endcode

#include "iso/lie/bal.hpp"
#include "iso/lie/elementary.hpp"
#include "iso/lie/enu_ned.hpp"
#include "iso/lie/gimbal_lock.hpp"
#include "iso/lie/interpolation.hpp"
#include "iso/lie/mat3.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/quaternion.hpp"
#include "iso/lie/rotation_mean.hpp"
#include "iso/lie/rpy.hpp"
#include "iso/lie/se3.hpp"
#include "iso/lie/so3.hpp"
