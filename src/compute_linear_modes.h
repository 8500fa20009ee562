/* -*- c++ -*- ----------------------------------------------------------
   granwave: compute linear/modes, normal modes of the packing's frozen
   lattice near a frequency (lattice_modes.h, checked shift-invert Lanczos):
   frequencies and participation ratios as a global array, mode shapes per
   atom. See doc/compute_linear_modes.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(linear/modes,ComputeLinearModes);
// clang-format on
#else

#ifndef LMP_COMPUTE_LINEAR_MODES_H
#define LMP_COMPUTE_LINEAR_MODES_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeLinearModes : public Compute {
 public:
  ComputeLinearModes(class LAMMPS *, int, char **);
  ~ComputeLinearModes() override;
  void init() override;
  void compute_array() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmodes;
  double target;    // frequency (Hz) the modes are nearest to
  class PairHertzLattice *pair;
  bigint solved_step;         // step of the last solve, -1 before the first
  int nmax;
  double **shapes;            // per atom: x, y of each mode
  void solve();
};

}    // namespace LAMMPS_NS

#endif
#endif
