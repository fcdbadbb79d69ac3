#pragma once
// Test support: method::orient with Levenberg-Marquardt + dense Schur complement (the engine itself is
// compiled once in iso_instances; tests/support/orient.cpp, library iso_test_orient). A test TU that calls
// method::orient<Backend> itself costs ~90 s at -O2 and ~200 s under ASan; tests that need another
// backend (the backend comparisons) still instantiate it themselves.
#include "iso/core/status.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/solve/options.hpp"

namespace iso::test {

core::Result<method::OrientationResult> orient_lm(const method::ImageBlock& block, const method::OrientationConfig& config,
                                                  const solve::SolverOptions& options = {});

}  // namespace iso::test
