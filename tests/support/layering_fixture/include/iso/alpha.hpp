#pragma once
// Fixture: alpha may include nobody. Three deliberate violations follow.
#include "iso/beta.hpp"          // 1: alpha does not depend on beta
#include <GeographicLib/Geoid.hpp>  // 2: undeclared third-party header
#include <vector>
