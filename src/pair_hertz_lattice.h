/* -*- c++ -*- ----------------------------------------------------------
   granwave: Hertz contacts with viscous dissipation over a bond topology
   that is frozen at the start of the first run (Melin, PRE 49, 2353).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(hertz/lattice,PairHertzLattice);
// clang-format on
#else

#ifndef LMP_PAIR_HERTZ_LATTICE_H
#define LMP_PAIR_HERTZ_LATTICE_H

#include "atom.h"
#include "pair.h"

#include "fix_lattice_bonds.h"
#include "hertz_bonds.h"
#include "hertz_kernel.h"

#include <cmath>
#include <vector>

namespace LAMMPS_NS {

class PairHertzLattice : public Pair {
 public:
  // ID of the internal fix that stores the topology
  static constexpr const char *FIX_ID = "HERTZ_LATTICE_BONDS";

  PairHertzLattice(class LAMMPS *);
  ~PairHertzLattice() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  double memory_usage() override;

  // the constants of the bond between local atoms i and j (hertz_kernel.h)
  granwave::BondLaw bond_law(int i, int j) const
  {
    const int it = atom->type[i], jt = atom->type[j];
    return granwave::bond_law(Y[it][jt], gamma_n[it][jt], gamma_s[it][jt], atom->radius[i],
                              atom->radius[j], atom->rmass[i], atom->rmass[j]);
  }
  // the frozen topology (created at init_style)
  class FixLatticeBonds *topology() const { return fix_bonds; }

  // A loaded bond as for_each_contact shows it: owned atom i and partner j
  // (owned or ghost), del = xi - xj, rsq = |del|^2, r = |del|, radsum =
  // Ri + Rj, overlap d = radsum - r > 0, and the bond's force law
  struct Contact {
    int i, j;
    tagint jtag;
    double del[3];
    double rsq, r, radsum, d;
    granwave::BondLaw law;
  };
  // visit(c) for every loaded bond of every owned atom, in the topology's
  // order (an atom's bonds together), from each end the bond has on this
  // proc; bonds whose beads do not touch are skipped. The caller refreshes
  // ghosts (comm->forward_comm) if x changed since the forces were computed.
  template <class Visit> void for_each_contact(Visit visit) const
  {
    if (!fix_bonds || !fix_bonds->built) return;
    double **x = atom->x;
    const double *radius = atom->radius;
    fix_bonds->for_each_partner([&](int i, int j, tagint jtag) {
      Contact c;
      c.i = i;
      c.j = j;
      c.jtag = jtag;
      for (int k = 0; k < 3; ++k) c.del[k] = x[i][k] - x[j][k];
      c.rsq = c.del[0] * c.del[0] + c.del[1] * c.del[1] + c.del[2] * c.del[2];
      c.radsum = radius[i] + radius[j];
      if (c.rsq >= c.radsum * c.radsum) return;
      c.r = std::sqrt(c.rsq);
      c.d = c.radsum - c.r;
      c.law = bond_law(i, j);
      visit(c);
    });
  }

 protected:
  double tolerance;    // bond if r < (1 + tolerance) (Ri + Rj) at set-up
  int unbonded_error;  // 1: a non-bonded contact is an error, 0: a warning
  int check_every;     // steps between non-bonded contact checks, 0 = never
  double **Y, **gamma_n, **gamma_s;
  int damping;      // 1 if any gamma > 0: selects the dissipative kernel
  int avx2;         // 1 if the CPU runs the four-bond AVX2 loop
  double maxrad;    // largest atom radius, sets the ghost cutoff
  class FixLatticeBonds *fix_bonds;

  // bonds this proc computes and the constants of their force law, one
  // entry per bond or a single one shared by all; valid for one neighbor
  // build (local indices change at reneighboring)
  std::vector<granwave::BondIndex> bonds;
  std::vector<granwave::BondConstants> bond_coeffs;
  bigint bonds_ncalls;    // neighbor->ncalls when bonds was built

  void allocate();
  void check_unbonded();
  void build_bond_list();
  template <int EVFLAG, int DAMP, int NEWTON_PAIR, int DIM> void eval();
};

}    // namespace LAMMPS_NS

#endif
#endif
