/* ----------------------------------------------------------------------
   granwave tests: the measured stability limits of Gear-5 and velocity
   Verlet behind stability_kernel.h, from the spectral radius of one step
   on the damped oscillator x'' = -x - 2 zeta x' (omega = 1).
------------------------------------------------------------------------- */

#include "gear5_kernel.h"
#include "stability_kernel.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

using granwave::GEAR5_LIMITS;
using granwave::VERLET_LIMITS;

namespace {

// Step = linear map of the state vector s (in place)
using Step = std::function<void(std::vector<double> &s, double dt, double zeta)>;

void gear5_step(std::vector<double> &s, double dt, double zeta, double c0)
{
  const auto c = granwave::gear5_coeffs(dt, c0);
  granwave::gear5_predict(c, s[0], s[1], s[2], &s[3]);
  granwave::gear5_correct(c, -s[0] - 2.0 * zeta * s[1], s[0], s[1], s[2], &s[3]);
}

// fix nve: the force of the new positions uses the half-step velocity
void verlet_step(std::vector<double> &s, double dt, double zeta)
{
  s[1] += 0.5 * dt * s[2];
  s[0] += dt * s[1];
  s[2] = -s[0] - 2.0 * zeta * s[1];
  s[1] += 0.5 * dt * s[2];
}

double spectral_radius(const Step &step, int n, double dt, double zeta)
{
  Eigen::MatrixXd m(n, n);
  for (int k = 0; k < n; ++k) {
    std::vector<double> s(n, 0.0);
    s[k] = 1.0;
    step(s, dt, zeta);
    for (int j = 0; j < n; ++j) m(j, k) = s[j];
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(m).eigenvalues().cwiseAbs().maxCoeff();
}

// smallest omega dt (step 1e-3) with spectral radius > 1 + tol
double limit(const Step &step, int n, double zeta, double tol = 1e-9)
{
  double wdt = 1e-3;
  while (wdt < 4.0 && spectral_radius(step, n, wdt, zeta) <= 1.0 + tol) wdt += 1e-3;
  return wdt;
}

const Step gear_3_20 = [](std::vector<double> &s, double dt, double z) {
  gear5_step(s, dt, z, granwave::GEAR5_C0_3_20);
};
const Step gear_3_16 = [](std::vector<double> &s, double dt, double z) {
  gear5_step(s, dt, z, granwave::GEAR5_C0_3_16);
};

}    // namespace

// Undamped Gear-5 is weakly unstable: the growth per period is tiny below
// omega dt = 0.8 and jumps above it, where the practical limit lies.
TEST(StabilityKernel, Gear5UndampedGrowthPerPeriod)
{
  for (double wdt : {0.1, 0.5, 0.8, 0.9}) {
    const double r = spectral_radius(gear_3_20, 6, wdt, 0.0);
    const double per_period = std::pow(r, 2.0 * M_PI / wdt);
    std::printf("gear5 c0 3/20, zeta 0, omega dt %.2f: rho - 1 = %.3e, growth per period %.4f\n",
                wdt, r - 1.0, per_period);
    if (wdt <= 0.1) EXPECT_LT(r - 1.0, 1e-9);
    if (wdt <= 0.8) EXPECT_LT(per_period, 1.06);
    if (wdt >= 0.9) EXPECT_GT(per_period, 1.5);
  }
}

// The formula dt_stable = 1/(omega/C_omega + gamma/C_gamma) is below the
// measured limit for every damping ratio, and not far below it.
TEST(StabilityKernel, FormulaBelowMeasuredLimits)
{
  struct Case {
    const char *name;
    Step step;
    int n;
    granwave::StabilityLimits lim;
  };
  const std::vector<Case> cases = {{"gear5 c0 3/20", gear_3_20, 6, GEAR5_LIMITS},
                                   {"gear5 c0 3/16", gear_3_16, 6, GEAR5_LIMITS},
                                   {"verlet", verlet_step, 3, VERLET_LIMITS}};
  for (const Case &c : cases)
    for (double zeta : {0.01, 0.05, 0.1, 0.3, 1.0, 3.0, 10.0}) {
      const double measured = limit(c.step, c.n, zeta);
      const double formula = granwave::stable_timestep(1.0, 2.0 * zeta, c.lim);
      std::printf("%s zeta %5.2f: measured omega dt limit %.3f, formula %.3f (ratio %.2f)\n",
                  c.name, zeta, measured, formula, formula / measured);
      EXPECT_LT(formula, measured);
      EXPECT_GT(formula, 0.6 * measured);
      // and the formula's dt itself is stable
      EXPECT_LE(spectral_radius(c.step, c.n, formula, zeta), 1.0 + 1e-9);
    }
}

// One contact between two free spheres: the Gershgorin bound equals k/m_eff.
TEST(StabilityKernel, GershgorinExactForOneContact)
{
  const double mi = 1.3e-6, mj = 2.1e-6, k = 7.5e3;
  const double bound_i = k * granwave::gershgorin_weight(mi, mj);
  const double bound_j = k * granwave::gershgorin_weight(mj, mi);
  const double exact = k * (mi + mj) / (mi * mj);
  EXPECT_GE(std::fmax(bound_i, bound_j), exact * (1.0 - 1e-14));
  EXPECT_NEAR(granwave::hertz_tangent_stiffness(2.0, 0.25), 1.5, 1e-15);
  EXPECT_EQ(granwave::hertz_tangent_stiffness(2.0, -0.1), 0.0);
  EXPECT_TRUE(std::isinf(granwave::stable_timestep(0.0, 0.0, GEAR5_LIMITS)));
}
