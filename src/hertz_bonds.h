/* -*- c++ -*- ----------------------------------------------------------
   granwave: the 2D bond loop of pair_style hertz/lattice, L bonds per
   iteration (hertz_contact_2d_lanes). Header-only and free of LAMMPS, so
   the same template serves the SSE2 build (double2) and the AVX2
   translation unit (double4, src/hertz_bonds_avx2.cpp), and is
   unit-tested against a scalar loop.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_HERTZ_BONDS_H
#define GRANWAVE_HERTZ_BONDS_H

#include "hertz_kernel.h"

#include <cstring>
#include <utility>

namespace granwave {

// a bond between local atoms i and j and the constants of its force law
struct BondIndex {
  int i, j;
};
struct BondConstants {
  double g, cn, cs;    // Y sqrt(Reff), gamma_n m_eff, gamma_s m_eff
};

// V with lane k = value(k)
template <class V, class F, std::size_t... K> inline V lanes_of(F value, std::index_sequence<K...>)
{
  return V{value(static_cast<int>(K))...};
}

// hertz_bonds_2d (below) for one stride: with UNIFORM (stride 0) the
// constants and the radius sum are loop invariants
template <bool DAMP, bool NEWTON_PAIR, bool UNIFORM, class V>
inline int hertz_bonds_2d_loop(const BondIndex *bond, int nbonds, const BondConstants *coeffs,
                               const double *x, const double *v, const double *radius,
                               double *f, int nlocal)
{
  constexpr int L = sizeof(V) / sizeof(double);
  // (coeffs may be empty then)
  if (nbonds < L) return 0;
  const auto lane = std::make_index_sequence<L>();
  auto constants = [&](int n, double BondConstants::*member) {
    return lanes_of<V>([&](int k) { return coeffs[UNIFORM ? 0 : n + k].*member; }, lane);
  };
  const V g0 = UNIFORM ? constants(0, &BondConstants::g) : V{};
  const V cn0 = UNIFORM ? constants(0, &BondConstants::cn) : V{};
  const V cs0 = UNIFORM ? constants(0, &BondConstants::cs) : V{};
  const V rsum0 = V{} + (UNIFORM ? radius[bond[0].i] + radius[bond[0].j] : 0.0);
  auto row = [](const double *p) {
    double2 a;
    memcpy(&a, p, sizeof(a));
    return a;
  };
  // the force on i is summed in a register over a run of bonds of the same
  // atom i (the pair lists each atom's bonds together) and stored when the
  // run ends: no bond of the run has i as its j, and the order of the
  // terms, memory value first, is the scalar loop's
  int iacc = -1;
  double2 facc = {0.0, 0.0};
  int n = 0;
  for (; n + L <= nbonds; n += L) {
    const BondIndex *b = bond + n;
    double2 del[L], vij[L];
    for (int k = 0; k < L; ++k) {
      del[k] = row(x + 3 * b[k].i) - row(x + 3 * b[k].j);
      vij[k] = DAMP ? row(v + 3 * b[k].i) - row(v + 3 * b[k].j) : double2{};
    }
    V fx, fy;
    if (!hertz_contact_2d_lanes<DAMP>(
            lanes_of<V>([&](int k) { return del[k][0]; }, lane),
            lanes_of<V>([&](int k) { return del[k][1]; }, lane),
            UNIFORM ? rsum0
                    : lanes_of<V>([&](int k) { return radius[b[k].i] + radius[b[k].j]; }, lane),
            UNIFORM ? g0 : constants(n, &BondConstants::g),
            UNIFORM ? cn0 : constants(n, &BondConstants::cn),
            UNIFORM ? cs0 : constants(n, &BondConstants::cs),
            lanes_of<V>([&](int k) { return vij[k][0]; }, lane),
            lanes_of<V>([&](int k) { return vij[k][1]; }, lane), fx, fy))
      continue;
    for (int k = 0; k < L; ++k) {
      const double2 fk = {fx[k], fy[k]};
      if (b[k].i != iacc) {
        if (iacc >= 0) memcpy(f + 3 * iacc, &facc, sizeof(facc));
        iacc = b[k].i;
        facc = row(f + 3 * iacc);
      }
      facc += fk;
      if (NEWTON_PAIR || b[k].j < nlocal) {
        const double2 fj = row(f + 3 * b[k].j) - fk;
        memcpy(f + 3 * b[k].j, &fj, sizeof(fj));
      }
    }
  }
  if (iacc >= 0) memcpy(f + 3 * iacc, &facc, sizeof(facc));
  return n;
}

// Adds the forces of bonds [0, n) to f, n the largest multiple of L not
// above nbonds, and returns n (the caller does the rest). x, v, f are the
// atoms' rows of 3 (x, y of atom i at 3 i); coefficient k of bond n is
// coeffs[n * stride] (stride 0: one entry for all bonds, which then also
// share the radius sum of the first bond); with NEWTON_PAIR
// false, ghosts (j >= nlocal) get no force. Bonds are summed into f in
// list order, as a scalar loop would, so the forces are bitwise its forces.
template <bool DAMP, bool NEWTON_PAIR, class V>
inline int hertz_bonds_2d(const BondIndex *bond, int nbonds, const BondConstants *coeffs,
                          int stride, const double *x, const double *v, const double *radius,
                          double *f, int nlocal)
{
  return stride ? hertz_bonds_2d_loop<DAMP, NEWTON_PAIR, false, V>(bond, nbonds, coeffs, x, v,
                                                                    radius, f, nlocal)
                : hertz_bonds_2d_loop<DAMP, NEWTON_PAIR, true, V>(bond, nbonds, coeffs, x, v,
                                                                   radius, f, nlocal);
}

#if defined(GRANWAVE_AVX2)
// hertz_bonds_2d with V = double4, compiled for AVX2 (src/hertz_bonds_avx2.cpp);
// call only if use_avx2()
int hertz_bonds_2d_avx2(bool damp, bool newton_pair, const BondIndex *bond, int nbonds,
                        const BondConstants *coeffs, int stride, const double *x,
                        const double *v, const double *radius, double *f, int nlocal);
#endif

}    // namespace granwave

#endif
