#pragma once
/// \file
/// The Ceres dual number used to instantiate iso kernels for automatic differentiation.

#include <ceres/jet.h>

#include "iso/core/scalar_traits.hpp"

namespace iso::ceres {

/// ceres::Jet<double, N>: value part `a`, derivative part `v` (N partial derivatives).
template <int N>
using Jet = ::ceres::Jet<double, N>;

static_assert(core::kIsJet<Jet<1>>, "ceres::Jet must be recognised by iso::core::kIsJet");

}  // namespace iso::ceres
