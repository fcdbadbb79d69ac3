#pragma once
/// \file
/// Comparison of two calibrations of the same camera (thesis §7.6, Tab. 7.20: IO parameters of
/// different projects and their precision): for every parameter name present in both,
///   d = a - b,   sigma_d = sqrt(sigma_a² + sigma_b²)   (independent adjustments),
///   z = d / sigma_d  (the difference in units of the combined sigma),
/// flagged as significant when |z| >= `critical` (default 3). A parameter fixed in one of them
/// (sigma 0) is compared against the other's sigma alone; fixed in both: z is not defined (NaN) and
/// the difference is reported with `comparable` false.
///
/// Example:
/// \code
///   auto rows = iso::method::compare_calibrations(cr2.parameters, fw1.parameters);
///   for (const auto& r : rows) std::printf("%-6s %+.4g  %.1f sigma\n", r.name.c_str(), r.difference, r.z);
/// \endcode

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "iso/method/orientation_result.hpp"

namespace iso::method {

struct CalibrationDifference {
  std::string name;
  double a = 0.0, sigma_a = 0.0;
  double b = 0.0, sigma_b = 0.0;
  double difference = 0.0;  ///< a - b
  double sigma = 0.0;       ///< sqrt(sigma_a² + sigma_b²)
  double z = 0.0;           ///< difference / sigma (NaN when both are fixed)
  bool comparable = false;  ///< sigma > 0
  bool significant = false; ///< |z| >= critical
};

/// Differences of the parameters named in both lists, in the order of `a`.
inline std::vector<CalibrationDifference> compare_calibrations(const std::vector<ParameterEstimate>& a,
                                                               const std::vector<ParameterEstimate>& b,
                                                               double critical = 3.0) {
  std::vector<CalibrationDifference> out;
  for (const auto& pa : a)
    for (const auto& pb : b) {
      if (pa.name != pb.name) continue;
      CalibrationDifference d;
      d.name = pa.name;
      d.a = pa.value;
      d.sigma_a = pa.sigma;
      d.b = pb.value;
      d.sigma_b = pb.sigma;
      d.difference = pa.value - pb.value;
      d.sigma = std::sqrt(pa.sigma * pa.sigma + pb.sigma * pb.sigma);
      d.comparable = d.sigma > 0;
      d.z = d.comparable ? d.difference / d.sigma : std::numeric_limits<double>::quiet_NaN();
      d.significant = d.comparable && std::abs(d.z) >= critical;
      out.push_back(d);
      break;
    }
  return out;
}

}  // namespace iso::method
