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

#include "hertz_bonds.h"
#include "hertz_kernel.h"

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

  // State of the contacts of this proc's atoms, for the energy ledger and
  // the stability guard (src/pair_hertz_lattice_contacts.cpp). Sums count
  // each bond once over all procs; maxima are over this proc's atoms. The
  // caller reduces across procs, and refreshes ghosts (comm->forward_comm)
  // if x or v changed since the forces were computed.
  struct ContactSummary {
    double elastic;          // sum of (2/5) g d^2.5
    double dissipation_n;    // normal dissipation rate, sum gamma_n m_eff (u.vij)^2
    double dissipation_s;    // tangential, sum gamma_s m_eff |vij - (u.vij) u|^2
    double omega_sq;         // Gershgorin bound of omega_max^2 (stability_kernel.h)
    double gamma;            // Gershgorin bound of the largest damping rate
    double omega_contact;    // largest sqrt(k / m_eff) of one loaded contact
    double overlap;          // largest d / min(Ri, Rj)
    tagint overlap_tags[2];  // the pair with that overlap
  };
  // drive_bits/drive_dims: groups and components of prescribed motion; for
  // each, drive_force[k] gets the pair force summed over its atoms
  void contact_summary(ContactSummary &, const std::vector<int> &drive_bits,
                       const std::vector<int> &drive_dims, double *drive_force) const;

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
