/* -*- c++ -*- ----------------------------------------------------------
   granwave: how granwave's styles find each other in a run. The fixes
   that are a T (a style class such as FixGear5, or an interface such as
   PrescribedMotion), in their order in Modify: a suffixed or derived style
   is found as its base would be, which a comparison of style names misses.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_FIX_LOOKUP_H
#define GRANWAVE_FIX_LOOKUP_H

#include "fix.h"
#include "modify.h"

#include <vector>

namespace granwave {

template <class T> std::vector<T *> fixes_of(LAMMPS_NS::Modify *modify)
{
  std::vector<T *> out;
  for (int m = 0; m < modify->nfix; m++)
    if (auto fix = dynamic_cast<T *>(modify->fix[m])) out.push_back(fix);
  return out;
}

}    // namespace granwave

#endif
