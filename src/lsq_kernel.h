/* -*- c++ -*- ----------------------------------------------------------
   granwave kernel: linear least squares from accumulated normal equations,
   for the in-situ diagnostics (fix front/speed: x = x0 + v t per layer;
   fix lockin: a = p0 cos(wt) + p1 sin(wt) + p2 per atom). Sums are
   accumulated during a run, so neither diagnostic stores time series.
   Header-only, no LAMMPS dependency.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LSQ_KERNEL_H
#define GRANWAVE_LSQ_KERNEL_H

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace granwave {

/* ----------------------------------------------------------------------
   straight line x = x0 + v t. sums = {n, St, Stt, Sx, Stx, Sxx}.
   The slope error is the usual standard error of a least-squares slope,
   sqrt(s^2 (G^-1)_vv) with s^2 = residual sum of squares / (n - 2).
------------------------------------------------------------------------- */

constexpr int LINE_NSUMS = 6;

inline void line_fit_add(double sums[LINE_NSUMS], double t, double x)
{
  sums[0] += 1.0;
  sums[1] += t;
  sums[2] += t * t;
  sums[3] += x;
  sums[4] += t * x;
  sums[5] += x * x;
}

struct LineFit {
  bool valid;     // at least two distinct times
  double x0, v;
  double v_error;    // 0 unless n > 2
};

inline LineFit line_fit(const double sums[LINE_NSUMS])
{
  LineFit fit = {false, 0.0, 0.0, 0.0};
  const double n = sums[0];
  if (n < 2.0) return fit;
  // centred in t: the normal equations in t stay well conditioned when the
  // samples lie far from t = 0 (late in a run)
  const double tm = sums[1] / n;
  const double stt = sums[2] - n * tm * tm;
  if (!(stt > 1e-12 * sums[2])) return fit;
  Eigen::Matrix2d gram;
  gram << n, 0.0, 0.0, stt;
  const Eigen::Vector2d rhs(sums[3], sums[4] - tm * sums[3]);
  const Eigen::Vector2d p = gram.ldlt().solve(rhs);
  fit.valid = true;
  fit.v = p(1);
  fit.x0 = p(0) - p(1) * tm;
  if (n > 2.0) {
    const double rss = std::max(0.0, sums[5] - p.dot(rhs));
    fit.v_error = std::sqrt(rss / (n - 2.0) / stt);
  }
  return fit;
}

/* ----------------------------------------------------------------------
   lock-in: basis (cos theta, sin theta, 1). All atoms are sampled at the
   same times, so they share one Gram matrix; per atom only the projections
   rhs = sum(a * basis) are stored. The fit is exact for a signal of the
   form p0 cos + p1 sin + p2 whatever the sampling (no need for a whole
   number of steps per cycle), once the Gram matrix is non-singular.
------------------------------------------------------------------------- */

constexpr int LOCKIN_NBASIS = 3;

inline Eigen::Vector3d lockin_basis(double theta)
{
  return Eigen::Vector3d(std::cos(theta), std::sin(theta), 1.0);
}

// a(t) = amplitude sin(theta + phase) + mean, phase in (-pi, pi]
struct LockinResult {
  double amplitude, phase, mean;
};

inline LockinResult lockin_result(const Eigen::Matrix3d &gram_inverse, const double rhs[3])
{
  const Eigen::Vector3d p = gram_inverse * Eigen::Vector3d(rhs[0], rhs[1], rhs[2]);
  // p0 cos + p1 sin = A sin(theta + phi) with A sin(phi) = p0, A cos(phi) = p1
  return {std::hypot(p(0), p(1)), std::atan2(p(0), p(1)), p(2)};
}

}    // namespace granwave

#endif
