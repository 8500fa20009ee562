/* ----------------------------------------------------------------------
   granwave: the 2D bond loop with four bonds per iteration, compiled with
   -mavx2 (CMakeLists.txt) and only called on CPUs that have AVX2. This
   file uses nothing but the double4 instantiation, so no AVX2 code can
   stand in for a function the rest of the build also compiles.
------------------------------------------------------------------------- */

#include "hertz_bonds.h"

int granwave::hertz_bonds_2d_avx2(bool damp, bool newton_pair, const BondIndex *bond,
                                  int nbonds, const BondConstants *coeffs, int stride,
                                  const double *x, const double *v, const double *radius,
                                  double *f, int nlocal)
{
  using granwave::double4;
  if (damp)
    return newton_pair ? hertz_bonds_2d<true, true, double4>(bond, nbonds, coeffs, stride, x, v,
                                                              radius, f, nlocal)
                       : hertz_bonds_2d<true, false, double4>(bond, nbonds, coeffs, stride, x,
                                                               v, radius, f, nlocal);
  return newton_pair ? hertz_bonds_2d<false, true, double4>(bond, nbonds, coeffs, stride, x, v,
                                                             radius, f, nlocal)
                     : hertz_bonds_2d<false, false, double4>(bond, nbonds, coeffs, stride, x, v,
                                                              radius, f, nlocal);
}
