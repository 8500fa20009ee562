/* -*- c++ -*- ----------------------------------------------------------
   granwave: packed doubles for the hot loops (GCC vector extension).
   double2 is one SSE2 register, part of every x86-64 CPU, so kernels
   written with it need no -march flag; double4 (AVX) exists only in a
   translation unit compiled for AVX2 (src/hertz_bonds_avx2.cpp), called
   when the CPU has it. Each lane does the same correctly rounded
   operations as scalar code (no FMA), so results are bitwise the same.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_SIMD_H
#define GRANWAVE_SIMD_H

#include <cmath>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#ifdef __AVX__
#include <immintrin.h>
#endif

namespace granwave {

typedef double double2 __attribute__((vector_size(2 * sizeof(double))));

inline double2 sqrt_lanes(double2 a)
{
#ifdef __SSE2__
  return _mm_sqrt_pd(a);
#else
  return double2{std::sqrt(a[0]), std::sqrt(a[1])};
#endif
}

#ifdef __AVX__
typedef double double4 __attribute__((vector_size(4 * sizeof(double))));

inline double4 sqrt_lanes(double4 a)
{
  return _mm256_sqrt_pd(a);
}
#endif

}    // namespace granwave

#endif
