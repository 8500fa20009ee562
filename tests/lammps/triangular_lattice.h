// The lattice of the in-situ diagnostics' LAMMPS tests (test_fix_lockin,
// test_compute_wave_front, test_compute_contact_local) and the look-up of
// their fixes and computes by ID.

#ifndef GRANWAVE_TEST_TRIANGULAR_LATTICE_H
#define GRANWAVE_TEST_TRIANGULAR_LATTICE_H

#include "compute.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"

namespace granwave_test {

// NX x NY triangular lattice of 1 mm spheres laid out as inputs/in.packing
// (NX beads per row, odd rows shifted by D/2), lattice constant ${a}
inline const char *const LATTICE = R"(
units si
dimension 2
boundary f f p
atom_style sphere
atom_modify map array sort 0 0
comm_modify vel yes
variable a index 0.001
lattice hex ${a}
region box block -2 10 -1 4 -0.5 0.5
region pack block -0.1 7.6 -0.1 1.9 -0.5 0.5
create_box 1 box
create_atoms 1 region pack
reset_atom_ids sort yes
set group all diameter 0.001
set group all density 2500
timestep 3e-5
)";

constexpr int NX = 8, NY = 4;

inline LAMMPS_NS::Fix *find_fix(LAMMPS_NS::LAMMPS *lmp, const char *id)
{
  return lmp->modify->fix[lmp->modify->find_fix(id)];
}

inline LAMMPS_NS::Compute *find_compute(LAMMPS_NS::LAMMPS *lmp, const char *id)
{
  return lmp->modify->compute[lmp->modify->find_compute(id)];
}

}    // namespace granwave_test

#endif
