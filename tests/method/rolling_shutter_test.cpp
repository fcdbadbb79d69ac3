// Rolling shutter in the adjustment (issue 22, first part): a DJI-like block (OpenCV camera in px,
// 33 ms readout, 10 m/s, cm-grade GNSS, IMU rates) simulated with every row exposed at its own time
// (the exact pose of the row, fixed-point iteration on the row). Adjusted as a global shutter its
// sigma0 is far above 1; with the rolling-shutter image points (velocity and body rates from the
// aerial control) and the readout time free, sigma0 is 1 within 10 % and tau is recovered within
// 1 ms. Errors: a rolling shutter on a mm camera, without image height, without aerial rates.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/method/adjustment.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/linear.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_rolling_shutter_test {

namespace m = iso::method;
namespace sim = iso::simulation;
using Lm = iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>;

namespace {
m::CameraIo dji_like() {
  m::CameraIo c = m::CameraIo::of_model(m::CameraModel::kOpenCv, "dji");
  c.width_px = 4000;
  c.height_px = 3000;
  const char* names[] = {"fx", "fy", "cx", "cy", "k1", "k2"};
  const double values[] = {2950.0, 2950.0, 1999.5, 1499.5, -0.01, 0.005};
  for (int k = 0; k < 6; ++k) c.io[static_cast<std::size_t>(*c.index_of(names[k]))] = values[k];
  return c;
}
sim::SimulatedBlock simulate_rs(double readout_s) {
  auto o = *sim::preset("cr1");
  o.seed = 12;
  o.camera = dji_like();
  o.readout_s = readout_s;
  o.speed_mps = 10;
  o.speed_variation_mps = 0;
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  s->block.system = s->truth.system;  // calibrated lever-arm and boresight
  return *s;
}
m::Composition full_control() {
  m::Composition c = m::presets::iso_full_aerial_control();
  c.unknowns.free_boresight = false;
  return c;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("rolling shutter: 33 ms readout, global shutter model fails, the rolling-shutter group recovers tau") {
  const auto s = simulate_rs(0.033);
  REQUIRE(s.block.cameras[0].readout_s == doctest::Approx(0.033));
  // as a global shutter
  m::ImageBlock global = s.block;
  global.cameras[0].readout_s = 0;
  m::Adjustment g(global, full_control());
  auto rg = g.solve(Lm{});
  REQUIRE_MESSAGE(rg.ok(), rg.status().to_string());
  // with the rolling shutter, tau free from 20 ms
  m::ImageBlock rs = s.block;
  rs.cameras[0].readout_s = 0.020;
  rs.cameras[0].free_readout = true;
  m::Adjustment a(rs, full_control());
  auto r = a.solve(Lm{});
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const m::ParameterEstimate* tau = nullptr;
  for (const auto& p : r->parameters)
    if (p.name == "readout_s") tau = &p;
  REQUIRE(tau != nullptr);
  MESSAGE("global shutter sigma0 " << rg->sigma0 << ", rolling shutter sigma0 " << r->sigma0 << ", tau "
                                   << 1e3 * tau->value << " +- " << 1e3 * tau->sigma << " ms, check points "
                                   << m::to_string(rg->checkpoints) << " / " << m::to_string(r->checkpoints));
  CHECK(rg->sigma0 > 1.5);
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.1));
  CHECK(tau->unit == m::ParameterUnit::kSecond);
  CHECK(std::abs(tau->value - 0.033) < 0.001);
  CHECK(tau->sigma > 0);
  CHECK(std::abs(r->adjusted.cameras[0].readout_s - tau->value) < 1e-15);
  CHECK(r->checkpoints.rms_m.norm() < rg->checkpoints.rms_m.norm());
}

TEST_CASE("rolling shutter: a camera that cannot carry it is an error naming the camera") {
  const auto s = simulate_rs(0.033);
  {
    m::ImageBlock b = s.block;
    b.cameras[0].height_px = 0;
    m::Adjustment a(b, full_control());
    const auto st = a.build();
    REQUIRE(!st.ok());
    CHECK(has(st.message(), "camera 'dji' has a rolling shutter but no image height"));
  }
  {
    m::ImageBlock b = s.block;
    for (auto& e : b.aerial) e.has_angular_rate = false;
    m::Adjustment a(b, full_control());
    const auto st = a.build();
    REQUIRE(!st.ok());
    CHECK(has(st.message(), "has no aerial observation with velocity and body rates"));
  }
  {
    auto o = *sim::preset("cr1");
    o.readout_s = 0.03;  // the thesis camera (mm)
    auto t = sim::simulate(o);
    REQUIRE(!t.ok());
    CHECK(has(t.status().message(), "readout_s = 0.03 needs a generic px camera"));
  }
}

}  // namespace iso_tests_method_rolling_shutter_test
