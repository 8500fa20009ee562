/* -*- c++ -*- ----------------------------------------------------------
   granwave: compute contact/local, one row per bond of pair_style
   hertz/lattice: atom IDs, overlap, elastic normal force and direction
   (Melin, PRE 49, 2353 (1994), Fig. 1). See doc/compute_contact_local.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(contact/local,ComputeContactLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_CONTACT_LOCAL_H
#define LMP_COMPUTE_CONTACT_LOCAL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeContactLocal : public Compute {
 public:
  static constexpr int NCOL = 5;    // id1 id2 overlap force angle

  ComputeContactLocal(class LAMMPS *, int, char **);
  ~ComputeContactLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  class PairHertzLattice *pair;    // the force law and the topology
  int nmax;                        // rows allocated in array
  double **array;

  template <class Visit> void for_each_bond(Visit visit);
};

}    // namespace LAMMPS_NS

#endif
#endif
