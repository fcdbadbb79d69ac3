// iso_demo: placeholder for the main job until `iso_adjust` and the embedded demo project exist
// (issue "Project files, readers/writers, reports and the iso_adjust command").
// It exercises the foundation: units and time conversions, and the error vocabulary.
#include <cstdio>

#include <iso/iso.hpp>

int main() {
  namespace core = iso::core;
  std::printf("iso %s demo (placeholder for iso_adjust)\n", "0.1.0");
  std::printf("  boresight kappa 0.942 deg = %.9f rad = %.6f gon\n", core::deg_to_rad(0.942),
              core::rad_to_gon(core::deg_to_rad(0.942)));
  const auto t = core::from_utc({2015, 6, 17, 10, 30, 0.0});
  if (!t.ok()) {
    std::fprintf(stderr, "%s\n", t.status().to_string().c_str());
    return 1;
  }
  const auto wt = core::to_week_time(*t);
  std::printf("  2015-06-17T10:30:00 UTC = GPS week %d, %.1f s of week\n", wt.week, wt.sow);
  const core::InputError e{"gcp.txt", 12, 3, "sigma_z", "-0.01", "must be positive"};
  std::printf("  an input error reads: %s\n", e.what().c_str());
  return 0;
}
