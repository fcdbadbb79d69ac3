// Minimal integrator program, so that a broken install (missing header, wrong include dir, missing
// component) fails to build. The find_package build includes the umbrella header (every installed
// public header); the ceres-component and add_subdirectory builds check only their wiring and
// include the core facade (plus the Ceres module): parsing the umbrella takes ~30 s per build.
#ifdef ISO_CONSUMER_UMBRELLA
#include <iso/iso.hpp>
#else
#include <iso/core.hpp>
#endif
#ifdef ISO_CONSUMER_WITH_CERES
#include <iso/ceres.hpp>
#endif
#include <cmath>
#include <cstdio>

int main() {
  const double right_angle = iso::core::gon_to_rad(100.0);
  const iso::core::Status s = iso::core::Status::out_of_domain("consumer check");
  if (std::abs(right_angle - iso::core::kPi<double> / 2) > 1e-15 || s.ok()) return 1;
#ifdef ISO_CONSUMER_WITH_CERES
  std::puts("iso consumer ok (ceres)");
#else
  std::puts("iso consumer ok");
#endif
  return 0;
}
