#pragma once
/// \file
/// Module `core`: the vocabulary every other iso module speaks.
///
/// - Scalars (`scalar_traits.hpp`): kernels are templates on T = float, double or ceres::Jet;
///   `value_of(x)` gives the real part for branching only, `kIsJet<T>` recognises dual numbers
///   structurally (core never includes Ceres).
/// - Errors (`status.hpp`, `input_error.hpp`): `Status` (ok, or code + message), `Result<V>`, and
///   `InputError` with source, line, column, field and offending value. Library code never throws
///   for bad input, never prints, never aborts.
/// - Jacobians (`jacobian.hpp`): out-parameters are `T*` (row-major, rows = outputs) or `NoJac`;
///   `if constexpr (kWantsJacobian<J>)` keeps value-only calls free.
/// - Parameter blocks (`parameter_block.hpp`): `Block<Size, ManifoldKind>` descriptors that solvers
///   read from observation types.
/// - Units (`units.hpp`): SI and radians inside; deg/gon/mm/px only at the edges, with suffixes.
/// - Time (`time.hpp`): `GpsSeconds` (continuous GPS scale), GPS week/SOW and UTC conversions.
/// - Text (`text.hpp`): locale-independent number parsing (whole field, NaN/inf/range rejected,
///   messages naming the reason) and shortest round-trip formatting, whitespace fields with
///   1-based columns, a token stream and a line cursor with line/column, trim/iequals, whole-file
///   read/write with io_error naming the path. Every reader of iso is built on it.
///
/// Example:
/// \code
///   #include <iso/core.hpp>
///   double omega = iso::core::gon_to_rad(100.0);          // pi/2
///   iso::core::Status s = iso::core::Status::out_of_domain("latitude 91 deg > 90 deg");
///   if (!s.ok()) std::cerr << s.to_string() << '\n';       // "out_of_domain: latitude 91 deg > 90 deg"
/// \endcode

#include "iso/core/input_error.hpp"
#include "iso/core/jacobian.hpp"
#include "iso/core/parameter_block.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/time.hpp"
#include "iso/core/units.hpp"
