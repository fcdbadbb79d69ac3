#include "iso/imu/allan_variance.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "tests/imu/stable32_reader.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_imu_allan_variance_test {

using iso::imu::AllanKind;
using iso::imu::DataKind;

namespace {
void check_file(const std::string& rel, const std::vector<double>& data, DataKind kind, AllanKind est, bool ci,
                bool print = false, double dev_tol = 0.0, double ci_tol = 5e-4) {
  const auto rows = iso::test::read_stable32(ISO_REQUIRE_DATA(rel));
  REQUIRE(!rows.empty());
  std::vector<int> ms;
  for (const auto& r : rows) ms.push_back(r.m);
  auto res = iso::imu::allan_deviation(data, 1.0, kind, est, ms);
  REQUIRE(res.ok());
  std::size_t exact = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& p = (*res)[i];
    const auto& r = rows[i];
    if (print)
      std::printf("%5d n %ld/%ld alpha %d/%d dev %.4e/%.4e min %.4e/%.4e max %.4e/%.4e edf %.2f\n", r.m, p.num_terms,
                  r.n, p.alpha, r.alpha, p.deviation, r.dev, p.min_deviation, r.min, p.max_deviation, r.max, p.edf);
    CAPTURE(rel);
    CAPTURE(r.text);
    CHECK(p.num_terms == r.n);
    if (dev_tol == 0.0) {
      const double printed = iso::test::round_sig(p.deviation, 5);
      if (printed == r.dev) ++exact;
      // Matches to the printed digits: |ours - printed| <= half a unit of the 5th digit, plus 2e-6
      // relative for the 5 OCXO values (of 807) that are rounding ties (ours ...2500x): Stable32 read
      // its own converted copy of the 17-digit counter readings (ocxo_frequency.003).
      const double half_unit = 0.5 * std::pow(10.0, std::floor(std::log10(r.dev)) - 4);
      CHECK(std::abs(p.deviation - r.dev) <= half_unit + 2e-6 * r.dev);
      if (printed != r.dev) std::printf("%s: m %d last digit differs: %.6e vs %.4e\n", rel.c_str(), r.m, p.deviation, r.dev);
    }
    else
      CHECK(iso::test::rel_near(p.deviation, r.dev, dev_tol));
    const long n_phase = static_cast<long>(data.size()) + (kind == DataKind::kRate ? 1 : 0);
    if (ci && n_phase / r.m < 30) {
      // Lag-1 ACF noise identification needs 30 reduced samples; check the EDF code with Stable32's
      // alpha instead.
      auto edf = iso::imu::edf_greenhall(r.alpha, 2, r.m, n_phase, est != AllanKind::kNonOverlapping,
                                         est == AllanKind::kModified);
      REQUIRE(edf.ok());
      auto b = iso::imu::confidence_interval(p.deviation, *edf);
      REQUIRE(b.ok());
      CHECK(iso::test::rel_near(b->min, r.min, ci_tol));
      CHECK(iso::test::rel_near(b->max, r.max, ci_tol));
    } else if (ci) {
      CHECK(p.alpha == r.alpha);
      // Bounds: the Greenhall-Riley EDF as published; Stable32 1.60's EDF is up to ~1.2 % larger at
      // EDF > 100 (e.g. 791 vs 782 for PHASE.DAT, m = 1), which moves the bounds by <= 5e-4
      // relative (the 4th-5th printed digit); at small EDF they agree to the printed digits.
      CHECK(iso::test::rel_near(p.min_deviation, r.min, ci_tol));
      CHECK(iso::test::rel_near(p.max_deviation, r.max, ci_tol));
    }
  }
  if (dev_tol == 0.0) {
    std::printf("%s: %zu of %zu deviations equal to all printed digits\n", rel.c_str(), exact, rows.size());
  }
}
}  // namespace

TEST_CASE("Stable32 PHASE.DAT: ADEV, OADEV and MDEV with confidence intervals") {
  const auto x = iso::test::read_column(ISO_REQUIRE_DATA("allantools_stable32_reference/phasedat/PHASE.DAT"));
  REQUIRE(x.size() == 1001);
  check_file("allantools_stable32_reference/phasedat/phase_dat_adev_octave.txt", x, DataKind::kIntegrated,
             AllanKind::kNonOverlapping, true, true);
  check_file("allantools_stable32_reference/phasedat/phase_dat_oadev_octave.txt", x, DataKind::kIntegrated,
             AllanKind::kOverlapping, true, true);
  check_file("allantools_stable32_reference/phasedat/phase_dat_mdev_octave.txt", x, DataKind::kIntegrated,
             AllanKind::kModified, true, true);
  check_file("allantools_stable32_reference/phasedat/phase_dat_adev.txt", x, DataKind::kIntegrated,
             AllanKind::kNonOverlapping, false);
  check_file("allantools_stable32_reference/phasedat/phase_dat_oadev.txt", x, DataKind::kIntegrated,
             AllanKind::kOverlapping, false);
  check_file("allantools_stable32_reference/phasedat/phase_dat_mdev.txt", x, DataKind::kIntegrated,
             AllanKind::kModified, false);
}

TEST_CASE("Stable32 OCXO frequency data: ADEV, OADEV and MDEV at every tau") {
  auto f = iso::test::read_column(ISO_REQUIRE_DATA("allantools_stable32_reference/ocxo/ocxo_frequency.txt"));
  REQUIRE(f.size() == 19982);
  for (double& v : f) v = v / 1.0e7 - 1.0;
  check_file("allantools_stable32_reference/ocxo/stable32_adev_alltau.txt", f, DataKind::kRate,
             AllanKind::kNonOverlapping, false);
  check_file("allantools_stable32_reference/ocxo/stable32_oadev_alltau.txt", f, DataKind::kRate,
             AllanKind::kOverlapping, false);
  check_file("allantools_stable32_reference/ocxo/stable32_mdev_alltau.txt", f, DataKind::kRate,
             AllanKind::kModified, false);
}

// The octave tables were computed by Stable32 from another import of the counter file
// (ocxo_frequency.001, normalised to 1.0: its tau = 1 s OADEV 7.6143e-11 differs from the ADEV
// 7.6106e-11 of the .003 import, although both must be equal at m = 1), so deviations and bounds
// agree to 2e-3 here, not to the printed digits; the alpha column must match exactly.
TEST_CASE("Stable32 OCXO frequency data: octave ADEV, OADEV and MDEV with confidence intervals") {
  auto f = iso::test::read_column(ISO_REQUIRE_DATA("allantools_stable32_reference/ocxo/ocxo_frequency.txt"));
  for (double& v : f) v = v / 1.0e7 - 1.0;
  check_file("allantools_stable32_reference/ocxo/adev_octave.txt", f, DataKind::kRate, AllanKind::kNonOverlapping, true, true, 2e-3, 2e-3);
  check_file("allantools_stable32_reference/ocxo/oadev_octave.txt", f, DataKind::kRate, AllanKind::kOverlapping, true, true, 2e-3, 2e-3);
  check_file("allantools_stable32_reference/ocxo/mdev_octave.txt", f, DataKind::kRate, AllanKind::kModified, true, true, 2e-3, 2e-3);
}

TEST_CASE("Stable32 GPS 1PPS phase data: ADEV, OADEV and MDEV with confidence intervals") {
  const std::string text = iso::test::gunzip_to_string(ISO_REQUIRE_DATA("allantools_stable32_reference/gps/gps_1pps_phase_data.txt.gz"));
  std::vector<double> x;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) if (!line.empty() && line[0] != '#') x.push_back(std::stod(line));
  REQUIRE(x.size() == 241218);
  check_file("allantools_stable32_reference/gps/stable32_ADEV_decade.txt", x, DataKind::kIntegrated, AllanKind::kNonOverlapping, true, true);
  check_file("allantools_stable32_reference/gps/stable32_OADEV_octave.txt", x, DataKind::kIntegrated, AllanKind::kOverlapping, true, true);
  check_file("allantools_stable32_reference/gps/stable32_MDEV_octave.txt", x, DataKind::kIntegrated, AllanKind::kModified, true, true);
}
}  // namespace iso_tests_imu_allan_variance_test
