/* ----------------------------------------------------------------------
   granwave tests: Gear-5 kernel, measured order of convergence against
   analytic solutions, and exactness on polynomial trajectories.
------------------------------------------------------------------------- */

#include "gear5_kernel.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

using granwave::GEAR5_C0_3_16;
using granwave::GEAR5_C0_3_20;

namespace {

using Accel = std::function<double(double x, double v, double t)>;

struct State {
  double x, v;
  std::array<double, 1 + granwave::GEAR5_NHIGH> d;    // x'', x''', x'''', x^(5)
};

State integrate(State s, const Accel &accel, double c0, double dt, int nsteps)
{
  const auto coeffs = granwave::gear5_coeffs(dt, c0);
  for (int n = 1; n <= nsteps; ++n) {
    granwave::gear5_predict(coeffs, s.x, s.v, s.d[0], &s.d[1]);
    granwave::gear5_correct(coeffs, accel(s.x, s.v, n * dt), s.x, s.v, s.d[0], &s.d[1]);
  }
  return s;
}

// x'' = -w^2 x - 2 z w x', x(0) = 1, v(0) = 0, w = 1, integrated to T = 10.
constexpr double W = 1.0, T = 10.0;

double damped_x(double z, double t)
{
  const double wd = W * std::sqrt(1.0 - z * z);
  return std::exp(-z * W * t) * (std::cos(wd * t) + z * W / wd * std::sin(wd * t));
}

// Initial state; with exact = true the higher derivatives follow from the
// ODE (x^(k+2) = -w^2 x^(k) - 2 z w x^(k+1)), else they are 0 as the fix
// starts them.
State initial(double z, bool exact)
{
  State s{1.0, 0.0, {}};
  std::array<double, 6> k{s.x, s.v, 0, 0, 0, 0};
  for (int i = 2; i < 6; ++i) k[i] = -W * W * k[i - 2] - 2.0 * z * W * k[i - 1];
  s.d = {k[2], exact ? k[3] : 0.0, exact ? k[4] : 0.0, exact ? k[5] : 0.0};
  return s;
}

// Orders log2(e(dt)/e(dt/2)) over dt = 0.2, 0.1, ... 0.0125 (w dt <= 0.2).
std::vector<double> orders(double z, double c0, bool exact)
{
  const Accel accel = [z](double x, double v, double) { return -W * W * x - 2.0 * z * W * v; };
  std::vector<double> err, ord;
  for (int k = 0; k < 5; ++k) {
    const double dt = 0.2 / (1 << k);
    const State s = integrate(initial(z, exact), accel, c0, dt, static_cast<int>(T / dt + 0.5));
    err.push_back(std::fabs(s.x - damped_x(z, T)));
  }
  std::printf("z=%g c0=%s %s init: |x-x_exact|(T=10) =", z, c0 == GEAR5_C0_3_20 ? "3/20" : "3/16",
              exact ? "exact" : "zero");
  for (double e : err) std::printf(" %.3e", e);
  std::printf("  orders:");
  for (size_t i = 0; i + 1 < err.size(); ++i) {
    ord.push_back(std::log2(err[i] / err[i + 1]));
    std::printf(" %.2f", ord.back());
  }
  std::printf("\n");
  return ord;
}

// the last two halvings are in the asymptotic regime
void expect_order(const std::vector<double> &ord, double expected, double tol)
{
  EXPECT_NEAR(ord[ord.size() - 1], expected, tol);
  EXPECT_NEAR(ord[ord.size() - 2], expected, tol);
}

}    // namespace

// Position-only force: 3/20 is superconvergent (order 6), 3/16 order 5.
TEST(Gear5Kernel, HarmonicOrders)
{
  expect_order(orders(0.0, GEAR5_C0_3_20, true), 6.0, 0.2);
  expect_order(orders(0.0, GEAR5_C0_3_16, true), 5.0, 0.15);
}

// Velocity-dependent force: both c0 give order 5, with 3/20 no worse.
TEST(Gear5Kernel, DampedOrders)
{
  for (double z : {0.1, 0.3}) {
    expect_order(orders(z, GEAR5_C0_3_20, true), 5.0, 0.1);
    expect_order(orders(z, GEAR5_C0_3_16, true), 5.0, 0.1);
  }
}

// Starting with zero higher derivatives (what fix gear5 does) leaves a
// start-up error: order 4 when only x'''' is wrong (at rest, position-only
// force), order 2 when x''' is wrong (damping with a != 0 at t = 0).
TEST(Gear5Kernel, ZeroStartOrders)
{
  const auto harmonic = orders(0.0, GEAR5_C0_3_20, false);
  EXPECT_NEAR(harmonic.back(), 4.0, 0.1);
  const auto damped = orders(0.1, GEAR5_C0_3_20, false);
  EXPECT_NEAR(damped.back(), 2.0, 0.05);
}

// With a prescribed a(t) the predictor is an exact Taylor step: polynomial
// trajectories up to degree 5 are reproduced to round-off from an exact
// start, for both c0. Degree 6 is not.
TEST(Gear5Kernel, PolynomialExactness)
{
  // x(t) = sum p_k t^k, k <= 5; a(t) = x''(t)
  const std::array<double, 7> p{0.3, -1.1, 0.7, 0.25, -0.4, 0.15, 0.05};
  for (int degree : {3, 5, 6}) {
    auto deriv = [&](int order, double t) {
      double sum = 0.0;
      for (int k = order; k <= degree; ++k) {
        double c = p[k];
        for (int j = 0; j < order; ++j) c *= k - j;
        sum += c * std::pow(t, k - order);
      }
      return sum;
    };
    const Accel accel = [&](double, double, double t) { return deriv(2, t); };
    const State s0{deriv(0, 0.0), deriv(1, 0.0),
                   {deriv(2, 0.0), deriv(3, 0.0), deriv(4, 0.0), deriv(5, 0.0)}};
    for (double c0 : {GEAR5_C0_3_20, GEAR5_C0_3_16}) {
      const double dt = 0.01;
      const State s = integrate(s0, accel, c0, dt, 200);
      const double ex = std::fabs(s.x - deriv(0, 2.0)), ev = std::fabs(s.v - deriv(1, 2.0));
      std::printf("degree %d c0=%.4f: |x err| %.2e |v err| %.2e\n", degree, c0, ex, ev);
      if (degree <= 5) {
        EXPECT_LT(ex, 1e-13);
        EXPECT_LT(ev, 1e-12);
      } else {
        EXPECT_GT(ev, 1e-11);
      }
    }
  }
}

// Constant acceleration with inconsistent higher derivatives (an atom whose
// force has become constant): the corrector damps x''' .. x^(5) toward 0.
// In SI units with dt = 1e-7 s they must never pass through subnormal
// numbers (the slow path of the FPU); with a = 0 they reach exactly 0 (with
// a != 0 they stop changing once a_pred rounds to a).
TEST(Gear5Kernel, DecayingDerivativesNeverSubnormal)
{
  for (double a : {0.0, -9.81}) {
    State s{1e-3, 0.0, {a, 1e3, 1e9, 1e15}};
    const auto coeffs = granwave::gear5_coeffs(1e-7, GEAR5_C0_3_20);
    int subnormal = 0, steps_to_zero = -1;
    for (int n = 0; n < 20000; ++n) {
      granwave::gear5_predict(coeffs, s.x, s.v, s.d[0], &s.d[1]);
      granwave::gear5_correct(coeffs, a, s.x, s.v, s.d[0], &s.d[1]);
      for (double value : {s.x, s.v, s.d[0], s.d[1], s.d[2], s.d[3]})
        if (std::fpclassify(value) == FP_SUBNORMAL) ++subnormal;
      if (steps_to_zero < 0 && s.d[1] == 0.0 && s.d[2] == 0.0 && s.d[3] == 0.0) steps_to_zero = n;
    }
    std::printf("a = %g: x''' x'''' x5 = %.3e %.3e %.3e, exactly 0 after %d steps\n", a, s.d[1],
                s.d[2], s.d[3], steps_to_zero);
    EXPECT_EQ(subnormal, 0);
    if (a == 0.0) {
      EXPECT_GE(steps_to_zero, 0);
    }
  }
}

// fix gear5 runs the kernel on (x, y) pairs as a GCC vector of two doubles
// and scales held components by 0: both must give exactly the scalar
// results, and a held component must keep every value bit for bit.
TEST(Gear5Kernel, VectorAndHeldComponentsExact)
{
  typedef double double2 __attribute__((vector_size(2 * sizeof(double))));
  const auto coeffs = granwave::gear5_coeffs(5e-7, GEAR5_C0_3_20);
  State s[2] = {{1e-3, 0.02, {-9.81, 3e3, -2e8, 5e13}}, {-2e-4, -0.5, {1.5, -7e2, 4e7, -1e12}}};
  const State held = s[1];
  double2 x = {s[0].x, s[1].x}, v = {s[0].v, s[1].v}, d[4];
  for (int k = 0; k < 4; ++k) d[k] = double2{s[0].d[k], s[1].d[k]};
  const double2 on = {1.0, 0.0};
  for (int n = 1; n <= 1000; ++n) {
    const double a_new = -9.81 + 1e3 * std::sin(1e4 * n * 5e-7) - 4e6 * s[0].x;
    granwave::gear5_predict(coeffs, s[0].x, s[0].v, s[0].d[0], &s[0].d[1]);
    granwave::gear5_correct(coeffs, a_new, s[0].x, s[0].v, s[0].d[0], &s[0].d[1]);
    granwave::gear5_predict(coeffs, x, v, d[0], &d[1], on);
    granwave::gear5_correct(coeffs, double2{a_new, 123.0}, x, v, d[0], &d[1], on);
  }
  EXPECT_EQ(x[0], s[0].x);
  EXPECT_EQ(v[0], s[0].v);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(d[k][0], s[0].d[k]);
  EXPECT_EQ(x[1], held.x);
  EXPECT_EQ(v[1], held.v);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(d[k][1], held.d[k]);
}

// The flush of a vector (sign bits cleared, then one comparison) gives the
// scalar flush (fabs) lane by lane: 0 below the limit, the value kept at and
// above it, NaN and infinities kept, -0 becoming +0 as in the scalar code.
TEST(Gear5Kernel, VectorFlushIsTheScalarFlush)
{
  typedef double double2 __attribute__((vector_size(2 * sizeof(double))));
  const double tiny = 1e-250;
  const double values[] = {0.0,         -0.0,       tiny,       -tiny,      0.5 * tiny,
                           -0.5 * tiny, 4e-320,     -4e-320,    2.0 * tiny, -2.0 * tiny,
                           1.0,         -1.0,       INFINITY,   -INFINITY,  NAN};
  for (double value : values) {
    double scalar = value;
    granwave::gear5_flush(scalar, tiny);
    double2 vector = {value, -value};
    granwave::gear5_flush(vector, tiny);
    double negated = -value;
    granwave::gear5_flush(negated, tiny);
    EXPECT_EQ(std::memcmp(&vector[0], &scalar, sizeof(double)), 0) << value;
    EXPECT_EQ(std::memcmp(&vector[1], &negated, sizeof(double)), 0) << -value;
    EXPECT_EQ(scalar == 0.0, std::fabs(value) < tiny) << value;
  }
}
