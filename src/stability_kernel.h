/* -*- c++ -*- ----------------------------------------------------------
   granwave kernel: time-step stability estimate for Hertz contacts with
   viscous dissipation, and the trapezoidal rule of the energy ledger.
   Header-only, no LAMMPS dependency.

   A loaded contact with overlap d has the tangent stiffness
   k = dF/dd = 1.5 g sqrt(d) (F = g d^1.5). Linearised, the modes of the
   packing obey x'' = -omega^2 x - gamma x' with omega^2 and gamma the
   eigenvalues of M^-1/2 K M^-1/2 and M^-1/2 C M^-1/2. Gershgorin's theorem
   bounds both by per-atom sums over the loaded contacts:
     omega_max^2 <= max_i sum_j k_ij (1/m_i + 1/sqrt(m_i m_j)),
     gamma_max   <= max_i sum_j c_ij (1/m_i + 1/sqrt(m_i m_j)),
   c_ij = max(gamma_n, gamma_s) m_eff (the larger of the two damping
   coefficients of a contact). For one contact between two free spheres the
   omega bound is exact: omega^2 = k / m_eff.

   Stable time step (measured, tests/unit/test_stability_kernel.cpp): the
   spectral radius of one step on x'' = -omega^2 x - 2 zeta omega x' stays
   <= 1 for omega dt below L(zeta); both limits, omega dt -> C_omega at
   zeta -> 0 and gamma dt -> C_gamma at zeta >> 1, are covered by
     dt_stable = 1 / (omega / C_omega + gamma / C_gamma),
   which lies below L(zeta) for every zeta measured (0.01 .. 20).
------------------------------------------------------------------------- */

#ifndef GRANWAVE_STABILITY_KERNEL_H
#define GRANWAVE_STABILITY_KERNEL_H

#include "hertz_kernel.h"

#include <cmath>
#include <limits>

namespace granwave {

struct StabilityLimits {
  double omega_dt;    // C_omega: limit of omega dt without damping
  double gamma_dt;    // C_gamma: limit of gamma dt of an overdamped mode
};

// Gear-5 (both c0): undamped, the spectral radius exceeds 1 by ~1e-9 per
// step already at omega dt = 0.1 (c0 3/20) and the growth per period jumps
// from 5 % to 76 % between omega dt = 0.8 and 0.9; with any damping
// (zeta >= 0.01) it is strictly stable up to omega dt = 0.76 .. 0.80.
// Overdamped modes limit gamma dt to 0.163.
constexpr StabilityLimits GEAR5_LIMITS = {0.8, 0.16};
// velocity Verlet as fix nve runs it (forces from half-step velocities):
// omega dt < 2, gamma dt < 2.
constexpr StabilityLimits VERLET_LIMITS = {2.0, 2.0};

// accurate time step: omega_max dt <= 0.1, where undamped Gear-5 grows by
// < 1e-9 per step and velocity Verlet's frequency error (omega dt)^2/24 is
// 4e-4 (the work-precision report, doc/accuracy.md, checks it on the scenes)
constexpr double ACCURATE_OMEGA_DT = 0.1;

// weight of a contact of atom i (mass mi) with j in the Gershgorin row sum
inline double gershgorin_weight(double mi, double mj)
{
  return 1.0 / mi + 1.0 / std::sqrt(mi * mj);
}

// largest stable dt for a stiffest mode omega and damping rate gamma
// (infinite when nothing constrains it: no loaded contact)
inline double stable_timestep(double omega, double gamma, const StabilityLimits &lim)
{
  const double rate = omega / lim.omega_dt + gamma / lim.gamma_dt;
  return rate > 0.0 ? 1.0 / rate : std::numeric_limits<double>::infinity();
}

// trapezoidal rule for one step of a rate: second order in dt
inline double trapezoid(double rate_old, double rate_new, double dt)
{
  return 0.5 * dt * (rate_old + rate_new);
}

}    // namespace granwave

#endif
