/* -*- c++ -*- ----------------------------------------------------------
   granwave: how many atoms two groups share, over all processors; for
   the checks of fixes that must not act on the same atoms as another.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_GROUP_OVERLAP_H
#define GRANWAVE_GROUP_OVERLAP_H

#include "atom.h"
#include "lmptype.h"
#include "pointers.h"

#include <mpi.h>

namespace granwave {

inline LAMMPS_NS::bigint group_overlap(LAMMPS_NS::LAMMPS *lmp, int groupbit1, int groupbit2)
{
  const int *mask = lmp->atom->mask;
  LAMMPS_NS::bigint n = 0, nall = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    if ((mask[i] & groupbit1) && (mask[i] & groupbit2)) n++;
  MPI_Allreduce(&n, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  return nall;
}

}    // namespace granwave

#endif
