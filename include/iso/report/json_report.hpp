#pragma once
/// \file
/// Machine-readable report of an `OrientationResult` (keys documented in docs/report.md; they are
/// stable: new keys may be added, existing ones keep their name, unit and shape).
///
/// Top-level keys: `method`, `converged`, `termination`, `iterations`, `seconds` (= `seconds_total`),
/// `seconds_solve`, `seconds_stochastic`, `sigma0`,
/// `redundancy`, `num_observations`, `num_unknowns`, `groups`, `checkpoints` {`count`, `mean_m`,
/// `rms_m`, `max_m` as [X, Y, Z]}, `parameters` {name: {`value`, `sigma`, `free`}}, `correlations`,
/// `rejected`, `position_residuals`, `image_residuals` {`count`, `unit`, `rms`, `max`},
/// `point_precision`, `control_point_precision`, `notes`.
/// Units: SI (m, rad, s) unless the key or parameter name says otherwise (`c_mm`, `delay_s`); image
/// residuals in the camera model's image unit, stated beside them (`unit`: mm or px, of a group and
/// of `image_residuals`). Non-finite numbers are written as null.

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "iso/core/status.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation_result.hpp"
#include "iso/report/statistics.hpp"
#include "iso/report/write_file.hpp"
#include "iso/solve/options.hpp"

namespace iso::report {

namespace detail {
template <class Lazy = void>
nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
template <class Vec>
nlohmann::ordered_json array(const Vec& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) a.push_back(number(v[k]));
  return a;
}
template <class Lazy = void>
const char* termination_key(solve::Termination t) {
  switch (t) {
    case solve::Termination::kConvergence: return "convergence";
    case solve::Termination::kNoConvergence: return "no_convergence";
    case solve::Termination::kFailure: return "failure";
  }
  return "unknown";
}
template <class Lazy = void>
nlohmann::ordered_json precision_json(const PrecisionSummary& p) {
  return {{"count", p.count}, {"mean_sigma_m", array(p.mean_sigma_m)}, {"max_sigma_m", array(p.max_sigma_m)}};
}
}  // namespace detail

/// The report as a JSON value, keys in the documented order (see the file comment and docs/report.md).
template <class Lazy = void>
nlohmann::ordered_json to_json(const method::OrientationResult& r) {
  using detail::array;
  using detail::number;
  nlohmann::ordered_json j;
  j["method"] = r.method;
  j["converged"] = r.summary.termination == solve::Termination::kConvergence;
  j["termination"] = detail::termination_key(r.summary.termination);
  j["iterations"] = r.summary.iterations;
  j["seconds"] = number(r.seconds);
  j["seconds_total"] = number(r.seconds);
  j["seconds_solve"] = number(r.seconds_solve);
  j["seconds_stochastic"] = number(r.seconds_stochastic);
  j["sigma0"] = number(r.sigma0);
  j["redundancy"] = r.redundancy;
  j["num_observations"] = r.num_observations;
  j["num_unknowns"] = r.num_unknowns;

  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  for (const auto& g : r.groups)
    groups.push_back({{"type", method::to_string(g.type)},
                      {"name", g.name.empty() ? std::string(method::to_string(g.type)) : g.name},
                      {"unit", g.unit},
                      {"count", g.count},
                      {"rms", array(g.rms)},
                      {"rms_normalised", number(g.rms_normalised)},
                      {"redundancy_sum", number(g.redundancy_sum)}});
  j["groups"] = groups;

  j["checkpoints"] = {{"count", r.checkpoints.count},
                      {"mean_m", array(r.checkpoints.mean_m)},
                      {"rms_m", array(r.checkpoints.rms_m)},
                      {"max_m", array(r.checkpoints.max_abs_m)}};
  nlohmann::ordered_json cps = nlohmann::ordered_json::array();
  for (const auto& c : r.checkpoint_residuals) {
    const bool known = c.point >= 0 && static_cast<std::size_t>(c.point) < r.adjusted.points.size();
    cps.push_back({{"point", known ? r.adjusted.points[static_cast<std::size_t>(c.point)].id : std::string()},
                   {"index", c.point},
                   {"d_m", array(c.d_m)},
                   {"rays", c.rays}});
  }
  j["checkpoints"]["residuals"] = cps;

  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& p : r.parameters)
    params[p.name] = {{"value", number(p.value)}, {"sigma", number(p.sigma)}, {"free", p.free},
                      {"unit", std::string(method::to_string(p.unit))}};
  j["parameters"] = params;

  nlohmann::ordered_json corr = nlohmann::ordered_json::array();
  for (const auto& c : r.correlations) corr.push_back({{"a", c.a}, {"b", c.b}, {"rho", number(c.rho)}});
  j["correlations"] = corr;

  nlohmann::ordered_json rej = nlohmann::ordered_json::array();
  for (const auto& x : r.rejected)
    rej.push_back({{"type", method::to_string(x.type)},
                   {"group", x.group.empty() ? std::string(method::to_string(x.type)) : x.group},
                   {"index", x.index},
                   {"image", x.image},
                   {"point", x.point},
                   {"component", x.component},
                   {"w", number(x.w)},
                   {"cycle", x.cycle}});
  j["rejected"] = rej;

  const VectorStats pos = position_residual_stats(r);
  j["position_residuals"] = {
      {"count", pos.count}, {"mean_m", array(pos.mean)}, {"rms_m", array(pos.rms)}, {"max_m", array(pos.max_abs)}};
  const ImageResidualStats img = image_residual_stats(r);
  j["image_residuals"] = {
      {"count", img.count}, {"unit", img.unit}, {"rms", array(img.rms)}, {"max", array(img.max_abs)}};
  j["point_precision"] = detail::precision_json(point_precision_summary(r, method::PointRole::kTie));
  j["control_point_precision"] = detail::precision_json(point_precision_summary(r, method::PointRole::kControl));
  j["has_covariance"] = r.has_covariance;
  j["notes"] = r.notes;
  return j;
}

/// `to_json(r)` serialised (indent < 0: one line). Invalid UTF-8 in ids is replaced (U+FFFD), so
/// the output is always valid JSON and nothing throws.
template <class Lazy = void>
std::string json_report(const method::OrientationResult& r, int indent = 2) {
  return to_json(r).dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

/// Writes `json_report(r, indent)` to `path`. Errors: kIoError naming the path and the errno text.
template <class Lazy = void>
core::Status write_json_report(const method::OrientationResult& r, const std::string& path, int indent = 2) {
  return write_file(path, json_report(r, indent));
}

}  // namespace iso::report
