/* -*- c++ -*- ----------------------------------------------------------
   granwave: per-atom storage of a frozen bond topology (partner atom IDs)
   for pair_style hertz/lattice. Internal fix, created by the pair style.
   The partner lists migrate with their atoms, follow atom sorting and are
   written to restart files, like fix NEIGH_HISTORY does for pair granular.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(LATTICE_BONDS,FixLatticeBonds);
// clang-format on
#else

#ifndef LMP_FIX_LATTICE_BONDS_H
#define LMP_FIX_LATTICE_BONDS_H

#include "fix.h"

namespace LAMMPS_NS {

class FixLatticeBonds : public Fix {
 public:
  // most partners the pair style accepts (triangular lattice: 6, fcc/hcp: 12)
  static constexpr int MAXPARTNER = 12;

  FixLatticeBonds(class LAMMPS *, int, char **);
  ~FixLatticeBonds() override;
  int setmask() override;

  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  bool has_partner(int i, tagint jtag) const;
  // partner slots per atom, the same on all procs: 0 before the topology
  // is built, then the most partners of any atom
  int slots() const { return nslot; }
  void set_slots(int);

  int built;            // 1 once the topology is frozen
  double tolerance;     // pair tolerance it was frozen with; < 0 if not known
  int *npartner;        // number of bonded partners of each owned atom
  tagint **partner;     // their atom IDs, nslot per atom (nullptr if 0)

 private:
  int nslot;
  int nmax_grown;    // atoms allocated so far
};

}    // namespace LAMMPS_NS

#endif
#endif
