/* -*- c++ -*- ----------------------------------------------------------
   granwave: fifth-order (six-value) Gear predictor-corrector for one
   component of a second-order ODE x'' = a(x, x', t).

   The state is x, v = x', a = x'' and h = (x''', x'''', x^(5)), all
   UNSCALED. Allen & Tildesley's scaled values r_k = dt^k/k! x^(k) underflow
   into denormal numbers with SI units and dt ~ 1e-7 s (a kernel ran 7x
   slower); here the dt factors live in the coefficients instead, computed
   once per time step size. The predictor is the Taylor (Pascal) step in
   Horner form; the corrector adds c_k k!/dt^k * (dt^2/2)(a_new - a_pred)
   to x^(k) with Gear's c = (c0, 251/360, 1, 11/18, 1/6, 1/60).

   Unscaled storage is not enough on its own: where the acceleration is
   constant (a_x = 0 in a quiet lattice, free flight) the corrector damps
   x''' .. x^(5) geometrically, right through the subnormal range. So the
   corrector flushes them to 0 once their contribution to a step,
   dt^k |x^(k)|, is below GEAR5_FLUSH: far below any meaningful length in
   any unit system, and far enough above DBL_MIN that every product in the
   predictor stays a normal number.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_GEAR5_KERNEL_H
#define GRANWAVE_GEAR5_KERNEL_H

#include <cmath>

namespace granwave {

// Gear's c0 for the six-value method: 3/20 (default, see doc/fix_gear5.rst
// for the measured orders) and 3/16 (the value often quoted for
// velocity-dependent forces).
constexpr double GEAR5_C0_3_20 = 3.0 / 20.0;
constexpr double GEAR5_C0_3_16 = 3.0 / 16.0;

// Number of derivatives above x'' per component (x''', x'''', x^(5)).
constexpr int GEAR5_NHIGH = 3;

constexpr double GEAR5_FLUSH = 1e-250;

struct Gear5Coeffs {
  double dt;                     // predictor Horner factors: dt, dt/2 .. dt/5
  double h2, h3, h4, h5;
  double k0, k1, k3, k4, k5;     // corrector gains on (a_new - a_pred)
  double tiny3, tiny4, tiny5;    // flush-to-zero limits GEAR5_FLUSH / dt^k
};

inline Gear5Coeffs gear5_coeffs(double dt, double c0)
{
  Gear5Coeffs c;
  c.dt = dt;
  c.h2 = dt / 2.0;
  c.h3 = dt / 3.0;
  c.h4 = dt / 4.0;
  c.h5 = dt / 5.0;
  // c_k k! / (2 dt^(k-2)) for k = 0, 1, 3, 4, 5 (c_2 k!/2 = 1: a = a_new)
  c.k0 = c0 * dt * dt / 2.0;
  c.k1 = (251.0 / 360.0) * dt / 2.0;
  c.k3 = 3.0 * (11.0 / 18.0) / dt;
  c.k4 = 12.0 * (1.0 / 6.0) / (dt * dt);
  c.k5 = 60.0 * (1.0 / 60.0) / (dt * dt * dt);
  c.tiny3 = GEAR5_FLUSH / (dt * dt * dt);
  c.tiny4 = c.tiny3 / dt;
  c.tiny5 = c.tiny4 / dt;
  return c;
}

// h[0] = x''', h[S] = x'''', h[2S] = x^(5) of one component: S = 1 for a
// plain array, S = DIM when the DIM components of each derivative are
// stored together (fix gear5's per-atom layout). T is double, or a GCC
// vector of doubles (vector_size) that carries several components at once:
// the same operations, each exactly rounded, so the results are identical.

// Taylor step of all six values; in place works because each line reads
// only values of higher order that are still the old ones. With on = 0
// (a held component) every value stays exactly what it is: the increments
// are scaled by 0 or 1, both exact, so free and held components share one
// branch-free code path.
template <int S = 1, class T = double>
inline void gear5_predict(const Gear5Coeffs &c, T &x, T &v, T &a, T *h, const T &on = T{} + 1.0)
{
  x += on * (c.dt * (v + c.h2 * (a + c.h3 * (h[0] + c.h4 * (h[S] + c.h5 * h[2 * S])))));
  v += on * (c.dt * (a + c.h2 * (h[0] + c.h3 * (h[S] + c.h4 * h[2 * S]))));
  a += on * (c.dt * (h[0] + c.h2 * (h[S] + c.h3 * h[2 * S])));
  h[0] += on * (c.dt * (h[S] + c.h2 * h[2 * S]));
  h[S] += on * (c.dt * h[2 * S]);
}

// value = 0 where |value| < tiny, in place (T only by reference: no vector
// is passed or returned by value, whose calling convention would depend on
// the instruction set); a NaN is kept. For GCC vectors of doubles |value|
// clears the sign bits (their comparisons give the integer vector type of
// the same size).
inline void gear5_flush(double &value, double tiny)
{
  value = std::fabs(value) < tiny ? 0.0 : value;
}
template <class T> inline void gear5_flush(T &value, double tiny)
{
  using Bits = decltype(value < value);
  const T magnitude = (T) ((Bits) value & ~(Bits) (-T{}));
  value = magnitude < tiny ? T{} : value;
}

// Correction from the acceleration evaluated at the predicted state. With
// on = 0 the correction is zero: x, v and a keep their values exactly.
template <int S = 1, class T = double>
inline void gear5_correct(const Gear5Coeffs &c, const T &a_new, T &x, T &v, T &a, T *h,
                          const T &on = T{} + 1.0)
{
  const T delta = on * (a_new - a);
  x += c.k0 * delta;
  v += c.k1 * delta;
  a = on != 0.0 ? a_new : a;
  h[0] += c.k3 * delta;
  h[S] += c.k4 * delta;
  h[2 * S] += c.k5 * delta;
  gear5_flush(h[0], c.tiny3);
  gear5_flush(h[S], c.tiny4);
  gear5_flush(h[2 * S], c.tiny5);
}

}    // namespace granwave

#endif
