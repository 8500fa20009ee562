/* -*- c++ -*- ----------------------------------------------------------
   granwave: Hertz contact with normal and tangential viscous dissipation
   (Melin, PRE 49, 2353 (1994), Sec. II). Header-only, no LAMMPS
   dependency, so the force law is unit-tested on its own.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_HERTZ_KERNEL_H
#define GRANWAVE_HERTZ_KERNEL_H

#include "simd.h"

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

// the constants of one bond's force law, from the pair coefficients of its
// types and its atoms' radii and masses: the one place they are computed
struct BondLaw {
  double g;       // Y sqrt(Reff)
  double meff;    // mi mj / (mi + mj)
  double cn;      // gamma_n m_eff
  double cs;      // gamma_s m_eff
};

inline BondLaw bond_law(double Y, double gamma_n, double gamma_s, double Ri, double Rj, double mi,
                        double mj)
{
  const double meff = effective_mass(mi, mj);
  return {hertz_stiffness(Y, Ri, Rj), meff, gamma_n * meff, gamma_s * meff};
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

// tangent stiffness dF/dd = 1.5 g sqrt(d) of a contact at overlap d
inline double hertz_tangent_stiffness(double g, double d)
{
  return d > 0.0 ? 1.5 * g * std::sqrt(d) : 0.0;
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

// L 2D bonds at once (V = double2 or double4, lane k = bond k; dx, dy the
// components of del, vx, vy of vij, fx, fy of the force on i). Each lane
// does exactly the operations of hertz_contact<DAMP, 2>, in the same order,
// so the forces are bitwise the same; what is gained is that the two square
// roots and the division, the slowest instructions of a bond, serve L bonds
// (packed). A lane that does not touch gets f = 0. Returns the touching
// lanes as bits (lane k -> 1 << k); if none touches (0), fx and fy are left
// untouched.
template <bool DAMP, class V>
inline int hertz_contact_2d_lanes(V dx, V dy, V radsum, V g, V cn, V cs, V vx, V vy, V &fx,
                                  V &fy)
{
  const V r = sqrt_lanes(dx * dx + dy * dy);
  // r < radsum exactly when the scalar kernel finds a positive overlap
  const auto touch = r < radsum;
  using Mask = decltype(touch);
  const int bits = lane_bits(touch);
  if (!bits) return 0;
  // branch-free from here: which lanes touch is not predictable
  const V d = (V) ((Mask) (radsum - r) & touch);
  const V rinv = 1.0 / r;
  const V ux = dx * rinv, uy = dy * rinv;
  V fn = g * d * sqrt_lanes(d);
  if (DAMP) {
    const V vn = (V{} + ux * vx) + uy * vy;
    fn -= cn * vn;
    fx = fn * ux - cs * (vx - vn * ux);
    fy = fn * uy - cs * (vy - vn * uy);
  } else {
    fx = fn * ux;
    fy = fn * uy;
  }
  fx = (V) ((Mask) fx & touch);
  fy = (V) ((Mask) fy & touch);
  return bits;
}

}    // namespace granwave

#endif
