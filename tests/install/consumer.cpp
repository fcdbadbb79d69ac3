// Minimal integrator program: includes the umbrella header (and the Ceres module when asked) and
// uses a few types, so that a broken install (missing header, wrong include dir) fails to build.
#include <iso/iso.hpp>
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
