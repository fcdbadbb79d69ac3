#pragma once
#include "iso/beta/detail/impl.hpp"  // 3: another module's detail/ (and alpha may not use beta)
