#pragma once
/// \file
/// The composable adjustment (thesis Tab. 4.1, §4.11, §7.3-7.5): an `Adjustment` is an image block,
/// a list of observation groups, the calibration unknowns and the stochastic output asked for. It
/// is built into a `solve::Problem`, which the caller may inspect or extend before the solve (the
/// escape hatch of Ceres' Problem and COLMAP's BundleAdjuster), and solved by any backend:
/// \code
///   namespace m = iso::method;
///   m::Adjustment adj(sim->block, "iso_full_aerial_control");
///   adj.add(m::group::ImagePoints{})     // collinearity of tie and control points (any camera model)
///      .add(m::group::GroundControl{})   // the GCPs' surveyed coordinates
///      .add(m::group::GnssPosition{})    // eq 4.5.1: antenna = X0 + R_c^m A^c
///      .add(m::group::ImuAttitude{});    // eq 4.5.2: R_b^m M^T = R_c^m exp([delta]x)
///   adj.unknowns().free_boresight = true;
///   auto result = adj.solve(iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>{});
/// \endcode
/// The presets of Tab. 4.1 and ch. 7 are compositions (`presets::iso_full_aerial_control()`, ...);
/// `OrientationConfig` is the same composition flattened into fields (the form of the project file
/// and of `orient`), and `OrientationConfig::X()` is `presets::X().to_config()`.
///
/// Groups (one of each built-in kind; several user groups):
/// | group                | observations                                   | unknowns it reaches          |
/// |----------------------|------------------------------------------------|------------------------------|
/// | group::ImagePoints   | image points of ties, GCPs (and check points)  | EO, points, camera IO        |
/// | group::GroundControl | GCP coordinates (their sigmas)                 | points                       |
/// | group::GnssPosition  | absolute 4.5.1 / relative 4.6.1 antenna positions; with `spatio_temporal` 4.7.1 / 4.8.1 (V, dt) | EO, lever-arm, shift/drift per strip, dt |
/// | group::ImuAttitude   | absolute 4.5.2 / relative 4.6.2 attitudes; with `spatio_temporal` 4.7.2-4 / 4.8.2 (rates, dt) | EO, boresight per navigation set, dt |
/// | UserGroup            | any observation solve accepts, by name         | any (UserGroupContext)       |
/// Priors (lever-arm, boresight, dt from `Unknowns`; IO from `CameraIo::prior_sigma`) are added
/// for free parameters and reported as the group "prior". Control is chosen per image
/// (`AerialObservation::position_control` / `attitude_control`, default the group's mode): one
/// block carries absolute positions on some images and relative ones on the others (CR1 B2/C2).
/// The delay dt is an unknown exactly when a group is spatio-temporal. The datum is decided by the
/// normal equations (a defect names the free unknowns), never by a count rule. A combination that
/// would be ignored is an `invalid_argument` naming both settings.
///
/// Compile cost: the engine behind `Adjustment` and `orient` is not templated on the backend
/// (`AnyBackend`); with `ISO_METHOD_EXTERN_TEMPLATES` and method/instantiate.hpp compiled once it
/// is not compiled again in the program's other translation units.

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "iso/core/status.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/orientation.hpp"
#include "iso/observation/stochastic.hpp"

namespace iso::method {

namespace group {

/// Image points (collinearity eq 4.2.x or the camera model's projection; `observation::ImagePoint`)
/// in the camera's image unit (px or mm) with the measurement's sigma. Which points' image
/// observations enter: tie points, control points, and the check points as tie points (TopoBun
/// §4.1; they are still reported as check points, their surveyed coordinates never enter).
struct ImagePoints {
  bool tie_points = true;
  bool control_points = true;  ///< needs group::GroundControl (else the GCP coordinates would be ignored)
  bool check_points_as_ties = false;
};

/// Ground control points: the surveyed coordinates (mapping frame, m) with their sigmas.
struct GroundControl {};

/// GNSS bias per strip of the absolute positions (eq 4.5.1): none, a shift S^m, or S^m + D^m (t - t0).
enum class GnssBiasModel { kNone, kShiftPerStrip, kShiftDriftPerStrip };

/// GNSS antenna positions with the lever-arm A^c: absolute (eq 4.5.1, X_GNSS = X0 + R_c^m A^c
/// [+ S^m + D^m dt_strip]) or relative between consecutive events of a strip (eq 4.6.1, sigmas eq
/// 4.9.1). `spatio_temporal`: the position moved by the velocity over the delay (eq 4.7.1 absolute,
/// 4.8.1 relative; the velocity enters as a pseudo-observation), dt an unknown.
struct GnssPosition {
  ControlMode mode = ControlMode::kAbsolute;  ///< for events whose `position_control` is kFromConfig
  GnssBiasModel bias = GnssBiasModel::kNone;  ///< absolute positions only
  bool spatio_temporal = false;
  double max_pair_separation_s = 10.0;  ///< relative pairs: same strip, 0 < t_j - t_i <= this
};

/// IMU attitudes with the boresight misalignment delta (R_b^c = exp([delta]x) M, one block per
/// navigation set unless `shared_boresight`): absolute (eq 4.5.2) or relative between consecutive
/// events of a strip (eq 4.6.2; sigmas eq 4.9.2 from `gyro`, else the root sum square of the two
/// absolute sigmas). `spatio_temporal`: the attitude moved by the body rates over the delay (eqs
/// 4.7.2-4.7.4, 4.8.2), dt an unknown.
struct ImuAttitude {
  ControlMode mode = ControlMode::kAbsolute;  ///< for events whose `attitude_control` is kFromConfig
  bool spatio_temporal = false;
  observation::GyroRelativeModel gyro{};
  bool shared_boresight = false;
  double max_pair_separation_s = 10.0;  ///< relative pairs (must equal GnssPosition's when both are relative)
};

}  // namespace group

/// One observation group of a composition.
using Group = std::variant<group::ImagePoints, group::GroundControl, group::GnssPosition, group::ImuAttitude, UserGroup>;

/// The calibration unknowns beside the EO and the points (camera IO: `CameraIo::free` and
/// `prior_sigma`). A prior sigma > 0 adds a weighted prior at the block's value (needs the
/// parameter free). The delay dt is free exactly when a group is spatio-temporal.
struct Unknowns {
  bool free_lever_arm = false;
  double lever_arm_prior_sigma_m = 0.0;
  bool free_boresight = false;
  double boresight_prior_sigma_rad = 0.0;
  double delay_prior_sigma_s = 0.0;
};

/// The stochastic output asked for (§4.10); the fields mean what OrientationConfig's fields of the
/// same names mean.
struct StochasticOutput {
  bool covariance = true;
  bool redundancy_numbers = true;
  double correlation_threshold = 0.8;
  std::vector<std::string> correlated_images;
  bool sigmas_from_a_priori = false;
  bool data_snooping = false;
  double snooping_critical_value = 3.29;
  bool snooping_multiple = false;
};

/// A composition: the groups, the unknowns and the output of one adjustment, by name.
struct Composition {
  std::string name = "custom";
  std::vector<Group> groups;
  Unknowns unknowns;
  StochasticOutput output;
  /// Called with the complete problem before it is solved (as OrientationConfig::before_solve).
  std::function<core::Status(solve::Problem&, const UserGroupContext&)> before_solve;

  Composition& add(Group g) {
    groups.push_back(std::move(g));
    return *this;
  }

  /// The flat configuration of `orient` and the project file. Errors name the composition and the
  /// settings: a built-in group twice, no group::ImagePoints, control-point image observations
  /// without group::GroundControl (or the reverse), a group mode kNone (leave the group out), the
  /// two aerial groups with different pair separations, a delay prior without a spatio-temporal
  /// group; the engine then checks the rest (check_combinations).
  core::Result<OrientationConfig> to_config() const {
    const std::string where = "composition '" + name + "'";
    OrientationConfig c;
    c.name = name;
    const group::ImagePoints* ip = nullptr;
    const group::GnssPosition* gp = nullptr;
    const group::ImuAttitude* ia = nullptr;
    bool gcp = false;
    for (const Group& g : groups) {
      if (const auto* p = std::get_if<group::ImagePoints>(&g)) {
        if (ip != nullptr) return twice(where, "group::ImagePoints");
        ip = p;
      } else if (std::holds_alternative<group::GroundControl>(g)) {
        if (gcp) return twice(where, "group::GroundControl");
        gcp = true;
      } else if (const auto* q = std::get_if<group::GnssPosition>(&g)) {
        if (gp != nullptr) return twice(where, "group::GnssPosition");
        gp = q;
      } else if (const auto* a = std::get_if<group::ImuAttitude>(&g)) {
        if (ia != nullptr) return twice(where, "group::ImuAttitude");
        ia = a;
      } else {
        c.user_groups.push_back(std::get<UserGroup>(g));
      }
    }
    if (ip == nullptr)
      return core::Status::invalid_argument(where + ": needs group::ImagePoints (the image observations tie the block)");
    if (ip->control_points && !gcp)
      return core::Status::invalid_argument(where + ": group::ImagePoints{control_points = true} without "
                                            "group::GroundControl: the control points' coordinates would be ignored "
                                            "(add GroundControl, or set control_points = false)");
    if (gcp && !ip->control_points)
      return core::Status::invalid_argument(where + ": group::GroundControl with group::ImagePoints{control_points = "
                                            "false}: control points without image observations do not enter");
    c.use_tie_points = ip->tie_points;
    c.use_control_points = ip->control_points;
    c.check_points_as_ties = ip->check_points_as_ties;
    if ((gp != nullptr && gp->mode == ControlMode::kNone) || (ia != nullptr && ia->mode == ControlMode::kNone))
      return core::Status::invalid_argument(where + ": a group with mode kNone (" +
                                            (gp != nullptr && gp->mode == ControlMode::kNone ? "GnssPosition" : "ImuAttitude") +
                                            "): leave the group out instead");
    if (gp != nullptr && ia != nullptr && gp->max_pair_separation_s != ia->max_pair_separation_s)
      return core::Status::invalid_argument(where + ": group::GnssPosition{max_pair_separation_s = " +
                                            core::to_text(gp->max_pair_separation_s) +
                                            "} with group::ImuAttitude{max_pair_separation_s = " +
                                            core::to_text(ia->max_pair_separation_s) + "}: one pair rule for both");
    const bool st_pos = gp != nullptr && gp->spatio_temporal, st_att = ia != nullptr && ia->spatio_temporal;
    if (gp != nullptr) {
      c.position = gp->mode;
      c.gnss_shift_per_strip = gp->bias == group::GnssBiasModel::kShiftPerStrip;
      c.gnss_drift_per_strip = gp->bias == group::GnssBiasModel::kShiftDriftPerStrip;
      c.max_pair_separation_s = gp->max_pair_separation_s;
    }
    if (ia != nullptr) {
      c.attitude = ia->mode;
      c.gyro = ia->gyro;
      c.shared_boresight = ia->shared_boresight;
      c.max_pair_separation_s = ia->max_pair_separation_s;
    }
    c.estimate_delay = st_pos || st_att;
    if (c.estimate_delay) {
      c.use_velocity = st_pos;
      c.use_angular_rate = st_att;
    }
    c.free_lever_arm = unknowns.free_lever_arm;
    c.lever_arm_prior_sigma_m = unknowns.lever_arm_prior_sigma_m;
    c.free_boresight = unknowns.free_boresight;
    c.boresight_prior_sigma_rad = unknowns.boresight_prior_sigma_rad;
    c.delay_prior_sigma_s = unknowns.delay_prior_sigma_s;
    if (c.delay_prior_sigma_s > 0 && !c.estimate_delay)
      return core::Status::invalid_argument(where + ": unknowns.delay_prior_sigma_s with no spatio-temporal group: dt "
                                            "is not an unknown, the prior would have no effect");
    c.covariance = output.covariance;
    c.redundancy_numbers = output.redundancy_numbers;
    c.correlation_threshold = output.correlation_threshold;
    c.correlated_images = output.correlated_images;
    c.sigmas_from_a_priori = output.sigmas_from_a_priori;
    c.data_snooping = output.data_snooping;
    c.snooping_critical_value = output.snooping_critical_value;
    c.snooping_multiple = output.snooping_multiple;
    c.before_solve = before_solve;
    return c;
  }

  /// True when the composition has a group of kind G.
  template <class G>
  bool has() const {
    for (const Group& g : groups)
      if (std::holds_alternative<G>(g)) return true;
    return false;
  }

 private:
  static core::Status twice(const std::string& where, const char* what) {
    return core::Status::invalid_argument(where + ": " + what + " twice (one group per built-in kind; choose the "
                                          "control per image with AerialObservation::position_control / attitude_control)");
  }
};

/// The orientation methods of Tab. 4.1 and ch. 7 as compositions (`OrientationConfig::X()` is
/// `presets::X().to_config()`).
namespace presets {
/// Indirect sensor orientation (§2.6.1): image points and GCPs.
inline Composition indirect_so() {
  Composition c;
  c.name = "indirect_so";
  c.add(group::ImagePoints{}).add(group::GroundControl{});
  return c;
}
/// ISO with absolute GNSS positions (eq 4.5.1, lever-arm known unless freed).
inline Composition iso_absolute_position() {
  Composition c = indirect_so();
  c.name = "iso_absolute_position";
  c.add(group::GnssPosition{});
  return c;
}
/// ISO with relative GNSS positions between consecutive events (eq 4.6.1).
inline Composition iso_relative_position() {
  Composition c = indirect_so();
  c.name = "iso_relative_position";
  group::GnssPosition g;
  g.mode = ControlMode::kRelative;
  c.add(g);
  return c;
}
/// ISO with absolute positions and attitudes, boresight estimated (eqs 4.5.1, 4.5.2).
inline Composition iso_full_aerial_control() {
  Composition c = iso_absolute_position();
  c.name = "iso_full_aerial_control";
  c.add(group::ImuAttitude{});
  c.unknowns.free_boresight = true;
  return c;
}
/// ISO with absolute positions and relative attitudes (eq 4.6.2; the boresight cancels).
inline Composition iso_relative_attitude() {
  Composition c = iso_absolute_position();
  c.name = "iso_relative_attitude";
  group::ImuAttitude g;
  g.mode = ControlMode::kRelative;
  c.add(g);
  return c;
}
/// Fast AT (§7.4): no tie points; the image observations of the GCPs (and, with
/// `check_points_as_ties`, of the check points) with absolute GNSS/IMU control; the boresight is
/// known (calibrated beforehand, fixed at the block's value).
inline Composition fast_at() {
  Composition c;
  c.name = "fast_at";
  group::ImagePoints ip;
  ip.tie_points = false;
  c.add(ip).add(group::GroundControl{}).add(group::GnssPosition{}).add(group::ImuAttitude{});
  return c;
}
/// Spatio-temporal ISO (eqs 4.7.1-4.7.4): absolute positions with velocities and attitudes with body
/// rates, the boresight and the synchronisation delay dt estimated.
inline Composition spatio_temporal() {
  Composition c = indirect_so();
  c.name = "spatio_temporal";
  group::GnssPosition gp;
  gp.spatio_temporal = true;
  group::ImuAttitude ia;
  ia.spatio_temporal = true;
  c.add(gp).add(ia);
  c.unknowns.free_boresight = true;
  return c;
}
}  // namespace presets

inline OrientationConfig OrientationConfig::indirect_so() { return presets::indirect_so().to_config().value(); }
inline OrientationConfig OrientationConfig::iso_absolute_position() {
  return presets::iso_absolute_position().to_config().value();
}
inline OrientationConfig OrientationConfig::iso_relative_position() {
  return presets::iso_relative_position().to_config().value();
}
inline OrientationConfig OrientationConfig::iso_full_aerial_control() {
  return presets::iso_full_aerial_control().to_config().value();
}
inline OrientationConfig OrientationConfig::iso_relative_attitude() {
  return presets::iso_relative_attitude().to_config().value();
}
inline OrientationConfig OrientationConfig::fast_at() { return presets::fast_at().to_config().value(); }
inline OrientationConfig OrientationConfig::spatio_temporal() { return presets::spatio_temporal().to_config().value(); }

/// The builder: a block, its composition (or a flat OrientationConfig), `build()` into a
/// `solve::Problem`, access to that problem, `solve(backend)`. One adjustment per object; the
/// block is copied in. `Lazy` defers the compilation to the TUs that use it (method/instantiate.hpp
/// compiles it once); use the alias `Adjustment`.
template <class Lazy = void>
class AdjustmentT {
 public:
  explicit AdjustmentT(ImageBlock block, std::string name = "custom") : block_(std::move(block)) {
    composition_.name = std::move(name);
  }
  AdjustmentT(ImageBlock block, Composition composition) : block_(std::move(block)), composition_(std::move(composition)) {}
  /// The flat form (iso_adjust's projects, `orient`): the configuration as it is, including
  /// per-event control on events whose configured mode is none.
  AdjustmentT(ImageBlock block, OrientationConfig config) : block_(std::move(block)), flat_(std::move(config)) {
    has_flat_ = true;
    composition_.name = flat_.name;
  }

  /// Adds a group (before build).
  AdjustmentT& add(Group g) {
    composition_.add(std::move(g));
    return *this;
  }
  Unknowns& unknowns() { return composition_.unknowns; }
  StochasticOutput& output() { return composition_.output; }
  const Composition& composition() const { return composition_; }
  const std::string& name() const { return has_flat_ ? flat_.name : composition_.name; }

  /// Composes the problem (validation, the data checks of §4.11.1, approximations, every group's
  /// observations, fixed parameters). Errors name the setting or observation; a second call after
  /// success does nothing.
  core::Status build() {
    if (engine_ != nullptr && engine_->built()) return {};
    if (has_flat_ && (!composition_.groups.empty() || composition_.before_solve))
      return core::Status::invalid_argument("adjustment '" + flat_.name + "': groups added to an adjustment made from an "
                                            "OrientationConfig (add them to config.user_groups, or start from a Composition)");
    OrientationConfig config;
    if (has_flat_) {
      config = flat_;
    } else {
      auto c = composition_.to_config();
      if (!c.ok()) return c.status();
      config = std::move(*c);
      if (core::Status s = per_event_control_reached(config); !s.ok()) return s;
    }
    engine_ = std::make_unique<detail::OrientationEngineT<Lazy>>();
    return engine_->build(block_, config);
  }
  bool built() const { return engine_ != nullptr && engine_->built(); }

  /// The composed problem after a successful build (nullptr before): set blocks constant, add a
  /// loss or residuals, inspect it. Whoever takes it may have fixed the datum: the count rule
  /// ("no control points and no absolute positions") is then left to the rank check.
  solve::Problem* problem() {
    if (!built()) return nullptr;
    touched_ = true;
    return &engine_->problem();
  }
  /// The unknowns' parameter blocks by image / point / camera (after build; nullptr before).
  const UserGroupContext* context() const { return built() ? &engine_->context() : nullptr; }

  /// Builds when needed, then the datum check, the solve, the stochastic output and the adjusted
  /// block. Runs once.
  core::Result<OrientationResult> solve(const AnyBackend& backend) {
    if (core::Status s = build(); !s.ok()) return s;
    return engine_->solve(backend, touched_);
  }

 private:
  // Per-event control asks for a group the composition does not have: an error, not a silent
  // absolute or relative observation.
  core::Status per_event_control_reached(const OrientationConfig& c) const {
    for (const AerialObservation& a : block_.aerial) {
      const bool pos = a.has_position && a.position_control != EventControl::kFromConfig && a.position_control != EventControl::kNone;
      const bool att = a.has_attitude && a.attitude_control != EventControl::kFromConfig && a.attitude_control != EventControl::kNone;
      const std::string img = a.image >= 0 && a.image < static_cast<int>(block_.images.size())
                                  ? block_.images[static_cast<std::size_t>(a.image)].id
                                  : core::to_text(a.image);
      if (pos && c.position == ControlMode::kNone)
        return core::Status::invalid_argument("composition '" + c.name + "': image '" + img +
                                              "' asks for position control (AerialObservation::position_control) but "
                                              "the composition has no group::GnssPosition");
      if (att && c.attitude == ControlMode::kNone)
        return core::Status::invalid_argument("composition '" + c.name + "': image '" + img +
                                              "' asks for attitude control (AerialObservation::attitude_control) but "
                                              "the composition has no group::ImuAttitude");
    }
    return {};
  }

  ImageBlock block_;
  Composition composition_;
  OrientationConfig flat_;
  bool has_flat_ = false;
  bool touched_ = false;
  std::unique_ptr<detail::OrientationEngineT<Lazy>> engine_;
};

/// The builder (see AdjustmentT).
using Adjustment = AdjustmentT<>;

}  // namespace iso::method
