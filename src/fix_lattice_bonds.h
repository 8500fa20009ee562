/* -*- c++ -*- ----------------------------------------------------------
   granwave: the frozen bond topology of pair_style hertz/lattice, its one
   owner. Internal fix, created by the pair style. It freezes the bonds
   (partner atom IDs per atom), checks for contacts outside them, and is
   the one way to visit a bead's bonds (pair, its for_each_contact, compute
   contact/local). The partner lists migrate with their atoms, follow atom
   sorting and are written to restart files, like fix NEIGH_HISTORY does
   for pair granular.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(LATTICE_BONDS,FixLatticeBonds);
// clang-format on
#else

#ifndef LMP_FIX_LATTICE_BONDS_H
#define LMP_FIX_LATTICE_BONDS_H

#include "atom.h"
#include "domain.h"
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

  // every pair with r < (1 + tolerance) (Ri + Rj) becomes a bond; maxrad
  // is the largest radius of all atoms. Collective, once per system.
  void freeze(double tolerance, double maxrad);
  // touching pairs (r < Ri + Rj) that are not bonded, over all procs.
  // Collective.
  bigint unbonded_contacts(double maxrad) const;

  // visit(j, jtag) for each partner jtag of owned atom i that is here as
  // an owned or ghost atom, j its image closest to i. A partner that is
  // not even a ghost here is farther than the ghost cutoff: an open bond.
  template <class Visit> void for_each_partner_of(int i, Visit visit) const
  {
    for (int n = 0; n < npartner[i]; ++n) {
      const tagint jtag = partner[i][n];
      const int j = atom->map(jtag);
      if (j >= 0) visit(domain->closest_image(i, j), jtag);
    }
  }
  // visit(i, j, jtag) for the partners of every owned atom i: each bond is
  // visited from both ends it has on this proc
  template <class Visit> void for_each_partner(Visit visit) const
  {
    for (int i = 0; i < atom->nlocal; ++i)
      for_each_partner_of(i, [&](int j, tagint jtag) { visit(i, j, jtag); });
  }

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
