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

// p0 cos + p1 sin + p2 = A sin(theta + phi) + p2 with A sin(phi) = p0, A cos(phi) = p1
inline LockinResult lockin_coefficients(double p0, double p1, double p2)
{
  return {std::hypot(p0, p1), std::atan2(p0, p1), p2};
}

inline LockinResult lockin_result(const Eigen::Matrix3d &gram_inverse, const double rhs[3])
{
  const Eigen::Vector3d p = gram_inverse * Eigen::Vector3d(rhs[0], rhs[1], rhs[2]);
  return lockin_coefficients(p(0), p(1), p(2));
}

/* ----------------------------------------------------------------------
   the lock-in of the acceleration a = u'' from samples of the displacement
   u, every h from t0 to t1 = t0 + M h (rhs = the sums of u * basis over
   the M samples before t1), with u and v known at both ends: the least-squares
   fit of a over the interval [t0, t1] itself, whose Gram matrix is known in
   closed form and whose projections follow by integration by parts, exact:
     int a cos = [v cos + w u sin] - w^2 int u cos
     int a sin = [v sin - w u cos] - w^2 int u sin,      int a = [v]
   with the integrals of u from its samples by the trapezoidal rule and the
   Euler-Maclaurin end correction -(h^2/12)[f'] (f' = (u cos)' or (u sin)',
   known from u and v at the ends): fourth order in h for a smooth u, exact
   for u of the fitted form over whole cycles. The
   displacement is smooth, so it may be sampled every N steps, where the
   acceleration of clapping contacts is broadband and may not
   (doc/fix_lockin.rst).
------------------------------------------------------------------------- */

struct LockinEnds {
  double t0, u0, v0;    // first sample: time, u, v
  double t1, u1, v1;    // the sample that ends the interval
};

inline LockinResult lockin_second_derivative(double omega, double h, const double rhs[3],
                                             const LockinEnds &e)
{
  const double T = e.t1 - e.t0;
  const double th0 = omega * e.t0, th1 = omega * e.t1;
  const double c0 = std::cos(th0), s0 = std::sin(th0);
  const double c1 = std::cos(th1), s1 = std::sin(th1);
  // [f] = f(t1) - f(t0); the trapezoid weighs both ends by 1/2
  const double ucos = e.u1 * c1 - e.u0 * c0, usin = e.u1 * s1 - e.u0 * s0;
  const double vcos = e.v1 * c1 - e.v0 * c0, vsin = e.v1 * s1 - e.v0 * s0;
  const double end = h * h / 12.0;
  const double int_ucos =
      h * (rhs[0] + 0.5 * ucos) - end * (vcos - omega * usin);
  const double int_usin =
      h * (rhs[1] + 0.5 * usin) - end * (vsin + omega * ucos);
  const double w2 = omega * omega;
  const Eigen::Vector3d proj(vcos + omega * usin - w2 * int_ucos,
                             vsin - omega * ucos - w2 * int_usin, e.v1 - e.v0);
  // int over [t0, t1] of the basis' products
  const double d2 = (std::sin(2.0 * th1) - std::sin(2.0 * th0)) / (4.0 * omega);
  Eigen::Matrix3d gram;
  gram(0, 0) = 0.5 * T + d2;
  gram(1, 1) = 0.5 * T - d2;
  gram(2, 2) = T;
  gram(0, 1) = gram(1, 0) = (s1 * s1 - s0 * s0) / (2.0 * omega);
  gram(0, 2) = gram(2, 0) = (s1 - s0) / omega;
  gram(1, 2) = gram(2, 1) = (c0 - c1) / omega;
  const Eigen::Vector3d p = gram.ldlt().solve(proj);
  return lockin_coefficients(p(0), p(1), p(2));
}

}    // namespace granwave

#endif
