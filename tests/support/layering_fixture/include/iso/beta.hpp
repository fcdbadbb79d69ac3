#pragma once
// Fixture: beta depends on alpha (allowed) and includes its own detail (allowed).
#include "iso/alpha.hpp"
#include "iso/beta/detail/impl.hpp"
