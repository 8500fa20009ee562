/* -*- c++ -*- ----------------------------------------------------------
   granwave: Hertz contact with normal and tangential viscous dissipation
   (Melin, PRE 49, 2353 (1994), Sec. II). Header-only, no LAMMPS
   dependency, so the force law is unit-tested on its own.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_HERTZ_KERNEL_H
#define GRANWAVE_HERTZ_KERNEL_H

#include "double2.h"

#include <cmath>

namespace granwave {

// g = Y sqrt(Reff), Reff = Ri Rj / (Ri + Rj)
inline double hertz_stiffness(double Y, double Ri, double Rj)
{
  return Y * std::sqrt(Ri * Rj / (Ri + Rj));
}

inline double effective_mass(double mi, double mj)
{
  return mi * mj / (mi + mj);
}

// elastic force magnitude g d^1.5 and energy (2/5) g d^2.5 for overlap d > 0;
// d*sqrt(d) instead of pow() keeps the hot loop cheap
inline double hertz_force(double g, double d)
{
  return d > 0.0 ? g * d * std::sqrt(d) : 0.0;
}

inline double hertz_energy(double g, double d)
{
  return d > 0.0 ? 0.4 * g * d * d * std::sqrt(d) : 0.0;
}

// in-plane perpendicular t = (-u_y, u_x) of a 2D unit vector
inline void perpendicular_2d(const double u[3], double t[3])
{
  t[0] = -u[1];
  t[1] = u[0];
  t[2] = 0.0;
}

// Force on i from j for del = xi - xj (rsq = |del|^2), radsum = Ri + Rj,
// vij = vi - vj, cn = gamma_n m_eff, cs = gamma_s m_eff:
//   f = g d^1.5 u - cn (u.vij) u - cs (vij - (u.vij) u),   u = del / r.
// The tangential term is the full tangential part of vij; in 2D it equals
// (t.vij) t with t = perpendicular_2d(u). With DAMP false the dissipation is
// not computed at all. Only the first DIM components are read and written:
// DIM = 2 for 2D, where the z components are zero and would add nothing.
// Returns the overlap d = radsum - r > 0, or 0 (and leaves f untouched)
// when the spheres do not touch.
template <bool DAMP, int DIM = 3>
inline double hertz_contact(const double del[], double rsq, double radsum, double g, double cn,
                            double cs, const double vij[], double f[])
{
  if (rsq >= radsum * radsum) return 0.0;
  const double r = std::sqrt(rsq);
  const double d = radsum - r;
  const double rinv = 1.0 / r;
  double u[DIM];
  for (int k = 0; k < DIM; ++k) u[k] = del[k] * rinv;
  double fn = g * d * std::sqrt(d);
  if (DAMP) {
    double vn = 0.0;
    for (int k = 0; k < DIM; ++k) vn += u[k] * vij[k];
    fn -= cn * vn;
    for (int k = 0; k < DIM; ++k) f[k] = fn * u[k] - cs * (vij[k] - vn * u[k]);
  } else {
    for (int k = 0; k < DIM; ++k) f[k] = fn * u[k];
  }
  return d;
}

// Two 2D bonds at once, for the hot loop: lane k of every double2 belongs
// to bond k, except del*, vij* and f*, which are the (x, y) vectors of one
// bond. Each lane does exactly the operations of hertz_contact<DAMP, 2>, in
// the same order, so the forces are bitwise the same; what is gained is
// that the two square roots and the division, the slowest instructions of
// a bond, serve both bonds (packed SSE2). A lane that does not touch gets
// f = 0. Returns the touching lanes as bits (bond 0 -> 1, bond 1 -> 2); if
// neither touches (0), f0 and f1 are left untouched.
template <bool DAMP>
inline int hertz_contact_2d_x2(double2 del0, double2 del1, double2 radsum, double2 g, double2 cn,
                               double2 cs, double2 vij0, double2 vij1, double2 &f0, double2 &f1)
{
  const double2 sq0 = del0 * del0, sq1 = del1 * del1;
  const double2 rsq = double2{sq0[0], sq1[0]} + double2{sq0[1], sq1[1]};
  const double2 r = sqrt2(rsq);
  const double2 zero = {0.0, 0.0};
  // r < radsum exactly when the scalar kernel finds a positive overlap
  const auto touch = r < radsum;
  const int bits = (touch[0] ? 1 : 0) | (touch[1] ? 2 : 0);
  if (!bits) return 0;
  const double2 d = (double2) ((mask2) (radsum - r) & touch);
  const double2 rinv = 1.0 / r;
  const double2 u0 = del0 * rinv[0], u1 = del1 * rinv[1];
  double2 fn = g * d * sqrt2(d);
  if (DAMP) {
    const double2 p0 = u0 * vij0, p1 = u1 * vij1;
    const double2 vn = (zero + double2{p0[0], p1[0]}) + double2{p0[1], p1[1]};
    fn -= cn * vn;
    f0 = fn[0] * u0 - cs[0] * (vij0 - vn[0] * u0);
    f1 = fn[1] * u1 - cs[1] * (vij1 - vn[1] * u1);
  } else {
    f0 = fn[0] * u0;
    f1 = fn[1] * u1;
  }
  // branch-free: which lanes touch is not predictable in a moving packing
  f0 = keep2(f0, touch[0]);
  f1 = keep2(f1, touch[1]);
  return bits;
}

}    // namespace granwave

#endif
