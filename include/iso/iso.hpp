#pragma once
/// \file
/// Umbrella header of iso: every module except the optional Ceres backend (`#include <iso/ceres.hpp>`
/// and link `iso::ceres` for that). Prefer the module facades (`iso/lie.hpp`, `iso/camera.hpp`, ...)
/// in code that cares about compile time.

#include "iso/core.hpp"
