#pragma once
/// \file
/// Frame tags (thesis Tab. 2.2). A tag is an empty type with a name and a dimension; typed vectors,
/// points, rotations and transforms carry their frames as template parameters so that mixing frames
/// is a compile error, not a wrong number.
///
/// | tag             | thesis | axes                                                              |
/// |-----------------|--------|-------------------------------------------------------------------|
/// | `Image`         | c'     | 2D, x right, y up, origin at the principal point reference [mm]  |
/// | `Camera`        | c      | x, y parallel to c', z out of the back (the camera looks along -z) |
/// | `Body`          | b      | IMU: x forward, y right, z down                                   |
/// | `Ecef`          | e      | Earth-centred, Earth-fixed                                        |
/// | `LocalLevelNed` | l      | north, east, down at a point                                      |
/// | `LocalLevelEnu` | l      | east, north, up at a point                                        |
/// | `Mapping`       | m      | local Cartesian tangent plane or map projection + ellipsoidal h  |
///
/// Users may add tags (e.g. a second camera, an antenna frame): any type with
/// `static constexpr std::string_view kName` and `static constexpr int kDimension` (2 or 3).

#include <string_view>
#include <type_traits>

namespace iso::frames {

/// Image coordinate system c' (2D). Not an endpoint of a Rotation or Transform (3D only).
struct Image {
  static constexpr std::string_view kName = "c'";
  static constexpr int kDimension = 2;
};
/// Camera frame c: origin at the projection centre, x, y parallel to c', z = x cross y (backwards).
struct Camera {
  static constexpr std::string_view kName = "c";
  static constexpr int kDimension = 3;
};
/// Body frame b (IMU): x forward, y right, z down.
struct Body {
  static constexpr std::string_view kName = "b";
  static constexpr int kDimension = 3;
};
/// Earth-centred, Earth-fixed frame e.
struct Ecef {
  static constexpr std::string_view kName = "e";
  static constexpr int kDimension = 3;
};
/// Local-level frame l, north-east-down, at a point.
struct LocalLevelNed {
  static constexpr std::string_view kName = "l(NED)";
  static constexpr int kDimension = 3;
};
/// Local-level frame l, east-north-up, at a point.
struct LocalLevelEnu {
  static constexpr std::string_view kName = "l(ENU)";
  static constexpr int kDimension = 3;
};
/// Mapping frame m (local Cartesian or projected, ellipsoidal heights).
struct Mapping {
  static constexpr std::string_view kName = "m";
  static constexpr int kDimension = 3;
};

namespace detail {
template <class F, class = void>
struct IsFrame : std::false_type {};
template <class F>
struct IsFrame<F, std::void_t<decltype(F::kName), decltype(F::kDimension)>> : std::true_type {};
}  // namespace detail

/// True for frame tags (types with kName and kDimension).
template <class F>
inline constexpr bool kIsFrame = detail::IsFrame<F>::value;

/// True for 3D frame tags: valid endpoints of Rotation and Transform.
template <class F>
constexpr bool is_frame3() {
  if constexpr (kIsFrame<F>) {
    return F::kDimension == 3;
  } else {
    return false;
  }
}
template <class F>
inline constexpr bool kIsFrame3 = is_frame3<F>();

}  // namespace iso::frames
