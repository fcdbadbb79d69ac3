// user_group_distance: an adjustment composed with a user-defined observation group: a taped
// distance between two tie points (observation::Distance, eq: |X_b - X_a| - s) added to indirect
// SO as one more group of the builder (method::Adjustment::add) and reported by its name like the built-in groups
// (residual RMS, redundancy, data snooping). Estimated: EO, tie points. Fixed: camera IO.
// Observations: image points, GCPs, one distance (sigma 2 mm). Backend: iso LM + dense Schur. Data:
// simulated 'cr1' block; the distance is the true one, so the adjusted distance moves towards it.
#include <cstdio>
#include <string>

#include <iso/method/adjustment.hpp>
#include <iso/observation/distance.hpp>
#include <iso/simulation/block_simulator.hpp>

#include "orient_backends.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso::simulation::simulate(*iso::simulation::preset("cr1"));
  if (!sim.ok()) {
    std::fprintf(stderr, "simulation: %s\n", sim.status().to_string().c_str());
    return 1;
  }
  // two tie points about 60 m apart
  int a = -1, b = -1;
  const auto& pts = sim->truth.points;
  for (std::size_t p = 0; p < pts.size() && b < 0; ++p) {
    if (pts[p].role != m::PointRole::kTie) continue;
    if (a < 0) a = static_cast<int>(p);
    else if ((pts[p].x_in_m - pts[static_cast<std::size_t>(a)].x_in_m).norm() > 60) b = static_cast<int>(p);
  }
  if (b < 0) return 1;
  const double taped_m = (pts[static_cast<std::size_t>(b)].x_in_m - pts[static_cast<std::size_t>(a)].x_in_m).norm();

  // indirect SO, then the same composition with one more group: the taped distance
  m::Adjustment plain(sim->block, m::presets::indirect_so());
  const auto without = plain.solve(*iso_examples::backend("lm-schur-dense"));
  m::Adjustment taped(sim->block, m::presets::indirect_so());
  taped.add(m::UserGroup{"taped distance", [=](m::UserGroupContext& ctx) {
              iso::observation::Distance d;
              d.observed_m = taped_m;
              return ctx.add(d, Eigen::Matrix<double, 1, 1>::Constant(0.002), ctx.point(a), ctx.point(b));
            }});
  const auto with = taped.solve(*iso_examples::backend("lm-schur-dense"));
  if (!without.ok() || !with.ok()) {
    std::fprintf(stderr, "orient: %s\n", (!with.ok() ? with.status() : without.status()).to_string().c_str());
    return 2;
  }
  auto dist = [&](const m::OrientationResult& r) {
    return (r.adjusted.points[static_cast<std::size_t>(b)].x_in_m - r.adjusted.points[static_cast<std::size_t>(a)].x_in_m).norm();
  };
  std::printf("taped distance %s - %s: %.4f m\n", pts[static_cast<std::size_t>(a)].id.c_str(),
              pts[static_cast<std::size_t>(b)].id.c_str(), taped_m);
  std::printf("adjusted without the group: %.4f m (%+.1f mm), with it: %.4f m (%+.1f mm)\n", dist(*without),
              1e3 * (dist(*without) - taped_m), dist(*with), 1e3 * (dist(*with) - taped_m));
  for (const auto& g : with->groups)
    std::printf("  group %-18s n = %5d  RMS %s  sum r_i %.2f\n", g.name.c_str(), g.count,
                g.rms.size() > 0 ? (std::to_string(g.rms[0]) + " " + g.unit).c_str() : "-", g.redundancy_sum);
  std::printf("check points: %s\n", m::to_string(with->checkpoints).c_str());
  return 0;
}
