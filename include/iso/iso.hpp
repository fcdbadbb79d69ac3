#pragma once
/// \file
/// Umbrella header of iso: every module except the optional Ceres backend (`#include <iso/ceres.hpp>`
/// and link `iso::ceres` for that). Prefer the module facades (`iso/lie.hpp`, `iso/camera.hpp`, ...)
/// in code that cares about compile time.

#include "iso/core.hpp"
#include "iso/geodesy.hpp"
#include "iso/camera.hpp"
#include "iso/lie.hpp"
#include "iso/solve.hpp"
#include "iso/frames.hpp"
#include "iso/trajectory.hpp"
#include "iso/observation.hpp"
#include "iso/method.hpp"
#include "iso/imu.hpp"
#include "iso/simulation.hpp"
#include "iso/io.hpp"
#include "iso/report.hpp"
