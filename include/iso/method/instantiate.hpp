#pragma once
/// \file
/// Explicit instantiation of the method layer's adjustment engine (the one behind `orient`, the
/// builder `Adjustment` and the calibration methods): include this header in exactly ONE
/// translation unit of a program, and compile every translation unit of that program with
/// `ISO_METHOD_EXTERN_TEMPLATES` (and `ISO_SOLVE_EXTERN_TEMPLATES`: this header instantiates the
/// solve engine too). The other translation units then see `extern template` declarations and do not
/// compile the engine (every observation type of every camera model, the stochastic output, the
/// reports): a TU that calls `orient` or `Adjustment::solve` compiles in seconds instead of about
/// 90 s (docs/engineering.md). The engine is not templated on the backend (`AnyBackend`), so one
/// instantiation serves every backend.
///
/// CMake: iso's build offers this as the static library `iso_instances` (installed as
/// `iso::instances`, an opt-in component compiled with the package's compiler and flags); an
/// integrator with other flags (e.g. -march=native, which changes Eigen's alignment) compiles it
/// in one of its own TUs:
/// \code
///   // iso_instances.cpp, compiled once:
///   #include <iso/method/instantiate.hpp>
///   // everywhere: target_compile_definitions(app PRIVATE ISO_SOLVE_EXTERN_TEMPLATES ISO_METHOD_EXTERN_TEMPLATES)
/// \endcode

#include "iso/method/adjustment.hpp"
#include "iso/method/orientation.hpp"
#include "iso/solve/instantiate.hpp"

namespace iso::method {

template class detail::OrientationEngineT<void>;

}  // namespace iso::method
