/* -*- c++ -*- ----------------------------------------------------------
   granwave: packed doubles for the hot loops (GCC vector extension).
   double2 is one SSE2 register, part of every x86-64 CPU, so kernels
   written with it need no -march flag; double4 (AVX) is used only in code
   compiled for AVX2 (src/*_avx2.cpp), called when the CPU has it. Each lane does the same
   correctly rounded operations as scalar code (no FMA), so results are
   bitwise the same.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_SIMD_H
#define GRANWAVE_SIMD_H

#include <cmath>
#include <cstdlib>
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

// bit k set where lane k of a comparison is true (its lanes are all ones
// or all zeros)
inline int lane_bits(const decltype(double2{} < double2{}) &mask)
{
#ifdef __SSE2__
  return _mm_movemask_pd((__m128d) mask);
#else
  return (mask[0] ? 1 : 0) | (mask[1] ? 2 : 0);
#endif
}

// (code with double4 arithmetic belongs in functions compiled for AVX2)
typedef double double4 __attribute__((vector_size(4 * sizeof(double))));

#ifdef __AVX__
inline double4 sqrt_lanes(double4 a)
{
  return _mm256_sqrt_pd(a);
}

inline int lane_bits(const decltype(double4{} < double4{}) &mask)
{
  return _mm256_movemask_pd((__m256d) mask);
}
#endif

#if defined(GRANWAVE_AVX2)
// the AVX2 loops run unless the CPU lacks AVX2 or the environment sets
// GRANWAVE_NO_AVX2 (the two paths give the same bits; tests compare them)
inline bool use_avx2()
{
  return __builtin_cpu_supports("avx2") && !std::getenv("GRANWAVE_NO_AVX2");
}
#endif

}    // namespace granwave

#endif
