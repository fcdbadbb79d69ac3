#pragma once
/// \file
/// Module `camera`: camera models as compositions of stages (DESIGN.md section 4). Depends on core
/// only: it knows nothing of poses or frames, so every projection takes a point already in the
/// camera frame. Two exceptions take the pose as plain numbers: `BalSnavely` (the BAL camera with its
/// angle-axis pose, so BAL files are read unchanged) and the fused thesis kernel `CollinearityBrown`
/// (rotation matrix R_c^m and projection centre X0 as arrays).
///
/// Stages (`stage.hpp`): R^kIn -> R^kOut with kNumParams named parameters, `project` (prediction
/// direction) and `unproject` (measurement direction), optional row-major Jacobians w.r.t. input and
/// parameters (`core::NoJac` default: value-only calls cost nothing), templated on T (float, double,
/// ceres::Jet), returning `core::Status` naming the cause and the domain.
/// - projection/: Perspective (+z, CV), Collinearity (eq 4.2.1: c, x0, y0 mm, -z, y up),
///   PrincipalDistance (c only: reduced coordinates), Equidistant (fisheye), Bal (f, k1, k2, -z).
/// - distortion/: None; Brown<> (thesis eq 4.3.1, corrects the measurement, optional B1 B2);
///   Australis<> (Fraser ordering and sign, corrects the measurement); OpenCv (k1..k6, p1, p2,
///   s1..s4 in distCoeffs order, distorts the prediction); KannalaBrandt (k1..k4, distorts the
///   prediction). Each provides the closed form in its natural direction and a Newton inverse with
///   convergence status (InverseOptions) in the other.
/// - intrinsics/: FocalCentre (fx fy cx cy), PrincipalPoint (x0 y0).
/// - sensor.hpp: Sensor (image size, pixel size, mm <-> px, pixel-centre convention, y flip).
/// - chain.hpp: Chain<S...> (a stage; chain rule at compile time). models.hpp: ready-made chains.
/// - camera.hpp: Camera<Model, T> (values, kParamNames, fixed/free mask). registry.hpp: name -> model.
///
/// Conventions: photogrammetric models use the thesis frames (camera looks along -z, image x right,
/// y up, mm); computer-vision models +z and pixels (row down). "distorts the prediction" stages are
/// applied to the prediction, "corrects the measurement" stages to the measurement (the thesis' Brown:
/// residual = PrincipalDistance(N) - Brown::unproject(x_meas - x0), exactly eq 4.2.1).
///
/// Example:
/// \code
///   #include <iso/camera.hpp>
///   using namespace iso::camera;
///   Camera<PhotogrammetricBrown> cam(make_photogrammetric_brown(Sensor::square(4912, 3264, 4.78e-3)),
///       {15.8777, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5, -0.1694, 0.1190});
///   const double n[3] = {1.0, -0.5, -10.0};   // point in the camera frame (looks along -z)
///   double px[2];
///   iso::core::Status s = cam.project(n, px);  // pixels (column, row), Brown inverted by Newton
///   cam.free_only({"c", "x0", "y0", "K1", "K2"}).ignore();  // self-calibration subset (Tab. 7.6)
/// \endcode

#include "iso/camera/bal_snavely.hpp"
#include "iso/camera/camera.hpp"
#include "iso/camera/chain.hpp"
#include "iso/camera/collinearity_brown.hpp"
#include "iso/camera/distortion/aicon.hpp"
#include "iso/camera/distortion/australis.hpp"
#include "iso/camera/distortion/brown.hpp"
#include "iso/camera/distortion/kannala_brandt.hpp"
#include "iso/camera/distortion/none.hpp"
#include "iso/camera/distortion/open_cv.hpp"
#include "iso/camera/intrinsics/focal_centre.hpp"
#include "iso/camera/intrinsics/principal_point.hpp"
#include "iso/camera/models.hpp"
#include "iso/camera/projection/bal.hpp"
#include "iso/camera/projection/collinearity.hpp"
#include "iso/camera/projection/equidistant.hpp"
#include "iso/camera/projection/perspective.hpp"
#include "iso/camera/projection/principal_distance.hpp"
#include "iso/camera/registry.hpp"
#include "iso/camera/sensor.hpp"
#include "iso/camera/stage.hpp"
