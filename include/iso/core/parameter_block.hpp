#pragma once
/// \file
/// Parameter-block descriptors: what a solver must know about a block of unknowns, derived from the
/// observation types alone (size in the ambient space, size of the tangent space, manifold kind).

#include <string_view>

namespace iso::core {

/// The manifold a parameter block lives on. The storage conventions are fixed:
/// - kEuclidean: R^n, plus is addition.
/// - kSO3: rotation stored as an angle-axis vector (3), updated on the right,
///   R <- R exp([delta]) with delta in R^3 (body-frame / local perturbation).
/// - kUnitQuaternion: (w, x, y, z) Hamilton, unit norm, tangent 3, right perturbation.
/// - kSE3AngleAxis: (angle-axis(3), translation(3)), tangent 6, rotation and translation updated
///   independently (R <- R exp([d_r]), t <- t + d_t); this is the pose parametrisation of BAL.
/// - kSphere: unit vector in R^n, tangent n-1.
enum class ManifoldKind { kEuclidean, kSO3, kUnitQuaternion, kSE3AngleAxis, kSphere };

constexpr std::string_view to_string(ManifoldKind kind) noexcept {
  switch (kind) {
    case ManifoldKind::kEuclidean: return "euclidean";
    case ManifoldKind::kSO3: return "so3";
    case ManifoldKind::kUnitQuaternion: return "unit_quaternion";
    case ManifoldKind::kSE3AngleAxis: return "se3_angle_axis";
    case ManifoldKind::kSphere: return "sphere";
  }
  return "unknown";
}

/// Tangent size implied by a manifold kind for an ambient size.
constexpr int tangent_size_of(ManifoldKind kind, int size) noexcept {
  switch (kind) {
    case ManifoldKind::kEuclidean: return size;
    case ManifoldKind::kSO3: return 3;
    case ManifoldKind::kUnitQuaternion: return 3;
    case ManifoldKind::kSE3AngleAxis: return 6;
    case ManifoldKind::kSphere: return size - 1;
  }
  return size;
}

/// Compile-time descriptor of one parameter block.
template <int kSizeV, ManifoldKind kKindV = ManifoldKind::kEuclidean>
struct Block {
  static constexpr int kSize = kSizeV;
  static constexpr ManifoldKind kKind = kKindV;
  static constexpr int kTangentSize = tangent_size_of(kKindV, kSizeV);
  static_assert(kSizeV > 0, "a parameter block has at least one element");
  static_assert(kKindV != ManifoldKind::kSO3 || kSizeV == 3, "SO(3) blocks are angle-axis, size 3");
  static_assert(kKindV != ManifoldKind::kUnitQuaternion || kSizeV == 4, "quaternion blocks have size 4");
  static_assert(kKindV != ManifoldKind::kSE3AngleAxis || kSizeV == 6, "SE(3) blocks have size 6");
};

/// Common descriptors.
using EuclideanBlock3 = Block<3>;
using RotationBlock = Block<3, ManifoldKind::kSO3>;
using QuaternionBlock = Block<4, ManifoldKind::kUnitQuaternion>;
using PoseBlock = Block<6, ManifoldKind::kSE3AngleAxis>;

/// Run-time descriptor (what a solver stores per block).
struct BlockInfo {
  int size = 0;
  int tangent_size = 0;
  ManifoldKind kind = ManifoldKind::kEuclidean;

  template <class B>
  static constexpr BlockInfo of() noexcept {
    return BlockInfo{B::kSize, B::kTangentSize, B::kKind};
  }
  friend constexpr bool operator==(const BlockInfo& a, const BlockInfo& b) noexcept {
    return a.size == b.size && a.tangent_size == b.tangent_size && a.kind == b.kind;
  }
  friend constexpr bool operator!=(const BlockInfo& a, const BlockInfo& b) noexcept { return !(a == b); }
};

}  // namespace iso::core
