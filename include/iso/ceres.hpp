#pragma once
/// \file
/// Module `ceres` (optional, target `iso::ceres`, present when Ceres is found): the Ceres Solver
/// backend. It builds the same problems as iso's own solvers from the same observation types
/// (autodiff from their templated functors, manifolds from their block descriptors).
///
/// Inside namespace iso, `ceres` names this module: Ceres itself is always spelled `::ceres`.

#include "iso/ceres/jet.hpp"
