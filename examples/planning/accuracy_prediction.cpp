// Accuracy prediction before the flight (thesis §8.3, Fig. 2.18, Tab. 7.11): a single-strip corridor
// (simulation preset "fw1-corridor", shortened to 600 m) with 4 GCPs, two across the strip at each end.
// Estimated: EO of every image and the tie/control points, in one noise-free bundle adjustment per
// configuration; the object-point precision (sigma X, Y, Z and a precision map) comes from its
// cofactor matrix. Fixed: camera IO, lever-arm (calibrated system); the boresight is estimated where
// the preset frees it. Observations: image points (1 px), GCPs (1 cm), and, per configuration, GNSS
// positions (2/2/4 cm) and IMU attitudes (0.014 deg). Backend: Levenberg-Marquardt, dense Schur.
// A 10-run Monte Carlo of noisy adjustments checks the GCP-only prediction.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "iso/planning/accuracy_prediction.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "orient_backends.hpp"

namespace pl = iso::planning;
namespace m = iso::method;

// The adjustment: method::orient with LM + dense Schur, instantiated once in iso_example_orient.
iso::core::Result<m::OrientationResult> adjust(const m::ImageBlock& b, const m::OrientationConfig& c) {
  return iso_examples::orient("lm-schur-dense", b, c);
}

int main() {
  auto o = iso::simulation::preset("fw1-corridor");
  if (!o.ok()) return 1;
  o->area_length_m = 600;
  o->tie_spacing_m = 30;
  o->num_check = 0;
  auto sim = iso::simulation::simulate(*o);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  m::ImageBlock nf = pl::noise_free_block(*sim);
  // GCP layout of Fig. 2.18: two GCPs across the strip at each end (corners of the tie points' extent).
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : nf.points)
    if (p.role == m::PointRole::kTie)
      x0 = std::min(x0, p.x_in_m.x()), x1 = std::max(x1, p.x_in_m.x()), y0 = std::min(y0, p.x_in_m.y()),
      y1 = std::max(y1, p.x_in_m.y());
  if (auto s = pl::set_control_layout(nf, {{x0, y0}, {x0, y1}, {x1, y0}, {x1, y1}}, Eigen::Vector3d::Constant(0.01), 40);
      !s.ok()) {
    std::fprintf(stderr, "%s\n", s.to_string().c_str());
    return 1;
  }
  std::printf("corridor: %zu images, %zu points, %zu image measurements\n\n", nf.images.size(), nf.points.size(),
              nf.measurements.size());
  std::printf("%-26s  RMS sigma X/Y/Z [mm]    max sigma X/Y/Z [mm]\n", "configuration");
  pl::AccuracyPrediction gcp_only;
  for (const auto& cfg : {m::OrientationConfig::indirect_so(), m::OrientationConfig::iso_absolute_position(),
                          m::OrientationConfig::iso_full_aerial_control()}) {
    auto p = pl::predict_accuracy(nf, cfg, adjust, 60.0);
    if (!p.ok()) {
      std::fprintf(stderr, "%s\n", p.status().to_string().c_str());
      return 1;
    }
    std::printf("%-26s  %6.1f %6.1f %6.1f    %6.1f %6.1f %6.1f\n", cfg.name.c_str(), 1e3 * p->rms_sigma_m.x(),
                1e3 * p->rms_sigma_m.y(), 1e3 * p->rms_sigma_m.z(), 1e3 * p->max_sigma_m.x(), 1e3 * p->max_sigma_m.y(),
                1e3 * p->max_sigma_m.z());
    if (cfg.name == "indirect_so") gcp_only = *p;
  }
  std::printf("\nprecision map, GCPs only: sigma Z [mm] per 60 m cell along the corridor\n");
  for (int c = 0; c < gcp_only.map.cols; ++c) {
    double s2 = 0;
    int n = 0;
    for (int r = 0; r < gcp_only.map.rows; ++r)
      if (gcp_only.map.count[static_cast<std::size_t>(r * gcp_only.map.cols + c)] > 0) {
        s2 += std::pow(gcp_only.map.at(c, r).z(), 2);
        ++n;
      }
    const double x = gcp_only.map.x_min + (c + 0.5) * gcp_only.map.cell_m;
    if (n == 0) std::printf("  x = %6.0f m: -\n", x);
    else std::printf("  x = %6.0f m: %.1f\n", x, 1e3 * std::sqrt(s2 / n));
  }
  auto mc = pl::monte_carlo_accuracy(nf, m::OrientationConfig::indirect_so(), adjust, 10, 3);
  if (!mc.ok()) {
    std::fprintf(stderr, "%s\n", mc.status().to_string().c_str());
    return 1;
  }
  std::printf("\nMonte Carlo (10 noisy adjustments, GCPs only): RMS error X/Y/Z %.1f %.1f %.1f mm\n",
              1e3 * mc->rms_error_m.x(), 1e3 * mc->rms_error_m.y(), 1e3 * mc->rms_error_m.z());
  return 0;
}
