#pragma once
/// \file
/// Module `observation`: residual models for every observation of the thesis ch. 4, each a functor
/// in the `solve` contract (kNumResiduals, a `Blocks` tuple of core::Block descriptors, a templated
/// `operator()(const T*... blocks, T* residuals)` usable with ceres::Jet, and for the hot ones an
/// analytic `evaluate` with Jacobians w.r.t. the ambient block parameters).
///
/// Conventions:
/// - residual = prediction - observation, unweighted, SI units / radians; whitening by the stochastic
///   model is applied by the caller (`solve::Whitened<O>` with the sigmas from `stochastic.hpp` or a
///   trajectory covariance).
/// - Camera exterior orientation = two blocks: projection centre X0^m (3, m) and attitude
///   w = angle-axis of R_c^m = m_from_c (core::RotationBlock, right perturbation). omega-phi-kappa
///   (lie::from_opk, eq 4.2.2) is for input/output only.
/// - Lever-arm A^c (3, m) in the camera frame, boresight R_b^c = c_from_b (RotationBlock), GNSS shift
///   S^m and drift D^m (3), velocity V^m (3, m/s), body rates omega (3, rad/s), delay dt (1, s) with
///   dt = t_exposure - t_mark.
///
/// - `RollingShutterImagePoint<Model>` (rolling_shutter_image_point.hpp): the image point of a sensor
///   whose rows are exposed one after the other; the measured row's pose moved by V^m and omega^c
///   over tau * (v - v_ref) / rows, three more blocks (V, omega, readout tau), analytic Jacobians.
///
/// - Not evaluable: `operator()` / `evaluate` return false where the model is undefined (a point
///   behind the camera or outside the camera model's domain, coincident points of a distance, a
///   component index out of range). That hot path stays a bare bool; the cause is given, off the
///   hot path, by the member `core::Status why_not_evaluable(const double* const* parameters) const`
///   (parameters[k]: the values of block k; the solve contract's optional diagnostic, detected by
///   `solve::kHasWhyNotEvaluable<O>`, see solve/observation.hpp): ImagePointBrown and ImagePoint<M>
///   give the camera stage's status (what, value, domain) with the depth of the point in front of
///   the camera (-N_z, m) and N in c; ComponentPrior the index; Distance both points. It returns
///   ok where the observation is evaluable. `solve::Problem::explain(id)` and the solver's failure
///   messages use it ("residual 17 (Whitened<ImagePoint<...>>): perspective: point behind the
///   camera, z (value -3.2; valid: z > 0) (depth ... -3.2 m ...); blocks #3 (...), ...").
///   A new observation that can return false should provide it.
///
/// Headers: `image_point.hpp` (eq 4.2.1 with 4.3.1; any camera model), `prior.hpp` (GCP, velocity, rate, delay, rotation priors), `absolute_position.hpp`
/// (eq 4.5.1), `absolute_attitude.hpp` (eqs 4.5.2 and 4.6.2), `relative_position.hpp` (eq 4.6.1),
/// `spatio_temporal.hpp` (eqs 4.7.1-4.8.2), `stochastic.hpp` (eqs 4.9.1-4.9.3), `distance.hpp`
/// (spatial distances / scale bars of close-range networks).
///
/// Example (absolute GNSS position with lever-arm and a strip shift):
/// \code
///   iso::observation::AbsolutePosition<iso::observation::GnssBias::kShift> gnss;
///   gnss.observed_in_m = {2533012.41, 1152347.20, 612.35};
///   double r[3];
///   gnss(x0, w, lever_arm, shift, r);   // r = X0 + R(w) A + S - X_gnss
/// \endcode

#include "iso/observation/absolute_attitude.hpp"
#include "iso/observation/absolute_position.hpp"
#include "iso/observation/distance.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/observation/prior.hpp"
#include "iso/observation/relative_position.hpp"
#include "iso/observation/rolling_shutter_image_point.hpp"
#include "iso/observation/spatio_temporal.hpp"
#include "iso/observation/stochastic.hpp"
