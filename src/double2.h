/* -*- c++ -*- ----------------------------------------------------------
   granwave: two doubles as one SSE2 register (GCC vector extension).
   SSE2 is part of every x86-64 CPU, so kernels written with these types
   need no -march flag; each lane's operations are the same correctly
   rounded ones as scalar code, so the results are bitwise the same.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_DOUBLE2_H
#define GRANWAVE_DOUBLE2_H

#include <cmath>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace granwave {

typedef double double2 __attribute__((vector_size(2 * sizeof(double))));
// what a comparison of two double2 gives: all bits set in a true lane
typedef long mask2 __attribute__((vector_size(2 * sizeof(long))));

inline double2 sqrt2(double2 a)
{
#ifdef __SSE2__
  return _mm_sqrt_pd(a);
#else
  return double2{std::sqrt(a[0]), std::sqrt(a[1])};
#endif
}

// a where lane k of mask is true, else +0
inline double2 keep2(double2 a, long mask)
{
  return (double2) ((mask2) a & mask2{mask, mask});
}

}    // namespace granwave

#endif
