// Convert the thesis' Brown calibration of the Sony NEX-5R + 16 mm (Tab. 6.7; eq 4.3.1, mm, y up,
// a correction of the measured coordinates) into OpenCV coefficients (k1, k2, p1, p2, k3 on the
// normalised plane, y down, a distortion of the prediction), and back, printing the residuals.
// Estimated: OpenCV k1 k2 p1 p2 k3 by linear least squares, then k1..k6 p1 p2 by Levenberg-Marquardt (with
// the analytic Jacobian of distortion::OpenCv), and thesis K1 K2 K3 P1 P2 back from the 5-coefficient
// OpenCV set, all on a 41 x 27 grid of pixels covering the whole image. Fixed: c, x0, y0 (mapped exactly to fx, fy, cx,
// cy). Observations: the grid pixels and their ideal directions. Backend: Eigen QR (dense), no solver module.
// The two models are not algebraically equivalent (one corrects, the other distorts), so the
// conversion is a fit; its residual in pixels is the quantity to look at.
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include <iso/camera.hpp>

int main() {
  using namespace iso::camera;
  const Sensor sensor = Sensor::square(4912, 3264, 4.78e-3);
  const double c = 15.8777, x0 = -0.1694, y0 = 0.1190;
  const double thesis[5] = {-2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5};  // K1 K2 K3 P1 P2
  const distortion::Brown<> brown;
  // Camera matrix: principal point of x0, y0 (y up) in pixel coordinates (row down).
  const double pix = sensor.pixel_width_mm_;
  const double fx = c / pix, fy = c / pix;
  const double cx = sensor.centre_col() + x0 / pix, cy = sensor.centre_row() - y0 / pix;
  std::printf("fx = fy = %.4f px, cx = %.4f px, cy = %.4f px\n", fx, cx, cy);

  // Samples: measured pixel -> measured reduced mm -> ideal reduced mm (thesis, closed form) ->
  // ideal normalised OpenCV coordinates (x right, y down, z forward: u = xb/c, v = -yb/c).
  struct Sample { double px[2], ideal_n[2], meas_red[2]; };
  std::vector<Sample> samples;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 26; ++j) {
      Sample s;
      s.px[0] = -0.5 + sensor.width_px_ * i / 40.0;
      s.px[1] = -0.5 + sensor.height_px_ * j / 26.0;
      double mm[2];
      sensor.unproject(s.px, static_cast<const double*>(nullptr), mm).ignore();
      s.meas_red[0] = mm[0] - x0;
      s.meas_red[1] = mm[1] - y0;
      double ideal[2];
      if (!brown.unproject(s.meas_red, thesis, ideal).ok()) return 1;
      s.ideal_n[0] = ideal[0] / c;
      s.ideal_n[1] = -ideal[1] / c;
      samples.push_back(s);
    }

  // Forward fit: distorted normalised target d = ((u - cx)/fx, (v - cy)/fy) = D(ideal; k1 k2 p1 p2 k3),
  // linear in the coefficients.
  const int n = static_cast<int>(samples.size());
  Eigen::MatrixXd a(2 * n, 5);
  Eigen::VectorXd b(2 * n);
  for (int k = 0; k < n; ++k) {
    const double x = samples[k].ideal_n[0], y = samples[k].ideal_n[1], r2 = x * x + y * y;
    a.row(2 * k) << x * r2, x * r2 * r2, 2 * x * y, r2 + 2 * x * x, x * r2 * r2 * r2;
    a.row(2 * k + 1) << y * r2, y * r2 * r2, r2 + 2 * y * y, 2 * x * y, y * r2 * r2 * r2;
    b(2 * k) = (samples[k].px[0] - cx) / fx - x;
    b(2 * k + 1) = (samples[k].px[1] - cy) / fy - y;
  }
  const Eigen::VectorXd k5 = a.colPivHouseholderQr().solve(b);
  double cv[16] = {k5(0), k5(1), k5(2), k5(3), k5(4), 0, 0, 0, 0, 0, 0, 0, fx, fy, cx, cy};
  std::printf("OpenCV distCoeffs (k1, k2, p1, p2, k3) = (%.6e, %.6e, %.6e, %.6e, %.6e)\n", cv[0], cv[1], cv[2], cv[3], cv[4]);

  // Residual of the conversion: project the ideal directions with OpenCV, compare with the pixels.
  const OpenCvCamera ocv;
  double rms = 0, worst = 0;
  for (const auto& s : samples) {
    const double p[3] = {s.ideal_n[0], s.ideal_n[1], 1.0};
    double px[2];
    if (!ocv.project(p, cv, px).ok()) return 1;
    const double e = std::hypot(px[0] - s.px[0], px[1] - s.px[1]);
    rms += e * e;
    worst = std::max(worst, e);
  }
  rms = std::sqrt(rms / n);
  std::printf("thesis -> OpenCV (5 coefficients) residual over the image: RMS %.4f px, max %.4f px\n", rms, worst);

  // Rational model: Levenberg-Marquardt on k1 k2 p1 p2 k3 k4 k5 k6 with the analytic parameter
  // Jacobian of distortion::OpenCv (2 x 12, the first 8 columns), started from the linear solution.
  // (The rational numerator and denominator are nearly interchangeable: damping is required.)
  double cv8[16];
  for (int i = 0; i < 16; ++i) cv8[i] = cv[i];
  auto evaluate = [&](const double* q, Eigen::VectorXd& res, Eigen::MatrixXd* jac) {
    for (int k = 0; k < n; ++k) {
      double d[2], jp[24];
      if (!distortion::OpenCv::closed_form(samples[k].ideal_n, q, d, iso::core::NoJac{}, jp).ok()) return false;
      res(2 * k) = fx * d[0] + cx - samples[k].px[0];
      res(2 * k + 1) = fy * d[1] + cy - samples[k].px[1];
      if (jac)
        for (int j = 0; j < 8; ++j) {
          (*jac)(2 * k, j) = fx * jp[j];
          (*jac)(2 * k + 1, j) = fy * jp[12 + j];
        }
    }
    return true;
  };
  Eigen::VectorXd res(2 * n), trial_res(2 * n);
  Eigen::MatrixXd jac(2 * n, 8);
  if (!evaluate(cv8, res, &jac)) return 1;
  double lambda = 1e-3;
  for (int it = 0; it < 100 && lambda < 1e12; ++it) {
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    Eigen::MatrixXd damped = jtj;
    damped.diagonal() += lambda * jtj.diagonal();
    const Eigen::VectorXd step = damped.ldlt().solve(-jac.transpose() * res);
    double trial[16];
    for (int i = 0; i < 16; ++i) trial[i] = cv8[i];
    for (int j = 0; j < 8; ++j) trial[j] += step(j);
    if (evaluate(trial, trial_res, nullptr) && trial_res.squaredNorm() < res.squaredNorm()) {
      const bool done = res.squaredNorm() - trial_res.squaredNorm() < 1e-12 * res.squaredNorm();
      for (int j = 0; j < 8; ++j) cv8[j] = trial[j];
      evaluate(cv8, res, &jac);
      lambda *= 0.3;
      if (done) break;
    } else {
      lambda *= 10;
    }
  }
  double rms8 = 0, worst8 = 0;
  for (const auto& s : samples) {
    const double p[3] = {s.ideal_n[0], s.ideal_n[1], 1.0};
    double px[2];
    if (!ocv.project(p, cv8, px).ok()) return 1;
    const double e = std::hypot(px[0] - s.px[0], px[1] - s.px[1]);
    rms8 += e * e;
    worst8 = std::max(worst8, e);
  }
  rms8 = std::sqrt(rms8 / n);
  std::printf("OpenCV rational (k1 k2 p1 p2 k3 k4 k5 k6) = (%.6e, %.6e, %.6e, %.6e, %.6e, %.6e, %.6e, %.6e)\n", cv8[0],
              cv8[1], cv8[2], cv8[3], cv8[4], cv8[5], cv8[6], cv8[7]);
  std::printf("thesis -> OpenCV (8 coefficients) residual over the image: RMS %.4f px, max %.4f px\n", rms8, worst8);

  // Back: from the OpenCV model to thesis coefficients. Ideal directions by OpenCV undistortion
  // (Newton), then delta(meas) = meas - ideal is linear in K1 K2 K3 P1 P2.
  Eigen::MatrixXd a2(2 * n, 5);
  Eigen::VectorXd b2(2 * n);
  for (int k = 0; k < n; ++k) {
    double ray[3];
    if (!ocv.unproject(samples[k].px, cv, ray).ok()) return 1;
    const double ideal[2] = {c * ray[0] / ray[2], -c * ray[1] / ray[2]};
    const double xb = samples[k].meas_red[0], yb = samples[k].meas_red[1], r2 = xb * xb + yb * yb;
    a2.row(2 * k) << xb * r2, xb * r2 * r2, xb * r2 * r2 * r2, 2 * xb * yb, r2 + 2 * xb * xb;
    a2.row(2 * k + 1) << yb * r2, yb * r2 * r2, yb * r2 * r2 * r2, r2 + 2 * yb * yb, 2 * xb * yb;
    b2(2 * k) = xb - ideal[0];
    b2(2 * k + 1) = yb - ideal[1];
  }
  const Eigen::VectorXd back = a2.colPivHouseholderQr().solve(b2);
  std::printf("thesis K1 K2 K3 P1 P2: original (%.4e, %.4e, %.4e, %.4e, %.4e)\n", thesis[0], thesis[1], thesis[2],
              thesis[3], thesis[4]);
  std::printf("                       back     (%.4e, %.4e, %.4e, %.4e, %.4e)\n", back(0), back(1), back(2), back(3),
              back(4));
  double rms2 = 0, worst2 = 0;
  const double back_k[5] = {back(0), back(1), back(2), back(3), back(4)};
  for (const auto& s : samples) {
    double i0[2], i1[2];
    brown.unproject(s.meas_red, thesis, i0).ignore();
    brown.unproject(s.meas_red, back_k, i1).ignore();
    const double e = std::hypot(i1[0] - i0[0], i1[1] - i0[1]) / pix;
    rms2 += e * e;
    worst2 = std::max(worst2, e);
  }
  rms2 = std::sqrt(rms2 / n);
  std::printf("round trip thesis -> OpenCV -> thesis, corrected coordinates: RMS %.4f px, max %.4f px\n", rms2, worst2);
  return (rms < 1.0 && rms2 < 1.0) ? 0 : 1;
}
