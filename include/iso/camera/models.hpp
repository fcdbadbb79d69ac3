#pragma once
/// \file
/// Ready-made camera models (chains of stages). Point in the camera frame -> pixels.
/// - `PhotogrammetricBrown` (thesis, eqs 4.2.1 + 4.3.1, Tab. 6.7): camera looking along -z,
///   PrincipalDistance(c) -> Brown(K1 K2 K3 P1 P2; corrects the measurement, so `project` inverts it)
///   -> PrincipalPoint(x0 y0) -> Sensor (mm, y up -> pixel column/row). Parameters
///   c, K1, K2, K3, P1, P2, x0, y0 (mm units).
/// - `PhotogrammetricAustralis`: the same with Australis ordering/sign.
/// - `PhotogrammetricPinhole`: Collinearity(c x0 y0) -> Sensor.
/// - `OpenCvCamera`: Perspective -> OpenCv(12) -> FocalCentre(fx fy cx cy): cv::projectPoints.
/// - `PinholeCamera`: Perspective -> FocalCentre.
/// - `KannalaBrandtCamera`: Equidistant -> KannalaBrandt(k1..k4) -> FocalCentre (cv::fisheye).
/// - `BalCamera`: projection::Bal (f, k1, k2), pixels relative to the image centre, y up.
/// - `FovCamera`: Perspective -> Fov(omega) -> FocalCentre (COLMAP FOV, Devernay-Faugeras).
/// - `ThinPrismFisheyeCamera`: Equidistant -> ThinPrismFisheye(k1 k2 p1 p2 k3 k4 sx1 sy1) ->
///   FocalCentre (COLMAP THIN_PRISM_FISHEYE).

#include "iso/camera/chain.hpp"
#include "iso/camera/distortion/australis.hpp"
#include "iso/camera/distortion/brown.hpp"
#include "iso/camera/distortion/fov.hpp"
#include "iso/camera/distortion/kannala_brandt.hpp"
#include "iso/camera/distortion/open_cv.hpp"
#include "iso/camera/distortion/thin_prism_fisheye.hpp"
#include "iso/camera/intrinsics/focal_centre.hpp"
#include "iso/camera/intrinsics/principal_point.hpp"
#include "iso/camera/projection/bal.hpp"
#include "iso/camera/projection/collinearity.hpp"
#include "iso/camera/projection/equidistant.hpp"
#include "iso/camera/projection/perspective.hpp"
#include "iso/camera/projection/principal_distance.hpp"
#include "iso/camera/sensor.hpp"

namespace iso::camera {

using PhotogrammetricBrown =
    Chain<projection::PrincipalDistance, distortion::Brown<>, intrinsics::PrincipalPoint, Sensor>;
using PhotogrammetricAustralis =
    Chain<projection::PrincipalDistance, distortion::Australis<>, intrinsics::PrincipalPoint, Sensor>;
using PhotogrammetricPinhole = Chain<projection::Collinearity, Sensor>;
using OpenCvCamera = Chain<projection::Perspective, distortion::OpenCv, intrinsics::FocalCentre>;
using PinholeCamera = Chain<projection::Perspective, intrinsics::FocalCentre>;
using KannalaBrandtCamera = Chain<projection::Equidistant, distortion::KannalaBrandt, intrinsics::FocalCentre>;
using BalCamera = projection::Bal;
using FovCamera = Chain<projection::Perspective, distortion::Fov, intrinsics::FocalCentre>;
using ThinPrismFisheyeCamera =
    Chain<projection::Equidistant, distortion::ThinPrismFisheye, intrinsics::FocalCentre>;

/// A photogrammetric Brown camera on a given sensor.
inline PhotogrammetricBrown make_photogrammetric_brown(const Sensor& sensor) {
  return PhotogrammetricBrown({}, {}, {}, sensor);
}

}  // namespace iso::camera
