#pragma once
/// \file
/// A block reconstructed in an arbitrary similarity frame (a COLMAP or OpenSfM model: scale,
/// orientation and origin unknown) brought into the mapping frame by a robust 7-parameter
/// similarity X^m = s R X^model + t, estimated from correspondences of
/// - the GNSS antenna positions of images (aerial observation `has_position`), the model point being
///   X0 + R_c^model A^c / s with the block's lever-arm A^c and the current scale s (first 1/s = 0,
///   then refined with the consensus set; a wrong lever-arm only widens the residuals), and
/// - the control points (surveyed `reference_in_m`) intersected in the model frame from their image
///   observations (>= 2 rays);
/// by RANSAC over triples (every triple up to 20 correspondences, else random ones) and least
/// squares on the largest consensus set (closed form, `solve::fit_to_datum`), refined until the set
/// is stable. `apply_alignment` then moves EO (X0 and R_c^m) and the estimated points. The
/// adjustment afterwards (e.g. `presets::iso_absolute_position()`) estimates everything rigorously;
/// the alignment only gives it approximate values in the mapping frame, and reports how well the
/// model fits the positions (residuals, rejected outliers) before any adjustment.
/// \code
///   auto a = method::align_to_positions(block);             // block EO in the model frame
///   if (!a.ok()) return a.status();                          // < 3 positions, collinear, no consensus
///   method::apply_alignment(block, a->m_from_model);         // now in the mapping frame
/// \endcode

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/method/intersection.hpp"
#include "iso/solve/datum.hpp"

namespace iso::method {

/// Options of `align_to_positions`.
struct AlignmentOptions {
  /// RANSAC inlier distance (m); 0: 3 x the largest sigma of the correspondences plus the length of
  /// the block's lever-arm, at least 0.5 m (an approximate alignment: the adjustment afterwards
  /// weights and tests every position rigorously).
  double inlier_threshold_m = 0.0;
  int ransac_iterations = 2000;  ///< random triples when there are more than 20 correspondences
  unsigned seed = 1;             ///< of the random triples (deterministic)
  bool use_control_points = true;  ///< the GCPs as correspondences too
};

/// One correspondence of the alignment and its residual T(X^model) - X^m.
struct AlignmentResidual {
  enum class Kind { kImagePosition, kControlPoint } kind = Kind::kImagePosition;
  std::string id;  ///< image id or point id
  Eigen::Vector3d residual_m = Eigen::Vector3d::Zero();
  bool inlier = false;
};

/// The estimated similarity and how well the model fits.
struct Alignment {
  solve::SimilarityTransform m_from_model;  ///< X^m = scale R X^model + t
  double threshold_m = 0;                   ///< the inlier distance used
  int num_correspondences = 0;
  int num_inliers = 0;
  double rms_m = 0;  ///< 3D RMS of the inliers' residuals
  std::vector<AlignmentResidual> residuals;
};

/// Robust similarity from the block's model frame to the mapping frame (see the file comment).
/// Errors: fewer than 3 usable correspondences (the message counts them by kind), all of them on a
/// line (rotation about it undetermined), no 3 correspondences that agree within the threshold, a
/// non-finite or non-positive scale.
template <class Lazy = void>
core::Result<Alignment> align_to_positions(const ImageBlock& block, const AlignmentOptions& o = {}) {
  if (!(o.inlier_threshold_m >= 0) || !std::isfinite(o.inlier_threshold_m))
    return core::Status::invalid_argument("align_to_positions: inlier_threshold_m = " + core::to_text(o.inlier_threshold_m) +
                                          " must be finite and >= 0");
  std::vector<Eigen::Vector3d> model, target, lever_in_model;  // lever_in_model: R_c^model A^c (image correspondences)
  std::vector<double> sigma;
  std::vector<AlignmentResidual> res;
  std::vector<bool> image_done(block.images.size(), false);
  int n_images = 0, n_points = 0;
  for (const AerialObservation& a : block.aerial) {
    if (!a.has_position || a.image < 0 || a.image >= static_cast<int>(block.images.size())) continue;
    const auto i = static_cast<std::size_t>(a.image);
    if (image_done[i] || !block.images[i].has_eo) continue;
    image_done[i] = true;
    model.push_back(block.images[i].x0_in_m);
    lever_in_model.push_back(lie::rotation_from_angle_axis<double>(block.images[i].w_m_from_c) * block.system.lever_arm_in_c);
    target.push_back(a.position_in_m);
    sigma.push_back(a.sigma_position_m.maxCoeff());
    AlignmentResidual r;
    r.id = block.images[i].id;
    res.push_back(r);
    ++n_images;
  }
  if (o.use_control_points) {
    std::vector<std::vector<int>> rays(block.points.size());
    for (std::size_t k = 0; k < block.measurements.size(); ++k)
      rays[static_cast<std::size_t>(block.measurements[k].point)].push_back(static_cast<int>(k));
    for (std::size_t p = 0; p < block.points.size(); ++p) {
      const ObjectPoint& pt = block.points[p];
      if (pt.role != PointRole::kControl) continue;
      // intersected in the model frame (a control point's x_in_m comes from its surveyed file, in
      // the mapping frame, whatever has_estimate says)
      if (rays[p].size() < 2) continue;
      auto xi = intersect_point(block, rays[p]);
      if (!xi.ok()) continue;
      model.push_back(xi->x_in_m);
      lever_in_model.push_back(Eigen::Vector3d::Zero());
      target.push_back(pt.reference_in_m);
      sigma.push_back(pt.sigma_m.maxCoeff());
      AlignmentResidual r;
      r.kind = AlignmentResidual::Kind::kControlPoint;
      r.id = pt.id;
      res.push_back(r);
      ++n_points;
    }
  }
  const int n = static_cast<int>(model.size());
  if (n < 3)
    return core::Status::invalid_argument(
        "align_to_positions: the similarity to the mapping frame needs at least 3 positions, found " + core::to_text(n) +
        " (" + core::to_text(n_images) + " images with a GNSS position and approximate EO, " + core::to_text(n_points) +
        " control points intersected from >= 2 rays)");
  for (int k = 0; k < n; ++k)
    if (!model[static_cast<std::size_t>(k)].allFinite() || !target[static_cast<std::size_t>(k)].allFinite())
      return core::Status::invalid_argument("align_to_positions: correspondence '" + res[static_cast<std::size_t>(k)].id +
                                            "' is not finite");
  double thr = o.inlier_threshold_m;
  if (!(thr > 0)) {
    const double smax = *std::max_element(sigma.begin(), sigma.end());
    thr = std::max(0.5, 3.0 * (std::isfinite(smax) ? smax : 0.0) + block.system.lever_arm_in_c.norm());
  }
  const solve::DatumDefect similarity{true, true, true};
  auto consensus = [&](const solve::SimilarityTransform& T, std::vector<bool>* in, double* ss) {
    int c = 0;
    *ss = 0;
    for (int k = 0; k < n; ++k) {
      const double d = (T.apply(model[static_cast<std::size_t>(k)]) - target[static_cast<std::size_t>(k)]).norm();
      const bool ok = d < thr;
      (*in)[static_cast<std::size_t>(k)] = ok;
      if (ok) {
        ++c;
        *ss += d * d;
      }
    }
    return c;
  };
  std::vector<bool> best_in(static_cast<std::size_t>(n), false), in(static_cast<std::size_t>(n), false);
  int best = 0;
  double best_ss = 0;
  bool any_fit = false;
  auto try_triple = [&](int a, int b, int c) {
    std::vector<bool> sel(static_cast<std::size_t>(n), false);
    sel[static_cast<std::size_t>(a)] = sel[static_cast<std::size_t>(b)] = sel[static_cast<std::size_t>(c)] = true;
    auto T = solve::fit_to_datum(model, target, similarity, sel);
    if (!T.ok() || !(T->scale > 0) || !std::isfinite(T->scale)) return;
    any_fit = true;
    double ss = 0;
    const int cnt = consensus(*T, &in, &ss);
    if (cnt > best || (cnt == best && ss < best_ss)) {
      best = cnt;
      best_ss = ss;
      best_in = in;
    }
  };
  if (n <= 20) {
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int c = b + 1; c < n; ++c) try_triple(a, b, c);
  } else {
    std::mt19937 rng(o.seed);
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int it = 0; it < o.ransac_iterations; ++it) {
      const int a = pick(rng), b = pick(rng), c = pick(rng);
      if (a == b || b == c || a == c) continue;
      try_triple(a, b, c);
    }
  }
  if (!any_fit)
    return core::Status::rank_deficient("align_to_positions: the " + core::to_text(n) +
                                        " positions lie on a line (or coincide): the rotation about that line is not "
                                        "determined; add control points or positions off the line");
  if (best < 3)
    return core::Status::numerical_failure("align_to_positions: no 3 of the " + core::to_text(n) +
                                           " positions agree with one similarity within " + core::to_text(thr) +
                                           " m (set AlignmentOptions::inlier_threshold_m if the positions are coarser)");
  // least squares on the consensus set with the antenna offset at the current scale, refined until
  // the set no longer changes
  const std::vector<Eigen::Vector3d> centres = model;
  solve::SimilarityTransform T;
  for (int round = 0; round < 10; ++round) {
    auto fit = solve::fit_to_datum(model, target, similarity, best_in);
    if (!fit.ok()) return fit.status().with_context("align_to_positions: least squares on the consensus set");
    T = *fit;
    if (!(T.scale > 0) || !std::isfinite(T.scale)) break;
    for (int k = 0; k < n; ++k)
      model[static_cast<std::size_t>(k)] = centres[static_cast<std::size_t>(k)] + lever_in_model[static_cast<std::size_t>(k)] / T.scale;
    if (auto refit = solve::fit_to_datum(model, target, similarity, best_in); refit.ok()) T = *refit;
    double ss = 0;
    const int cnt = consensus(T, &in, &ss);
    if (in == best_in || cnt < 3) break;
    best_in = in;
  }
  if (!(T.scale > 0) || !std::isfinite(T.scale))
    return core::Status::numerical_failure("align_to_positions: scale " + core::to_text(T.scale) + " is not positive");
  Alignment out;
  out.m_from_model = T;
  out.threshold_m = thr;
  out.num_correspondences = n;
  double ss = 0;
  for (int k = 0; k < n; ++k) {
    AlignmentResidual r = res[static_cast<std::size_t>(k)];
    r.residual_m = T.apply(model[static_cast<std::size_t>(k)]) - target[static_cast<std::size_t>(k)];
    r.inlier = best_in[static_cast<std::size_t>(k)];
    if (r.inlier) {
      ++out.num_inliers;
      ss += r.residual_m.squaredNorm();
    }
    out.residuals.push_back(std::move(r));
  }
  out.rms_m = out.num_inliers > 0 ? std::sqrt(ss / out.num_inliers) : 0.0;
  return out;
}

/// Moves the block from the model frame into the mapping frame: X0 <- T(X0), R_c^m <- R R_c^model,
/// the tie points' estimates x <- T(x). Control and check points lose their estimates (they came
/// in the mapping frame from their files, or nowhere; the adjustment starts control points at their
/// surveyed coordinates and intersects the others). Aerial observations, references and cameras are
/// unchanged (mapping frame, resp. frame-free).
inline void apply_alignment(ImageBlock& block, const solve::SimilarityTransform& m_from_model) {
  for (Image& im : block.images) {
    im.x0_in_m = m_from_model.apply(im.x0_in_m);
    const Eigen::Matrix3d r = m_from_model.rotation * lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    im.w_m_from_c = lie::angle_axis_from_rotation<double>(r);
  }
  for (ObjectPoint& p : block.points) {
    if (p.role == PointRole::kTie) {
      if (p.has_estimate) p.x_in_m = m_from_model.apply(p.x_in_m);
    } else {
      p.has_estimate = false;
      p.x_in_m = p.reference_in_m;
    }
  }
}

}  // namespace iso::method
